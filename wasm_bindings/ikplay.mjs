// The package's JS face over the WebAssembly core: scenes, forward kinematics and solvers with typed arrays in and
// out and explicit dispose(). Loaders for Node (node.mjs) and browsers (browser.mjs) hand the instantiated core here.
import { throwingCore } from './boundary.mjs';

const FRAME = 7; // position xyz + quaternion xyzw per frame in the packed arrays

function sceneText(json) {
  if (typeof json === 'string') return json;
  if (json === null || typeof json !== 'object') throw new Error('scene: must be a JSON object or its text');
  return JSON.stringify(json);
}

function poseArray(pose, field, dof) {
  if (pose === undefined) return undefined;
  if (!(pose instanceof Float64Array)) {
    if (!Array.isArray(pose) && !ArrayBuffer.isView(pose)) throw new Error(`${field}: must be an array of numbers`);
    const bad = Array.from(pose).findIndex((v) => typeof v !== 'number');
    if (bad >= 0) throw new Error(`${field}[${bad}]: must be a number`);
    pose = Float64Array.from(pose);
  }
  if (dof !== undefined && pose.length !== dof) throw new Error(`${field}: expected ${dof} values, got ${pose.length}`);
  return pose;
}

/** Splits a packed Float64Array of frames into { position, quaternion } objects. */
export function unpackFrames(packed, names) {
  return names.map((name, i) => ({
    name,
    position: Array.from(packed.subarray(i * FRAME, i * FRAME + 3)),
    quaternion: Array.from(packed.subarray(i * FRAME + 3, i * FRAME + 7)),
  }));
}

function reportToJs(report) {
  return { ...report, atLimit: Array.from(report.atLimit ?? []) };
}

export function createApi(rawCore) {
  const core = throwingCore(rawCore);
  let defaults;
  const solverDefaults = () => (defaults ??= JSON.parse(core.defaultSolverOptions()));
  let methods;
  const methodTable = () => (methods ??= JSON.parse(core.solverMethods()));
  let jointTypes;

  /** An IK problem over a scene: targets, a method with its parameters, and the pose it iterates from. */
  class Solver {
    #scene;
    #handle;
    #targets;
    #options;
    #start;

    constructor(scene, { targets, pose, ...options } = {}) {
      const section = scene.toJSON();
      this.#scene = scene;
      this.#targets = targets ?? section.targets ?? [];
      this.#options = { ...(section.solver ?? {}), ...options };
      this.#start = poseArray(pose, 'pose') ?? scene.defaultPose();
      this.#rebuild();
    }

    #rebuild() {
      const handle = new core.SolverHandle(
        this.#scene.handle,
        JSON.stringify(this.#targets),
        JSON.stringify(this.#options),
        this.#start,
      );
      this.#handle?.delete();
      this.#handle = handle;
    }

    get handle() {
      if (!this.#handle) throw new Error('solver: used after dispose()');
      return this.#handle;
    }

    get method() {
      return this.#options.method ?? solverDefaults().method;
    }

    /** The parameters in force: the method's own defaults (lm's time budget, say) overlaid with what was set. */
    get options() {
      const method = methodTable().find((m) => m.name === this.method);
      const own = Object.fromEntries((method?.parameters ?? []).map((p) => [p.name, p.default]));
      return { ...solverDefaults(), ...own, ...this.#options };
    }

    get targets() {
      return structuredClone(this.#targets);
    }

    /** Exactly one iteration: what it did (errors, step, damping, singular values, joints at limits, status). */
    step() {
      return reportToJs(this.handle.step());
    }

    /**
     * Where the solver stands without iterating (iteration 0 after a reset): errors, error and singular values at the
     * current pose, on the same weighted scale as step()'s reports.
     */
    report() {
      return reportToJs(this.handle.report());
    }

    /**
     * Iterates until a stop (converged, unreachable, stalled, diverged, max-iterations, singular or timeout) and says
     * why in `reason`; `pose` is the closest approach seen, `lastPose` the last iterate.
     */
    solve() {
      return this.handle.solve();
    }

    /** Back to the start pose (or to `pose`, which becomes the start); iteration 0, trace cleared. */
    reset(pose) {
      if (pose !== undefined) this.#start = poseArray(pose, 'pose');
      this.handle.reset(this.#start);
    }

    pose() {
      return this.handle.pose();
    }

    get status() {
      return this.handle.status();
    }

    get iteration() {
      return this.handle.iteration();
    }

    errors() {
      return this.handle.errors();
    }

    /** New targets; by default the solver goes on from its current pose (a target dragged while playing). */
    setTargets(targets, { keepPose = true } = {}) {
      if (!Array.isArray(targets)) throw new Error('targets: must be an array');
      this.handle.setGoals(JSON.stringify(targets), keepPose);
      this.#targets = structuredClone(targets);
    }

    /** Changes the target of one effector (position, quaternion, weight, enabled), keeping the others. */
    setTarget(effector, target) {
      const targets = this.targets;
      const i = targets.findIndex((t) => t.effector === effector);
      const next = { effector, ...target };
      if (i >= 0) targets[i] = next;
      else targets.push(next);
      this.setTargets(targets);
    }

    /** Changes parameters (method included); the solver restarts from the current pose. */
    setOptions(options) {
      const previous = this.#options;
      const start = this.#start;
      this.#options = { ...previous, ...options };
      this.#start = this.pose();
      try {
        this.#rebuild();
      } catch (e) {
        this.#options = previous;
        this.#start = start;
        throw e;
      }
    }

    /**
     * The stacked Jacobian at the current pose (row-major), the inverse the method uses, its measures, and the velocity
     * ellipsoid of the first position target's effector.
     */
    jacobian() {
      return this.handle.jacobian();
    }

    /** Every iteration so far: { iteration, error, stepNorm, pose, errors }. */
    trace() {
      return this.handle.trace();
    }

    dispose() {
      this.#handle?.delete();
      this.#handle = null;
    }
  }

  class Scene {
    #handle;
    #info;

    constructor(json) {
      this.#handle = new core.SceneModel(sceneText(json));
      const d = this.#handle.describe();
      this.#info = d;
      this.name = d.name;
      this.dof = d.dof;
      this.isDh = d.isDh;
      this.links = d.linkNames.map((name, i) => ({
        name,
        parent: d.linkParents[i],
        origin: {
          position: Array.from(d.linkOrigins.subarray(i * FRAME, i * FRAME + 3)),
          quaternion: Array.from(d.linkOrigins.subarray(i * FRAME + 3, i * FRAME + 7)),
        },
        joint: {
          type: d.jointTypes[i],
          axis: Array.from(d.jointAxes.subarray(i * 3, i * 3 + 3)),
          poseIndex: d.jointPoseIndex[i],
        },
      }));
      this.joints = Array.from(d.poseLinks, (link, i) => ({
        link,
        name: d.linkNames[link],
        type: d.jointTypes[link],
        limits: Number.isFinite(d.limits[2 * i]) ? [d.limits[2 * i], d.limits[2 * i + 1]] : null,
      }));
      this.effectors = d.effectorNames.map((name, i) => ({
        name,
        link: d.effectorLinks[i],
        offset: Array.from(d.effectorOffsets.subarray(i * 3, i * 3 + 3)),
      }));
      this.root = { position: Array.from(d.root.subarray(0, 3)), quaternion: Array.from(d.root.subarray(3, 7)) };
      this.complexJoints = d.complexJoints.map((c) => ({ name: c.name, kind: c.kind, links: Array.from(c.links) }));
    }

    #effectorIndex(effector = 0) {
      if (typeof effector === 'string') {
        const i = this.effectors.findIndex((e) => e.name === effector);
        if (i < 0) throw new Error(`effector: unknown "${effector}"`);
        return i;
      }
      if (!Number.isInteger(effector)) throw new Error('effector: must be a name or an index');
      return effector;
    }

    get handle() {
      if (!this.#handle) throw new Error('scene: used after dispose()');
      return this.#handle;
    }

    /** The joints' `value`s from the scene (0 where absent), one per non-fixed joint in scene order. */
    defaultPose() {
      return this.handle.defaultPose();
    }

    /** World frames of every link and effector: Float64Arrays of 7 numbers per frame (x, y, z, qx, qy, qz, qw). */
    forwardKinematics(pose = this.defaultPose()) {
      return this.handle.forwardKinematics(poseArray(pose, 'pose'));
    }

    /** forwardKinematics as named objects: { links: [{ name, position, quaternion }], effectors: [...] }. */
    frames(pose) {
      const fk = this.forwardKinematics(pose);
      return {
        links: unpackFrames(
          fk.links,
          this.links.map((l) => l.name),
        ),
        effectors: unpackFrames(
          fk.effectors,
          this.effectors.map((e) => e.name),
        ),
      };
    }

    /**
     * The factors of forward kinematics at `pose`, as column-major 4×4 matrices (16 numbers each, as three.js
     * Matrix4.fromArray reads): `root` (T0), and per link its `attachments` (A, the origin), `articulations` (J, the
     * joint's motion), `arcs` (A·J) and world `frames`.
     */
    arcs(pose = this.defaultPose()) {
      return this.handle.arcs(poseArray(pose, 'pose'));
    }

    /** The core's depth-first walk of the tree: [{ kind: 'push' | 'pop', link }], every link pushed and popped once. */
    traversalEvents() {
      return this.handle.traversalEvents();
    }

    /**
     * The planar two-link arm that moves `effector` (name or index, default the first): { effector, origin, axis,
     * xAxis, l1, l2, inner, outer }, or null when the scene is not one.
     */
    twoLinkArm(effector) {
      return this.handle.twoLinkArm(this.#effectorIndex(effector));
    }

    /**
     * How many poses of the two-link arm put `effector` at `target`: { count (0, 1, 2 or Infinity), case, radius,
     * height, inner, outer, poses (both elbow solutions), reached }, or null when the scene is not a two-link arm.
     */
    twoLinkSolutions(target, effector) {
      if (!Array.isArray(target) && !ArrayBuffer.isView(target)) throw new Error('target: must be 3 numbers');
      return this.handle.twoLinkSolutions(Float64Array.from(target), this.#effectorIndex(effector));
    }

    /**
     * `count` poses drawn uniformly within the joints' ranges (seeded: the same seed gives the same samples), with
     * each effector's position and tool direction (xyz per sample and effector, sample-major) and, per point, 1 where
     * the core's estimate counts it dextrous.
     */
    sampleWorkspace(count, seed = 1) {
      if (!Number.isInteger(count)) throw new Error('count: must be an integer');
      if (!Number.isInteger(seed)) throw new Error('seed: must be an integer');
      return this.handle.sampleWorkspace(count, seed);
    }

    /**
     * The unit normal of the plane the chain moves in, or null: every moving joint revolute about axes parallel to it
     * or prismatic within the plane, every link and effector in the plane.
     */
    planeNormal() {
      return this.handle.planeNormal();
    }

    /** Joint-space interpolation; continuous revolute joints take the short way round. */
    interpolatePose(from, to, t) {
      if (typeof t !== 'number') throw new Error('t: must be a number');
      return this.handle.interpolate(poseArray(from, 'from'), poseArray(to, 'to'), t);
    }

    /** An IK solver; targets and parameters default to the scene's `targets` and `solver` sections. */
    createSolver(options) {
      return new Solver(this, options);
    }

    /** The scene as JSON (an object); `JSON.stringify` of it reloads to the same tree. */
    toJSON() {
      return JSON.parse(this.handle.toJson());
    }

    dispose() {
      if (this.#handle) this.#handle.delete();
      this.#handle = null;
    }
  }

  const api = {
    Scene,
    Solver,
    /** The method table: name, label, summary, formulas, supports, parameters with defaults, ranges and docs. */
    get solverMethods() {
      return methodTable();
    },
    /** The joint types: { name, values, angular, periodic, defaultRange: [lo, hi], parameters } each. */
    get jointTypes() {
      return (jointTypes ??= core.jointTypes());
    },
    /** Every solver parameter with its default. */
    get solverDefaults() {
      return solverDefaults();
    },
    /** Runs a benchmark set (see README) in the module; returns { summary, solutions } as parsed JSON. */
    runBenchmark(set) {
      const result = core.runBenchmark(sceneText(set));
      return { summary: JSON.parse(result.summary), solutions: JSON.parse(result.solutions).solutions };
    },
    /** Parses and validates a scene (JSON text or object); throws an Error naming the offending field. */
    loadScene: (json) => new Scene(json),
    /** Number of core objects not yet disposed (for leak checks). */
    liveObjects: () => core.liveObjects(),
    /** Bytes of the module's heap in use (malloc's count): flat over repeated calls when nothing leaks. */
    heapBytes: () => core.heapBytes(),
  };
  warmUp(api);
  loadedApi = api;
  return api;
}

let loadedApi = null;

/** The API of the module loaded last (by loadIkplay), or null: what ikplay/three's synchronous constructors use. */
export function loadedIkplay() {
  return loadedApi;
}

// The engine compiles a WebAssembly function when it is first called; a first solve would pay for that inside its
// time budget (lm's default 5 ms, which a cold UR5 solve then spent on 4 iterations). One small untimed solve per
// method at load compiles the solvers' code first, a few milliseconds once.
const WARM_UP_SCENE = {
  format: 'ikplay-scene',
  version: 1,
  name: 'warm-up',
  links: [
    { name: 'a', parent: null, joint: { type: 'revolute', axis: [0, 0, 1], limits: [-3, 3] } },
    { name: 'b', parent: 'a', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 1, 0] } },
    { name: 'c', parent: 'b', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
  ],
  effectors: [{ name: 'tip', link: 'c', offset: [0.5, 0, 0] }],
};

function warmUp(api) {
  const scene = api.loadScene(WARM_UP_SCENE);
  try {
    for (const { name, supports } of api.solverMethods) {
      if (name === 'analytic2') continue;
      const target = {
        effector: 'tip',
        position: [0.8, 0.9, 0.6],
        ...(supports.orientation ? { quaternion: [0, 0, 0, 1] } : {}),
      };
      const solver = scene.createSolver({ method: name, targets: [target], maxIterations: 20, timeBudgetMs: 0 });
      solver.solve();
      solver.dispose();
    }
  } finally {
    scene.dispose();
  }
}

/**
 * Scene links for a spherical joint: the scene format's declared `spherical` link, which the core builds the lecture's
 * way (revolute x, y, z with zero-length links between them) and records among the scene's complexJoints.
 */
export function sphericalJointLinks(name, parent, origin = { xyz: [0, 0, 0], rpy: [0, 0, 0] }) {
  return [{ name, parent, origin, joint: { type: 'spherical' } }];
}

/** Scene links for a universal joint: revolute about axis1, then about axis2 as the first turn carries it. */
export function universalJointLinks(name, parent, origin, axis1, axis2) {
  return [{ name, parent, origin, joint: { type: 'universal', axis: axis1, axis2 } }];
}
