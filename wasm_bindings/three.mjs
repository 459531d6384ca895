// ikplay/three: an Object3D (or bone) hierarchy as an ikplay scene and a pose written back to it, and IKSolver, which
// takes three.js's CCDIKSolver arguments and solves each chain with an ikplay method. three.js is this entry's peer.
import { Matrix4, Vector3 } from 'three';
import { CCDIKHelper } from 'three/addons/animation/CCDIKSolver.js';
import { loadedIkplay } from './ikplay.mjs';

const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
const SCALE_TOLERANCE = 1e-9;
const _axis = new Vector3();
const _inverse = new Matrix4();

const vector = (v) => (v === undefined || v === null ? undefined : [v.x, v.y, v.z]);

/** A uniform positive scale factor of `object`, or an Error naming the object and its scale. */
function uniformScale(object, field) {
  const { x, y, z } = object.scale;
  const size = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(x > 0) || Math.abs(x - y) > SCALE_TOLERANCE * size || Math.abs(x - z) > SCALE_TOLERANCE * size) {
    throw new Error(
      `${field}: scale (${x}, ${y}, ${z}) is not uniform and positive; a rigid chain takes a uniform scale only ` +
        '(ikplay folds it into the lengths below it)',
    );
  }
  return x;
}

/** The angle of a rotation about a unit axis (the twist; exact for a rotation about that axis). */
function angleAbout(quaternion, axis) {
  const s = quaternion.x * axis[0] + quaternion.y * axis[1] + quaternion.z * axis[2];
  return 2 * Math.atan2(s, quaternion.w);
}

/** The joint's range for pose value `k` from CCDIKSolver's rotationMin/rotationMax (Euler components), or null. */
function eulerLimits(joint, component) {
  if (!joint.rotationMin && !joint.rotationMax) return null;
  return [joint.rotationMin?.[component] ?? -Math.PI, joint.rotationMax?.[component] ?? Math.PI];
}

function hingeLimits(joint, axis, field) {
  if (!joint.rotationMin && !joint.rotationMax) return null;
  // Along a coordinate axis the hinge angle is that Euler component (the others stay 0); any other axis has no such
  // component to bound.
  const k = axis.findIndex((v) => Math.abs(v) === 1);
  if (k < 0 || axis.some((v, i) => i !== k && v !== 0)) {
    throw new Error(`${field}: rotationMin/rotationMax with a limitation axis off x, y and z is not supported`);
  }
  for (const c of 'xyz') {
    const [lo, hi] = eulerLimits(joint, c);
    if (c !== 'xyz'[k] && (lo > 0 || hi < 0)) {
      throw new Error(`${field}: rotationMin/rotationMax exclude 0 about ${c}, which a hinge about ${'xyz'[k]} keeps`);
    }
  }
  const [lo, hi] = eulerLimits(joint, 'xyz'[k]);
  return axis[k] > 0 ? [lo, hi] : [-hi, -lo];
}

/** What sceneFromObject3D returns: the scene document (`scene`, also its toJSON) and how its pose maps to objects. */
export class Object3DScene {
  constructor(fields) {
    Object.assign(this, fields);
    Object.freeze(this);
  }

  toJSON() {
    return this.scene;
  }

  /** The pose the objects hold now (Euler angles in their order, hinge angles about their axes). */
  poseFromObjects(out = new Float64Array(this.dof)) {
    for (const joint of this.joints) {
      if (joint.axis) out[joint.poseIndex] = angleAbout(joint.object.quaternion, joint.axis);
      else [...joint.order].forEach((c, k) => (out[joint.poseIndex + k] = joint.object.rotation[c.toLowerCase()]));
    }
    return out;
  }
}

function resolveObject(root, entry, field) {
  const object = typeof entry === 'string' ? root.getObjectByName(entry) : (entry?.object ?? entry);
  if (!object?.isObject3D)
    throw new Error(`${field}: ${JSON.stringify(entry?.name ?? entry)} is not an object under the root`);
  let ancestor = object.parent;
  while (ancestor && ancestor !== root) ancestor = ancestor.parent;
  if (!ancestor) throw new Error(`${field}: "${object.name}" is not below the root (the scene is in the root's frame)`);
  return object;
}

/**
 * An Object3D hierarchy below `root` as an ikplay scene in `root`'s frame. `joints`: objects (or names, or
 * { object, limitation, rotationMin, rotationMax } as CCDIKSolver's links) that turn: three revolute joints in the
 * object's Euler order, bounded by rotationMin/rotationMax, or one about `limitation` (the whole rotation, as
 * CCDIKSolver sets it). `effectors`: objects or { object, name, offset } (offset in the object's frame). Objects on
 * the way are fixed at their current transforms. Uniform scales are folded into the lengths below them; a
 * non-uniform or negative one is an Error.
 */
export function sceneFromObject3D(root, { effectors = [], joints = [] } = {}) {
  if (!root?.isObject3D) throw new Error('root: must be a three.js Object3D');
  const jointSpecs = joints.map((entry, i) => {
    const object = resolveObject(root, entry, `joints[${i}]`);
    return { ...(entry?.isObject3D || typeof entry === 'string' ? {} : entry), object, field: `joints[${i}]` };
  });
  const effectorSpecs = effectors.map((entry, i) => {
    const object = resolveObject(root, entry, `effectors[${i}]`);
    const spec = entry?.isObject3D || typeof entry === 'string' ? {} : entry;
    return { object, name: spec.name ?? (object.name || `effector${i}`), offset: vector(spec.offset) ?? [0, 0, 0] };
  });

  // Every object between the root and an effector or joint is a link, named by its name (its id where that is
  // missing or shared).
  const included = new Set();
  for (const { object } of [...jointSpecs, ...effectorSpecs]) {
    for (let o = object; o !== root; o = o.parent) included.add(o);
  }
  const counts = new Map();
  for (const o of included) counts.set(o.name, (counts.get(o.name) ?? 0) + 1);
  const nameOf = (o) => (o.name && counts.get(o.name) === 1 ? o.name : `${o.name || o.type}#${o.id}`);
  // Lengths below an object are in its parent's units times its own scale: the product up to the root.
  const scaleOf = new Map();
  const cumulative = (o) => {
    if (o === root) return 1;
    if (!scaleOf.has(o)) scaleOf.set(o, cumulative(o.parent) * uniformScale(o, `"${nameOf(o)}"`));
    return scaleOf.get(o);
  };

  const jointOf = new Map(jointSpecs.map((s) => [s.object, s]));
  if (jointOf.size !== jointSpecs.length) throw new Error('joints: an object is listed twice');
  const links = [];
  const jointMap = [];
  let poseIndex = 0;
  const linkFor = (o, suffix, parent, origin, joint) => ({
    name: nameOf(o) + suffix,
    parent,
    origin: origin ?? { xyz: [0, 0, 0], rpy: [0, 0, 0] },
    ...(joint && { joint }),
  });
  const parentName = (o) => (o.parent === root ? null : nameOf(o.parent));
  const originOf = (o, rpy = [0, 0, 0]) => ({ xyz: o.position.toArray().map((v) => v * cumulative(o.parent)), rpy });
  for (const spec of jointSpecs) {
    const o = spec.object;
    cumulative(o);
    if (spec.limitation) {
      const axis = new Vector3().copy(spec.limitation).normalize().toArray();
      if (!axis.every(Number.isFinite)) throw new Error(`${spec.field}.limitation: must be a non-zero vector`);
      const limits = hingeLimits(spec, axis, spec.field);
      links.push(linkFor(o, '', parentName(o), originOf(o), { type: 'revolute', axis, ...(limits && { limits }) }));
      jointMap.push({ object: o, axis, poseIndex });
      poseIndex += 1;
      continue;
    }
    // Euler order "XYZ" is Rx Ry Rz (three's Euler): the first letter's joint nearest the parent.
    const order = o.rotation.order;
    [...order].forEach((c, k) => {
      const axisName = c.toLowerCase();
      const limits = eulerLimits(spec, axisName);
      const last = k === 2;
      links.push(
        linkFor(
          o,
          last ? '' : `.${axisName}`,
          k === 0 ? parentName(o) : `${nameOf(o)}.${order[k - 1].toLowerCase()}`,
          k === 0 ? originOf(o) : undefined,
          { type: 'revolute', axis: AXES[axisName], ...(limits && { limits }) },
        ),
      );
    });
    jointMap.push({ object: o, order, poseIndex });
    poseIndex += 3;
  }
  for (const o of included) {
    if (!jointOf.has(o)) links.push(linkFor(o, '', parentName(o), originOf(o, rpyOf(o.quaternion)), { type: 'fixed' }));
  }
  const scene = {
    format: 'ikplay-scene',
    version: 1,
    name: root.name || 'object3d',
    links,
    effectors: effectorSpecs.map((e) => ({
      name: e.name,
      link: nameOf(e.object),
      offset: e.offset.map((v) => v * cumulative(e.object)),
    })),
  };
  return new Object3DScene({ root, scene, joints: jointMap, dof: poseIndex });
}

/** Roll, pitch, yaw (URDF's fixed-axis x-y-z, the scene format's rpy) of a quaternion. */
function rpyOf(q) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): pitch from r31 = -sin(pitch); the others from the rows and columns beside it.
  const { x, y, z, w } = q;
  const r31 = 2 * (x * z - w * y);
  const r32 = 2 * (y * z + w * x);
  const r33 = 1 - 2 * (x * x + y * y);
  const r21 = 2 * (x * y + w * z);
  const r11 = 1 - 2 * (y * y + z * z);
  return [Math.atan2(r32, r33), Math.asin(Math.max(-1, Math.min(1, -r31))), Math.atan2(r21, r11)];
}

/** Writes `pose` (a pose of `scene`, made by sceneFromObject3D for `root`) to the objects' rotations. */
export function applyPose(root, scene, pose) {
  if (!(scene instanceof Object3DScene)) throw new Error('scene: must be what sceneFromObject3D returned');
  if (scene.root !== root) throw new Error('root: is not the root this scene was made from');
  if (pose?.length !== scene.dof) throw new Error(`pose: expected ${scene.dof} values, got ${pose?.length}`);
  for (const joint of scene.joints) {
    if (joint.axis) {
      joint.object.quaternion.setFromAxisAngle(_axis.fromArray(joint.axis), pose[joint.poseIndex]);
    } else {
      const [a, b, c] = [0, 1, 2].map((k) => pose[joint.poseIndex + k]);
      const values = {};
      [...joint.order].forEach((letter, k) => (values[letter.toLowerCase()] = [a, b, c][k]));
      joint.object.rotation.set(values.x, values.y, values.z, joint.order);
    }
  }
  root.updateMatrixWorld(true);
}

/** Wraps an angle to within ±π of its range's centre, then clamps it into the range: CCDIKSolver's rule. */
function intoRange(v, [lo, hi]) {
  const centre = (lo + hi) / 2;
  const wrapped = centre + ((((v - centre + Math.PI) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI)) - Math.PI;
  return Math.min(hi, Math.max(lo, wrapped));
}

/**
 * three.js's CCDIKSolver interface over ikplay: `new IKSolver(mesh, iks, options)` once `await loadIkplay()` has
 * run. Each chain is solved with `options.method` (default dls) from the bones' current rotations to the target
 * bone's world position, within rotationMin/rotationMax and about `limitation`. `iteration` caps the iterations per
 * update, `maxAngle` the joint step of the methods that take one (maxJointStep); `minAngle` has no ikplay meaning.
 * `options.solver` adds solver parameters; `options.ik` is the loaded API to use.
 */
export class IKSolver {
  constructor(mesh, iks = [], options = {}) {
    const ik = options.ik ?? loadedIkplay();
    if (!ik) throw new Error('IKSolver: the ikplay module is not loaded yet; await loadIkplay() first');
    if (!mesh?.skeleton?.bones) throw new Error('mesh: must be a SkinnedMesh with a skeleton');
    this.mesh = mesh;
    this.iks = iks;
    this.method = options.method ?? 'dls';
    this._chains = iks.map((chain, i) => this.#chain(ik, chain, `iks[${i}]`, options));
  }

  #chain(ik, chain, field, options) {
    const bones = this.mesh.skeleton.bones;
    const bone = (index, f) => {
      if (!Number.isInteger(index) || !bones[index]) {
        throw new Error(`${f}: must be the index of a bone of mesh.skeleton (0..${bones.length - 1}), got ${index}`);
      }
      return bones[index];
    };
    const effector = bone(chain.effector, `${field}.effector`);
    const target = bone(chain.target, `${field}.target`);
    const links = chain.links ?? [];
    links.forEach((l, j) => {
      const b = bone(l.index, `${field}.links[${j}].index`);
      let o = effector.parent;
      while (o && o !== b) o = o.parent;
      if (!o) throw new Error(`${field}.links[${j}].index: bone "${b.name}" is not an ancestor of the effector`);
    });
    if (!links.length) return null;
    // As CCDIKSolver: a disabled link stops the chain there (it and the links above it do not move).
    const stop = links.findIndex((l) => l.enabled === false);
    const active = stop < 0 ? links : links.slice(0, stop);
    const base = bones[links[links.length - 1].index].parent;
    if (!base)
      throw new Error(`${field}.links: the last link's bone needs a parent (its chain is solved in that frame)`);
    const description = sceneFromObject3D(base, {
      joints: active.map((l) => ({ ...l, object: bones[l.index] })),
      effectors: [{ object: effector, name: 'effector' }],
    });
    const scene = ik.loadScene(description.scene);
    const parameters = { ...options.solver, method: this.method };
    const table = ik.solverMethods.find((m) => m.name === this.method);
    if (chain.iteration !== undefined) parameters.maxIterations = chain.iteration;
    if (chain.maxAngle !== undefined && table?.parameters.some((p) => p.name === 'maxJointStep')) {
      parameters.maxJointStep = chain.maxAngle;
    }
    const goal = [{ effector: 'effector', position: [0, 0, 0] }];
    const solver = scene.createSolver({ ...parameters, targets: goal });
    const limits = scene.joints.map((j) => j.limits);
    return { chain, base, target, description, scene, solver, limits, start: new Float64Array(description.dof) };
  }

  /** Solves every chain once (call once per frame); `globalBlendFactor` < 1 blends from the rotations before. */
  update(globalBlendFactor = 1.0) {
    for (const chain of this.iks) this.updateOne(chain, globalBlendFactor);
    return this;
  }

  updateOne(chain, overrideBlend = 1.0) {
    const c = this._chains[this.iks.indexOf(chain)];
    if (!c || c.description.dof === 0) return this;
    const blend = chain.blendFactor ?? overrideBlend;
    const before = blend < 1 ? c.description.joints.map((j) => j.object.quaternion.clone()) : null;
    c.base.updateWorldMatrix(true, false);
    c.target.updateWorldMatrix(true, false);
    const goal = new Vector3().setFromMatrixPosition(c.target.matrixWorld);
    goal.applyMatrix4(_inverse.copy(c.base.matrixWorld).invert());
    // The bones as they are, brought into their ranges as CCDIKSolver brings them on its first step.
    const start = c.description.poseFromObjects(c.start);
    c.limits.forEach((range, k) => range && (start[k] = intoRange(start[k], range)));
    c.solver.reset(start);
    c.solver.setTargets([{ effector: 'effector', position: goal.toArray() }]);
    const result = c.solver.solve();
    applyPose(c.base, c.description, result.pose);
    if (before) {
      c.description.joints.forEach((j, k) => j.object.quaternion.copy(before[k].slerp(j.object.quaternion, blend)));
      c.base.updateMatrixWorld(true);
    }
    c.lastResult = result;
    return this;
  }

  /** three's CCDIKHelper for these chains. */
  createHelper(sphereSize) {
    return new CCDIKHelper(this.mesh, this.iks, sphereSize);
  }

  /** Frees the chains' ikplay scenes and solvers. */
  dispose() {
    for (const c of this._chains) {
      c?.solver.dispose();
      c?.scene.dispose();
    }
    this._chains = [];
  }
}
