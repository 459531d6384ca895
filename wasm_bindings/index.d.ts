// TypeScript declarations for the ikplay package (written by hand: Emscripten 3.1.6 cannot emit them).

export type Vec3 = [number, number, number];
/** [x, y, z, w], as three.js orders quaternions. */
export type Quat = [number, number, number, number];
export type JointType = 'revolute' | 'prismatic' | 'fixed';
export type PoseLike = ArrayLike<number>;

/** Scene JSON, format "ikplay-scene" version 1 (see README). */
export interface SceneJson {
  format: 'ikplay-scene';
  version: 1;
  name?: string;
  root?: { position?: Vec3; quaternion?: Quat };
  links?: LinkJson[];
  dh?: DhJson;
  effectors?: { name: string; link: string; offset?: Vec3 }[];
  targets?: TargetJson[];
  solver?: { method: SolverName; [parameter: string]: unknown };
}
export interface LinkJson {
  name: string;
  parent: string | null;
  origin?: { xyz?: Vec3; rpy?: Vec3 };
  joint?: { type: JointType; axis?: Vec3; limits?: [number, number]; value?: number };
}
export interface DhJson {
  convention: 'standard' | 'modified';
  joints: { type?: 'revolute' | 'prismatic'; a: number; alpha: number; d?: number; theta?: number; limits?: [number, number] }[];
  tool?: { xyz?: Vec3; rpy?: Vec3 };
}
export interface TargetJson {
  effector: string;
  position?: Vec3;
  quaternion?: Quat;
  weight?: number;
  enabled?: boolean;
}

export interface Frame {
  name: string;
  position: Vec3;
  quaternion: Quat;
}
/** 7 numbers per frame: x, y, z, qx, qy, qz, qw, in world coordinates. */
export interface PackedFrames {
  links: Float64Array;
  effectors: Float64Array;
}

export interface SceneLink {
  name: string;
  /** Index of the parent in `links`, -1 for a link on the root. `links` is parent-before-child. */
  parent: number;
  origin: { position: Vec3; quaternion: Quat };
  joint: { type: JointType; axis: Vec3; poseIndex: number };
}
export interface SceneJoint {
  link: number;
  name: string;
  type: JointType;
  /** null for a continuous revolute joint. */
  limits: [number, number] | null;
}
export interface SceneEffector {
  name: string;
  link: number;
  offset: Vec3;
}

export declare class Scene {
  readonly name: string;
  /** Number of joint values in a pose (non-fixed joints, in scene order). */
  readonly dof: number;
  readonly isDh: boolean;
  readonly links: SceneLink[];
  readonly joints: SceneJoint[];
  readonly effectors: SceneEffector[];
  readonly root: { position: Vec3; quaternion: Quat };
  defaultPose(): Float64Array;
  forwardKinematics(pose?: PoseLike): PackedFrames;
  frames(pose?: PoseLike): { links: Frame[]; effectors: Frame[] };
  interpolatePose(from: PoseLike, to: PoseLike, t: number): Float64Array;
  toJSON(): SceneJson;
  /** Frees the core's memory for this scene; the object is unusable afterwards. */
  dispose(): void;
}

export interface Ikplay {
  Scene: typeof Scene;
  /** Parses and validates a scene; throws an Error whose message starts with the offending field's path. */
  loadScene(json: string | SceneJson): Scene;
  /** Core objects not yet disposed. */
  liveObjects(): number;
}

export declare function loadIkplay(): Promise<Ikplay>;
export default loadIkplay;
export declare function unpackFrames(packed: Float64Array, names: string[]): Frame[];
export declare function sphericalJointLinks(name: string, parent: string | null, origin?: LinkJson['origin']): LinkJson[];
export declare function universalJointLinks(
  name: string,
  parent: string | null,
  origin: LinkJson['origin'],
  axis1: Vec3,
  axis2: Vec3,
): LinkJson[];

export type SolverName = 'analytic2' | 'transpose' | 'pinv' | 'dls' | 'sdls' | 'lm' | 'ccd' | 'fabrik';
