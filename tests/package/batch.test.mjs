// scene.solveMany against its oracles: the same solves one at a time through a Solver, and forward kinematics of the
// poses it returns; warm starts, per-target starts, several effectors, refusals naming the field.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import { createSolvePool, loadIkplay } from 'ikplay';
import { movingTargets, twoLink } from './fixtures.mjs';

const ik = await loadIkplay();
const ur5 = JSON.parse(readFileSync(new URL('../../bench/robots/ur5.json', import.meta.url), 'utf8'));
const OPTIONS = { method: 'lm', timeBudgetMs: 0 }; // no clock: batch and single solves take the same iterations

/** Effector frames of seeded pseudo-random poses: reachable targets (positions and quaternions, packed). */
function reachableTargets(scene, count, seed) {
  let s = seed;
  const random = () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648) * 4 - 2;
  const positions = new Float64Array(3 * count);
  const quaternions = new Float64Array(4 * count);
  for (let t = 0; t < count; t++) {
    const fk = scene.forwardKinematics(Float64Array.from({ length: scene.dof }, random)).effectors;
    positions.set(fk.subarray(0, 3), 3 * t);
    quaternions.set(fk.subarray(3, 7), 4 * t);
  }
  return { positions, quaternions };
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

test('solveMany returns what one solve per target returns, and its poses reach the targets by FK', () => {
  const scene = ik.loadScene(ur5);
  const { positions, quaternions } = reachableTargets(scene, 30, 11);
  const pose = new Float64Array(scene.dof).fill(0.3);
  const batch = scene.solveMany({ positions, quaternions }, { ...OPTIONS, pose });
  assert.equal(batch.count, 30);
  assert.equal(batch.poses.length, 30 * scene.dof);
  assert.deepEqual(batch.effectors, ['tool']);
  const solver = scene.createSolver({ ...OPTIONS, pose, targets: [{ effector: 'tool', position: [0, 0, 0.5] }] });
  let converged = 0;
  for (let t = 0; t < batch.count; t++) {
    const target = {
      effector: 'tool',
      position: positions.subarray(3 * t, 3 * t + 3),
      quaternion: quaternions.subarray(4 * t, 4 * t + 4),
    };
    solver.setTargets([target], { keepPose: false });
    const one = solver.solve();
    const got = batch.poses.subarray(t * scene.dof, (t + 1) * scene.dof);
    assert.deepEqual(Array.from(got), Array.from(one.pose), `target ${t}`);
    assert.equal(batch.statusNames[batch.statuses[t]], one.status);
    assert.equal(batch.iterations[t], one.iterations);
    assert.equal(batch.errors[t], one.error);
    const reached = scene.forwardKinematics(got).effectors;
    assert.ok(Math.abs(batch.positionErrors[t] - distance(reached, target.position)) < 1e-12);
    if (one.status === 'converged') {
      converged++;
      assert.ok(distance(reached, target.position) <= 1e-5);
    }
  }
  assert.ok(converged >= 27, `${converged} of 30 converged`);
  solver.dispose();
  scene.dispose();
});

test('warmStart starts each target from the previous result, as a Solver kept going would', () => {
  const scene = ik.loadScene(twoLink());
  const count = 40;
  const positions = new Float64Array(3 * count);
  for (let t = 0; t < count; t++) positions.set([1.5 * Math.cos(0.03 * t), 1.5 * Math.sin(0.03 * t), 0], 3 * t);
  const batch = scene.solveMany({ positions }, { method: 'dls', warmStart: true });
  const solver = scene.createSolver({ method: 'dls', targets: [{ effector: 'hand', position: [1.5, 0, 0] }] });
  for (let t = 0; t < count; t++) {
    if (t > 0) solver.reset(batch.poses.subarray(2 * (t - 1), 2 * t));
    solver.setTargets([{ effector: 'hand', position: positions.subarray(3 * t, 3 * t + 3) }], { keepPose: false });
    assert.deepEqual(
      Array.from(batch.poses.subarray(2 * t, 2 * t + 2)),
      Array.from(solver.solve().pose),
      `target ${t}`,
    );
    assert.equal(batch.statusNames[batch.statuses[t]], 'converged');
  }
  solver.dispose();
  scene.dispose();
});

test('starts give every target its own start pose; several effectors are solved together', () => {
  const scene = ik.loadScene(twoLink());
  const batch = scene.solveMany(
    { positions: [1, 1, 0, 1, 1, 0], starts: new Float64Array([0.1, 1, 1.5, -1]) },
    { method: 'dls' },
  );
  assert.ok(batch.poses[1] > 0.5 && batch.poses[3] < -0.5, 'the two elbows');
  const tree = ik.loadScene({
    format: 'ikplay-scene',
    version: 1,
    links: [
      { name: 'base', parent: null, joint: { type: 'revolute', axis: [0, 0, 1] } },
      { name: 'left', parent: 'base', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
      { name: 'right', parent: 'base', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
    ],
    effectors: [
      { name: 'l', link: 'left', offset: [0, 1, 0] },
      { name: 'r', link: 'right', offset: [0, -1, 0] },
    ],
  });
  const want = tree.forwardKinematics([0.4, 0.3, -0.2]).effectors;
  const positions = [...want.subarray(0, 3), ...want.subarray(7, 10)];
  const both = tree.solveMany({ effectors: ['l', 'r'], positions }, { method: 'lm', timeBudgetMs: 0 });
  assert.equal(both.statusNames[both.statuses[0]], 'converged');
  const got = tree.forwardKinematics(both.poses).effectors;
  assert.ok(distance(got.subarray(0, 3), positions.slice(0, 3)) < 1e-5);
  assert.ok(distance(got.subarray(7, 10), positions.slice(3, 6)) < 1e-5);
  assert.equal(both.positionErrors.length, 2);
  tree.dispose();
  scene.dispose();
});

test('bad batches are Errors naming the field, and nothing stays allocated', () => {
  const scene = ik.loadScene(twoLink());
  const live = ik.liveObjects();
  const cases = [
    [{ positions: [1, 1] }, /^Error: positions: 2 numbers is not 3 per effector/],
    [{ positions: [1, NaN, 0] }, /^Error: positions\[1\]: must be a finite number/],
    [{ positions: [1, 1, 0], quaternions: [0, 0, 0] }, /^Error: quaternions: expected 4 numbers/],
    [{ positions: [1, 1, 0], quaternions: [0, 0, 0, 0] }, /^Error: quaternions\[0\.\.3\]: must have non-zero length/],
    [{ positions: [1, 1, 0], starts: [0] }, /^Error: starts: expected 2 numbers/],
    [{ positions: [1, 1, 0], effectors: ['ghost'] }, /^Error: effectors\[0\]: must name an effector/],
    [{}, /^Error: positions: required/],
  ];
  for (const [targets, message] of cases) assert.throws(() => scene.solveMany(targets, { method: 'dls' }), message);
  assert.throws(() => scene.solveMany({ positions: [1, 1, 0] }, { method: 'magic' }), /solver\.method/);
  assert.equal(ik.liveObjects(), live);
  const empty = scene.solveMany({ positions: new Float64Array(0) });
  assert.equal(empty.count, 0);
  assert.equal(scene.solveMany({ positions: [1, 1, 0] }, { method: 'dls' }).count, 1, 'still usable');
  scene.dispose();
});

test('a pool of workers solves a batch to the same results as solveMany in one thread', async () => {
  const scene = ik.loadScene(ur5);
  const { positions, quaternions } = reachableTargets(scene, 25, 5);
  const options = { ...OPTIONS, pose: new Float64Array(scene.dof).fill(0.3) };
  const here = scene.solveMany({ positions, quaternions }, options);
  const pool = createSolvePool({ workers: 2 });
  try {
    const [split, one] = await Promise.all([
      pool.solveMany(scene, { positions, quaternions }, options),
      pool.solveMany(ur5, { positions: positions.subarray(0, 3), quaternions: quaternions.subarray(0, 4) }, options),
    ]);
    assert.equal(split.count, 25);
    for (const key of ['poses', 'statuses', 'errors', 'iterations', 'positionErrors', 'orientationErrors']) {
      assert.deepEqual(Array.from(split[key]), Array.from(here[key]), key);
    }
    assert.deepEqual(Array.from(one.poses), Array.from(here.poses.subarray(0, scene.dof)));
    await assert.rejects(pool.solveMany(scene, { positions: [1, 2] }, options), /^Error: positions: 2 numbers/);
  } finally {
    pool.terminate();
    scene.dispose();
  }
});

test('a pool followed frame by frame with fromLast solves as solveMany from the last poses; FK reaches', async () => {
  const scene = ik.loadScene(ur5);
  const arms = 41; // odd: the two workers' slices differ by one arm
  const options = { ...OPTIONS, positionTolerance: 1e-4, orientationTolerance: 1e-4 };
  let last = new Float64Array(arms * scene.dof).fill(0.3);
  const pool = createSolvePool({ workers: 2 });
  try {
    for (let f = 0; f < 4; f++) {
      const targets = movingTargets(scene, arms, f);
      const here = scene.solveMany({ ...targets, starts: last }, options);
      // Only the first frame sends start poses; after it the workers start each arm from the pose they kept.
      const split = await pool.solveMany(scene, f === 0 ? { ...targets, starts: last } : targets, {
        ...options,
        fromLast: true,
      });
      assert.equal(split.count, arms);
      for (const key of ['poses', 'statuses', 'errors', 'iterations', 'positionErrors', 'orientationErrors']) {
        assert.deepEqual(Array.from(split[key]), Array.from(here[key]), `frame ${f}: ${key}`);
      }
      for (let k = 0; k < arms; k++) {
        assert.equal(split.statusNames[split.statuses[k]], 'converged', `frame ${f}, arm ${k}`);
        const at = scene.forwardKinematics(split.poses.subarray(k * scene.dof, (k + 1) * scene.dof)).effectors;
        assert.ok(distance(at, targets.positions.subarray(3 * k, 3 * k + 3)) <= 1e-4, `frame ${f}, arm ${k}`);
        const q = targets.quaternions.subarray(4 * k, 4 * k + 4);
        const dot = Math.abs(at[3] * q[0] + at[4] * q[1] + at[5] * q[2] + at[6] * q[3]);
        assert.ok(2 * Math.acos(Math.min(1, dot)) <= 1e-4, `frame ${f}, arm ${k}: orientation`);
      }
      last = here.poses;
    }
    // Another split of the same scene keeps poses of its own: it starts from options.pose, as solveMany does.
    const targets = movingTargets(scene, arms, 4);
    const alone = await pool.solveMany(scene, targets, { ...options, fromLast: true, workers: 1 });
    assert.deepEqual(Array.from(alone.poses), Array.from(scene.solveMany(targets, options).poses));
    await assert.rejects(pool.solveMany(scene, targets, { fromLast: 1 }), /^Error: fromLast: must be true or false/);
    await assert.rejects(
      pool.solveMany(scene, targets, { fromLast: true, warmStart: true }),
      /^Error: fromLast: cannot be combined with warmStart/,
    );
  } finally {
    pool.terminate();
    scene.dispose();
  }
});

test('terminate() ends the workers: a batch in flight and later calls reject, no worker port stays open', async () => {
  const pool = createSolvePool({ workers: 2 });
  const scene = ik.loadScene(ur5);
  const targets = movingTargets(scene, 10, 0);
  await pool.solveMany(scene, targets, OPTIONS); // the workers are up
  const inFlight = pool.solveMany(scene, targets, OPTIONS);
  pool.terminate();
  await assert.rejects(inFlight, /^Error: pool: terminated/);
  await assert.rejects(pool.solveMany(scene, targets, OPTIONS), /^Error: pool: used after terminate/);
  // The workers' ports close as they exit, which a loaded machine may take a while to get to.
  for (let round = 0; round < 100 && process.getActiveResourcesInfo().includes('MessagePort'); round++)
    await new Promise((resolve) => setTimeout(resolve, 50));
  assert.ok(!process.getActiveResourcesInfo().includes('MessagePort'), String(process.getActiveResourcesInfo()));
  scene.dispose();
});
