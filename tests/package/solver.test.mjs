// Solvers through the JS face: step-by-step reports, solve outcomes checked by forward kinematics, the Jacobian
// against finite differences, bad targets, and lifetime.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadIkplay } from 'ikplay';
import { robotScene, twoLink } from './fixtures.mjs';

const ik = await loadIkplay();

const distance = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

function withTarget(scene, target) {
  return { ...scene, targets: [target] };
}

test('every method reaches a reachable two-link target, as forward kinematics of its pose confirms', () => {
  const target = [0.9, 0.8, 0];
  const scene = ik.loadScene(withTarget(twoLink(), { effector: 'hand', position: target }));
  for (const { name: method } of ik.solverMethods) {
    // pinv is started away from the stretched-out (singular) default pose. The time budget is the longest allowed so
    // the outcome never depends on the machine's speed (a loaded machine timed a slow method out once).
    const solver = scene.createSolver({ method, pose: [0.3, 0.5], timeBudgetMs: 60000 });
    const result = solver.solve();
    assert.equal(result.status, 'converged', method);
    const hand = scene.frames(result.pose).effectors[0].position;
    assert.ok(distance(hand, target) < 1e-5, `${method}: ${hand}`);
    solver.dispose();
  }
  scene.dispose();
});

test('step() runs exactly one iteration and reports what it did', () => {
  const scene = ik.loadScene(withTarget(twoLink(), { effector: 'hand', position: [0.9, 0.8, 0] }));
  const solver = scene.createSolver({ method: 'dls', damping: 0.2 });
  const start = solver.pose();
  const r = solver.step();
  assert.equal(r.iteration, 1);
  assert.equal(solver.iteration, 1);
  assert.equal(typeof r.error, 'number');
  assert.equal(r.status, 'running');
  assert.equal(r.damping, 0.2);
  assert.equal(r.delta.length, 2);
  assert.equal(r.singularValues.length, 2);
  const moved = Array.from(solver.pose(), (q, i) => q - start[i]);
  moved.forEach((d, i) => assert.ok(Math.abs(d - r.delta[i]) < 1e-12));
  assert.ok(Math.abs(r.stepNorm - Math.hypot(...r.delta)) < 1e-12);
  const hand = scene.frames(solver.pose()).effectors[0].position;
  assert.ok(Math.abs(r.errors[0].position - distance(hand, [0.9, 0.8, 0])) < 1e-12);
  solver.reset();
  assert.equal(solver.iteration, 0);
  assert.deepEqual(Array.from(solver.pose()), Array.from(start));
  scene.dispose();
});

test("report() is iteration 0 on the steps' scale: the weighted stacked error norm of the enabled targets", () => {
  const scene = ik.loadScene({
    ...twoLink(),
    effectors: [
      { name: 'hand', link: 'fore', offset: [0.7, 0, 0] },
      { name: 'elbow', link: 'upper', offset: [1, 0, 0] },
      { name: 'mid', link: 'fore', offset: [0.3, 0, 0] },
    ],
  });
  const half = 0.2; // the hand's target turned 0.4 rad about z
  const targets = [
    { effector: 'hand', position: [0.9, 0.8, 0], quaternion: [0, 0, Math.sin(half), Math.cos(half)], weight: 4 },
    { effector: 'elbow', position: [0.2, 0.9, 0.1], weight: 0.25 },
    { effector: 'mid', position: [5, 5, 5], enabled: false },
  ];
  // sqrt(sum of weight * (distance^2 + angle^2)) over the enabled targets, from forward kinematics alone.
  const expected = (pose) => {
    const frames = new Map(scene.frames(pose).effectors.map((f) => [f.name, f]));
    let sum = 0;
    for (const t of targets.filter((t) => t.enabled !== false)) {
      const f = frames.get(t.effector);
      const dot = t.quaternion ? Math.abs(t.quaternion.reduce((a, v, k) => a + v * f.quaternion[k], 0)) : 1;
      const angle = 2 * Math.acos(Math.min(1, dot));
      sum += (t.weight ?? 1) * (distance(f.position, t.position) ** 2 + angle ** 2);
    }
    return Math.sqrt(sum);
  };
  const solver = scene.createSolver({ method: 'dls', targets, pose: [0.3, 0.5] });
  const start = solver.report();
  assert.equal(start.iteration, 0);
  assert.equal(start.status, 'running');
  assert.equal(start.reason, '');
  assert.ok(Math.abs(start.error - expected([0.3, 0.5])) < 1e-12 * expected([0.3, 0.5]), `${start.error}`);
  assert.equal(start.closestError, start.error);
  assert.deepEqual(Array.from(start.pose), [0.3, 0.5]);
  assert.deepEqual(Array.from(start.delta), [0, 0]);
  assert.equal(start.singularValues.length, 2, 'of the 9-row stacked Jacobian at the pose');
  const hand = scene.frames([0.3, 0.5]).effectors[0].position;
  assert.ok(Math.abs(start.errors[0].position - distance(hand, targets[0].position)) < 1e-12, 'errors unweighted');
  assert.equal(start.errors.length, 3);
  const step = solver.step();
  const after = solver.report();
  assert.equal(after.iteration, 1);
  assert.equal(after.error, step.error, 'the same scale as the steps');
  assert.ok(Math.abs(after.error - expected(solver.pose())) < 1e-12 * after.error);
  solver.reset();
  assert.equal(solver.report().error, start.error);
  solver.dispose();
  scene.dispose();
});

test('jacobian().inverse is the matrix the method applies: dls J^T(JJ^T + λ²I)^-1 at its λ; none for ccd', () => {
  const scene = ik.loadScene(withTarget(twoLink(), { effector: 'hand', position: [0.9, 0.8, 0] }));
  const lambda = 0.3;
  const dls = scene.createSolver({ method: 'dls', damping: lambda, pose: [0.3, 0.5] });
  const { rows, cols, data, inverse, inverseKind } = dls.jacobian();
  assert.match(inverseKind, /λ = 0\.3/);
  assert.equal(cols, 2);
  // J^T(JJ^T + λ²I)^-1 = (J^TJ + λ²I)^-1 J^T: a 2×2 inverse in closed form.
  const at = (r, c) => data[r * cols + c];
  const g = [0, 1].map((i) =>
    [0, 1].map((j) => {
      let sum = i === j ? lambda * lambda : 0;
      for (let r = 0; r < rows; r++) sum += at(r, i) * at(r, j);
      return sum;
    }),
  );
  const det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
  const gi = [
    [g[1][1] / det, -g[0][1] / det],
    [-g[1][0] / det, g[0][0] / det],
  ];
  assert.equal(inverse.length, rows * cols);
  for (let i = 0; i < cols; i++)
    for (let r = 0; r < rows; r++) {
      const expected = gi[i][0] * at(r, 0) + gi[i][1] * at(r, 1);
      assert.ok(Math.abs(inverse[i * rows + r] - expected) < 1e-12, `inverse[${i}][${r}]`);
    }
  const ccd = scene.createSolver({ method: 'ccd' });
  const none = ccd.jacobian();
  assert.equal(none.inverseKind, '');
  assert.equal(none.inverse.length, 0);
  dls.dispose();
  ccd.dispose();
  scene.dispose();
});

test('analytic2 returns both elbows, and unreachable with the nearest point outside the annulus', () => {
  const scene = ik.loadScene(withTarget(twoLink(), { effector: 'hand', position: [0.9, 0.8, 0] }));
  const solver = scene.createSolver({ method: 'analytic2' });
  const r = solver.solve();
  assert.equal(r.solutions.length, 2);
  for (const pose of r.solutions) assert.ok(distance(scene.frames(pose).effectors[0].position, [0.9, 0.8, 0]) < 1e-12);
  assert.ok(Math.abs(r.solutions[0][1] + r.solutions[1][1]) < 1e-12, 'elbows mirror each other');
  solver.setTargets([{ effector: 'hand', position: [3, 0, 0] }]);
  const far = solver.solve();
  assert.equal(far.status, 'unreachable');
  assert.ok(distance(Array.from(far.nearestReachable), [1.7, 0, 0]) < 1e-12);
  solver.dispose();
  scene.dispose();
});

test('the Jacobian matches central differences of forward kinematics on the PUMA 560', () => {
  const pose = [0.1, -0.4, 0.3, 0.2, 0.5, -0.6];
  const scene = ik.loadScene(withTarget(robotScene('puma560.json'), { effector: 'tool', position: [0.4, 0.1, 0.3] }));
  const solver = scene.createSolver({ pose });
  const j = solver.jacobian();
  assert.equal(j.rows, 3);
  assert.equal(j.cols, 6);
  const h = 1e-6;
  for (let c = 0; c < 6; c++) {
    const plus = pose.slice();
    const minus = pose.slice();
    plus[c] += h;
    minus[c] -= h;
    const a = scene.frames(plus).effectors[0].position;
    const b = scene.frames(minus).effectors[0].position;
    for (let r = 0; r < 3; r++) {
      const fd = (a[r] - b[r]) / (2 * h);
      assert.ok(Math.abs(j.data[r * 6 + c] - fd) < 1e-6, `J[${r}][${c}] ${j.data[r * 6 + c]} vs ${fd}`);
    }
  }
  const product = j.singularValues.reduce((p, s) => p * s, 1);
  assert.ok(Math.abs(j.manipulability - product) < 1e-9);
  solver.dispose();
  scene.dispose();
});

test('lm solves a full-pose PUMA 560 target within tolerance and inside the joint limits', () => {
  const ref = robotScene('puma560.json');
  const goal = ik.loadScene(ref).frames([0.3, -0.5, 0.8, 0.2, -0.4, 0.6]).effectors[0];
  const scene = ik.loadScene(
    withTarget(ref, { effector: 'tool', position: goal.position, quaternion: goal.quaternion }),
  );
  const solver = scene.createSolver({ method: 'lm' });
  const r = solver.solve();
  assert.equal(r.status, 'converged');
  const reached = scene.frames(r.pose).effectors[0];
  assert.ok(distance(reached.position, goal.position) < 1e-5);
  const dot = Math.abs(reached.quaternion.reduce((s, v, i) => s + v * goal.quaternion[i], 0));
  assert.ok(2 * Math.acos(Math.min(1, dot)) < 1e-5);
  scene.joints.forEach((joint, i) => assert.ok(r.pose[i] >= joint.limits[0] && r.pose[i] <= joint.limits[1]));
  solver.dispose();
  scene.dispose();
});

test('bad targets and parameters are Errors naming the field, and the scene stays usable', () => {
  const scene = ik.loadScene(twoLink());
  const cases = [
    [{ targets: [{ effector: 'ghost', position: [0, 0, 0] }] }, /^Error: targets\[0\]\.effector: .*ghost/],
    [{ targets: [{ effector: 'hand', quaternion: [0, 0, 0, 0] }] }, /^Error: targets\[0\]\.quaternion: /],
    [{ targets: [{ effector: 'hand', position: [0, null, 0] }] }, /^Error: targets\[0\]\.position/],
    [{ method: 'magic' }, /^Error: solver\.method: .*magic/],
    [{ damping: 'lots' }, /^Error: solver\.damping: /],
  ];
  for (const [options, message] of cases) {
    assert.throws(
      () => scene.createSolver({ targets: [{ effector: 'hand', position: [1, 1, 0] }], ...options }),
      message,
    );
  }
  const solver = scene.createSolver({ targets: [{ effector: 'hand', position: [1, 1, 0] }] });
  assert.throws(
    () => solver.setTargets([{ effector: 'hand', position: [Infinity, 0, 0] }]),
    /^Error: targets\[0\]\.position/,
  );
  assert.throws(() => solver.setOptions({ method: 'magic' }), /solver\.method/);
  assert.equal(solver.method, 'dls', 'a refused change leaves the solver as it was');
  assert.equal(solver.solve().status, 'converged');
  solver.dispose();
  scene.dispose();
});

test('solvers are freed by dispose(), and failed constructions leak nothing', () => {
  const scene = ik.loadScene(withTarget(twoLink(), { effector: 'hand', position: [1, 1, 0] }));
  const before = ik.liveObjects();
  const solvers = ik.solverMethods.map(({ name: method }) => scene.createSolver({ method }));
  assert.throws(() => scene.createSolver({ method: 'magic' }));
  assert.equal(ik.liveObjects(), before + solvers.length);
  for (const s of solvers) s.dispose();
  assert.equal(ik.liveObjects(), before);
  scene.dispose();
});
