// The solve pool's protocol, with its workers run in this thread (serveWorker wired to createPool): every worker is
// posted the compiled module first and instantiates it instead of compiling the .wasm itself, a scene's text goes to a
// worker only when it changes, the split is even, and the joined results are scene.solveMany's; a failed load is
// each batch's error. Then both transports with real worker threads (messages; shared memory with Atomics): a crowd
// followed with fromLast, scene and option changes, growing batches, a worker's error, calls made before the last
// one's results and terminate() mid-batch, every result value for value one-thread scene.solveMany's. Then warm
// starts: solveMany from given starts (and the pool's fromLast) begins lm at warmStartDamping, checked against a
// Solver started cold at the same pose with damping set to that value, and every returned pose is checked by forward
// kinematics.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { Worker } from 'node:worker_threads';
import { test } from 'node:test';
import { createSolvePool, loadIkplay } from 'ikplay';
import createIkplayCore from '../../wasm_bindings/dist/ikplay_core.mjs';
import { apiOnModule } from '../../wasm_bindings/loader.mjs';
import { canShareMemory, createPool, serveWorker, threadPort } from '../../wasm_bindings/solve-pool.mjs';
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

/**
 * A pool of `workers` worker threads running the package's worker (as createSolvePool starts them) over `transport`
 * ('message' or 'shared'); `posts[w]` counts the messages posted to worker w.
 */
async function threadPool(workers, transport, script = '../../wasm_bindings/solve-worker-node.mjs') {
  const module = await WebAssembly.compile(await readFile(wasm));
  const posts = [];
  const pool = createPool(
    () => {
      const port = threadPort(new Worker(new URL(script, import.meta.url)));
      const w = posts.push(0) - 1; // messages posted to each worker
      return { ...port, post: (message, transfer) => (posts[w]++, port.post(message, transfer)) };
    },
    workers,
    module,
    { shared: transport === 'shared' },
  );
  return { pool, posts };
}

/** Asserts that `split` is `one` value for value (every array of solveMany's result, and its other members). */
function assertSame(split, one, what) {
  assert.deepEqual(Object.keys(split).sort(), Object.keys(one).sort(), `${what}: members`);
  for (const [key, value] of Object.entries(one)) {
    if (ArrayBuffer.isView(value)) {
      assert.equal(split[key].constructor, value.constructor, `${what}: ${key}'s type`);
      assert.ok(!(split[key].buffer instanceof SharedArrayBuffer), `${what}: ${key} is the caller's own`);
      assert.deepEqual(Array.from(split[key]), Array.from(value), `${what}: ${key}`);
    } else assert.deepEqual(split[key], value, `${what}: ${key}`);
  }
}

test('Node can share memory with its workers: createSolvePool takes the shared transport', () => {
  assert.equal(canShareMemory(), true);
});

for (const transport of ['message', 'shared']) {
  const over = transport === 'shared' ? 'shared memory' : 'messages';
  test(`real worker threads over ${over}: a followed crowd, scene and option changes, growing batches`, async () => {
    const { pool, posts } = await threadPool(2, transport);
    const scene = ik.loadScene(ur5);
    const other = { ...JSON.parse(ur5), name: 'another UR5' };
    const otherScene = ik.loadScene(JSON.stringify(other));
    // Messages posted since the last look, per worker.
    let seen = [0, 0];
    const posted = () => {
      const now = posts.map((n, w) => n - seen[w]);
      seen = [...posts];
      return now;
    };
    try {
      const arms = 9;
      let last = new Float64Array(arms * scene.dof).fill(0.3);
      // Frame 0 goes by message (the scene, and the region when shared); when shared, later frames go through the
      // regions, no message at all.
      for (let f = 0; f < 5; f++) {
        const targets = movingTargets(scene, arms, f);
        const one = scene.solveMany({ ...targets, starts: last }, OPTIONS);
        const split = await pool.solveMany(ur5, f === 0 ? { ...targets, starts: last } : targets, {
          ...OPTIONS,
          fromLast: true,
        });
        assertSame(split, one, `frame ${f}`);
        assertReached(scene, split, targets, `frame ${f}`);
        last = one.poses;
        const sent = posted();
        if (f === 0) assert.deepEqual(sent, [2, 2], 'frame 0: the module and the batch');
        else if (transport === 'message') assert.deepEqual(sent, [1, 1], `frame ${f}: one message each`);
        else assert.deepEqual(sent, [0, 0], `frame ${f}: no message`);
      }
      // Another scene goes by message; back to the first, its kept poses go on (they are kept per scene).
      const targets = movingTargets(scene, arms, 5);
      assertSame(await pool.solveMany(other, targets, OPTIONS), otherScene.solveMany(targets, OPTIONS), 'other');
      assert.deepEqual(posted(), [1, 1]);
      const one = scene.solveMany({ ...targets, starts: last }, OPTIONS);
      assertSame(await pool.solveMany(ur5, targets, { ...OPTIONS, fromLast: true }), one, 'back, fromLast');
      assert.deepEqual(posted(), [1, 1]);
      // Other options (here the method) go by message, then through the regions.
      const dls = { ...OPTIONS, method: 'dls', maxIterations: 60 };
      for (let i = 0; i < 2; i++) {
        assertSame(await pool.solveMany(ur5, targets, dls), scene.solveMany(targets, dls), `dls ${i}`);
        assert.deepEqual(posted(), transport === 'shared' && i === 1 ? [0, 0] : [1, 1], `dls ${i}`);
      }
      // Batches of the same options: 10 targets, then 1,200 (more than a region holds: regrown and posted), with
      // and without starts, then 10 again; each pose checked against one thread's.
      const sizes = [10, 10, 1200, 1200, 10];
      for (const [i, n] of sizes.entries()) {
        const batch = movingTargets(scene, n, 20 + i);
        const starts = i % 2 ? new Float64Array(n * scene.dof).fill(0.2) : undefined;
        const input = starts ? { ...batch, starts } : batch;
        assertSame(await pool.solveMany(ur5, input, OPTIONS), scene.solveMany(input, OPTIONS), `${n} targets (${i})`);
        const sent = posted();
        // The first batch of these options is a message; the first of 1,200 when shared, the region regrown.
        const byMessage = transport === 'message' || i === 0 || i === 2;
        assert.deepEqual(sent, byMessage ? [1, 1] : [0, 0], `${n} targets (${i})`);
      }
      // warmStart: each slice follows the path from options.pose, as two one-thread calls on the halves do.
      const path = movingTargets(scene, 8, 30);
      const warm = { ...OPTIONS, warmStart: true, pose: new Float64Array(scene.dof).fill(0.3) };
      const halves = [0, 4].map((at) =>
        scene.solveMany(
          {
            positions: path.positions.slice(3 * at, 3 * at + 12),
            quaternions: path.quaternions.slice(4 * at, 4 * at + 16),
          },
          warm,
        ),
      );
      const joined = await pool.solveMany(ur5, path, warm);
      assert.deepEqual(Array.from(joined.poses), [...halves[0].poses, ...halves[1].poses]);
    } finally {
      pool.terminate();
      scene.dispose();
      otherScene.dispose();
    }
  });

  test(`real worker threads over ${over}: a worker's error rejects the call, calls made before the last one's results, terminate()`, async () => {
    const { pool, posts } = await threadPool(2, transport);
    const scene = ik.loadScene(ur5);
    try {
      const arms = 6;
      let last = new Float64Array(arms * scene.dof).fill(0.3);
      const follow = async (f) => {
        const targets = movingTargets(scene, arms, f);
        const one = scene.solveMany({ ...targets, starts: last }, OPTIONS);
        const split = await pool.solveMany(ur5, f === 0 ? { ...targets, starts: last } : targets, {
          ...OPTIONS,
          fromLast: true,
        });
        assertSame(split, one, `frame ${f}`);
        last = one.poses;
      };
      for (let f = 0; f < 3; f++) await follow(f);
      // A bad number in the first worker's slice: its solveMany's error, the same text one thread gives.
      const bad = movingTargets(scene, arms, 3);
      bad.positions[4] = NaN;
      const expected = (() => {
        try {
          scene.solveMany(bad, OPTIONS);
        } catch (error) {
          return error.message;
        }
      })();
      assert.match(expected, /^positions\[4\]: must be a finite number/);
      const sent = [...posts];
      await assert.rejects(pool.solveMany(ur5, bad, { ...OPTIONS, fromLast: true }), { message: expected });
      // Over shared memory the worker's error is its only message.
      if (transport === 'shared') assert.deepEqual(posts, sent, 'no message to the workers');
      // The pool goes on. The refused slice kept its poses; the other worker solved its slice and kept those.
      const dof = scene.dof;
      const good = scene.solveMany(
        { positions: bad.positions.slice(9), quaternions: bad.quaternions.slice(12), starts: last.slice(3 * dof) },
        OPTIONS,
      );
      last = Float64Array.of(...last.subarray(0, 3 * dof), ...good.poses);
      for (let f = 4; f < 6; f++) await follow(f);
      // Two calls at once, the caller's arrays changed right after: each result is of the arrays as they were.
      const a = movingTargets(scene, arms, 6);
      const b = movingTargets(scene, arms, 7);
      const oneA = scene.solveMany({ ...a, starts: last }, OPTIONS);
      const oneB = scene.solveMany({ ...b, starts: oneA.poses }, OPTIONS);
      const calls = [a, b].map((t) => pool.solveMany(ur5, t, { ...OPTIONS, fromLast: true }));
      a.positions.fill(0);
      b.quaternions.fill(0.5);
      const [splitA, splitB] = await Promise.all(calls);
      assertSame(splitA, oneA, 'the first of two calls');
      assertSame(splitB, oneB, 'the second');
      // terminate() with a batch out rejects it, and the workers stop (the test process ends).
      const out = pool.solveMany(ur5, movingTargets(scene, arms, 8), { ...OPTIONS, fromLast: true });
      pool.terminate();
      await assert.rejects(out, /^Error: pool: terminated/);
      await assert.rejects(pool.solveMany(ur5, a, OPTIONS), /^Error: pool: used after terminate/);
    } finally {
      pool.terminate();
      scene.dispose();
    }
  });

  test(`real worker threads over ${over}: an error about a number in a later slice names its index in the batch`, async () => {
    const { pool } = await threadPool(2, transport);
    const scene = ik.loadScene(ur5);
    try {
      const arms = 6; // 3 per worker: the second worker's numbers start at target 3
      for (const [name, index] of [
        ['positions', 3 * 4 + 1],
        ['quaternions', 4 * 5 + 2],
        ['starts', 4 * scene.dof + 2],
      ]) {
        const bad = { ...movingTargets(scene, arms, 0), starts: new Float64Array(arms * scene.dof).fill(0.3) };
        bad[name][index] = NaN;
        let expected;
        assert.throws(
          () => scene.solveMany(bad, OPTIONS),
          (error) => ((expected = error.message), true),
        );
        assert.match(expected, new RegExp(`^${name}\\[${index}\\]: `));
        await assert.rejects(pool.solveMany(ur5, bad, OPTIONS), { message: expected });
      }
    } finally {
      pool.terminate();
      scene.dispose();
    }
  });
}

test('over shared memory, a batch written while a worker that posted an error has not yet marked it is solved', async () => {
  // The worker posts a region batch's error, then stalls before it writes POSTED (slow-reply-worker.mjs): the pool,
  // told of the error by the message, has already written the next batch and RUN. Marked after its post, that worker
  // overwrote RUN with POSTED, the next batch was never solved and its call never settled.
  const { pool } = await threadPool(2, 'shared', './slow-reply-worker.mjs');
  const scene = ik.loadScene(ur5);
  try {
    const arms = 6;
    const targets = movingTargets(scene, arms, 0);
    for (let i = 0; i < 2; i++) {
      assertSame(await pool.solveMany(ur5, targets, OPTIONS), scene.solveMany(targets, OPTIONS), `batch ${i}`);
    }
    const bad = movingTargets(scene, arms, 1);
    bad.positions[4] = NaN;
    await assert.rejects(pool.solveMany(ur5, bad, OPTIONS), /^Error: positions\[4\]: must be a finite number/);
    const next = movingTargets(scene, arms, 2);
    let timer;
    const late = new Promise((resolve) => (timer = setTimeout(() => resolve('no result after 5 s'), 5000)));
    const result = await Promise.race([pool.solveMany(ur5, next, OPTIONS), late]);
    clearTimeout(timer);
    assert.notEqual(result, 'no result after 5 s');
    assertSame(result, scene.solveMany(next, OPTIONS), 'the batch after the error');
  } finally {
    pool.terminate();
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
