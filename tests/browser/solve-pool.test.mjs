// The package's solve pool in headless Chromium (module Web Workers, the page's compiled module posted to them):
// createSolvePool's results for a small crowd followed over frames with fromLast equal the page's own one-thread
// scene.solveMany from the same starts, value for value, and every returned pose is checked here under Node by the
// package's forward kinematics. The bench page measures the pool but falls back to its own workers when the pool
// fails, so this is where a pool broken in browsers shows.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { startBrowser } from './harness.mjs';
import { loadIkplay } from '../../wasm_bindings/node.mjs';
import { movingTargets } from '../package/fixtures.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));
const ur5 = readFileSync(new URL('../../bench/robots/ur5.json', import.meta.url), 'utf8');
const OPTIONS = { method: 'lm', timeBudgetMs: 0, positionTolerance: 1e-4, orientationTolerance: 1e-4 };
const KEYS = ['poses', 'statuses', 'errors', 'iterations', 'positionErrors', 'orientationErrors'];

test("createSolvePool in Chromium: fromLast frames equal the page's one-thread solveMany, and reach their targets", async () => {
  const ik = await loadIkplay();
  const scene = ik.loadScene(ur5);
  const browser = await startBrowser({ root });
  try {
    const arms = 9; // odd: slices of 5 and 4 arms
    const frames = [0, 1, 2].map((f) => movingTargets(scene, arms, f));
    const page = await browser.open('bench/browser/index.html');
    const runs = await page.evaluate(
      async ({ ur5, frames, options, arms }) => {
        const entry = await import('/wasm_bindings/browser.mjs');
        const ik = await entry.loadIkplay();
        const here = ik.loadScene(ur5);
        const pool = entry.createSolvePool({ workers: 2 });
        const plain = (r) =>
          Object.fromEntries(Object.entries(r).map(([k, v]) => [k, ArrayBuffer.isView(v) ? [...v] : v]));
        try {
          let last = new Float64Array(arms * here.dof).fill(0.3);
          const out = [];
          for (const [f, t] of frames.entries()) {
            const targets = {
              positions: Float64Array.from(t.positions),
              quaternions: Float64Array.from(t.quaternions),
            };
            const one = here.solveMany({ ...targets, starts: last }, options);
            const split = await pool.solveMany(ur5, f === 0 ? { ...targets, starts: last } : targets, {
              ...options,
              fromLast: true,
            });
            out.push({ one: plain(one), split: plain(split) });
            last = one.poses;
          }
          return out;
        } finally {
          pool.terminate();
          here.dispose();
        }
      },
      {
        ur5,
        frames: frames.map((t) => ({ positions: [...t.positions], quaternions: [...t.quaternions] })),
        options: OPTIONS,
        arms,
      },
    );
    assert.deepEqual(page.consoleErrors, []);
    for (const [f, { one, split }] of runs.entries()) {
      assert.equal(split.count, arms, `frame ${f}: count`);
      for (const key of KEYS) assert.deepEqual(split[key], one[key], `frame ${f}: ${key}`);
      const { positions, quaternions } = frames[f];
      for (let k = 0; k < arms; k++) {
        assert.equal(split.statusNames[split.statuses[k]], 'converged', `frame ${f}, arm ${k}`);
        const at = scene.forwardKinematics(split.poses.slice(k * scene.dof, (k + 1) * scene.dof)).effectors;
        const p = positions.subarray(3 * k, 3 * k + 3);
        assert.ok(Math.hypot(at[0] - p[0], at[1] - p[1], at[2] - p[2]) <= 1e-4, `frame ${f}, arm ${k}: position`);
        const q = quaternions.subarray(4 * k, 4 * k + 4);
        const dot = Math.abs(at[3] * q[0] + at[4] * q[1] + at[5] * q[2] + at[6] * q[3]);
        assert.ok(2 * Math.acos(Math.min(1, dot)) <= 1e-4, `frame ${f}, arm ${k}: orientation`);
      }
    }
  } finally {
    await browser.close();
    scene.dispose();
  }
});
