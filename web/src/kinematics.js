// The lecture's forward kinematics as the core computes it, shaped for the page: the factors of the product from the
// root to a link (scene.arcs: per arc the attachment A_i, the articulation J_i(θ), their product and the world frame),
// the depth-first traversal with the stack each of its push/pop events leaves (scene.traversalEvents), and the
// complex joints the core recorded (scene.complexJoints). Matrices handed to the page are row-major arrays of 16.

/** Row-major copy of the `index`-th column-major 4×4 matrix of a packed array (the core's layout). */
export function rowMajor(packed, index = 0) {
  const o = index * 16;
  return Array.from({ length: 16 }, (_, i) => packed[o + (i & 3) * 4 + (i >> 2)]);
}

const IDENTITY = Object.freeze([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/** Exactly the identity: the core writes a zero-length link's attachment and a fixed joint's articulation as such. */
export const isIdentity = (m) => m.every((v, i) => v === IDENTITY[i]);

/** Whether the rotation part of a row-major 4×4 differs from the identity. */
export const rotates = (m) => [0, 1, 2, 4, 5, 6, 8, 9, 10].some((i) => m[i] !== IDENTITY[i]);

/** Link indices from the root's first arc down to `index` (inclusive). */
export function chainTo(scene, index) {
  const chain = [];
  for (let i = index; i >= 0; i = scene.links[i].parent) chain.push(i);
  return chain.reverse();
}

/**
 * One factor of a chain product: its link, the joint value and the matrices A, J and T = A·J of its arc, each copied
 * out of the core's packed arrays when first read (the FK panel reads those of the few factors it shows; copying all
 * of a 10,000-link chain's took it a tenth of a second per pose).
 */
class Factor {
  #arcs;
  #A;
  #J;
  #T;
  constructor(arcs, link, value) {
    this.#arcs = arcs;
    this.link = link;
    this.value = value;
  }

  get A() {
    return (this.#A ??= rowMajor(this.#arcs.attachments, this.link));
  }

  get J() {
    return (this.#J ??= rowMajor(this.#arcs.articulations, this.link));
  }

  get T() {
    return (this.#T ??= rowMajor(this.#arcs.arcs, this.link));
  }
}

/**
 * The factors of K_index in world coordinates at `pose`, all from the core: T0 (`root`), then per arc
 * { link, A, J, T = A·J, value }, and `world`, the core's frame of the link.
 */
export function chainProduct(scene, pose, index) {
  const arcs = scene.arcs(pose);
  const factors = chainTo(scene, index).map((i) => {
    const { poseIndex } = scene.links[i].joint;
    return new Factor(arcs, i, poseIndex >= 0 ? pose[poseIndex] : 0);
  });
  return { root: rowMajor(arcs.root), factors, world: rowMajor(arcs.frames, index) };
}

export function childrenOf(scene) {
  const children = scene.links.map(() => []);
  const roots = [];
  scene.links.forEach((l, i) => (l.parent < 0 ? roots : children[l.parent]).push(i));
  return { roots, children };
}

const BADGE = { spherical: 'S', universal: 'U' };

/**
 * The complex joints the core recorded (n one-DOF revolute joints on zero-length links, the lecture's way of
 * modelling an n-DOF joint). Returns per link its group (or null) and the groups { kind ("S" or "U"), name
 * ("spherical" or "universal"), joint (its name), links, dof, head, tail }, the last link of a group carrying its body.
 */
export function complexJoints(scene) {
  const groupOf = scene.links.map(() => null);
  const groups = scene.complexJoints.map(({ name, kind, links }) => {
    const group = {
      kind: BADGE[kind],
      name: kind,
      joint: name,
      links,
      dof: links.length,
      head: links[0],
      tail: links[links.length - 1],
    };
    for (const m of links) groupOf[m] = group;
    return group;
  });
  return { groupOf, groups };
}

/**
 * The core's traversal, depth first until a leaf, then back up to the first unexplored node, framed by a start and an
 * end. Each event has the operation ('start', 'push', 'pop', 'end'), the node (link index, -1 for the root node K0),
 * the stack after it (link indices, the root's T0 implicit at the bottom), whether the node is a leaf and, for a pop,
 * the node it goes `back` to. The stack after a push is the path from the root to the node, after a pop the path to
 * its parent, so each event computes it when read: the list stays O(links) on a 10,000-link chain, where a copy of
 * the stack per event would be 10⁸ entries.
 */
export function traversal(scene) {
  const { roots, children } = childrenOf(scene);
  const path = (top) => () => (top < 0 ? [] : chainTo(scene, top));
  const events = [{ op: 'start', node: -1, stack: [], leaf: roots.length === 0 }];
  for (const { kind, link } of scene.traversalEvents()) {
    const top = kind === 'push' ? link : scene.links[link].parent;
    const event = { op: kind, node: link, leaf: children[link].length === 0 };
    Object.defineProperty(event, 'stack', { get: path(top), enumerable: true });
    if (kind === 'pop') event.back = top;
    events.push(event);
  }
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
