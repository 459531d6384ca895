// Solvers that tell the truth, through the JS face: setTargets' keepPose and refusals, statuses on cases whose truth
// is known without the solver (a target made by forward kinematics is reachable; one beyond the sum of the link
// lengths or off a planar arm's plane is not), and solve() returning the closest approach it saw.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadIkplay } from 'ikplay';
import { robotScene, twoLink } from './fixtures.mjs';

const ik = await loadIkplay();

// Every method but the closed form, which takes only two-link arms.
const iterative = ik.solverMethods.filter((m) => m.name !== 'analytic2').map((m) => m.name);

/** The fixture's two-link arm (links 1 and 0.7 in the xy plane): its hand by trigonometry, not by the core. */
const twoLinkHand = ([a, b]) => [Math.cos(a) + 0.7 * Math.cos(a + b), Math.sin(a) + 0.7 * Math.sin(a + b), 0];

/** The lecture's three-link planar arm: unit links, the base limited to ±3.14, the other joints continuous. */
const threeLink = () => ({
  format: 'ikplay-scene',
  version: 1,
  name: 'three-link arm',
  links: [
    { name: 'l1', parent: null, joint: { type: 'revolute', axis: [0, 0, 1], limits: [-3.14, 3.14] } },
    { name: 'l2', parent: 'l1', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
    { name: 'l3', parent: 'l2', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
  ],
  effectors: [{ name: 'hand', link: 'l3', offset: [1, 0, 0] }],
});
const threeLinkHand = ([a, b, c]) => [
  Math.cos(a) + Math.cos(a + b) + Math.cos(a + b + c),
  Math.sin(a) + Math.sin(a + b) + Math.sin(a + b + c),
  0,
];

const distance = (p, q) => Math.hypot(...p.map((v, i) => v - q[i]));

/** A seeded generator (mulberry32), so that the random cases are the same on every run. */
function random(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 2 ** 32;
  };
}

test('setTargets with keepPose: false goes back to the start pose, also after setTarget()', () => {
  const scene = ik.loadScene(twoLink());
  const start = [0.1, 0.2];
  const solver = scene.createSolver({
    method: 'dls',
    pose: start,
    targets: [{ effector: 'hand', position: [0.9, 0.8, 0] }],
  });
  solver.step();
  solver.setTarget('hand', { position: [1.2, 0.6, 0] }); // goes on from where it stands
  solver.step();
  assert.ok(distance(Array.from(solver.pose()), start) > 0.1, 'the steps moved the arm');
  const target = [0.4, 1.1, 0];
  solver.setTargets([{ effector: 'hand', position: target }], { keepPose: false });
  Array.from(solver.pose()).forEach((v, i) => assert.ok(Math.abs(v - start[i]) < 1e-12, `pose ${solver.pose()}`));
  const report = solver.report();
  assert.equal(report.iteration, 0);
  assert.ok(Math.abs(report.error - distance(twoLinkHand(start), target)) < 1e-9, `error ${report.error}`);
  solver.dispose();
  scene.dispose();
});

test('a refused setTargets leaves the old targets in force in the core: step() still solves them', () => {
  const scene = ik.loadScene(twoLink());
  const start = [0.1, 0.2];
  const old = [0.9, 0.8, 0];
  const solver = scene.createSolver({ method: 'dls', pose: start, targets: [{ effector: 'hand', position: old }] });
  const refused = [
    [[{ effector: 'nobody', position: [0.5, 0.5, 0] }], /^targets\[0\]\.effector: .*nobody/],
    [[{ effector: 'hand', position: [0.5, 'far', 0] }], /^targets\[0\]\.position/],
    [[{ effector: 'hand', position: [0.5, 0.5, 0], quaternion: [0, 0, 0] }], /^targets\[0\]\.quaternion/],
    [
      [
        { effector: 'hand', position: [0.5, 0.5, 0] },
        { effector: 'ghost', position: [0, 0, 0] },
      ],
      /^targets\[1\]/,
    ],
  ];
  for (const [targets, message] of refused) {
    assert.throws(() => solver.setTargets(targets, { keepPose: false }), { message });
    assert.deepEqual(solver.targets, [{ effector: 'hand', position: old }]);
    // The core's error is still the distance to the old target, from the pose it stood at.
    assert.ok(Math.abs(solver.report().error - distance(twoLinkHand(Array.from(solver.pose())), old)) < 1e-9);
  }
  let report;
  for (let i = 0; i < 200 && (!report || report.status === 'running'); i++) report = solver.step();
  assert.equal(report.status, 'converged', report.reason);
  assert.ok(distance(twoLinkHand(Array.from(solver.pose())), old) < 1e-5, `hand at ${twoLinkHand(solver.pose())}`);
  solver.dispose();
  scene.dispose();
});

// The wall-clock budget (lm's default 5 ms) also counts V8 compiling code that runs for the first time (3.7 ms for
// lm's first solve in a fresh process, measured), so these cases run without one: the status is what they check.
const untimed = { timeBudgetMs: 0 };

test('three-link arm, target [1, 1, 0] from the straight pose: dls, lm and dogleg converge, and FK agrees', () => {
  const scene = ik.loadScene(threeLink());
  for (const method of ['dls', 'lm', 'dogleg']) {
    const solver = scene.createSolver({ method, ...untimed, targets: [{ effector: 'hand', position: [1, 1, 0] }] });
    const result = solver.solve();
    assert.equal(result.status, 'converged', `${method}: ${result.reason}`);
    assert.ok(result.reason.length > 0, `${method} says why`);
    assert.ok(distance(threeLinkHand(result.pose), [1, 1, 0]) < 1e-5, `${method}: ${result.pose}`);
    for (const v of result.pose.slice(1))
      assert.ok(v > -Math.PI - 1e-12 && v <= Math.PI + 1e-12, `${method} wraps ${v}`);
    solver.dispose();
  }
  scene.dispose();
});

test('three-link arm: [5, 0, 0] (beyond the reach of 3) and [1, 1, 0.5] (off the plane) are unreachable, with a reason', () => {
  const scene = ik.loadScene(threeLink());
  const cases = [
    // No pose comes closer than 2 to [5, 0, 0]: the hand is at most 3 from the base.
    { target: [5, 0, 0], reason: /reach/, least: 2 },
    // Every pose keeps the hand in z = 0.
    { target: [1, 1, 0.5], reason: /plane/, least: 0.5 },
  ];
  for (const { target, reason, least } of cases) {
    for (const method of iterative) {
      const solver = scene.createSolver({ method, ...untimed, targets: [{ effector: 'hand', position: target }] });
      const result = solver.solve();
      assert.equal(result.status, 'unreachable', `${method} on ${target}: ${result.status} (${result.reason})`);
      assert.match(result.reason, reason, `${method} on ${target}`);
      assert.ok(result.error >= least - 1e-9, `${method} on ${target}: error ${result.error}`);
      solver.dispose();
    }
  }
  scene.dispose();
});

test('no target made by forward kinematics is ever called unreachable, by any method', () => {
  const next = random(7);
  const three = ik.loadScene(threeLink());
  const puma = ik.loadScene(robotScene('puma560.json'));
  const cases = [];
  for (let k = 0; k < 25; k++) {
    const pose = [(2 * next() - 1) * 3.14, (2 * next() - 1) * Math.PI, (2 * next() - 1) * Math.PI];
    cases.push({ scene: three, position: threeLinkHand(pose) });
  }
  for (let k = 0; k < 10; k++) {
    const pose = puma.joints.map(({ limits: [lo, hi] }) => lo + (hi - lo) * next());
    cases.push({ scene: puma, position: puma.frames(pose).effectors[0].position });
  }
  for (const { scene, position } of cases) {
    for (const method of iterative) {
      const solver = scene.createSolver({
        method,
        ...untimed,
        targets: [{ effector: scene.effectors[0].name, position }],
      });
      const result = solver.solve();
      assert.notEqual(result.status, 'unreachable', `${scene.name} ${method} on ${position}: ${result.reason}`);
      solver.dispose();
    }
  }
  three.dispose();
  puma.dispose();
});

test('solve().pose is the best pose visited: its error is the smallest in the trace, whatever the method', () => {
  // PUMA 560, a target about 0.73 beyond its reach: several methods end farther than they had been.
  const scene = ik.loadScene(robotScene('puma560.json'));
  const target = [1.5, 0.5, 0.3];
  const effector = scene.effectors[0].name;
  const endedWorse = [];
  for (const method of iterative) {
    const solver = scene.createSolver({ method, recordTrace: true, targets: [{ effector, position: target }] });
    const result = solver.solve();
    const trace = solver.trace();
    const smallest = Math.min(...trace.map((t) => t.error));
    assert.ok(Math.abs(result.error - smallest) < 1e-12, `${method}: ${result.error} vs ${smallest}`);
    // Checked from the pose itself: forward kinematics of result.pose is that far from the target.
    assert.ok(Math.abs(distance(scene.frames(result.pose).effectors[0].position, target) - result.error) < 1e-9);
    assert.deepEqual(Array.from(result.closestPose), Array.from(result.pose));
    assert.deepEqual(Array.from(result.lastPose), Array.from(trace.at(-1).pose), `${method}: lastPose is the last`);
    if (trace.at(-1).error > result.error + 1e-6) endedWorse.push(method);
    solver.dispose();
  }
  // The case means something only if the last iterate is not always the best.
  assert.ok(endedWorse.length > 0, 'some method ends farther than its closest approach');
  scene.dispose();
});
