// The package's JS face in Node: forward kinematics against published values, typed arrays, errors, lifetime.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadIkplay, sphericalJointLinks } from 'ikplay';
import { badScenes, robot, robotScene, twoLink } from './fixtures.mjs';

const ik = await loadIkplay();

function assertClose(actual, expected, tolerance, label) {
  assert.equal(actual.length, expected.length, `${label}: length`);
  for (let i = 0; i < expected.length; i++) {
    assert.ok(Math.abs(actual[i] - expected[i]) <= tolerance, `${label}[${i}]: ${actual[i]} vs ${expected[i]}`);
  }
}

/** Rotation matrix rows of a unit quaternion [x, y, z, w]: an independent check of the quaternions the face returns. */
function rotationOf([x, y, z, w]) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
  ];
}

for (const file of ['puma560.json', 'panda.json']) {
  test(`${file}: the tool frame matches every published forward-kinematics case`, () => {
    const ref = robot(file);
    const scene = ik.loadScene(robotScene(file));
    try {
      assert.equal(scene.dof, ref.joints.length);
      for (const c of ref.cases) {
        const tool = scene.frames(c.q).effectors.find((e) => e.name === 'tool');
        const position = c.position ?? c.T.map((row) => row[3]);
        const rotation = c.rotation ?? c.T?.map((row) => row.slice(0, 3));
        assertClose(tool.position, position, ref.tolerance, `${c.label} position`);
        if (rotation)
          assertClose(rotationOf(tool.quaternion).flat(), rotation.flat(), ref.tolerance, `${c.label} rotation`);
      }
    } finally {
      scene.dispose();
    }
  });
}

test('forward kinematics of the two-link arm is the closed-form sum of its links', () => {
  const scene = ik.loadScene(twoLink());
  const [a, b] = [0.4, -1.1];
  const fk = scene.forwardKinematics(new Float64Array([a, b]));
  assert.ok(fk.links instanceof Float64Array && fk.effectors instanceof Float64Array);
  assert.equal(fk.links.length, 2 * 7);
  assertClose(
    fk.effectors.subarray(0, 3),
    [Math.cos(a) + 0.7 * Math.cos(a + b), Math.sin(a) + 0.7 * Math.sin(a + b), 0],
    1e-12,
    'hand',
  );
  assertClose(
    fk.effectors.subarray(3, 7),
    [0, 0, Math.sin((a + b) / 2), Math.cos((a + b) / 2)],
    1e-12,
    'hand quaternion',
  );
  scene.dispose();
});

test("the default pose is the joints' values, 0 where absent", () => {
  const scene = ik.loadScene(twoLink());
  assert.deepEqual(Array.from(scene.defaultPose()), [0.3, 0]);
  scene.dispose();
});

test('a scene round-trips through toJSON to the same forward kinematics', () => {
  for (const source of [twoLink(), robotScene('panda.json')]) {
    const a = ik.loadScene(source);
    const b = ik.loadScene(a.toJSON());
    const pose = Array.from({ length: a.dof }, (_, i) => 0.1 * (i + 1));
    assert.deepEqual(Array.from(b.forwardKinematics(pose).links), Array.from(a.forwardKinematics(pose).links));
    a.dispose();
    b.dispose();
  }
});

test('pose interpolation is linear and takes continuous joints the short way round', () => {
  const scene = ik.loadScene(twoLink()); // upper has limits, fore is continuous
  const mid = scene.interpolatePose([0, 3], [1, -3], 0.5);
  assert.ok(Math.abs(mid[0] - 0.5) < 1e-12);
  assert.ok(Math.abs(Math.abs(mid[1]) - Math.PI) < 1e-9, `fore went the long way: ${mid[1]}`);
  scene.dispose();
});

test('a spherical joint built from three revolute joints moves its child like the rotation it stands for', () => {
  const scene = ik.loadScene({
    format: 'ikplay-scene',
    version: 1,
    links: [
      ...sphericalJointLinks('shoulder', null),
      { name: 'arm', parent: 'shoulder', origin: { xyz: [1, 0, 0] }, joint: { type: 'fixed' } },
    ],
    effectors: [{ name: 'hand', link: 'arm' }],
  });
  assert.equal(scene.dof, 3);
  const hand = scene.frames([0, 0, Math.PI / 2]).effectors[0].position;
  assertClose(hand, [0, 1, 0], 1e-12, 'about z');
  const down = scene.frames([0, -Math.PI / 2, 0]).effectors[0].position;
  assertClose(down, [0, 0, 1], 1e-12, 'about y');
  scene.dispose();
});

for (const [label, scene, message] of badScenes()) {
  test(`bad input is an Error naming the field, and the module stays usable: ${label}`, () => {
    assert.throws(
      () => ik.loadScene(scene),
      (e) => e instanceof Error && message.test(e.message),
    );
    const ok = ik.loadScene(twoLink());
    assert.equal(ok.dof, 2);
    ok.dispose();
  });
}

test('a pose of the wrong length or with a non-number is refused by field', () => {
  const scene = ik.loadScene(twoLink());
  assert.throws(() => scene.forwardKinematics([1]), /^Error: pose: /);
  assert.throws(() => scene.forwardKinematics([1, 'x']), /pose\[1\]: must be a number/);
  assert.throws(() => scene.forwardKinematics([1, NaN]), /pose/);
  assert.equal(scene.forwardKinematics([0, 0]).effectors[0], 1.7);
  scene.dispose();
});

test('dispose() frees the core objects, failed loads leak none, and use after dispose is an Error', () => {
  const before = ik.liveObjects();
  const scenes = Array.from({ length: 5 }, () => ik.loadScene(twoLink()));
  assert.equal(ik.liveObjects(), before + 5);
  for (const [, bad] of badScenes()) assert.throws(() => ik.loadScene(bad));
  assert.equal(ik.liveObjects(), before + 5);
  for (const s of scenes) s.dispose();
  assert.equal(ik.liveObjects(), before);
  assert.throws(() => scenes[0].forwardKinematics([0, 0]), /after dispose/);
});

test('a 100,000-link chain loads and its tip lies at the sum of the links', () => {
  const n = 100000;
  const links = Array.from({ length: n }, (_, i) => ({
    name: `l${i}`,
    parent: i ? `l${i - 1}` : null,
    origin: { xyz: [i ? 0.001 : 0, 0, 0] },
    joint: { type: 'prismatic', axis: [1, 0, 0] },
  }));
  const scene = ik.loadScene({
    format: 'ikplay-scene',
    version: 1,
    links,
    effectors: [{ name: 'tip', link: `l${n - 1}` }],
  });
  const pose = new Float64Array(n).fill(0.001);
  const tip = scene.forwardKinematics(pose).effectors;
  assert.ok(Math.abs(tip[0] - (0.001 * (n - 1) + 0.001 * n)) < 1e-6, `tip x ${tip[0]}`);
  scene.dispose();
});

test("sections() reads the scene's targets and solver sections as toJSON() writes them, and solvers default to them", () => {
  const withBoth = twoLink();
  withBoth.targets = [{ effector: 'hand', position: [1.2, 0.5, 0] }];
  withBoth.solver = { method: 'dls', damping: 0.05, maxIterations: 50 };
  for (const doc of [twoLink(), withBoth]) {
    const scene = ik.loadScene(doc);
    const { targets, solver } = scene.toJSON();
    assert.deepEqual(scene.sections(), { ...(targets && { targets }), ...(solver && { solver }) });
    scene.dispose();
  }
  const scene = ik.loadScene(withBoth);
  const solver = scene.createSolver();
  assert.equal(solver.method, 'dls');
  assert.equal(solver.solve().status, 'converged');
  solver.dispose();
  scene.dispose();
});
