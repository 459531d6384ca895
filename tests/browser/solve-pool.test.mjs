// The package's solve pool in headless Chromium (module Web Workers, the page's compiled module posted to them), on a
// page that is not cross-origin isolated (batches by message) and on one that is (batches through shared memory):
// createSolvePool's results for a small crowd followed over frames with fromLast equal the page's own one-thread
// scene.solveMany from the same starts, value for value, and every returned pose is checked here under Node by the
// package's forward kinematics; a worker's error rejects the call with its message and the pool goes on. The bench
// page measures the pool but falls back to its own workers when the pool fails, so this is where a pool broken in
// browsers shows.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { isolate, startBrowser } from './harness.mjs';
import { loadIkplay } from '../../wasm_bindings/node.mjs';
import { movingTargets } from '../package/fixtures.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));
const ur5 = readFileSync(new URL('../../bench/robots/ur5.json', import.meta.url), 'utf8');
const OPTIONS = { method: 'lm', timeBudgetMs: 0, positionTolerance: 1e-4, orientationTolerance: 1e-4 };
const KEYS = ['poses', 'statuses', 'errors', 'iterations', 'positionErrors', 'orientationErrors'];

/**
 * In the page: a crowd of `arms` followed over `frames` with the pool's fromLast and with the page's one-thread
 * solveMany; then a frame with a bad number (the pool's error and one thread's) and one more frame. Returns the
 * results, the messages posted to the workers per frame, the two errors and whether the page was isolated.
 */
async function inPage(page, { frames, arms }) {
  return page.evaluate(
    async ({ ur5, frames, options, arms }) => {
      let posts = 0;
      const post = Worker.prototype.postMessage;
      Worker.prototype.postMessage = function (...args) {
        posts++;
        return post.apply(this, args);
      };
      const entry = await import('/wasm_bindings/browser.mjs');
      const ik = await entry.loadIkplay();
      const here = ik.loadScene(ur5);
      const pool = entry.createSolvePool({ workers: 2 });
      const plain = (r) =>
        Object.fromEntries(Object.entries(r).map(([k, v]) => [k, ArrayBuffer.isView(v) ? [...v] : v]));
      const asTargets = (t) => ({
        positions: Float64Array.from(t.positions),
        quaternions: Float64Array.from(t.quaternions),
      });
      try {
        let last = new Float64Array(arms * here.dof).fill(0.3);
        const out = [];
        const follow = async (f, t) => {
          const targets = asTargets(t);
          const one = here.solveMany({ ...targets, starts: last }, options);
          const before = posts;
          const split = await pool.solveMany(ur5, f === 0 ? { ...targets, starts: last } : targets, {
            ...options,
            fromLast: true,
          });
          out.push({ one: plain(one), split: plain(split), posts: posts - before });
          last = one.poses;
        };
        for (const [f, t] of frames.slice(0, -1).entries()) await follow(f, t);
        // A bad number in the first worker's slice: the call rejects with that worker's error.
        const bad = asTargets(frames.at(-1));
        bad.positions[4] = NaN;
        const errors = {};
        try {
          here.solveMany(bad, options);
        } catch (error) {
          errors.one = error.message;
        }
        const before = posts;
        await pool.solveMany(ur5, bad, { ...options, fromLast: true }).catch((error) => (errors.pool = error.message));
        errors.posts = posts - before;
        // The pool goes on: a frame with fresh starts (not fromLast) is one thread's.
        const again = asTargets(frames[0]);
        const one = here.solveMany(again, options);
        const split = await pool.solveMany(ur5, again, options);
        return { out, errors, after: { one: plain(one), split: plain(split) }, isolated: crossOriginIsolated };
      } finally {
        Worker.prototype.postMessage = post;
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
}

/** Asserts one frame's results: the pool's equal one thread's, and every pose reaches its targets. */
function assertFrame(scene, { one, split }, { positions, quaternions }, arms, what) {
  assert.equal(split.count, arms, `${what}: count`);
  assert.deepEqual(Object.keys(split).sort(), Object.keys(one).sort(), `${what}: members`);
  for (const key of Object.keys(one)) assert.deepEqual(split[key], one[key], `${what}: ${key}`);
  for (let k = 0; k < arms; k++) {
    assert.equal(split.statusNames[split.statuses[k]], 'converged', `${what}, arm ${k}`);
    const at = scene.forwardKinematics(split.poses.slice(k * scene.dof, (k + 1) * scene.dof)).effectors;
    const p = positions.subarray(3 * k, 3 * k + 3);
    assert.ok(Math.hypot(at[0] - p[0], at[1] - p[1], at[2] - p[2]) <= 1e-4, `${what}, arm ${k}: position`);
    const q = quaternions.subarray(4 * k, 4 * k + 4);
    const dot = Math.abs(at[3] * q[0] + at[4] * q[1] + at[5] * q[2] + at[6] * q[3]);
    assert.ok(2 * Math.acos(Math.min(1, dot)) <= 1e-4, `${what}, arm ${k}: orientation`);
  }
}

for (const isolated of [false, true]) {
  const way = isolated ? 'a cross-origin isolated page, through shared memory' : 'a page not isolated, by message';
  test(`createSolvePool in Chromium on ${way}: fromLast frames equal the page's one-thread solveMany`, async () => {
    const ik = await loadIkplay();
    const scene = ik.loadScene(ur5);
    const browser = await startBrowser({ root });
    try {
      if (isolated) await isolate(browser.context); // as the bench page is served (bench/chromium.mjs)
      const arms = 9; // odd: slices of 5 and 4 arms
      const frames = [0, 1, 2, 3, 4].map((f) => movingTargets(scene, arms, f));
      const page = await browser.open('bench/browser/index.html');
      const run = await inPage(page, { frames, arms });
      assert.deepEqual(page.consoleErrors, []);
      assert.equal(run.isolated, isolated);
      for (const [f, frame] of run.out.entries()) {
        assertFrame(scene, frame, frames[f], arms, `frame ${f}`);
        // Frame 0 posts the module and the batch (with the regions when shared) to each worker; later frames post
        // one message to each only without shared memory.
        assert.equal(frame.posts, f === 0 ? 4 : isolated ? 0 : 2, `frame ${f}: messages posted`);
      }
      assert.match(run.errors.one, /^positions\[4\]: must be a finite number/);
      assert.equal(run.errors.pool, run.errors.one, "the worker's error");
      assert.equal(run.errors.posts, isolated ? 0 : 2, 'the refused frame: messages posted');
      assertFrame(scene, run.after, frames[0], arms, 'after the error');
    } finally {
      await browser.close();
      scene.dispose();
    }
  });
}
