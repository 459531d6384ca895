// The quantities the playground's lessons show, as the package returns them: the arcs' matrices, the depth-first
// traversal, complex joints, the two-link arm's solution count, workspace samples, the plane of a planar chain and the
// manipulability ellipsoid; each checked against an independent oracle written here.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadIkplay } from 'ikplay';
import { robotScene, twoLink } from './fixtures.mjs';

const ik = await loadIkplay();

const near = (a, b, tolerance, label) => assert.ok(Math.abs(a - b) <= tolerance, `${label}: ${a} vs ${b}`);

/** Column-major 4×4 product (the layout the package returns). */
function multiply(a, b) {
  return Array.from({ length: 16 }, (_, i) => {
    const c = i >> 2;
    const r = i & 3;
    return a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
  });
}

/** Column-major 4×4 of a frame given as position and quaternion [x, y, z, w]. */
function frameMatrix([px, py, pz], [x, y, z, w]) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0],
    [2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0],
    [2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0],
    [px, py, pz, 1],
  ].flat();
}

const matrixAt = (packed, i) => Array.from(packed.subarray(i * 16, i * 16 + 16));

/** A tree with a branch, rotated origins and a prismatic joint. */
const tree = () => ({
  format: 'ikplay-scene',
  version: 1,
  root: { position: [0.1, -0.2, 0.3], quaternion: [0, 0, Math.sin(0.2), Math.cos(0.2)] },
  links: [
    { name: 'base', parent: null, joint: { type: 'revolute', axis: [0, 0, 1] } },
    {
      name: 'armA',
      parent: 'base',
      origin: { xyz: [0.5, 0, 0.2], rpy: [0.3, 0, 0] },
      joint: { type: 'revolute', axis: [0, 1, 0] },
    },
    { name: 'slide', parent: 'armA', origin: { xyz: [0.4, 0, 0] }, joint: { type: 'prismatic', axis: [1, 0, 0] } },
    {
      name: 'armB',
      parent: 'base',
      origin: { xyz: [-0.5, 0, 0.2], rpy: [0, 0.4, 1] },
      joint: { type: 'revolute', axis: [1, 0, 0] },
    },
    { name: 'tipB', parent: 'armB', origin: { xyz: [0, 0, 0.3] }, joint: { type: 'fixed' } },
  ],
  effectors: [
    { name: 'a', link: 'slide', offset: [0.1, 0, 0] },
    { name: 'b', link: 'tipB' },
  ],
});

test('arcs: T0 times the arcs from the root is each link frame, A is the origin and J the joint motion', () => {
  const scene = ik.loadScene(tree());
  try {
    const pose = [0.7, -0.4, 0.25, 1.3];
    const arcs = scene.arcs(pose);
    const frames = scene.frames(pose).links;
    for (const key of ['attachments', 'articulations', 'arcs', 'frames']) assert.equal(arcs[key].length, 16 * 5);
    assert.equal(arcs.root.length, 16);
    for (let i = 0; i < scene.links.length; i++) {
      const link = scene.links[i];
      const A = matrixAt(arcs.attachments, i);
      frameMatrix(link.origin.position, link.origin.quaternion).forEach((v, k) => near(A[k], v, 1e-12, `A${i}[${k}]`));
      const arc = matrixAt(arcs.arcs, i);
      multiply(A, matrixAt(arcs.articulations, i)).forEach((v, k) => near(arc[k], v, 1e-12, `A·J ${i}[${k}]`));
      let world = Array.from(arcs.root);
      const chain = [];
      for (let l = i; l >= 0; l = scene.links[l].parent) chain.unshift(l);
      for (const l of chain) world = multiply(world, matrixAt(arcs.arcs, l));
      const expected = frameMatrix(frames[i].position, frames[i].quaternion);
      const frame = matrixAt(arcs.frames, i);
      expected.forEach((v, k) => near(world[k], v, 1e-12, `product to ${link.name}[${k}]`));
      expected.forEach((v, k) => near(frame[k], v, 1e-12, `frame ${link.name}[${k}]`));
    }
    // J of the revolute base about z by 0.7, column-major: the first column is (cos, sin, 0, 0).
    const J0 = matrixAt(arcs.articulations, 0);
    [Math.cos(0.7), Math.sin(0.7), 0, 0, -Math.sin(0.7), Math.cos(0.7)].forEach((v, k) =>
      near(J0[k], v, 1e-15, `J0[${k}]`),
    );
    // The prismatic slide moves 0.25 along x; the fixed tip does not move.
    near(matrixAt(arcs.articulations, 2)[12], 0.25, 1e-15, 'slide');
    assert.deepEqual(matrixAt(arcs.articulations, 4), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    assert.throws(() => scene.arcs([1, 2]), /^Error: pose: must have 4 values/);
  } finally {
    scene.dispose();
  }
});

test('traversalEvents: a recursive depth-first walk, every link pushed and popped once', () => {
  const scene = ik.loadScene(tree());
  try {
    const expected = [];
    const visit = (node) =>
      scene.links.forEach((l, i) => {
        if (l.parent !== node) return;
        expected.push({ kind: 'push', link: i });
        visit(i);
        expected.push({ kind: 'pop', link: i });
      });
    visit(-1);
    assert.deepEqual(scene.traversalEvents(), expected);
  } finally {
    scene.dispose();
  }
});

test('complexJoints: what the scene declared as spherical and universal, with their links', () => {
  const scene = ik.loadScene({
    format: 'ikplay-scene',
    version: 1,
    links: [
      { name: 'shoulder', parent: null, joint: { type: 'spherical' } },
      { name: 'arm', parent: 'shoulder', origin: { xyz: [1, 0, 0] }, joint: { type: 'fixed' } },
      { name: 'wrist', parent: 'arm', joint: { type: 'universal', axis: [0, 0, 1], axis2: [0, 1, 0] } },
    ],
    effectors: [{ name: 'hand', link: 'wrist' }],
  });
  try {
    const names = scene.links.map((l) => l.name);
    assert.deepEqual(
      scene.complexJoints.map((c) => ({ ...c, links: c.links.map((i) => names[i]) })),
      [
        { name: 'shoulder', kind: 'spherical', links: ['shoulder.1', 'shoulder.2', 'shoulder'] },
        { name: 'wrist', kind: 'universal', links: ['wrist.1', 'wrist'] },
      ],
    );
    assert.equal(scene.dof, 5);
  } finally {
    scene.dispose();
  }
});

test('twoLinkSolutions: two inside the annulus 0.3 ≤ r ≤ 1.7, one on either edge, none outside or off the plane', () => {
  const scene = ik.loadScene(twoLink());
  try {
    const arm = scene.twoLinkArm('hand');
    near(arm.l1, 1, 1e-15, 'l1');
    near(arm.l2, 0.7, 1e-15, 'l2');
    near(arm.inner, 0.3, 1e-15, 'inner');
    near(arm.outer, 1.7, 1e-15, 'outer');
    assert.deepEqual(Array.from(arm.axis), [0, 0, 1]);
    const cases = [
      [[0.8, 0.6, 0], 2, 'inside'],
      [[0, 1.7, 0], 1, 'outer-boundary'],
      [[0.3, 0, 0], 1, 'inner-boundary'],
      [[2.2, 0.4, 0], 0, 'outside'],
      [[0.1, 0.05, 0], 0, 'in-hole'],
      [[0.8, 0.6, 0.3], 0, 'off-plane'],
    ];
    for (const [target, count, where] of cases) {
      const c = scene.twoLinkSolutions(target);
      assert.equal(c.count, count, `${target}: count`);
      assert.equal(c.case, where, `${target}: case`);
      near(c.radius, Math.hypot(target[0], target[1]), 1e-15, `${target}: radius`);
      near(c.height, target[2], 1e-15, `${target}: height`);
      for (const pose of count ? c.poses : []) {
        const hand = scene.frames(pose).effectors[0].position;
        hand.forEach((v, k) => near(v, target[k], 1e-7, `${target}: FK of a solution`));
      }
      if (!count) assert.ok(Math.hypot(...c.reached) >= 0.3 - 1e-12 && Math.hypot(...c.reached) <= 1.7 + 1e-12);
    }
    const shoulder = ik.loadScene({
      ...twoLink(),
      effectors: [{ name: 'hand', link: 'fore', offset: [1, 0, 0] }],
    });
    assert.equal(shoulder.twoLinkSolutions([0, 0, 0]).count, Infinity, 'L1 = L2 at the shoulder');
    shoulder.dispose();
    assert.throws(() => scene.twoLinkSolutions([1, 0]), /^Error: target: must be 3 finite numbers/);
    assert.throws(() => scene.twoLinkArm('foot'), /^Error: effector: unknown "foot"/);
    assert.throws(() => scene.twoLinkArm(3), /^Error: effector: must be the index of an effector, got 3/);
  } finally {
    scene.dispose();
  }
  const puma = ik.loadScene(robotScene('puma560.json'));
  assert.equal(puma.twoLinkArm(), null);
  assert.equal(puma.twoLinkSolutions([0.5, 0, 0]), null);
  puma.dispose();
});

test('sampleWorkspace: seeded samples of the annulus, a dextrous mask per point', () => {
  const scene = ik.loadScene(twoLink());
  try {
    const a = scene.sampleWorkspace(500, 9);
    const b = scene.sampleWorkspace(500, 9);
    assert.ok(a.points instanceof Float64Array && a.directions instanceof Float64Array);
    assert.ok(a.dextrous instanceof Uint8Array);
    assert.equal(a.points.length, 1500);
    assert.equal(a.dextrous.length, 500);
    assert.deepEqual(a.points, b.points, 'the same seed, the same samples');
    assert.notDeepEqual(a.points, scene.sampleWorkspace(500, 10).points);
    for (let i = 0; i < 500; i++) {
      const r = Math.hypot(a.points[3 * i], a.points[3 * i + 1]);
      assert.ok(r >= 0.3 - 1e-12 && r <= 1.7 + 1e-12, `sample ${i} at r = ${r}`);
      near(a.points[3 * i + 2], 0, 1e-12, `sample ${i} in the plane`);
    }
    assert.equal(
      a.dextrous.reduce((s, m) => s + m, 0),
      0,
      'two joints reach a point in at most two orientations',
    );
    assert.throws(() => scene.sampleWorkspace(-1), /^Error: count: must be 0 to 1000000, got -1/);
    assert.throws(() => scene.sampleWorkspace(10, 1.5), /^Error: seed: must be an integer/);
  } finally {
    scene.dispose();
  }
});

test('planeNormal: the two-link arm moves in z = 0; the PUMA 560 in space', () => {
  const arm = ik.loadScene(twoLink());
  const puma = ik.loadScene(robotScene('puma560.json'));
  try {
    assert.deepEqual(Array.from(arm.planeNormal()), [0, 0, 1]);
    assert.equal(puma.planeNormal(), null);
  } finally {
    arm.dispose();
    puma.dispose();
  }
});

test('jacobian().ellipsoid: radii² and axes are the eigen-pairs of J_v J_vᵀ; null without a position target', () => {
  const scene = ik.loadScene(robotScene('puma560.json'));
  try {
    const solver = scene.createSolver({
      method: 'dls',
      pose: [0.3, -0.8, 0.4, 0.9, -0.5, 1.1],
      targets: [{ effector: 'tool', position: [0.4, 0.2, 0.3] }],
    });
    const j = solver.jacobian();
    const { radii, axes, effector, center } = j.ellipsoid;
    assert.equal(effector, 'tool');
    assert.deepEqual(Array.from(center), scene.frames(solver.pose()).effectors[0].position);
    const row = (r) => Array.from(j.data.subarray(r * j.cols, (r + 1) * j.cols));
    const jjt = [0, 1, 2].map((r) => [0, 1, 2].map((c) => row(r).reduce((s, v, k) => s + v * row(c)[k], 0)));
    for (let k = 0; k < 3; ++k) {
      const a = [0, 1, 2].map((i) => axes[3 * k + i]);
      near(Math.hypot(...a), 1, 1e-12, `axis ${k} is a unit vector`);
      for (let r = 0; r < 3; r++) {
        const ja = jjt[r].reduce((s, v, c) => s + v * a[c], 0);
        near(ja, radii[k] * radii[k] * a[r], 1e-10, `J_v J_vᵀ a${k} = r${k}² a${k}, row ${r}`);
      }
      if (k) assert.ok(radii[k] <= radii[k - 1], 'largest first');
    }
    const dot = (p, q) => [0, 1, 2].reduce((s, i) => s + axes[3 * p + i] * axes[3 * q + i], 0);
    near(dot(0, 1), 0, 1e-12, 'axes 0, 1 orthogonal');
    near(dot(0, 2), 0, 1e-12, 'axes 0, 2 orthogonal');
    near(dot(1, 2), 0, 1e-12, 'axes 1, 2 orthogonal');
    assert.ok(
      ['rows', 'cols', 'data', 'inverse', 'singularValues', 'manipulability', 'condition'].every((k) => k in j),
    );
    solver.setTargets([{ effector: 'tool', quaternion: [0, 0, 0, 1] }]);
    assert.equal(solver.jacobian().ellipsoid, null);
    solver.dispose();
  } finally {
    scene.dispose();
  }
});

test('none of these calls leaves a core object alive', () => {
  const before = ik.liveObjects();
  const scene = ik.loadScene(twoLink());
  scene.arcs();
  scene.traversalEvents();
  scene.twoLinkSolutions([1, 0.5, 0]);
  scene.sampleWorkspace(50);
  scene.planeNormal();
  const solver = scene.createSolver({ targets: [{ effector: 'hand', position: [1, 0.5, 0] }] });
  solver.jacobian();
  assert.equal(ik.liveObjects(), before + 2, 'the scene and the solver, nothing else');
  solver.dispose();
  scene.dispose();
  assert.equal(ik.liveObjects(), before);
});
