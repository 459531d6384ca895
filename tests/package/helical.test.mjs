// The helical (screw) joint through the package and the command line: forward kinematics against the screw's closed
// form (rotation by θ about the axis with the rise p·θ along it, not periodic), every iterative method solving a
// target on a screw arm (checked by that closed form, not by the core), the scene round-tripping through toJSON(),
// and `ikplay fk` / `ikplay solve` on the same file.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { loadIkplay } from 'ikplay';

const ik = await loadIkplay();

const PITCH = 0.2;
const UPPER = 0.5; // the screw's arm to the elbow
const FORE = 0.4; // the elbow to the tip

/** A screw about z at the root (pitch PITCH), then a revolute elbow about z UPPER along x, the tip FORE further. */
const screwArm = (extra = {}) => ({
  format: 'ikplay-scene',
  version: 1,
  name: 'screw arm',
  links: [
    { name: 'screw', parent: null, joint: { type: 'helical', axis: [0, 0, 1], pitch: PITCH } },
    { name: 'elbow', parent: 'screw', origin: { xyz: [UPPER, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
  ],
  effectors: [{ name: 'tip', link: 'elbow', offset: [FORE, 0, 0] }],
  ...extra,
});

/** The closed form: the screw turns the arm by θ1 about z and lifts it by p·θ1; the elbow adds θ2. */
const screwArmFrames = ([a, b]) => ({
  screw: { position: [0, 0, PITCH * a], quaternion: aboutZ(a) },
  elbow: { position: [UPPER * Math.cos(a), UPPER * Math.sin(a), PITCH * a], quaternion: aboutZ(a + b) },
  tip: [UPPER * Math.cos(a) + FORE * Math.cos(a + b), UPPER * Math.sin(a) + FORE * Math.sin(a + b), PITCH * a],
});

/** [x, y, z, w] of a turn by `angle` about z. */
const aboutZ = (angle) => [0, 0, Math.sin(angle / 2), Math.cos(angle / 2)];

const distance = (p, q) => Math.hypot(...p.map((v, i) => v - q[i]));

function assertNear(actual, expected, tolerance, what) {
  assert.equal(actual.length, expected.length, what);
  const d = distance(Array.from(actual), expected);
  assert.ok(d < tolerance, `${what}: [${Array.from(actual)}] is ${d} from [${expected}]`);
}

/** Quaternions q and -q are one rotation. */
function assertSameRotation(actual, expected, what) {
  const dot = actual.reduce((s, v, i) => s + v * expected[i], 0);
  assert.ok(Math.abs(Math.abs(dot) - 1) < 1e-12, `${what}: [${actual}] vs [${expected}]`);
}

test('helical FK is the screw: rotation about z by θ and rise p·θ, another turn another height', () => {
  const scene = ik.loadScene(screwArm());
  assert.deepEqual(
    scene.joints.map((j) => j.type),
    ['helical', 'revolute'],
  );
  // Beyond a turn (7 rad) and negative: a helical value is not wrapped, the height keeps counting.
  for (const pose of [
    [0, 0],
    [0.8, 0.6],
    [-1.9, 2.4],
    [7, -0.3],
  ]) {
    const { links, effectors } = scene.frames(pose);
    const expected = screwArmFrames(pose);
    for (const link of links) {
      assertNear(link.position, expected[link.name].position, 1e-12, `${link.name} at [${pose}]`);
      assertSameRotation(link.quaternion, expected[link.name].quaternion, `${link.name} at [${pose}]`);
    }
    assertNear(effectors[0].position, expected.tip, 1e-12, `tip at [${pose}]`);
  }
  const lifted = scene.frames([7, 0]).effectors[0].position;
  const wrapped = scene.frames([7 - 2 * Math.PI, 0]).effectors[0].position;
  assert.ok(Math.abs(lifted[2] - wrapped[2] - 2 * Math.PI * PITCH) < 1e-12, 'one turn more is 2πp higher');
  scene.dispose();
});

test('helical FK about a tilted axis with an origin: the offset turned about the unit axis, then p·θ along it', () => {
  const axis = [1, 2, 2]; // length 3: the core normalises it
  const u = axis.map((v) => v / 3);
  const pitch = -0.15; // a left-handed screw
  const origin = [0.3, -0.2, 0.1];
  const offset = [0.4, 0.1, -0.3];
  const scene = ik.loadScene({
    format: 'ikplay-scene',
    version: 1,
    links: [{ name: 'nut', parent: null, origin: { xyz: origin }, joint: { type: 'helical', axis, pitch } }],
    effectors: [{ name: 'tip', link: 'nut', offset }],
  });
  for (const theta of [0.4, -2.2, 5]) {
    // Rodrigues: v cosθ + (u × v) sinθ + u (u·v)(1 − cosθ).
    const [c, s] = [Math.cos(theta), Math.sin(theta)];
    const cross = [
      u[1] * offset[2] - u[2] * offset[1],
      u[2] * offset[0] - u[0] * offset[2],
      u[0] * offset[1] - u[1] * offset[0],
    ];
    const along = u.reduce((sum, v, i) => sum + v * offset[i], 0);
    const tip = offset.map((v, i) => origin[i] + v * c + cross[i] * s + u[i] * along * (1 - c) + pitch * theta * u[i]);
    const { links, effectors } = scene.frames([theta]);
    assertNear(effectors[0].position, tip, 1e-12, `tip at θ = ${theta}`);
    assertNear(
      links[0].position,
      origin.map((v, i) => v + pitch * theta * u[i]),
      1e-12,
      `nut at θ = ${theta}`,
    );
    const half = theta / 2;
    assertSameRotation(
      links[0].quaternion,
      [...u.map((v) => v * Math.sin(half)), Math.cos(half)],
      `nut at θ = ${theta}`,
    );
  }
  scene.dispose();
});

// A target the screw arm reaches at [0.8, 0.6]: its height fixes θ1 = z/p (the screw is not periodic), so a method
// that lands there has found the one solution. No wall-clock budget: the status is what is checked (see
// solver-truth.test.mjs on lm's 5 ms and V8's first compile).
const GOAL_POSE = [0.8, 0.6];
const target = screwArmFrames(GOAL_POSE).tip;

for (const method of ik.solverMethods.filter((m) => m.name !== 'analytic2').map((m) => m.name)) {
  test(`${method} solves a target on the screw arm: the closed form of its pose is at the target`, () => {
    const scene = ik.loadScene(screwArm({ targets: [{ effector: 'tip', position: target }] }));
    const solver = scene.createSolver({ method, timeBudgetMs: 0 });
    const result = solver.solve();
    assert.equal(result.status, 'converged', `${method}: ${result.reason}`);
    const pose = Array.from(result.pose);
    assert.ok(distance(screwArmFrames(pose).tip, target) < 1e-5, `${method}: tip of [${pose}]`);
    assert.ok(Math.abs(pose[0] - GOAL_POSE[0]) < 1e-5 / PITCH, `${method}: the screw's value ${pose[0]}`);
    solver.dispose();
    scene.dispose();
  });
}

test('toJSON() keeps the helical joint (pitch, limits, value); reloading it gives the same frames', () => {
  const doc = screwArm();
  doc.links[0].joint.limits = [-4, 9];
  doc.links[0].joint.value = 1.25;
  const scene = ik.loadScene(doc);
  const json = scene.toJSON();
  assert.deepEqual(json.links[0].joint, {
    type: 'helical',
    axis: [0, 0, 1],
    pitch: PITCH,
    limits: [-4, 9],
    value: 1.25,
  });
  const again = ik.loadScene(json);
  assert.deepEqual(again.toJSON(), json, 'a second round trip changes nothing');
  assert.deepEqual(Array.from(again.defaultPose()), [1.25, 0]);
  assert.deepEqual(again.joints[0].limits, [-4, 9]);
  for (const pose of [
    [1.25, 0],
    [8.5, -1],
  ])
    assert.deepEqual(again.frames(pose), scene.frames(pose), `frames at [${pose}]`);
  again.dispose();
  scene.dispose();
});

const cli = fileURLToPath(new URL('../../wasm_bindings/cli.mjs', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'ikplay-helical-'));

function ikplay(...args) {
  const r = spawnSync(process.execPath, [cli, ...args], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  return JSON.parse(r.stdout);
}

test('ikplay fk on a helical scene prints the screw closed form at the given pose', () => {
  const file = join(dir, 'screw-arm.json');
  writeFileSync(file, JSON.stringify(screwArm()));
  const pose = [-1.9, 2.4];
  const out = ikplay('fk', file, '--pose', pose.join(','));
  const expected = screwArmFrames(pose);
  assert.deepEqual(
    out.links.map((l) => l.name),
    ['screw', 'elbow'],
  );
  for (const link of out.links) {
    assertNear(link.position, expected[link.name].position, 1e-12, link.name);
    assertSameRotation(link.quaternion, expected[link.name].quaternion, link.name);
  }
  assertNear(out.effectors[0].position, expected.tip, 1e-12, 'tip');
});

test('ikplay solve on a helical scene converges to a pose whose closed form is at the target', () => {
  const file = join(dir, 'screw-arm-target.json');
  writeFileSync(file, JSON.stringify(screwArm({ targets: [{ effector: 'tip', position: target }] })));
  for (const method of ['dls', 'ccd']) {
    const out = ikplay('solve', file, '--solver', method);
    assert.equal(out.status, 'converged', `${method}: ${out.reason}`);
    assert.ok(distance(screwArmFrames(out.pose).tip, target) < 1e-5, `${method}: tip of [${out.pose}]`);
    assert.ok(out.effectors[0].error.position < 1e-5);
  }
});
