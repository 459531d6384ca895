// TypeScript declarations for the ikplay package (written by hand: Emscripten 3.1.6 cannot emit them).

export type Vec3 = [number, number, number];
/** [x, y, z, w], as three.js orders quaternions. */
export type Quat = [number, number, number, number];
export type JointType = 'revolute' | 'prismatic' | 'helical' | 'fixed';
/** What a scene link may declare: a joint type, or a complex joint the core expands into revolute links. */
export type LinkJointType = JointType | 'spherical' | 'universal';
export type PoseLike = ArrayLike<number>;
/** A 3-vector wherever the API reads one: an array, a typed array, or an object with x, y, z (three.js Vector3). */
export type Vector3Like = ArrayLike<number> | { readonly x: number; readonly y: number; readonly z: number };
/** A quaternion [x, y, z, w], a typed array, or an object with x, y, z, w (three.js Quaternion). */
export type QuaternionLike =
  ArrayLike<number> | { readonly x: number; readonly y: number; readonly z: number; readonly w: number };

/** A joint type as the core's registry describes it. */
export interface JointTypeDescription {
  name: JointType;
  /** Pose values the joint takes (0 for fixed). */
  values: number;
  /** Its values are angles (radians), else lengths. */
  angular: boolean;
  /** The value plus a whole turn is the same configuration (revolute): continuous joints wrap to (-π, π]. */
  periodic: boolean;
  /** The range used where a joint has no limits (restarts, samples, sliders, a limit switched on). */
  defaultRange: [number, number];
  /** Keys of the scene's joint section this type adds (helical: "pitch"). */
  parameters: string[];
}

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
  solver?: SolverOptions;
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
    /** A coupled joint (URDF's mimic): value = multiplier * (the joint of link `link`) + offset; not in the pose. */
    mimic?: { link: string; multiplier?: number; offset?: number };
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
/** A target as setTargets and createSolver read it: vectors in any of their forms; `effector` defaults to the first. */
export interface TargetInput {
  effector?: string;
  position?: Vector3Like;
  quaternion?: QuaternionLike;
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

/**
 * A loaded scene (`ik.loadScene(json)` or `new ik.Scene(json)`). Its core memory is freed by dispose() (also
 * `[Symbol.dispose]`, so `using scene = ...` works where the language has it); a scene dropped without it is freed
 * once garbage-collected.
 */
export interface Scene {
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
  /** With `out`, the frames are written into its arrays (reused across calls) and `out` is returned. */
  forwardKinematics(pose?: PoseLike, out?: PackedFrames): PackedFrames;
  frames(pose?: PoseLike): { links: Frame[]; effectors: Frame[] };
  interpolatePose(from: PoseLike, to: PoseLike, t: number): Float64Array;
  arcs(pose?: PoseLike): ArcMatrices;
  traversalEvents(): TraversalEvent[];
  /** null unless the scene is a planar two-link arm moving `effector` (name or index; the first by default). */
  twoLinkArm(effector?: string | number): TwoLinkArm | null;
  twoLinkSolutions(target: Vector3Like, effector?: string | number): TwoLinkSolutions | null;
  /** Seeded: the same `count` and `seed` (default 1) give the same samples. */
  sampleWorkspace(count: number, seed?: number): WorkspaceSamples;
  /** The unit normal of the plane the chain moves in, or null for a spatial chain. */
  planeNormal(): Float64Array | null;
  toJSON(): SceneJson;
  /** An IK solver; targets and parameters default to the scene's `targets` and `solver` sections. */
  createSolver(options?: CreateSolverOptions): Solver;
  /** The index of the effector named `name` in `effectors`, or -1. */
  effectorIndex(name: string): number;
  /**
   * Solves a batch of targets in one call, the loop in the module: a solver with `options` (the scene's `solver`
   * section under them) solves every target from `options.pose` (default: the scene's default pose), from
   * `targets.starts`, or with `warmStart` from the previous target's result. Given starts and warmStart are warm
   * starts: lm begins them at `warmStartDamping` rather than `damping`.
   */
  solveMany(targets: BatchTargets, options?: SolveManyOptions): BatchResults;
  /** Frees the core's memory for this scene; the object is unusable afterwards. */
  dispose(): void;
}

/** Why a solver stopped (README, "Statuses"); `running` until it does. */
export type SolverStatus =
  'running' | 'converged' | 'unreachable' | 'stalled' | 'diverged' | 'max-iterations' | 'singular' | 'timeout';

/** The methods of the core's table, in its order (`ik.solverMethods` describes each). */
export type SolverMethodName =
  'analytic2' | 'transpose' | 'pinv' | 'pinv-svd' | 'dls' | 'sdls' | 'lm' | 'dogleg' | 'ccd' | 'fabrik';
/** The first release's name for SolverMethodName. */
export type SolverName = SolverMethodName;
export type LimitsMode = 'off' | 'clamp' | 'nullspace';

/**
 * Solver parameters (all optional): exactly the parameters of the core's method table. Which ones a method reads,
 * their defaults (a method may have its own), ranges and docs are in `ik.solverMethods`.
 */
export interface SolverOptions {
  method?: SolverMethodName;
  positionTolerance?: number;
  orientationTolerance?: number;
  maxIterations?: number;
  timeBudgetMs?: number;
  /** dls: the damping λ. lm: the initial μ (relative to max diag(JᵀJ)) of a cold start (default 0.1). */
  damping?: number;
  /**
   * lm: the initial μ of a warm start, a start pose given with the goals and believed close to their solution
   * (setTargets keeping the pose, solveMany's `starts` and `warmStart`, a pool's `fromLast`); default 1e-3,
   * Madsen, Nielsen and Tingleff's τ for that case. Starts from the solver's start pose (createSolver's `pose`,
   * reset(), setTargets with keepPose false, solveMany without starts) use `damping`.
   */
  warmStartDamping?: number;
  adaptiveDamping?: boolean;
  adaptiveThreshold?: number;
  svdCutoff?: number;
  maxJointStep?: number;
  /** -1 (default): automatic, a quarter of the chain's reach; 0: no clamp. */
  maxTargetDistance?: number;
  stepSize?: number;
  /** One gain for every joint, or one per joint. */
  nullspaceGains?: number | number[];
  /** Empty: the middle of each joint's limits. */
  restPose?: number[];
  limits?: LimitsMode;
  maxRestarts?: number;
  seed?: number;
  stallIterations?: number;
  stallTolerance?: number;
  restartIterations?: number;
  restartTolerance?: number;
  trustRadius?: number;
  settleTolerance?: number;
  recordTrace?: boolean;
}
export type SolverParameterName = Exclude<keyof SolverOptions, 'method'>;

/** What a method can do; interfaces enable and explain controls from it. */
export interface MethodSupport {
  /** Builds the Jacobian every iteration (solver.jacobian() then shows the method's own figures). */
  jacobian: boolean;
  orientation: boolean;
  /** Several targets solved together. */
  multipleEffectors: boolean;
  /** Keeps joint limits (the `limits` mode). */
  limits: boolean;
  /** Null-space bias toward a rest pose (nullspaceGains, restPose). */
  nullspace: boolean;
  /** Its step is a joint velocity integrated by an Euler step (stepSize, maxJointStep). */
  velocityStep: boolean;
  /** Restarts from random poses by its own rule (lm); the others restart after a stall only with a time budget. */
  restarts: boolean;
}

interface SolverParameterCommon {
  name: SolverParameterName;
  /** For interfaces, e.g. "damping λ". */
  label: string;
  /** One line. */
  doc: string;
  /** Accepted values, inclusive (for `numbers`, of every element); `positive`: min is exclusive. */
  min: number;
  max: number;
  positive: boolean;
  /** Where a slider starts, ends and steps. */
  slider: [number, number, number];
}
/** One parameter as the method table describes it, with the method's default. */
export type SolverParameterDescription = SolverParameterCommon &
  (
    | { kind: 'number' | 'integer'; default: number }
    | { kind: 'boolean'; default: boolean }
    | { kind: 'choice'; default: LimitsMode; choices: LimitsMode[] }
    | { kind: 'numbers'; default: number[] }
  );

/** One method of the core's table. */
export interface SolverMethodDescription {
  name: SolverMethodName;
  /** "Damped least squares". */
  label: string;
  /** One line: how it works. */
  summary: string;
  /** Its update rule, in TeX. */
  formulas: string[];
  supports: MethodSupport;
  /** What it reads: the common parameters first (tolerances, limits of a solve), then its own. */
  parameters: SolverParameterDescription[];
}
export interface CreateSolverOptions extends SolverOptions {
  targets?: TargetInput[];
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
  /** Why the solver stopped, in words; empty while running. */
  reason: string;
  /** Norm of the stacked, weighted error after the step (rows of a target scaled by sqrt(weight)). */
  error: number;
  /** The smallest error so far. */
  closestError: number;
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
  /** Why it stopped, in words. */
  reason: string;
  iterations: number;
  restarts: number;
  /** The closest approach seen: the pose of the smallest error (the last when converged). */
  pose: Float64Array;
  error: number;
  errors: EffectorError[];
  /** The same as `pose`. */
  closestPose: Float64Array;
  closestError: number;
  /** The last iterate (solver.pose()), from where stepping on would continue. */
  lastPose: Float64Array;
  /** analytic2: both elbow solutions; `pose` is the first. */
  solutions: Float64Array[];
  /** analytic2 when the target is outside the annulus: the nearest reachable point. */
  nearestReachable?: Float64Array;
}

/**
 * The stacked Jacobian over the task directions at the current pose: for a planar chain only the rows in its plane
 * (the others are zero at every pose), else every row of every enabled target.
 */
export interface JacobianReport {
  rows: number;
  cols: number;
  /** Row-major rows x cols. */
  data: Float64Array;
  /** Per row: the target's effector and direction, e.g. "hand vx", "hand ωz". */
  rowLabels: string[];
  /** The chain moves in a plane, and the rows are its in-plane directions. */
  planar: boolean;
  /** The task directions in words: "the plane x-y (...)" or "3D". */
  space: string;
  /** Row-major cols x rows: the matrix the method applies to the error in its current state; empty without one. */
  inverse: Float64Array;
  /** What `inverse` is, e.g. "Jᵀ(JJᵀ + λ²I)⁻¹, λ = 0.05"; empty for methods no single matrix describes. */
  inverseKind: string;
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

/** Packed targets for solveMany: k = effectors.length goals per target, target-major. */
export interface BatchTargets {
  /** The goals of every target (names or indices); every effector of the scene by default. */
  effectors?: (string | number)[];
  /** 3 numbers per effector per target. */
  positions: Float64Array | ArrayLike<number>;
  /** 4 numbers (x, y, z, w) per effector per target; without them the goals are positions only. */
  quaternions?: Float64Array | ArrayLike<number>;
  /** scene.dof numbers per target: each target's start pose (not with warmStart). */
  starts?: Float64Array | ArrayLike<number>;
}
export interface SolveManyOptions extends SolverOptions {
  /** The start pose of every target (and of the first with warmStart). */
  pose?: PoseLike;
  /** Each target starts from the previous target's result, as when following a path (default false). */
  warmStart?: boolean;
}
/** solveMany's results, packed target-major. */
export interface BatchResults {
  count: number;
  dof: number;
  /** The effector of each goal, by name. */
  effectors: string[];
  /** dof numbers per target: the closest approach of its solve. */
  poses: Float64Array;
  /** Per target, a code into `statusNames`. */
  statuses: Uint8Array;
  statusNames: readonly SolverStatus[];
  /** Per target, the stacked weighted error at its pose (SolveResult.error). */
  errors: Float64Array;
  iterations: Int32Array;
  /** Per target and goal: distance to the target position, at the pose. */
  positionErrors: Float64Array;
  /** Per target and goal: angle to the target orientation (0 for position goals). */
  orientationErrors: Float64Array;
}
/** solveManyParallel's options: solveMany's and the number of workers. */
export interface ParallelOptions extends SolveManyOptions {
  /** Workers to split the batch across (default: the machine's cores, at most the pool's size). */
  workers?: number;
  /**
   * Each target starts from its result in this pool's previous fromLast call of the same scene with the same count
   * and workers, kept in the workers (a crowd followed frame by frame sends only its targets); the first such call
   * starts from targets.starts or options.pose. Not with warmStart. Default false.
   */
  fromLast?: boolean;
}

/** An IK problem over a scene (`scene.createSolver(options)`); dispose() frees it, as for scenes. */
export interface Solver {
  readonly method: SolverMethodName;
  readonly options: Required<Omit<SolverOptions, 'nullspaceGains'>> & { nullspaceGains: number[] };
  readonly targets: TargetJson[];
  readonly status: SolverStatus;
  readonly iteration: number;
  step(): StepReport;
  /** Where the solver stands without iterating: the iteration-0 report, on the same weighted scale as the steps. */
  report(): StepReport;
  /** Iterates to a stop; `pose` is the closest approach, `lastPose` (and pose()) the last iterate. */
  solve(): SolveResult;
  reset(pose?: PoseLike): void;
  pose(): Float64Array;
  errors(): EffectorError[];
  /**
   * New targets; by default (keepPose) the solver continues from where it is, a warm start (lm: `warmStartDamping`);
   * with keepPose false it goes back to its start pose.
   */
  setTargets(targets: TargetInput[], options?: { keepPose?: boolean }): void;
  setTarget(effector: string, target: Omit<TargetInput, 'effector'>): void;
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
  /** `new ik.Scene(json)`, the same as ik.loadScene(json). */
  Scene: new (json: string | SceneJson) => Scene;
  Solver: new (scene: Scene, options?: CreateSolverOptions) => Solver;
  /** Solver statuses by their code in solveMany's `statuses`. */
  readonly statusNames: readonly SolverStatus[];
  /** The method table: every method with its label, summary, formulas, support and parameters. */
  readonly solverMethods: SolverMethodDescription[];
  readonly solverDefaults: Required<SolverOptions>;
  /** The joint types of the scene format (revolute, prismatic, helical, fixed) as the core's registry has them. */
  readonly jointTypes: JointTypeDescription[];
  runBenchmark(set: BenchmarkSet | string): {
    summary: BenchmarkSummary;
    solutions: { status: SolverStatus; pose: number[]; us: number }[];
  };
  /** Parses and validates a scene; throws an Error whose message starts with the offending field's path. */
  loadScene(json: string | SceneJson): Scene;
  /** Core objects not yet disposed. */
  liveObjects(): number;
  /** Bytes of the module's heap in use (malloc's count): flat over repeated calls when nothing leaks. */
  heapBytes(): number;
}

export interface LoadOptions {
  /** Where the .wasm is, when a bundler did not keep it beside the package's files (each call loads its own module). */
  wasmUrl?: string | URL;
  /** The .wasm's bytes (each call loads its own module). */
  wasmBinary?: ArrayBuffer | ArrayBufferView;
}
/** Loads the module; without options once per process or page. A failed load is not kept: calling again retries. */
export declare function loadIkplay(options?: LoadOptions): Promise<Ikplay>;
/**
 * Workers (worker_threads in Node, module Web Workers in browsers), each instantiating the compiled module of the
 * process or page (posted to it once, its compiled code shared), each batch's slice transferred, not copied.
 */
export interface SolvePool {
  /** The number of workers. */
  readonly size: number;
  /**
   * scene.solveMany(targets, options) split into contiguous slices, one per worker (at most `options.workers`), the
   * results joined in order; with warmStart each slice starts from options.pose.
   */
  solveMany(scene: Scene | SceneJson | string, targets: BatchTargets, options?: ParallelOptions): Promise<BatchResults>;
  /** Stops the workers; batches still out reject. */
  terminate(): void;
}
/** A pool of `workers` (default: the machine's cores) for solveMany batches; terminate() it when done. */
export declare function createSolvePool(options?: { workers?: number }): SolvePool;
/** A vector in any form the API reads (Vector3Like, QuaternionLike for n = 4) as a Float64Array; throws naming `field`. */
export declare function readVector(value: Vector3Like | QuaternionLike, n: 3 | 4, field: string): Float64Array;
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
export * from './urdf.js';
