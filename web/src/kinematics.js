// The lecture's forward kinematics in plain numbers: per arc the attachment transform A_i (the link's origin) and
// the joint articulation J_i(θ) (rotation about, or translation along, its axis), the product from the root to a
// link, complex joints (n one-DOF revolute joints with zero-length links between them), and the depth-first
// traversal with its stack of transforms. 4×4 matrices are row-major arrays of 16 numbers.

export const IDENTITY = Object.freeze([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

export function multiply(a, b) {
  const out = new Array(16);
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 4; c++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += a[r * 4 + k] * b[k * 4 + c];
      out[r * 4 + c] = s;
    }
  return out;
}

/** The homogeneous transform of a frame given as position and quaternion [x, y, z, w]. */
export function frameMatrix(position, [x, y, z, w]) {
  const [px, py, pz] = position;
  return [
    1 - 2 * (y * y + z * z),
    2 * (x * y - z * w),
    2 * (x * z + y * w),
    px,
    2 * (x * y + z * w),
    1 - 2 * (x * x + z * z),
    2 * (y * z - x * w),
    py,
    2 * (x * z - y * w),
    2 * (y * z + x * w),
    1 - 2 * (x * x + y * y),
    pz,
    0,
    0,
    0,
    1,
  ];
}

/** Rotation by `angle` about the unit `axis` (Rodrigues). */
export function rotation(axis, angle) {
  const n = Math.hypot(...axis) || 1;
  const [x, y, z] = axis.map((v) => v / n);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const t = 1 - c;
  return [
    t * x * x + c,
    t * x * y - s * z,
    t * x * z + s * y,
    0,
    t * x * y + s * z,
    t * y * y + c,
    t * y * z - s * x,
    0,
    t * x * z - s * y,
    t * y * z + s * x,
    t * z * z + c,
    0,
    0,
    0,
    0,
    1,
  ];
}

export function translation([x, y, z]) {
  return [1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1];
}

/** T0: the root node's placement in the world. */
export const rootMatrix = (scene) => frameMatrix(scene.root.position, scene.root.quaternion);

/** A_i: the arc's attachment to the parent (the link's origin: translate, then rotate). */
export const attachmentMatrix = (link) => frameMatrix(link.origin.position, link.origin.quaternion);

/** J_i(θ): the joint articulation (identity for a fixed joint). */
export function articulationMatrix(link, value) {
  const { type, axis } = link.joint;
  if (type === 'revolute') return rotation(axis, value);
  if (type === 'prismatic') {
    const n = Math.hypot(...axis) || 1;
    return translation(axis.map((v) => (v / n) * value));
  }
  return IDENTITY.slice();
}

export function isIdentity(m, tolerance = 1e-12) {
  return m.every((v, i) => Math.abs(v - IDENTITY[i]) <= tolerance);
}

/** Link indices from the root's first arc down to `index` (inclusive). */
export function chainTo(scene, index) {
  const chain = [];
  for (let i = index; i >= 0; i = scene.links[i].parent) chain.unshift(i);
  return chain;
}

/**
 * The factors of K_index in world coordinates: T0, then per arc { link, A, J, T = A·J, value }; `world` is their
 * product, computed here (not by the core) so that the shown product can be checked against the core's frames.
 */
export function chainProduct(scene, pose, index) {
  const root = rootMatrix(scene);
  let world = root;
  const factors = chainTo(scene, index).map((i) => {
    const link = scene.links[i];
    const value = link.joint.poseIndex >= 0 ? pose[link.joint.poseIndex] : 0;
    const A = attachmentMatrix(link);
    const J = articulationMatrix(link, value);
    const T = multiply(A, J);
    world = multiply(world, T);
    return { link: i, A, J, T, value };
  });
  return { root, factors, world };
}

export function childrenOf(scene) {
  const children = scene.links.map(() => []);
  const roots = [];
  scene.links.forEach((l, i) => (l.parent < 0 ? roots : children[l.parent]).push(i));
  return { roots, children };
}

const ZERO_ORIGIN = (link) =>
  Math.hypot(...link.origin.position) < 1e-12 && Math.abs(Math.abs(link.origin.quaternion[3]) - 1) < 1e-12;

/**
 * Complex joints: a revolute joint followed by one or two revolute joints on zero-length links (no offset, no
 * rotation), each the only child of the one before and with an axis not parallel to it, is one joint of 2 (universal,
 * "U") or 3 (spherical, "S") degrees of freedom — the lecture's way of modelling an n-DOF joint. Returns per link its
 * group (or null) and the groups { kind, links, dof, axes }, the last link of a group carrying its body.
 */
export function complexJoints(scene) {
  const { children } = childrenOf(scene);
  const carries = new Set(scene.effectors.map((e) => e.link));
  const groupOf = scene.links.map(() => null);
  const groups = [];
  scene.links.forEach((link, i) => {
    if (link.joint.type !== 'revolute' || groupOf[i]) return;
    const members = [i];
    let at = i;
    while (members.length < 3 && children[at].length === 1 && !carries.has(at)) {
      const next = children[at][0];
      const l = scene.links[next];
      if (l.joint.type !== 'revolute' || !ZERO_ORIGIN(l)) break;
      const b = l.joint.axis;
      const parallel = (m) => {
        const a = scene.links[m].joint.axis;
        const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        return Math.abs(dot) / (Math.hypot(...a) * Math.hypot(...b) || 1) > 0.999;
      };
      if (members.some(parallel)) break;
      members.push(next);
      at = next;
    }
    if (members.length < 2) return;
    const group = {
      kind: members.length === 3 ? 'S' : 'U',
      name: members.length === 3 ? 'spherical' : 'universal',
      links: members,
      dof: members.length,
      head: members[0],
      tail: members[members.length - 1],
    };
    for (const m of members) groupOf[m] = group;
    groups.push(group);
  });
  return { groupOf, groups };
}

/**
 * The lecture's traversal: depth first until a leaf, then back up to the first unexplored node. Each event has the
 * operation ('start', 'push', 'pop', 'end'), the node (link index, -1 for the root node K0), the stack after it (link
 * indices, the root's T0 implicit at the bottom) and whether the node is a leaf.
 */
export function traversal(scene) {
  const { roots, children } = childrenOf(scene);
  const events = [{ op: 'start', node: -1, stack: [], leaf: roots.length === 0 }];
  const stack = [];
  const visit = (i) => {
    stack.push(i);
    events.push({ op: 'push', node: i, stack: stack.slice(), leaf: children[i].length === 0 });
    for (const c of children[i]) visit(c);
    stack.pop();
    const parent = scene.links[i].parent;
    events.push({ op: 'pop', node: i, stack: stack.slice(), back: parent, leaf: children[i].length === 0 });
  };
  for (const r of roots) visit(r);
  events.push({ op: 'end', node: -1, stack: [], leaf: false });
  return events;
}

/** "z", "−x" or "(0.6, 0.8, 0)". */
export function axisName(axis) {
  const n = Math.hypot(...axis) || 1;
  const u = axis.map((v) => v / n);
  const k = u.findIndex((v) => Math.abs(Math.abs(v) - 1) < 1e-9);
  if (k >= 0) return `${u[k] < 0 ? '\u2212' : ''}${'xyz'[k]}`;
  return `(${axis.map((v) => Number(v.toFixed(3))).join(', ')})`;
}
