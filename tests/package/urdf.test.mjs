// URDF import: forward kinematics against urdf-loader's own three.js matrices (an independent implementation), the
// PUMA 560 against its published poses, the pose's order and names, mimic joints, every refusal, and the CLI.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { DOMParser, Document, Element } from '@xmldom/xmldom';
import { Matrix4, Quaternion, Vector3 } from 'three';
import URDFLoader from 'urdf-loader';
import { applyToURDFRobot, loadIkplay, sceneFromURDF, sceneFromURDFRobot } from 'ikplay';
import { robot as referenceRobot, seededRandom } from './fixtures.mjs';

const urdfDir = new URL('../data/urdf/', import.meta.url);
const urdfText = (name) => readFileSync(new URL(name, urdfDir), 'utf8');
const ROBOTS = ['ur5.urdf', 'puma560.urdf', 'gripper.urdf'];
const ik = await loadIkplay();

// urdf-loader reads a browser DOM; under Node it gets xmldom's, plus the one selector it asks a <robot> for
// (`child[link="..."]`: is this link some joint's child?). Its kinematics are its own.
globalThis.Document ??= Document;
globalThis.Element ??= Element;
Element.prototype.querySelector ??= function querySelector(selector) {
  const link = /^child\[link="(.*)"\]$/.exec(selector)?.[1];
  if (link === undefined) throw new Error(`querySelector: only child[link="..."] is provided, not ${selector}`);
  return Array.from(this.getElementsByTagName('child')).find((c) => c.getAttribute('link') === link) ?? null;
};

function loaderRobot(text) {
  const loader = new URDFLoader();
  loader.parseVisual = false;
  return loader.parse(new DOMParser().parseFromString(text, 'text/xml'));
}

function randomPose(scene, next) {
  return scene.joints.map(({ limits }) => {
    const [lo, hi] = limits ?? [-Math.PI, Math.PI];
    return lo + (hi - lo) * next();
  });
}

const frameMatrix = ({ position, quaternion }) =>
  new Matrix4().compose(new Vector3(...position), new Quaternion(...quaternion), new Vector3(1, 1, 1));

test('FK of every URDF matches urdf-loader to 1e-9 on 300 random poses, mimic joints included', () => {
  for (const file of ROBOTS) {
    const text = urdfText(file);
    const robot = loaderRobot(text);
    const urdf = sceneFromURDFRobot(robot);
    assert.deepEqual(JSON.parse(JSON.stringify(urdf)), JSON.parse(JSON.stringify(sceneFromURDF(text))), file);
    const scene = ik.loadScene(urdf);
    assert.deepEqual(
      scene.joints.map((j) => j.name),
      urdf.jointLinks,
      `${file}: the pose holds the URDF's moving joints in document order`,
    );
    const next = seededRandom(17);
    let worst = 0;
    for (let trial = 0; trial < 300; trial++) {
      const pose = randomPose(scene, next);
      applyToURDFRobot(robot, pose);
      robot.updateMatrixWorld(true);
      const { links } = scene.frames(pose);
      for (const frame of links) {
        const theirs = robot.links[frame.name].matrixWorld.elements;
        const ours = frameMatrix(frame).elements;
        for (let k = 0; k < 16; k++) worst = Math.max(worst, Math.abs(theirs[k] - ours[k]));
      }
      const values = urdf.jointValuesFromPose(pose);
      for (const m of urdf.mimicJoints) {
        assert.ok(Math.abs(robot.joints[m.name].jointValue[0] - values[m.name]) < 1e-12, `${file}: ${m.name}`);
      }
    }
    assert.ok(worst < 1e-9, `${file}: largest matrix entry difference ${worst}`);
    scene.dispose();
  }
});

test('the PUMA 560 written from its DH table reaches the published poses (tests/data/robots/puma560.json)', () => {
  const reference = referenceRobot('puma560.json');
  const scene = ik.loadScene(sceneFromURDF(urdfText('puma560.urdf')));
  for (const c of reference.cases) {
    const tool = scene.frames(c.q).effectors.find((e) => e.name === 'tool');
    tool.position.forEach((v, k) => assert.ok(Math.abs(v - c.position[k]) < reference.tolerance, `${c.label}[${k}]`));
    const m = frameMatrix(tool).elements;
    for (let r = 0; r < 3 && c.rotation; r++) {
      for (let col = 0; col < 3; col++) assert.ok(Math.abs(m[col * 4 + r] - c.rotation[r][col]) < 1e-4, c.label);
    }
  }
  scene.dispose();
});

test('links are named as the URDF names them, effectors sit at the leaves, and a pose maps to joint names', () => {
  const urdf = sceneFromURDF(urdfText('gripper.urdf'));
  assert.equal(urdf.robotName, 'gripper_arm');
  assert.deepEqual(urdf.jointNames, ['turn', 'shoulder', 'elbow', 'left_slide']);
  assert.deepEqual(urdf.mimicJoints, [
    { name: 'right_slide', joint: 'left_slide', multiplier: -1, offset: 0 },
    { name: 'left_knuckle_joint', joint: 'left_slide', multiplier: -10, offset: 0.1 },
  ]);
  assert.deepEqual(
    urdf.scene.effectors.map((e) => e.name),
    ['right_finger', 'left_knuckle', 'camera'],
  );
  const scene = ik.loadScene(urdf);
  assert.deepEqual(scene.links.map((l) => l.name).sort(), [...urdf.linkNames].sort());
  assert.equal(scene.dof, 4);
  const pose = urdf.poseFromJointValues({ elbow: 0.5, left_slide: 0.03 });
  assert.deepEqual(Array.from(pose), [0, 0, 0.5, 0.03]);
  assert.deepEqual(urdf.jointValuesFromPose(pose), {
    turn: 0,
    shoulder: 0,
    elbow: 0.5,
    left_slide: 0.03,
    right_slide: -0.03,
    left_knuckle_joint: -10 * 0.03 + 0.1,
  });
  assert.deepEqual(
    Array.from(urdf.poseFromJointValues(new Map(Object.entries(urdf.jointValuesFromPose(pose)).slice(0, 4)))),
    Array.from(pose),
  );
  assert.throws(
    () => urdf.poseFromJointValues({ right_slide: 0 }),
    /values\.right_slide: a mimic joint follows "left_slide"/,
  );
  assert.throws(() => urdf.poseFromJointValues({ wrist_mount: 0 }), /values\.wrist_mount: not a moving joint/);
  assert.throws(() => urdf.poseFromJointValues({ elbow: 'x' }), /values\.elbow: must be a finite number/);
  assert.throws(() => urdf.jointValuesFromPose([1, 2]), /pose: expected 4 values/);

  const named = sceneFromURDF(urdfText('gripper.urdf'), {
    effectors: ['left_finger', { name: 'lens', link: 'camera', offset: [0, 0, 0.02] }],
  });
  assert.deepEqual(named.scene.effectors, [
    { name: 'left_finger', link: 'left_finger', offset: [0, 0, 0] },
    { name: 'lens', link: 'camera', offset: [0, 0, 0.02] },
  ]);
  assert.throws(
    () => sceneFromURDF(urdfText('gripper.urdf'), { effectors: ['hand'] }),
    /options\.effectors\[0\]: "hand" is not a link/,
  );
  scene.dispose();
});

test('a Jacobian solver moves both fingers through the mimic coupling', () => {
  const urdf = sceneFromURDF(urdfText('gripper.urdf'), { effectors: ['left_finger', 'right_finger'] });
  const scene = ik.loadScene(urdf);
  const goal = urdf.poseFromJointValues({ turn: 0.4, shoulder: -0.6, elbow: 0.9, left_slide: 0.025 });
  const targets = scene.frames(goal).effectors.map((e) => ({ effector: e.name, position: e.position }));
  const solver = scene.createSolver({ method: 'lm', targets });
  const result = solver.solve();
  assert.equal(result.status, 'converged', result.reason);
  const values = urdf.jointValuesFromPose(result.pose);
  assert.ok(Math.abs(values.right_slide + values.left_slide) < 1e-12);
  solver.dispose();
  scene.dispose();
});

const robotWith = (joints, links = ['a', 'b']) =>
  `<robot name="r">${links.map((l) => `<link name="${l}"/>`).join('')}${joints}</robot>`;
const joint = (name, type, inner = '', parent = 'a', child = 'b') =>
  `<joint name="${name}" type="${type}"><parent link="${parent}"/><child link="${child}"/>${inner}</joint>`;
const LIMIT = '<limit lower="-1" upper="1"/>';

test('every refusal names what is wrong, the joint by its name', () => {
  const refusals = [
    [
      joint('free', 'floating'),
      /^Error: urdf: joint "free" is floating: a floating joint \(6 free values\) has no ikplay joint type$/,
    ],
    [joint('slab', 'planar'), /^Error: urdf: joint "slab" is planar: a planar joint/],
    [joint('j', 'ball'), /^Error: urdf: joint "j": unknown type "ball" \(revolute, continuous, prismatic, fixed\)$/],
    [joint('j', 'revolute'), /^Error: urdf: joint "j" is revolute: it needs <limit lower="..." upper="..."\/>$/],
    [
      joint('j', 'prismatic', '<limit lower="1" upper="0"/>'),
      /^Error: urdf: joint "j" limit: lower 1 exceeds upper 0$/,
    ],
    [
      joint('j', 'revolute', `<limit lower="x" upper="1"/>`),
      /^Error: urdf: joint "j" limit lower: must be 1 numbers, got "x"$/,
    ],
    [
      joint('j', 'continuous', '<origin xyz="1 2"/>'),
      /^Error: urdf: joint "j" origin xyz: must be 3 numbers, got "1 2"$/,
    ],
    [joint('j', 'continuous', '<axis xyz="0 0 0"/>'), /^Error: urdf: joint "j" axis xyz: must be a non-zero vector$/],
    [joint('j', 'fixed', '', 'a', 'c'), /^Error: urdf: joint "j": its child "c" is not a link of the robot$/],
    [
      joint('j', 'fixed', '', 'a', 'b') + joint('k', 'fixed', '', 'c', 'b'),
      /^Error: urdf: link "b" is the child of joints "j" and "k"$/,
      ['a', 'b', 'c'],
    ],
    [
      joint('j', 'fixed'),
      /^Error: urdf: links "a", "c" have no parent joint: a URDF has one root link$/,
      ['a', 'b', 'c'],
    ],
    [
      joint('j', 'fixed') + joint('k', 'fixed', '', 'b', 'a'),
      /^Error: urdf: every link has a parent joint: the joints form a cycle$/,
    ],
    [
      joint('j', 'fixed') + joint('j', 'fixed', '', 'b', 'c'),
      /^Error: urdf: two joints are named "j"$/,
      ['a', 'b', 'c'],
    ],
    [
      joint('j', 'continuous', '<mimic joint="nope"/>'),
      /^Error: urdf: joint "j" mimics "nope", which is not a joint of the robot$/,
    ],
    [
      joint('j', 'fixed') + joint('k', 'continuous', '<mimic joint="j"/>', 'b', 'c'),
      /^Error: urdf: joint "k" mimics "j", a fixed joint$/,
      ['a', 'b', 'c'],
    ],
    [
      joint('j', 'continuous', '<mimic joint="k"/>') + joint('k', 'continuous', '<mimic joint="j"/>', 'b', 'c'),
      /^Error: urdf: joint "j": its mimic chain comes back to "j"$/,
      ['a', 'b', 'c'],
    ],
    [joint('j', 'continuous', '<mimic multiplier="2"/>'), /^Error: urdf: joint "j" <mimic> needs joint="..."$/],
    [
      joint('j', 'continuous', '<axis xyz="1 0 0"/><axis xyz="0 1 0"/>'),
      /^Error: urdf: joint "j" has 2 <axis> elements/,
    ],
  ];
  for (const [joints, pattern, links] of refusals) {
    assert.throws(() => sceneFromURDF(robotWith(joints, links)), pattern);
  }
  assert.throws(() => sceneFromURDF('<robot><link name="a"></robot>'), /^Error: urdf: invalid XML: /);
  assert.throws(() => sceneFromURDF('<model/>'), /^Error: urdf: the document's root must be <robot>, got <model>$/);
  assert.throws(() => sceneFromURDF(robotWith('', ['a', 'a'])), /^Error: urdf: two links are named "a"$/);
  assert.throws(() => sceneFromURDF(42), /urdf: must be the URDF document as text/);
  assert.throws(() => sceneFromURDFRobot({}), /robot: must be a robot loaded with urdf-loader/);
  assert.throws(() => applyToURDFRobot(loaderRobot(urdfText('ur5.urdf')), [1, 2]), /pose: expected 6 values/);
});

const cli = fileURLToPath(new URL('../../wasm_bindings/cli.mjs', import.meta.url));
const ikplay = (...args) => spawnSync(process.execPath, [cli, ...args], { encoding: 'utf8' });

test('the CLI reads a .urdf where it reads a scene: fk, solve with --target, a wrapper scene, bench', () => {
  const urdf = fileURLToPath(new URL('gripper.urdf', urdfDir));
  const fk = ikplay('fk', urdf, '--pose', '0.4,-0.6,0.9,0.025');
  assert.equal(fk.status, 0, fk.stderr);
  const frames = JSON.parse(fk.stdout);
  const scene = ik.loadScene(sceneFromURDF(urdfText('gripper.urdf')));
  const expected = scene.frames([0.4, -0.6, 0.9, 0.025]);
  assert.deepEqual(
    frames.effectors.map((e) => e.name),
    ['right_finger', 'left_knuckle', 'camera'],
  );
  frames.effectors.forEach((e, i) => assert.deepEqual(e.position, expected.effectors[i].position));

  const target = expected.effectors[1].position.join(',');
  const solve = ikplay('solve', urdf, '--target', `left_knuckle:${target}`, '--solver', 'lm');
  assert.equal(solve.status, 0, solve.stderr);
  assert.equal(JSON.parse(solve.stdout).status, 'converged');

  const dir = mkdtempSync(join(tmpdir(), 'ikplay-urdf-'));
  const wrapper = join(dir, 'wrapper.json');
  writeFileSync(
    wrapper,
    JSON.stringify({ urdf, targets: [{ effector: 'camera', position: expected.effectors[2].position }] }),
  );
  const wrapped = ikplay('solve', wrapper, '--solver', 'lm');
  assert.equal(wrapped.status, 0, wrapped.stderr);
  assert.equal(JSON.parse(wrapped.stdout).status, 'converged');

  const set = join(dir, 'set.json');
  const camera = { effector: 'camera', position: expected.effectors[2].position };
  writeFileSync(set, JSON.stringify({ scene: { urdf }, seed: [0, 0, 0, 0], targets: [camera], positionOnly: true }));
  const bench = ikplay('bench', set);
  assert.equal(bench.status, 0, bench.stderr);
  assert.deepEqual([JSON.parse(bench.stdout).n, JSON.parse(bench.stdout).success], [1, 1]);

  const bad = ikplay('solve', urdf, '--target', 'hand:1,2,3');
  assert.equal(bad.status, 2);
  assert.equal(bad.stderr.trim().split('\n').length, 1);
  assert.match(bad.stderr, /hand/);
  const floating = join(dir, 'floating.urdf');
  writeFileSync(floating, robotWith(joint('free', 'floating')));
  const refused = ikplay('fk', floating);
  assert.equal(refused.status, 2);
  assert.match(refused.stderr, /^ikplay: urdf: joint "free" is floating/);
  scene.dispose();
});
