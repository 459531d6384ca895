// The solve pool's protocol, with its workers run in this thread (serveWorker wired to createPool): every worker is
// posted the compiled module first and instantiates it instead of compiling the .wasm itself, a scene's text goes to a
// worker only when it changes, the split is even, and the joined results are scene.solveMany's; a failed load is
// each batch's error. Then warm starts: solveMany from given starts (and the pool's fromLast) begins lm at
// warmStartDamping, checked against a Solver started cold at the same pose with damping set to that value, and every
// returned pose is checked by forward kinematics.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { test } from 'node:test';
import { createSolvePool, loadIkplay } from 'ikplay';
import createIkplayCore from '../../wasm_bindings/dist/ikplay_core.mjs';
import { apiOnModule } from '../../wasm_bindings/loader.mjs';
import { createPool, serveWorker } from '../../wasm_bindings/solve-pool.mjs';
import { movingTargets } from './fixtures.mjs';

const ik = await loadIkplay();
const ur5 = readFileSync(new URL('../../bench/robots/ur5.json', import.meta.url), 'utf8');
const wasm = new URL('../../wasm_bindings/dist/ikplay_core.wasm', import.meta.url);
const OPTIONS = { method: 'lm', timeBudgetMs: 0, positionTolerance: 1e-4, orientationTolerance: 1e-4 };
const KEYS = ['poses', 'statuses', 'errors', 'iterations', 'positionErrors', 'orientationErrors'];

/** Asserts that every pose of `result` puts the tool on its target within the tolerances (forward kinematics). */
function assertReached(scene, result, { positions, quaternions }, what) {
  for (let k = 0; k < result.count; k++) {
    assert.equal(result.statusNames[result.statuses[k]], 'converged', `${what}, arm ${k}`);
    const at = scene.forwardKinematics(result.poses.subarray(k * scene.dof, (k + 1) * scene.dof)).effectors;
    const p = positions.subarray(3 * k, 3 * k + 3);
    assert.ok(Math.hypot(at[0] - p[0], at[1] - p[1], at[2] - p[2]) <= 1e-4, `${what}, arm ${k}: position`);
    const q = quaternions.subarray(4 * k, 4 * k + 4);
    const dot = Math.abs(at[3] * q[0] + at[4] * q[1] + at[5] * q[2] + at[6] * q[3]);
    assert.ok(2 * Math.acos(Math.min(1, dot)) <= 1e-4, `${what}, arm ${k}: orientation`);
  }
}

/**
 * A pool whose workers run serveWorker in this thread (messages delivered as tasks, as a port would); `load` makes a
 * worker's API from the module it was sent. Returns the pool and, per worker, the messages it was posted and the
 * modules its load was given.
 */
function inThreadPool(workers, module, load) {
  const seen = [];
  const pool = createPool(
    () => {
      const log = { messages: [], loads: [], terminated: 0 };
      seen.push(log);
      let toWorker;
      let toPool;
      serveWorker(
        (m) => (log.loads.push(m), load(m)),
        (handler) => (toWorker = handler),
        (message) => setImmediate(() => toPool(message)),
      );
      return {
        post(message) {
          log.messages.push(message);
          setImmediate(() => toWorker(message));
        },
        listen: (onMessage) => (toPool = onMessage),
        terminate: () => log.terminated++,
        idle() {},
      };
    },
    workers,
    module,
  );
  return { pool, seen };
}

test('every worker is posted the compiled module first, instantiates it, and is sent a scene text once', async () => {
  const module = await WebAssembly.compile(await readFile(wasm));
  const { pool, seen } = inThreadPool(2, Promise.resolve(module), (m) => apiOnModule(createIkplayCore, m));
  const scene = ik.loadScene(ur5);
  try {
    const arms = 9; // odd: the slices are 5 and 4 arms
    let last = new Float64Array(arms * scene.dof).fill(0.3);
    for (let f = 0; f < 3; f++) {
      const targets = movingTargets(scene, arms, f);
      const here = scene.solveMany({ ...targets, starts: last }, OPTIONS);
      const split = await pool.solveMany(ur5, f === 0 ? { ...targets, starts: last } : targets, {
        ...OPTIONS,
        fromLast: true,
      });
      for (const key of KEYS) assert.deepEqual(Array.from(split[key]), Array.from(here[key]), `frame ${f}: ${key}`);
      assertReached(scene, split, targets, `frame ${f}`);
      last = here.poses;
    }
    for (const [w, log] of seen.entries()) {
      assert.deepEqual(Object.keys(log.messages[0]), ['module'], `worker ${w}: the module comes first`);
      assert.equal(log.messages[0].module, module, `worker ${w}: the pool's compiled module`);
      assert.deepEqual(log.loads, [module], `worker ${w} instantiated that module, once`);
      const batches = log.messages.slice(1);
      assert.equal(batches.length, 3);
      assert.equal(batches[0].sceneText, ur5, `worker ${w}: the first batch carries the scene`);
      assert.ok(
        batches.slice(1).every((b) => !('sceneText' in b)),
        `worker ${w}: later batches do not`,
      );
    }
    // An even split: 5 arms and 4.
    assert.deepEqual(
      seen.map((log) => log.messages[1].targets.positions.length / 3),
      [5, 4],
    );
    // Another scene is sent, and the next batch of the first scene sends its text again.
    const other = { ...JSON.parse(ur5), name: 'another UR5' };
    const targets = movingTargets(scene, 4, 9);
    const a = await pool.solveMany(other, targets, OPTIONS);
    const b = await pool.solveMany(ur5, targets, OPTIONS);
    assert.deepEqual(Array.from(a.poses), Array.from(b.poses));
    assert.deepEqual(Array.from(b.poses), Array.from(scene.solveMany(targets, OPTIONS).poses));
    assert.equal(seen[0].messages.at(-1).sceneText, ur5);
    // terminate() ends every worker, once, and the pool refuses work after it.
    pool.terminate();
    assert.deepEqual(
      seen.map((log) => log.terminated),
      [1, 1],
    );
    await assert.rejects(pool.solveMany(ur5, targets, OPTIONS), /^Error: pool: used after terminate/);
  } finally {
    pool.terminate();
    scene.dispose();
  }
});

test('a worker whose module fails to load rejects each batch with the failure; none sent: it loads itself', async () => {
  const failing = inThreadPool(2, Promise.reject(new Error('compile failed')), async (m) => {
    assert.equal(m, null, 'a failed compile is sent as no module');
    throw new Error('ikplay: cannot load the WebAssembly module from here');
  });
  const scene = ik.loadScene(ur5);
  try {
    const targets = movingTargets(scene, 4, 0);
    await assert.rejects(failing.pool.solveMany(ur5, targets, OPTIONS), /^Error: ikplay: cannot load the WebAssembly/);
    await assert.rejects(failing.pool.solveMany(ur5, targets, OPTIONS), /^Error: ikplay: cannot load the WebAssembly/);
    const own = inThreadPool(2, null, (m) => (assert.equal(m, null), loadIkplay({ wasmUrl: wasm })));
    const result = await own.pool.solveMany(ur5, targets, OPTIONS);
    assert.deepEqual(Array.from(result.poses), Array.from(scene.solveMany(targets, OPTIONS).poses));
    own.pool.terminate();
  } finally {
    failing.pool.terminate();
    scene.dispose();
  }
});

test('warm starts begin lm at warmStartDamping: as a cold Solver at that pose with damping set to it', () => {
  const scene = ik.loadScene(ur5);
  const arms = 12;
  const solver = scene.createSolver({
    ...OPTIONS,
    damping: 1e-3,
    targets: [{ effector: 'tool', position: [0.3, 0, 0.3] }],
  });
  try {
    assert.equal(ik.solverDefaults.warmStartDamping, 1e-3);
    assert.ok(ik.solverMethods.find((m) => m.name === 'lm').parameters.some((p) => p.name === 'warmStartDamping'));
    let last = new Float64Array(arms * scene.dof).fill(0.3);
    let warmIterations = 0;
    let asColdIterations = 0;
    for (let f = 0; f < 4; f++) {
      const targets = movingTargets(scene, arms, f);
      const warm = scene.solveMany({ ...targets, starts: last }, OPTIONS);
      // The same starts with warmStartDamping = damping's 0.1: what every start took before.
      const asCold = scene.solveMany({ ...targets, starts: last }, { ...OPTIONS, warmStartDamping: 0.1 });
      for (let k = 0; k < arms; k++) {
        // The oracle: a Solver reset to the arm's start (a cold start) with damping = the warm-start default.
        solver.setTargets([
          {
            effector: 'tool',
            position: targets.positions.subarray(3 * k, 3 * k + 3),
            quaternion: targets.quaternions.subarray(4 * k, 4 * k + 4),
          },
        ]);
        solver.reset(last.subarray(k * scene.dof, (k + 1) * scene.dof));
        const one = solver.solve();
        assert.deepEqual(Array.from(warm.poses.subarray(k * scene.dof, (k + 1) * scene.dof)), Array.from(one.pose));
        assert.equal(warm.iterations[k], one.iterations, `frame ${f}, arm ${k}`);
        warmIterations += warm.iterations[k];
        asColdIterations += asCold.iterations[k];
      }
      assertReached(scene, warm, targets, `frame ${f}`);
      assertReached(scene, asCold, targets, `frame ${f}, warmStartDamping 0.1`);
      last = warm.poses;
    }
    assert.ok(warmIterations < asColdIterations, `${warmIterations} trials warm, ${asColdIterations} at 0.1`);
    // Cold starts (every target from options.pose) do not read warmStartDamping.
    const targets = movingTargets(scene, arms, 7);
    const pose = new Float64Array(scene.dof).fill(0.3);
    const cold = scene.solveMany(targets, { ...OPTIONS, pose });
    const coldOther = scene.solveMany(targets, { ...OPTIONS, pose, warmStartDamping: 0.5 });
    for (const key of KEYS) assert.deepEqual(Array.from(coldOther[key]), Array.from(cold[key]), key);
  } finally {
    solver.dispose();
    scene.dispose();
  }
});

test("the package's pool with fromLast starts lm warm, as solveMany from the last poses does", async () => {
  const scene = ik.loadScene(ur5);
  const arms = 7;
  const pool = createSolvePool({ workers: 2 });
  try {
    let last = new Float64Array(arms * scene.dof).fill(0.3);
    for (let f = 0; f < 3; f++) {
      const targets = movingTargets(scene, arms, f);
      const here = scene.solveMany({ ...targets, starts: last }, OPTIONS);
      const split = await pool.solveMany(scene, f === 0 ? { ...targets, starts: last } : targets, {
        ...OPTIONS,
        fromLast: true,
      });
      for (const key of KEYS) assert.deepEqual(Array.from(split[key]), Array.from(here[key]), `frame ${f}: ${key}`);
      assertReached(scene, split, targets, `frame ${f}`);
      last = here.poses;
    }
  } finally {
    pool.terminate();
    scene.dispose();
  }
});
