// TypeScript declarations for the ikplay package (written by hand: Emscripten 3.1.6 cannot emit them).

export type Vec3 = [number, number, number];
/** [x, y, z, w], as three.js orders quaternions. */
export type Quat = [number, number, number, number];
export type JointType = 'revolute' | 'prismatic' | 'helical' | 'fixed';
/** What a scene link may declare: a joint type, or a complex joint the core expands into revolute links. */
export type LinkJointType = JointType | 'spherical' | 'universal';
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
  joint?: {
    type: LinkJointType;
    /** The axis; a universal joint's first axis (none for a spherical joint). */
    axis?: Vec3;
    /** A universal joint's second axis. */
    axis2?: Vec3;
    /** A helical joint's translation along the axis per radian. */
    pitch?: number;
    limits?: [number, number];
    value?: number;
  };
}
export interface DhJson {
  convention: 'standard' | 'modified';
  joints: {
    type?: 'revolute' | 'prismatic';
    a: number;
    alpha: number;
    d?: number;
    theta?: number;
    limits?: [number, number];
  }[];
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

/** A complex joint recorded by the core: n one-DOF revolute joints on zero-length links. */
export interface ComplexJoint {
  /** The last link's name; the others are "<name>.1", "<name>.2". */
  name: string;
  kind: 'spherical' | 'universal';
  /** Link indices, parent first. */
  links: number[];
}

/** Column-major 4×4 matrices, 16 numbers each (three.js `Matrix4.fromArray`). */
export interface ArcMatrices {
  /** T0: the root's placement in the world (16 numbers). */
  root: Float64Array;
  /** Per link, A: the attachment to the parent (the link's origin). */
  attachments: Float64Array;
  /** Per link, J: the joint's motion at its pose values (the identity for a fixed joint). */
  articulations: Float64Array;
  /** Per link, A·J. */
  arcs: Float64Array;
  /** Per link, its world frame: T0 times the arcs from the root. */
  frames: Float64Array;
}

export interface TraversalEvent {
  kind: 'push' | 'pop';
  link: number;
}

export interface TwoLinkArm {
  effector: number;
  /** On the first joint's axis, in the plane of motion. */
  origin: Float64Array;
  /** The first joint's world axis: the plane's normal. */
  axis: Float64Array;
  /** In the plane, toward the second joint at the zero pose. */
  xAxis: Float64Array;
  l1: number;
  l2: number;
  /** |l1 − l2|, the annulus' inner radius. */
  inner: number;
  /** l1 + l2, its outer radius. */
  outer: number;
}

export type TwoLinkCase =
  'off-plane' | 'outside' | 'in-hole' | 'outer-boundary' | 'inner-boundary' | 'inside' | 'at-shoulder';

export interface TwoLinkSolutions {
  /** 0, 1 or 2; Infinity at the shoulder when l1 = l2. */
  count: number;
  case: TwoLinkCase;
  /** The target's distance from the first axis, in the plane. */
  radius: number;
  /** The target's signed distance from the plane. */
  height: number;
  inner: number;
  outer: number;
  /** Both elbow solutions (equal on an edge of the annulus). */
  poses: [Float64Array, Float64Array];
  /** The target, or the nearest reachable point when there is no solution. */
  reached: Float64Array;
}

export interface WorkspaceSamples {
  /** xyz per sample and effector, sample-major. */
  points: Float64Array;
  /** The unit tool direction of each point: the effector offset, or its link's z axis without one. */
  directions: Float64Array;
  /** 1 where the core's estimate counts the point dextrous (reached in nearly every orientation). */
  dextrous: Uint8Array;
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
  readonly complexJoints: ComplexJoint[];
  defaultPose(): Float64Array;
  forwardKinematics(pose?: PoseLike): PackedFrames;
  frames(pose?: PoseLike): { links: Frame[]; effectors: Frame[] };
  interpolatePose(from: PoseLike, to: PoseLike, t: number): Float64Array;
  arcs(pose?: PoseLike): ArcMatrices;
  traversalEvents(): TraversalEvent[];
  /** null unless the scene is a planar two-link arm moving `effector` (name or index; the first by default). */
  twoLinkArm(effector?: string | number): TwoLinkArm | null;
  twoLinkSolutions(target: ArrayLike<number>, effector?: string | number): TwoLinkSolutions | null;
  /** Seeded: the same `count` and `seed` (default 1) give the same samples. */
  sampleWorkspace(count: number, seed?: number): WorkspaceSamples;
  /** The unit normal of the plane the chain moves in, or null for a spatial chain. */
  planeNormal(): Float64Array | null;
  toJSON(): SceneJson;
  /** An IK solver; targets and parameters default to the scene's `targets` and `solver` sections. */
  createSolver(options?: CreateSolverOptions): Solver;
  /** Frees the core's memory for this scene; the object is unusable afterwards. */
  dispose(): void;
}

export type SolverStatus = 'running' | 'converged' | 'unreachable' | 'max-iterations' | 'singular' | 'timeout';

/** Solver parameters (all optional; see README for what each method uses and the defaults). */
export interface SolverOptions {
  method?: SolverName;
  positionTolerance?: number;
  orientationTolerance?: number;
  maxIterations?: number;
  timeBudgetMs?: number;
  damping?: number;
  adaptiveDamping?: boolean;
  adaptiveThreshold?: number;
  svdCutoff?: number;
  maxJointStep?: number;
  maxTargetDistance?: number;
  stepSize?: number;
  nullspaceGains?: number | number[];
  restPose?: number[];
  limits?: 'off' | 'clamp' | 'nullspace';
  maxRestarts?: number;
  seed?: number;
  stallIterations?: number;
  stallTolerance?: number;
  restartIterations?: number;
  restartTolerance?: number;
  recordTrace?: boolean;
}
export interface CreateSolverOptions extends SolverOptions {
  targets?: TargetJson[];
  /** Start pose; the scene's default pose when absent. */
  pose?: PoseLike;
}

export interface EffectorError {
  effector: string;
  /** Distance to the target position (scene units), 0 without one. */
  position: number;
  /** Angle to the target orientation (radians), 0 without one. */
  orientation: number;
}

export interface StepReport {
  iteration: number;
  status: SolverStatus;
  /** Norm of the stacked, weighted error after the step. */
  error: number;
  errors: EffectorError[];
  delta: Float64Array;
  stepNorm: number;
  damping: number;
  singularValues: Float64Array;
  /** Pose indices of the joints at a limit. */
  atLimit: number[];
  restarted: boolean;
  pose: Float64Array;
}

export interface SolveResult {
  status: SolverStatus;
  iterations: number;
  restarts: number;
  pose: Float64Array;
  error: number;
  errors: EffectorError[];
  closestPose: Float64Array;
  closestError: number;
  /** analytic2: both elbow solutions; `pose` is the first. */
  solutions: Float64Array[];
  /** analytic2 when the target is outside the annulus: the nearest reachable point. */
  nearestReachable?: Float64Array;
}

export interface JacobianReport {
  rows: number;
  cols: number;
  /** Row-major rows x cols. */
  data: Float64Array;
  /** Row-major cols x rows: J+ or, for dls and lm, the damped inverse. */
  inverse: Float64Array;
  inverseKind: 'pseudoinverse' | 'damped';
  singularValues: Float64Array;
  manipulability: number;
  /** Infinity at a singularity. */
  condition: number;
  /** The velocity manipulability ellipsoid of the first enabled position target's effector; null without one. */
  ellipsoid: ManipulabilityEllipsoid | null;
}

export interface ManipulabilityEllipsoid {
  effector: string;
  /** The effector's position (world). */
  center: Float64Array;
  /** The singular values of the effector's J_v (its 3 linear-velocity rows), largest first; 0 beyond its rank. */
  radii: Float64Array;
  /** Column-major 3×3: axis k (numbers 3k..3k+2) belongs to radii[k]; orthonormal and right-handed. */
  axes: Float64Array;
}

export interface TraceEntry {
  iteration: number;
  error: number;
  stepNorm: number;
  pose: Float64Array;
  errors: EffectorError[];
}

export declare class Solver {
  readonly method: SolverName;
  readonly options: Required<Omit<SolverOptions, 'nullspaceGains'>> & { nullspaceGains: number[] };
  readonly targets: TargetJson[];
  readonly status: SolverStatus;
  readonly iteration: number;
  step(): StepReport;
  solve(): SolveResult;
  reset(pose?: PoseLike): void;
  pose(): Float64Array;
  errors(): EffectorError[];
  setTargets(targets: TargetJson[], options?: { keepPose?: boolean }): void;
  setTarget(effector: string, target: Omit<TargetJson, 'effector'>): void;
  setOptions(options: SolverOptions): void;
  jacobian(): JacobianReport;
  trace(): TraceEntry[];
  dispose(): void;
}

export interface BenchmarkSet {
  scene: SceneJson;
  seed: number[];
  targets: TargetJson[] | TargetJson[][];
  positionOnly?: boolean;
  tolerance?: { position?: number; orientation?: number };
  budgetMs?: number;
}
export interface BenchmarkSummary {
  solver: string;
  n: number;
  success: number;
  median_us: number;
  mean_us: number;
  p95_us: number;
  median_iterations: number;
}

export interface Ikplay {
  Scene: typeof Scene;
  Solver: typeof Solver;
  readonly solverMethods: SolverName[];
  readonly solverDefaults: Required<SolverOptions>;
  runBenchmark(set: BenchmarkSet | string): {
    summary: BenchmarkSummary;
    solutions: { status: SolverStatus; pose: number[]; us: number }[];
  };
  /** Parses and validates a scene; throws an Error whose message starts with the offending field's path. */
  loadScene(json: string | SceneJson): Scene;
  /** Core objects not yet disposed. */
  liveObjects(): number;
}

export declare function loadIkplay(): Promise<Ikplay>;
export default loadIkplay;
export declare function unpackFrames(packed: Float64Array, names: string[]): Frame[];
export declare function sphericalJointLinks(
  name: string,
  parent: string | null,
  origin?: LinkJson['origin'],
): LinkJson[];
export declare function universalJointLinks(
  name: string,
  parent: string | null,
  origin: LinkJson['origin'],
  axis1: Vec3,
  axis2: Vec3,
): LinkJson[];

export type SolverName = 'analytic2' | 'transpose' | 'pinv' | 'pinv-svd' | 'dls' | 'sdls' | 'lm' | 'ccd' | 'fabrik';
