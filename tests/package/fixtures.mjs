// Scenes shared by the package tests: the reference robots (tests/data/robots) and small hand-made chains.
import { readFileSync } from 'node:fs';

const robotsDir = new URL('../data/robots/', import.meta.url);

/** A reference robot file (PUMA 560, Panda) with its published FK cases. */
export function robot(file) {
  return JSON.parse(readFileSync(new URL(file, robotsDir), 'utf8'));
}

/** The robot file's DH table as a scene's `dh` section. */
export function robotScene(file) {
  const r = robot(file);
  const dh = { convention: r.convention, joints: r.joints };
  if (r.tool) dh.tool = r.tool;
  return { format: 'ikplay-scene', version: 1, name: r.name, dh };
}

export const twoLink = () => ({
  format: 'ikplay-scene',
  version: 1,
  name: 'two-link arm',
  root: { position: [0, 0, 0], quaternion: [0, 0, 0, 1] },
  links: [
    {
      name: 'upper',
      parent: null,
      origin: { xyz: [0, 0, 0], rpy: [0, 0, 0] },
      joint: { type: 'revolute', axis: [0, 0, 1], limits: [-3.14, 3.14], value: 0.3 },
    },
    {
      name: 'fore',
      parent: 'upper',
      origin: { xyz: [1, 0, 0], rpy: [0, 0, 0] },
      joint: { type: 'revolute', axis: [0, 0, 1] },
    },
  ],
  effectors: [{ name: 'hand', link: 'fore', offset: [0.7, 0, 0] }],
});

/** Every bad input the issue lists, as [label, scene (object or text), expected start of the message]. */
export const badScenes = () => {
  const withLinks = (edit) => {
    const s = twoLink();
    edit(s);
    return s;
  };
  return [
    ['invalid JSON', '{"format": "ikplay-scene", "version": 1,', /^scene: invalid JSON/],
    ['empty scene', '', /^scene: /],
    ['non-object scene', '[1, 2]', /^scene: /],
    ['zero axis', withLinks((s) => (s.links[1].joint.axis = [0, 0, 0])), /^links\[1\]\.joint\.axis: /],
    ['unknown parent', withLinks((s) => (s.links[1].parent = 'nobody')), /^links\[1\]\.parent: .*nobody/],
    ['duplicate names', withLinks((s) => (s.links[1].name = 'upper')), /^links\[1\]\.name: .*upper/],
    [
      'a cycle',
      withLinks((s) => {
        s.links[0].parent = 'fore';
      }),
      /^links\[\d\]\.parent: .*cycle/,
    ],
    ['limits min > max', withLinks((s) => (s.links[0].joint.limits = [1, -1])), /^links\[0\]\.joint\.limits: /],
    [
      'non-finite number',
      JSON.stringify(twoLink()).replace('"xyz":[1,0,0]', '"xyz":[1e999,0,0]'),
      /^links\[1\]\.origin\.xyz/,
    ],
    ['huge number', withLinks((s) => (s.links[1].origin.xyz = [1e300, 0, 0])), /^links\[1\]\.origin\.xyz/],
    ['wrong type', withLinks((s) => (s.links[1].origin.xyz = 'far')), /^links\[1\]\.origin\.xyz: /],
    ['unknown joint type', withLinks((s) => (s.links[1].joint.type = 'ball')), /^links\[1\]\.joint\.type: .*ball/],
    [
      'unknown DH convention',
      { format: 'ikplay-scene', version: 1, dh: { convention: 'sideways', joints: [{ a: 1, alpha: 0 }] } },
      /^dh\.convention: /,
    ],
    ['effector on a missing link', withLinks((s) => (s.effectors[0].link = 'ghost')), /^effectors\[0\]\.link: .*ghost/],
    ['unknown key', withLinks((s) => (s.links[0].joint.axes = [0, 0, 1])), /^links\[0\]\.joint\.axes: /],
    [
      'duplicate key',
      JSON.stringify(twoLink()).replace('"name":"fore",', '"name":"fore","name":"elbow",'),
      /^links\[1\]\.name: duplicate key$/,
    ],
    ['solver out of range', withLinks((s) => (s.solver = { maxIterations: -5 })), /^solver\.maxIterations: /],
    [
      'target on a missing effector',
      withLinks((s) => (s.targets = [{ effector: 'ghost', position: [1, 0, 0] }])),
      /^targets\[0\]\.effector: .*ghost/,
    ],
  ];
};

/** A seeded generator of numbers in [0, 1) (a linear congruential one): a failing case can be reproduced. */
export function seededRandom(seed) {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/** Arms' targets at frame `f` (packed positions and quaternions): FK of poses that move a little per frame. */
export function movingTargets(scene, arms, f) {
  const positions = new Float64Array(3 * arms);
  const quaternions = new Float64Array(4 * arms);
  const pose = new Float64Array(scene.dof);
  for (let k = 0; k < arms; k++) {
    for (let i = 0; i < scene.dof; i++) pose[i] = 0.3 + 0.4 * Math.sin(0.05 * f + 0.7 * k + 1.3 * i);
    const fk = scene.forwardKinematics(pose).effectors;
    positions.set(fk.subarray(0, 3), 3 * k);
    quaternions.set(fk.subarray(3, 7), 4 * k);
  }
  return { positions, quaternions };
}
