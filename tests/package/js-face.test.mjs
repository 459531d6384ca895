// The JS face's per-target calls (setTargets, reset, solve: plain exports, with the heap's views and the call-error
// flag read through views the JS face keeps between calls) against the same calls in a second module whose memory
// never grows, before and after the first module's memory grows (growing detaches the views the JS face kept). Fresh
// modules, so their heaps start at the initial 16 MiB.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { test } from 'node:test';
import { loadIkplay } from 'ikplay';
import { robotScene, seededRandom } from './fixtures.mjs';

const wasmBinary = await readFile(new URL('../../wasm_bindings/dist/ikplay_core.wasm', import.meta.url));
const ik = await loadIkplay({ wasmBinary });
const still = await loadIkplay({ wasmBinary }); // the oracle's module: nothing here grows its memory

/**
 * `count` targets for the scene's first effector: its frames at seeded poses within the joints' ranges, every third
 * moved 1.5 times as far from the base (out of reach: a solve that stops short, its closest pose not its last).
 */
function targetsOf(scene, count, seed) {
  const random = seededRandom(seed);
  return Array.from({ length: count }, (_, i) => {
    const pose = scene.joints.map((j) => (j.limits ? j.limits[0] + random() * (j.limits[1] - j.limits[0]) : random()));
    const { position, quaternion } = scene.frames(pose).effectors[0];
    return [{ position: i % 3 === 2 ? position.map((v) => 1.5 * v) : position, quaternion }];
  });
}

/** The per-target loop on `face` and the same calls on `oracle` (in the other module), result by result. */
function compareLoops(face, oracle, targets) {
  for (const [i, t] of targets.entries()) {
    face.setTargets(t);
    face.reset();
    const got = face.solve();
    oracle.setTargets(t);
    oracle.reset();
    const want = oracle.solve();
    assert.deepEqual(Object.keys(got).sort(), Object.keys(want).sort(), `target ${i}: fields`);
    for (const key of Object.keys(want)) assert.deepEqual(got[key], want[key], `target ${i}: ${key}`);
    statuses.add(got.status);
    if (got.pose.some((v, k) => v !== got.lastPose[k])) stoppedShort++;
  }
}
const statuses = new Set();
let stoppedShort = 0;

test('the per-target calls read the same results before and after the memory grows', () => {
  const scene = ik.loadScene(robotScene('panda.json'));
  const stillScene = still.loadScene(robotScene('panda.json'));
  // No time budget: the two solvers must take the same iterations whatever the machine's load.
  const options = { method: 'lm', timeBudgetMs: 0, maxIterations: 200 };
  const face = scene.createSolver(options);
  const oracle = stillScene.createSolver(options);
  try {
    compareLoops(face, oracle, targetsOf(scene, 40, 1));
    // 300,000 samples hold about 31 MB in the module at once (the samples, 48 bytes each, then their points,
    // directions and mask as the output's numbers, 56 bytes each): past the initial 16 MiB, so the memory grows and
    // the views kept before are detached.
    const before = ik.heapBytes();
    const samples = scene.sampleWorkspace(300000, 2);
    assert.equal(samples.points.length, 900000);
    assert.equal(ik.heapBytes(), before, 'the samples were freed once read');
    compareLoops(face, oracle, targetsOf(scene, 40, 3));
    // An error raised by a plain export is still read from the current view: the core's check of the quaternion.
    assert.throws(
      () => face.setTargets([{ position: [0.3, 0, 0.5], quaternion: [0, 0, 0, 0] }]),
      /^Error: targets\[0\]\.quaternion: must have non-zero length/,
    );
    compareLoops(face, oracle, targetsOf(scene, 5, 4));
    // The comparison covered solves that converged and solves whose closest pose is not their last.
    assert.ok(statuses.has('converged') && stoppedShort > 0, `${[...statuses]}, ${stoppedShort} stopped short`);
  } finally {
    face.dispose();
    oracle.dispose();
    scene.dispose();
    stillScene.dispose();
  }
});

test('the targets in force are those of the last accepted setTargets, whatever the number of targets', () => {
  const scene = ik.loadScene(robotScene('panda.json'));
  const solver = scene.createSolver({ targets: [{ position: [0.4, 0, 0.4] }] });
  try {
    const one = [{ effector: scene.effectors[0].name, position: [0.3, 0.1, 0.5], weight: 1, enabled: true }];
    const two = [
      { ...one[0], quaternion: [0, 0, 0, 1] },
      { ...one[0], position: [0.2, 0.2, 0.4], weight: 0.5, enabled: false },
    ];
    for (const targets of [one, two, one, two, two, one]) {
      solver.setTargets(targets);
      assert.deepEqual(solver.targets, targets);
      // A refused set (the JS face's check, then the core's) leaves them as they were.
      assert.throws(() => solver.setTargets([...targets, { position: [1, 2] }]), /position: must be 3 numbers/);
      assert.throws(() => solver.setTargets([{ position: [0, 0, 1e10] }]), /^Error: targets\[0\]\.position: /);
      assert.deepEqual(solver.targets, targets);
    }
  } finally {
    solver.dispose();
    scene.dispose();
  }
});
