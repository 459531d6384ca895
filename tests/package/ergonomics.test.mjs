// Vectors in every form three.js and typed-array code hold them, forwardKinematics into a reused buffer, disposal by
// Symbol.dispose and by the garbage collector's safety net, and the axis a joint gets without one.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { test } from 'node:test';
import { Quaternion, Vector3 } from 'three';
import { loadIkplay, readVector } from 'ikplay';
import { twoLink } from './fixtures.mjs';

const ik = await loadIkplay();

test('targets and points accept arrays, typed arrays, three.js Vector3 and Quaternion alike', () => {
  const scene = ik.loadScene(twoLink());
  const forms = [
    [0.9, 0.8, 0],
    new Float64Array([0.9, 0.8, 0]),
    new Float32Array([0.9, 0.8, 0]),
    new Vector3(0.9, 0.8, 0),
  ];
  const poses = forms.map((position) => {
    const solver = scene.createSolver({ method: 'dls', targets: [{ effector: 'hand', position }] });
    solver.setTargets([{ effector: 'hand', position }], { keepPose: false });
    const r = solver.solve();
    assert.equal(r.status, 'converged');
    solver.dispose();
    return Array.from(r.pose);
  });
  for (const pose of poses.slice(1)) {
    for (let i = 0; i < pose.length; i++) assert.ok(Math.abs(pose[i] - poses[0][i]) < 1e-6, 'float32 rounding only');
  }
  assert.deepEqual(Array.from(readVector(new Quaternion(0, 0, Math.SQRT1_2, Math.SQRT1_2), 4, 'q')), [
    0,
    0,
    Math.SQRT1_2,
    Math.SQRT1_2,
  ]);
  assert.deepEqual(Array.from(readVector({ x: 1, y: 2, z: 3 }, 3, 'p')), [1, 2, 3]);
  assert.throws(() => readVector({ x: 1, y: 2 }, 3, 'p'), /^Error: p\.z: must be a number/);
  assert.throws(() => readVector([1, 2], 3, 'p'), /^Error: p: must be 3 numbers, got 2/);
  const solutions = scene.twoLinkSolutions(new Vector3(1, 1, 0));
  assert.equal(solutions.count, 2);
  // A scene's vectors too: an axis and a root position given as a Vector3 and a Float64Array.
  const s = twoLink();
  s.links[1].joint.axis = new Vector3(0, 0, 1);
  s.root.position = new Float64Array([0, 0, 1]);
  const other = ik.loadScene(s);
  assert.equal(other.forwardKinematics([0, 0]).effectors[2], 1);
  other.dispose();
  scene.dispose();
});

test('forwardKinematics(pose, out) writes into the same arrays, equal to a fresh call', () => {
  const scene = ik.loadScene(twoLink());
  const out = { links: new Float64Array(14), effectors: new Float64Array(7) };
  for (const pose of [[0.3, 0.2], new Float64Array([1, -2]), [0, 0]]) {
    const fresh = scene.forwardKinematics(pose);
    const links = out.links;
    assert.equal(scene.forwardKinematics(pose, out), out);
    assert.equal(out.links, links, 'the same array, not a new one');
    assert.deepEqual(Array.from(out.links), Array.from(fresh.links));
    assert.deepEqual(Array.from(out.effectors), Array.from(fresh.effectors));
    // The closed form of the planar arm: the hand at l1 (cos a, sin a) + l2 (cos(a+b), sin(a+b)).
    const [a, b] = pose;
    assert.ok(Math.abs(out.effectors[0] - (Math.cos(a) + 0.7 * Math.cos(a + b))) < 1e-12);
    assert.ok(Math.abs(out.effectors[1] - (Math.sin(a) + 0.7 * Math.sin(a + b))) < 1e-12);
  }
  assert.throws(
    () => scene.forwardKinematics([0, 0], { links: new Float64Array(3), effectors: new Float64Array(7) }),
    /^Error: out\.links: /,
  );
  assert.throws(() => scene.forwardKinematics([1]), /^Error: pose: expected 2 values, got 1/);
  scene.dispose();
});

test('Symbol.dispose frees scenes and solvers, and new ik.Scene(json) is loadScene', () => {
  const before = ik.liveObjects();
  const scene = new ik.Scene(twoLink());
  const solver = scene.createSolver({ targets: [{ effector: 'hand', position: [1, 1, 0] }] });
  assert.equal(ik.liveObjects(), before + 2);
  solver[Symbol.dispose]();
  scene[Symbol.dispose]();
  assert.equal(ik.liveObjects(), before);
  assert.throws(() => new ik.Scene(), /^Error: scene: new Scene\(json\) needs the scene/);
});

test('scenes and solvers dropped without dispose() are freed after garbage collection, said once', () => {
  // In a child process with --expose-gc, so that collection can be forced and waited for.
  const script = `
    import { loadIkplay } from 'ikplay';
    const ik = await loadIkplay();
    const scene = JSON.parse(process.argv[1]);
    const before = ik.liveObjects();
    for (let i = 0; i < 300; i++) ik.loadScene(scene).createSolver({ targets: [{ effector: 'hand', position: [1, 1, 0] }] });
    const made = ik.liveObjects() - before;
    for (let round = 0; round < 100 && ik.liveObjects() > before; round++) {
      globalThis.gc();
      await new Promise((resolve) => setTimeout(resolve, 10));
    }
    console.log(JSON.stringify({ made, left: ik.liveObjects() - before }));`;
  const r = spawnSync(
    process.execPath,
    ['--expose-gc', '--input-type=module', '-e', script, JSON.stringify(twoLink())],
    {
      encoding: 'utf8',
      cwd: new URL('.', import.meta.url),
    },
  );
  assert.equal(r.status, 0, r.stderr);
  assert.deepEqual(JSON.parse(r.stdout), { made: 600, left: 0 });
  const told = r.stderr.split('\n').filter((line) => line.includes('garbage-collected without dispose()'));
  assert.equal(told.length, 1, r.stderr);
});

test('a joint without an axis turns about z, as the README says', () => {
  const s = twoLink();
  delete s.links[0].joint.axis;
  const scene = ik.loadScene(s);
  assert.deepEqual(scene.links[0].joint.axis, [0, 0, 1]);
  scene.dispose();
});
