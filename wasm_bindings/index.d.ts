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
