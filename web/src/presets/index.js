// The preset scenes: each is a scene document plus a goal pose from which its targets are made (so they are
// reachable), and the solver that suits it.
import { sphericalJointLinks } from 'ikplay';
import puma560 from './puma560.dh.json';
import panda from './panda.dh.json';
import { hundred } from './hundred.js';
import { crowd } from './crowd.js';

const HALF_PI = Math.PI / 2;
const deg = (d) => (d * Math.PI) / 180;

function scene(name, body) {
  return { format: 'ikplay-scene', version: 1, name, ...body };
}

function revolute(name, parent, xyz, axis, extra = {}) {
  return { name, parent, origin: { xyz, rpy: [0, 0, 0] }, joint: { type: 'revolute', axis, ...extra } };
}

function dhScene(name, table) {
  const { convention, joints, tool } = table;
  return scene(name, { dh: { convention, joints, ...(tool ? { tool } : {}) } });
}

/** UR5, standard DH (Universal Robots' published parameters), joint ranges of +-360 degrees. */
const ur5 = {
  convention: 'standard',
  joints: [
    [0, HALF_PI, 0.089159],
    [-0.425, 0, 0],
    [-0.39225, 0, 0],
    [0, HALF_PI, 0.10915],
    [0, -HALF_PI, 0.09465],
    [0, 0, 0.0823],
  ].map(([a, alpha, d]) => ({ type: 'revolute', a, alpha, d, theta: 0, limits: [-2 * Math.PI, 2 * Math.PI] })),
};

/** KUKA LBR iiwa 14 R820, standard DH, with its datasheet ranges (170, 120, 170, 120, 170, 120, 175 degrees). */
const iiwa14 = {
  convention: 'standard',
  joints: [
    [0.36, -HALF_PI, 170],
    [0, HALF_PI, 120],
    [0.42, HALF_PI, 170],
    [0, -HALF_PI, 120],
    [0.4, -HALF_PI, 170],
    [0, HALF_PI, 120],
    [0.126, 0, 175],
  ].map(([d, alpha, range]) => ({ type: 'revolute', a: 0, alpha, d, theta: 0, limits: [-deg(range), deg(range)] })),
};

/** An industrial arm from its DH table: a full-pose goal solved by lm from the middle of its joint ranges. */
function industrialArm(label, about, doc, goal) {
  return { label, about, doc, goal, orientation: true, start: 'mid-limits', solver: { method: 'lm' } };
}

function snake(count) {
  const links = [];
  for (let i = 1; i <= count; i++) {
    const axis = i % 2 ? [0, 0, 1] : [0, 1, 0];
    links.push(
      revolute(`s${i}`, i === 1 ? null : `s${i - 1}`, [i === 1 ? 0 : 0.1, 0, 0], axis, { limits: [-0.6, 0.6] }),
    );
  }
  return scene(`${count}-link snake`, {
    links,
    effectors: [{ name: 'head', link: `s${count}`, offset: [0.1, 0, 0] }],
  });
}

/** Buss's "double Y": a trunk that forks twice, four leaves with an effector each. */
function doubleY() {
  const links = [];
  const add = (name, parent, xyz, axis) => links.push(revolute(name, parent, xyz, axis));
  add('trunk1', null, [0, 0, 0], [0, 1, 0]);
  add('trunk2', 'trunk1', [0, 0, 0.5], [1, 0, 0]);
  const effectors = [];
  for (const [side, sx] of [
    ['L', -1],
    ['R', 1],
  ]) {
    add(`arm${side}1`, 'trunk2', [0.2 * sx, 0, 0.4], [0, 1, 0]);
    add(`arm${side}2`, `arm${side}1`, [0.2 * sx, 0, 0.3], [1, 0, 0]);
    for (const [twig, tx] of [
      ['a', -1],
      ['b', 1],
    ]) {
      add(`twig${side}${twig}1`, `arm${side}2`, [0.12 * tx, 0, 0.3], [0, 1, 0]);
      add(`twig${side}${twig}2`, `twig${side}${twig}1`, [0.08 * tx, 0, 0.25], [1, 0, 0]);
      effectors.push({ name: `tip${side}${twig}`, link: `twig${side}${twig}2`, offset: [0, 0, 0.2] });
    }
  }
  return scene('double Y tree', { links, effectors });
}

/** A simple humanoid: spherical hips and shoulders (three 1-DOF joints each), knees, elbows, hands and feet. */
function humanoid() {
  const links = [
    revolute('spine', null, [0, 0, 1], [0, 0, 1], { limits: [-0.8, 0.8] }),
    revolute('chest', 'spine', [0, 0, 0.25], [1, 0, 0], { limits: [-0.5, 0.8] }),
    revolute('neck', 'chest', [0, 0, 0.3], [0, 0, 1], { limits: [-1.2, 1.2] }),
    { name: 'head', parent: 'neck', origin: { xyz: [0, 0, 0.1], rpy: [0, 0, 0] }, joint: { type: 'fixed' } },
  ];
  const effectors = [];
  for (const [side, s] of [
    ['left', 1],
    ['right', -1],
  ]) {
    links.push(...sphericalJointLinks(`${side}Shoulder`, 'chest', { xyz: [0, 0.2 * s, 0.25], rpy: [0, 0, 0] }));
    links.push(revolute(`${side}Elbow`, `${side}Shoulder`, [0, 0, -0.3], [0, 1, 0], { limits: [-2.4, 0] }));
    effectors.push({ name: `${side}Hand`, link: `${side}Elbow`, offset: [0, 0, -0.28] });
    links.push(...sphericalJointLinks(`${side}Hip`, null, { xyz: [0, 0.1 * s, 0.95], rpy: [0, 0, 0] }));
    links.push(revolute(`${side}Knee`, `${side}Hip`, [0, 0, -0.45], [0, 1, 0], { limits: [0, 2.4] }));
    links.push(revolute(`${side}Ankle`, `${side}Knee`, [0, 0, -0.45], [0, 1, 0], { limits: [-0.8, 0.8] }));
    effectors.push({ name: `${side}Foot`, link: `${side}Ankle`, offset: [0.12, 0, -0.05] });
  }
  return scene('simple humanoid', { links, effectors });
}

/**
 * id → { label, about, doc(), goal: pose the targets come from (per joint, or a function of the dof),
 * orientation: whether targets carry a quaternion, solver: the method and parameters that suit it }.
 */
export const presets = {
  'two-link': {
    label: 'Two-link planar arm',
    about: 'The lecture\u2019s arm: reachable annulus |L1\u2212L2| \u2264 r \u2264 L1+L2 and two elbow solutions.',
    doc: () =>
      scene('two-link planar arm', {
        links: [
          revolute('upper', null, [0, 0, 0], [0, 0, 1], { value: 0.3 }),
          revolute('fore', 'upper', [1, 0, 0], [0, 0, 1], { value: 0.8 }),
        ],
        effectors: [{ name: 'hand', link: 'fore', offset: [0.7, 0, 0] }],
      }),
    goal: [1.1, -1.4],
    solver: { method: 'analytic2' },
  },
  'three-link': {
    label: 'Three-link planar (redundant)',
    about: 'Three joints for a 2-D goal: one dimension of null space to bias toward a rest pose.',
    doc: () =>
      scene('three-link planar arm', {
        links: [
          revolute('link1', null, [0, 0, 0], [0, 0, 1], { value: 0.2 }),
          revolute('link2', 'link1', [1, 0, 0], [0, 0, 1], { value: 0.4 }),
          revolute('link3', 'link2', [0.8, 0, 0], [0, 0, 1], { value: 0.4 }),
        ],
        effectors: [{ name: 'hand', link: 'link3', offset: [0.6, 0, 0] }],
      }),
    goal: [0.9, 0.9, -1.2],
    // Two task rows (the plane) for three joints: one dimension of null space, where a small gain shows the control
    // expression pulling the arm toward its rest pose.
    solver: { method: 'pinv-svd', nullspaceGains: 0.1 },
  },
  puma560: industrialArm(
    'PUMA 560 (standard DH)',
    'Corke\u2019s PUMA 560 table; full pose goal (position and orientation).',
    () => dhScene(puma560.name, puma560),
    [0.4, 0.6, -0.9, 0.3, 0.7, 0.2],
  ),
  ur5: industrialArm(
    'UR5 (standard DH)',
    'Universal Robots UR5, joint ranges \u00b1360\u00b0; full pose goal.',
    () => dhScene('UR5', ur5),
    [0.5, -1.2, 1.4, -1.5, -1.2, 0.4],
  ),
  iiwa14: industrialArm(
    'KUKA LBR iiwa 14 (standard DH)',
    'A 7-joint redundant arm with its datasheet limits; full pose goal.',
    () => dhScene('KUKA LBR iiwa 14', iiwa14),
    [0.4, 0.7, -0.3, -1.2, 0.5, 0.8, 0.2],
  ),
  panda: industrialArm(
    'Franka Panda (modified DH)',
    'Craig\u2019s proximal convention, flange and tool transform; full pose goal.',
    () => dhScene(panda.name, panda),
    [0.3, -0.4, 0.2, -2.2, 0.1, 1.9, 0.6],
  ),
  snake: {
    label: '40-link snake',
    about: 'Forty revolute joints with alternating axes; a position goal for the head.',
    doc: () => snake(40),
    goal: (dof) => Array.from({ length: dof }, (_, i) => 0.35 * Math.sin(i * 0.4)),
    solver: { method: 'dls' },
  },
  'double-y': {
    label: 'Double Y tree (4 effectors)',
    about: 'Buss\u2019s branching test figure: one stacked Jacobian for four effectors.',
    doc: doubleY,
    goal: (dof) => Array.from({ length: dof }, (_, i) => 0.45 * Math.sin(1.7 * i + 0.5)),
    solver: { method: 'sdls' },
  },
  humanoid: {
    label: 'Simple humanoid',
    about: 'Spherical shoulders and hips as three 1-DOF joints; hands and feet as effectors.',
    doc: humanoid,
    goal: (dof) => Array.from({ length: dof }, (_, i) => 0.3 * Math.sin(2.3 * i)),
    solver: { method: 'dls' },
  },
  hundred,
  crowd,
  blank: {
    label: 'Blank: one link',
    about: 'Start from a single revolute link; select it and add children.',
    doc: () => scene('my chain', { links: [revolute('link1', null, [0, 0, 0], [0, 0, 1])], effectors: [] }),
    goal: [0.5],
    solver: { method: 'dls' },
  },
};

export const DEFAULT_PRESET = 'two-link';

/** Targets for every effector of `scene` at the FK of `pose`, with orientation when asked. */
export function targetsAt(scene, pose, orientation) {
  const { effectors } = scene.frames(pose);
  return effectors.map((e) => ({
    effector: e.name,
    position: e.position.map((v) => +v.toFixed(4)),
    ...(orientation ? { quaternion: e.quaternion.map((v) => +v.toFixed(6)) } : {}),
  }));
}

/** The pose a preset starts from: the scene's joint values, or the middle of each joint's range. */
export function startPose(preset, scene) {
  const values = scene.defaultPose();
  return scene.joints.map((j, i) => {
    if (!j.limits) return values[i];
    if (preset.start === 'mid-limits') return (j.limits[0] + j.limits[1]) / 2;
    return Math.min(j.limits[1], Math.max(j.limits[0], values[i]));
  });
}

/** The goal pose of a preset for a scene with `dof` joints, clipped to the scene's limits. */
export function goalPose(preset, scene) {
  const raw = typeof preset.goal === 'function' ? preset.goal(scene.dof) : preset.goal;
  return scene.joints.map((j, i) => {
    const v = raw[i] ?? 0;
    return j.limits ? Math.min(j.limits[1], Math.max(j.limits[0], v)) : v;
  });
}
