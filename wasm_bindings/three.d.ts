// ikplay/three (three.mjs): three.js is a peer dependency of this entry (its types from @types/three).
import type { Object3D, SkinnedMesh, Vector3 } from 'three';
import type { CCDIKHelper } from 'three/examples/jsm/animation/CCDIKSolver.js';
import type { Ikplay, SceneJson, SolverMethodName, SolverOptions } from './index.js';

/** A link of a chain, as three's CCDIKSolver reads it. */
export interface IKLink {
  /** Bone index in mesh.skeleton.bones. */
  index: number;
  /** Hinge: the bone turns about this axis only (its whole rotation, as CCDIKSolver sets it). */
  limitation?: Vector3;
  /** Bounds of the bone's Euler angles (its rotation.order), radians. */
  rotationMin?: Vector3;
  rotationMax?: Vector3;
  /** false: this link and the links above it do not move. */
  enabled?: boolean;
}

/** A chain, as three's CCDIKSolver reads it. */
export interface IK {
  target: number;
  effector: number;
  links: IKLink[];
  /** The iteration cap of one update (ikplay's maxIterations). */
  iteration?: number;
  /** CCD's smallest step; no ikplay method has one (not read). */
  minAngle?: number;
  /** The largest joint step per iteration, for the methods that take one (maxJointStep). */
  maxAngle?: number;
  blendFactor?: number;
}

export interface IKSolverOptions {
  /** Any ikplay method; default 'dls'. */
  method?: SolverMethodName;
  /** Parameters of the method. */
  solver?: Omit<SolverOptions, 'method'>;
  /** The loaded API to use (default: the one loadIkplay() loaded). */
  ik?: Ikplay;
}

/** three's CCDIKSolver, solved by ikplay: construct after `await loadIkplay()`, call update() once per frame. */
export declare class IKSolver {
  constructor(mesh: SkinnedMesh, iks?: IK[], options?: IKSolverOptions);
  readonly mesh: SkinnedMesh;
  readonly iks: IK[];
  readonly method: SolverMethodName;
  update(globalBlendFactor?: number): this;
  updateOne(ik: IK, overrideBlend?: number): this;
  createHelper(sphereSize?: number): CCDIKHelper;
  dispose(): void;
}

/** A joint of sceneFromObject3D: an object, its name, or CCDIKSolver's link fields with the object. */
export type Object3DJoint =
  Object3D | string | { object: Object3D; limitation?: Vector3; rotationMin?: Vector3; rotationMax?: Vector3 };
export type Object3DEffector = Object3D | string | { object: Object3D; name?: string; offset?: Vector3 };

/** What sceneFromObject3D returns: the scene (in the root's frame) and how its pose maps to the objects. */
export declare class Object3DScene {
  /** Made by sceneFromObject3D only. */
  private constructor();
  readonly root: Object3D;
  readonly scene: SceneJson;
  readonly dof: number;
  readonly joints: { object: Object3D; poseIndex: number; order?: string; axis?: [number, number, number] }[];
  toJSON(): SceneJson;
  /** The pose the objects hold now. */
  poseFromObjects(out?: Float64Array): Float64Array;
}

/**
 * An Object3D hierarchy as an ikplay scene in `root`'s frame: each joint three revolute joints in the object's Euler
 * order (or one about `limitation`), objects on the way fixed at their current transforms, uniform scales folded into
 * the lengths; a non-uniform or negative scale throws naming the object.
 */
export declare function sceneFromObject3D(
  root: Object3D,
  options?: { joints?: Object3DJoint[]; effectors?: Object3DEffector[] },
): Object3DScene;
/** Writes a pose of `scene` to the objects' rotations and updates root's world matrices. */
export declare function applyPose(root: Object3D, scene: Object3DScene, pose: ArrayLike<number>): void;
