// JavaScript peers on the benchmark's target sets, under Node: closed-chain-ik's core (damped least squares over a frame
// graph, gkjohnson) and three.js's CCDIKSolver (three/examples/jsm/animation/CCDIKSolver.js, on a headless Bone
// hierarchy). Each builds the set's chain from the scene as the package reads it (a link's origin, then its joint
// about its axis), solves every target from the set's seed within the set's time budget, and hands back joint values
// in the package's pose order; bench/run.mjs scores them with the package's forward kinematics, as it scores ours.
import { Bone, Object3D, Skeleton, Vector3 } from 'three';
import { CCDIKSolver } from 'three/examples/jsm/animation/CCDIKSolver.js';
import { DOF, Goal, Joint, Link, SOLVE_STATUS, Solver } from 'closed-chain-ik/src/core/index.js';

const AXES = ['x', 'y', 'z'];

/**
 * The scene's moving links as a peer needs them: origin, the coordinate axis the joint turns about (with its sign),
 * pose index and limits. Null, with the reason, when a peer cannot take it (a joint about a skew axis, a prismatic
 * joint).
 */
function chainOf(scene) {
  const links = scene.links.map((link) => {
    const { type, axis, poseIndex } = link.joint;
    if (type === 'fixed') return { ...link, moving: false };
    if (type !== 'revolute') throw new Error(`${link.name}: ${type} joints are not built for the peers`);
    const k = axis.findIndex((v) => Math.abs(Math.abs(v) - 1) < 1e-12);
    if (k < 0) throw new Error(`${link.name}: a joint about a skew axis is not built for the peers`);
    const limits = scene.joints[poseIndex].limits;
    return { ...link, moving: true, axisIndex: k, sign: Math.sign(axis[k]), poseIndex, limits };
  });
  return links;
}

/** Distance of the first effector's world position (three.js Object3D) from a target Vector3. */
const gap = (object, target, scratch) => object.getWorldPosition(scratch).distanceTo(target);

/**
 * three.js's CCDIKSolver, one IK chain per set (single effector, position goals). Limits as `rotationMin/Max`
 * about each bone's `limitation` axis; one `iteration` per `update()`, repeated until the effector is within the
 * set's tolerance (three.js's own world positions) or the budget is spent.
 */
export function threeCcd(scene, set) {
  if (scene.effectors.length !== 1) return { applies: false, reason: 'one effector only' };
  if (!set.positionOnly) return { applies: false, reason: 'position goals only' };
  let chain;
  try {
    chain = chainOf(scene);
  } catch (error) {
    return { applies: false, reason: error.message };
  }
  // CCDIKSolver's `limitation` makes a bone's whole rotation the joint's: each joint bone sits at its link's origin,
  // so an origin may translate but not rotate.
  const rotated = chain.find((link) => Math.abs(Math.abs(link.origin.quaternion[3]) - 1) > 1e-12);
  if (rotated) return { applies: false, reason: `${rotated.name}: a rotated joint frame (CCDIKSolver's limitation)` };
  const root = new Object3D();
  const bones = [];
  const jointBones = [];
  chain.forEach((link, i) => {
    const bone = new Bone();
    bone.position.fromArray(link.origin.position);
    (link.parent < 0 ? root : bones[link.parent]).add(bone);
    bones[i] = bone;
    if (link.moving) jointBones.push({ bone, link, axis: new Vector3().setComponent(link.axisIndex, 1) });
  });
  const effector = new Bone();
  effector.position.fromArray(scene.effectors[0].offset);
  bones[scene.effectors[0].link].add(effector);
  const target = new Bone();
  root.add(target);
  const all = [...bones, effector, target];
  const index = (bone) => all.indexOf(bone);
  const links = [];
  // CCD links from the effector toward the root.
  for (let l = scene.effectors[0].link; l >= 0; l = chain[l].parent) {
    const link = chain[l];
    if (!link.moving) continue;
    const axis = new Vector3().setComponent(link.axisIndex, 1);
    const entry = { index: index(bones[l]), limitation: axis };
    if (link.limits) {
      const [lo, hi] = link.sign > 0 ? link.limits : [-link.limits[1], -link.limits[0]];
      entry.rotationMin = new Vector3().setComponent(link.axisIndex, lo);
      entry.rotationMax = new Vector3().setComponent(link.axisIndex, hi);
    }
    links.push(entry);
  }
  const solver = new CCDIKSolver({ skeleton: new Skeleton(all) }, [
    { target: index(target), effector: index(effector), links, iteration: 1 },
  ]);
  const scratch = new Vector3();
  const goal = new Vector3();
  const pose = () => {
    const values = new Array(scene.dof).fill(0);
    for (const { bone, link } of jointBones) {
      const angle = 2 * Math.atan2(bone.quaternion[AXES[link.axisIndex]], bone.quaternion.w);
      values[link.poseIndex] = link.sign * Math.atan2(Math.sin(angle), Math.cos(angle));
    }
    return values;
  };
  const solutions = set.targets.map((t) => {
    const [{ position }] = [t].flat();
    const started = performance.now();
    for (const { bone, link, axis } of jointBones)
      bone.quaternion.setFromAxisAngle(axis, link.sign * set.seed[link.poseIndex]);
    target.position.fromArray(position);
    root.updateMatrixWorld(true);
    goal.fromArray(position);
    let status = 'timeout';
    while (performance.now() - started < set.budgetMs) {
      solver.update();
      if (gap(effector, goal, scratch) <= set.tolerance.position) {
        status = 'converged';
        break;
      }
    }
    return { status, pose: pose(), us: 1000 * (performance.now() - started) };
  });
  return { applies: true, solutions };
}

/**
 * closed-chain-ik: its Solver with its defaults, except the convergence thresholds (the set's tolerances) and
 * `options` (a tuned row's); its `solve()` runs `maxIterations` (5) per call, as per animation frame, so it is called
 * again until every goal converges or the budget is spent. A solve that throws (its pseudo-inverse fails when every
 * joint is locked at a limit) ends that target with status `error`.
 */
export function closedChainIk(scene, set, options = {}) {
  let chain;
  try {
    chain = chainOf(scene);
  } catch (error) {
    return { applies: false, reason: error.message };
  }
  const base = new Link();
  const frames = [];
  const joints = [];
  const dofs = [DOF.EX, DOF.EY, DOF.EZ];
  chain.forEach((link, i) => {
    const joint = new Joint();
    joint.setPosition(...link.origin.position);
    joint.setQuaternion(...link.origin.quaternion);
    if (link.moving) {
      const dof = dofs[link.axisIndex];
      joint.setDoF(dof);
      if (link.limits) {
        const [lo, hi] = link.sign > 0 ? link.limits : [-link.limits[1], -link.limits[0]];
        joint.setMinLimit(dof, lo);
        joint.setMaxLimit(dof, hi);
      }
      joints.push({ joint, dof, link });
    } else joint.setDoF();
    const frame = new Link();
    joint.addChild(frame);
    (link.parent < 0 ? base : frames[link.parent]).addChild(joint);
    frames[i] = frame;
  });
  const goals = scene.effectors.map((e) => {
    const mount = new Joint();
    mount.setPosition(...e.offset);
    mount.setDoF();
    const tip = new Link();
    mount.addChild(tip);
    frames[e.link].addChild(mount);
    const goal = new Goal();
    if (set.positionOnly) goal.setGoalDoF(DOF.X, DOF.Y, DOF.Z);
    goal.makeClosure(tip);
    return goal;
  });
  const byName = new Map(scene.effectors.map((e, i) => [e.name, goals[i]]));
  const solver = new Solver(base);
  solver.translationConvergeThreshold = set.tolerance.position;
  solver.rotationConvergeThreshold = set.tolerance.orientation;
  Object.assign(solver, options);
  const solutions = set.targets.map((t) => {
    const started = performance.now();
    for (const { joint, dof, link } of joints) joint.setDoFValue(dof, link.sign * set.seed[link.poseIndex]);
    for (const g of [t].flat()) {
      const goal = byName.get(g.effector);
      goal.setPosition(...g.position);
      if (g.quaternion) goal.setQuaternion(...g.quaternion);
    }
    let status = 'timeout';
    try {
      while (performance.now() - started < set.budgetMs) {
        const results = solver.solve();
        if (results.every((r) => r === SOLVE_STATUS.CONVERGED)) {
          status = 'converged';
          break;
        }
      }
    } catch {
      status = 'error';
    }
    const pose = new Array(scene.dof).fill(0);
    for (const { joint, dof, link } of joints) pose[link.poseIndex] = link.sign * joint.dofValues[dof];
    return { status, pose, us: 1000 * (performance.now() - started) };
  });
  return { applies: true, solutions };
}

/**
 * The peers' rows: name, the options that differ from the peer's defaults (a row labelled "tuned"), and the run.
 * closed-chain-ik's default stall test (joint change below 1e-4) ends its solves short of 1e-5; the tuned row lowers it.
 */
export const PEERS = [
  { name: 'closed-chain-ik', options: {}, run: (scene, set) => closedChainIk(scene, set) },
  {
    name: 'closed-chain-ik',
    options: { stallThreshold: 1e-9 },
    run: (scene, set) => closedChainIk(scene, set, { stallThreshold: 1e-9 }),
  },
  { name: 'three CCDIKSolver', options: {}, run: threeCcd },
];
