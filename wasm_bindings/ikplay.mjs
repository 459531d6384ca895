// The package's JS face over the WebAssembly core: scenes, forward kinematics and solvers with typed arrays in and
// out and explicit dispose(). Loaders for Node (node.mjs) and browsers (browser.mjs) hand the instantiated core here.
import { checkFinite, throwingCore } from './boundary.mjs';

const FRAME = 7; // position xyz + quaternion xyzw per frame in the packed arrays
// The packed layouts the binding reads and writes in a solver's scratch area (solver_bindings.cpp says them too):
// a target is GOAL_STRIDE numbers [effector, flags, px, py, pz, qx, qy, qz, qw, weight]; a solve's result starts with
// RESULT_HEADER numbers [status, reason index, iterations, restarts, error, closestError, goals, solutions, nearest].
export const GOAL_STRIDE = 10;
export const HAS_POSITION = 1;
export const HAS_QUATERNION = 2;
export const ENABLED = 4;
const RESULT_HEADER = 9;
const TARGET_KEYS = new Set(['effector', 'position', 'quaternion', 'weight', 'enabled']);
const COMPONENTS = ['x', 'y', 'z', 'w'];

/**
 * Writes the n-vector `value` into `out` at `at`: an array, a typed array or any array-like of numbers, or an object
 * with numeric x, y, z (and w for n = 4), as three.js's Vector3 and Quaternion are.
 */
function writeVector(value, n, field, out, at) {
  if (value !== null && typeof value === 'object') {
    if (typeof value.length === 'number') {
      if (value.length !== n) throw new Error(`${field}: must be ${n} numbers, got ${value.length}`);
      for (let i = 0; i < n; i++) {
        const v = value[i];
        if (typeof v !== 'number') throw new Error(`${field}[${i}]: must be a number`);
        out[at + i] = v;
      }
      return;
    }
    if (typeof value.x === 'number') {
      for (let i = 0; i < n; i++) {
        const v = value[COMPONENTS[i]];
        if (typeof v !== 'number') throw new Error(`${field}.${COMPONENTS[i]}: must be a number`);
        out[at + i] = v;
      }
      return;
    }
  }
  throw new Error(`${field}: must be ${n} numbers (an array, a typed array or {${COMPONENTS.slice(0, n).join(', ')}})`);
}

/**
 * writeVector's per-target fast path for 3 or 4 numbers: writes `value` when it is one of the forms writeVector reads
 * and says whether it was, building no text (a field's name is made only for an error, by writeVector on the same
 * value). Straight-line code: the first few hundred targets run before the engine optimises it, at a cost per bytecode.
 */
function packVector(value, n, out, at) {
  if (value === null || typeof value !== 'object') return false;
  let a, b, c, d;
  const length = value.length;
  if (length === undefined) {
    a = value.x;
    b = value.y;
    c = value.z;
    d = n === 4 ? value.w : 0;
  } else {
    if (length !== n) return false;
    a = value[0];
    b = value[1];
    c = value[2];
    d = n === 4 ? value[3] : 0;
  }
  if (typeof a !== 'number' || typeof b !== 'number' || typeof c !== 'number' || typeof d !== 'number') return false;
  out[at] = a;
  out[at + 1] = b;
  out[at + 2] = c;
  if (n === 4) out[at + 3] = d;
  return true;
}

/** An n-vector from any of the forms writeVector reads, as a Float64Array. */
export function readVector(value, n, field) {
  const out = new Float64Array(n);
  writeVector(value, n, field, out, 0);
  return out;
}

// JSON.stringify's replacer for the documents the JS face sends: typed arrays become arrays, and a vector object
// (own keys exactly x, y, z or x, y, z, w, all numbers: a three.js Vector3; Quaternion has its own toJSON) its array.
function vectorsAsArrays(key, value) {
  if (ArrayBuffer.isView(value)) return Array.from(value);
  if (value !== null && typeof value === 'object' && !Array.isArray(value) && typeof value.x === 'number') {
    const keys = Object.keys(value);
    if ((keys.length === 3 || keys.length === 4) && keys.every((k, i) => k === COMPONENTS[i])) {
      return keys.map((k) => value[k]);
    }
  }
  return value;
}

function jsonText(value, field) {
  checkFinite(value, field);
  try {
    return JSON.stringify(value, vectorsAsArrays);
  } catch (e) {
    // JSON.stringify recurses once per level: a document nested thousands deep overflows the stack.
    if (e instanceof RangeError) throw new Error(`${field || 'scene'}: nested deeper than a document may (64 levels)`);
    throw e;
  }
}

function sceneText(json) {
  if (typeof json === 'string') return json;
  if (json === null || typeof json !== 'object') throw new Error('scene: must be a JSON object or its text');
  return jsonText(json, '');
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

const f64 = (numbers) => Float64Array.from(numbers);

/** A step report as the module's JSON has it, its vectors (in the output's numbers: `take`) as Float64Arrays. */
function reportToJs([report, take]) {
  report.delta = take(report.delta);
  report.singularValues = take(report.singularValues);
  report.pose = take(report.pose);
  return report;
}

// Development builds say once when the safety net frees something (bundlers replace process.env.NODE_ENV).
const DEVELOPMENT = globalThis.process?.env?.NODE_ENV !== 'production' && globalThis.process?.env !== undefined;

/** Writes a pose of `dof` numbers (any array-like) into `heap` at `base`: "pose: expected 6 values, got 5". */
function writePose(pose, dof, field, heap, base) {
  if (pose === null || typeof pose !== 'object' || typeof pose.length !== 'number') {
    throw new Error(`${field}: must be an array of numbers`);
  }
  if (pose.length !== dof) throw new Error(`${field}: expected ${dof} values, got ${pose.length}`);
  for (let i = 0; i < dof; i++) {
    if (typeof pose[i] !== 'number') throw new Error(`${field}[${i}]: must be a number`);
  }
  heap.set(pose, base);
}

/**
 * Packs targets[i] into GOAL_STRIDE numbers at `at`; the core then checks the numbers (checkGoal). It runs once per
 * target of every setTargets, so a field's name ("targets[0].position") is built only for the error that needs it.
 */
function packTarget(target, i, effectorIndices, out, at) {
  if (target === null || typeof target !== 'object' || Array.isArray(target)) {
    throw new Error(`targets[${i}]: must be an object`);
  }
  for (const key in target) {
    if (key !== 'effector' && key !== 'position' && key !== 'quaternion' && key !== 'weight' && key !== 'enabled') {
      throw new Error(`targets[${i}]: unknown key "${key}" (allowed: ${[...TARGET_KEYS].join(', ')})`);
    }
  }
  const { effector, position, quaternion, weight = 1, enabled = true } = target;
  if (effector === undefined) {
    if (!effectorIndices.size) throw new Error(`targets[${i}]: the scene has no effectors`);
    out[at] = 0;
  } else if (typeof effector !== 'string') {
    throw new Error(`targets[${i}].effector: must be a string`);
  } else {
    const index = effectorIndices.get(effector);
    if (index === undefined) throw new Error(`targets[${i}].effector: unknown effector "${effector}"`);
    out[at] = index;
  }
  let flags = 0;
  if (position !== undefined) {
    if (!packVector(position, 3, out, at + 2)) writeVector(position, 3, `targets[${i}].position`, out, at + 2);
    flags |= HAS_POSITION;
  }
  if (quaternion !== undefined) {
    if (!packVector(quaternion, 4, out, at + 5)) writeVector(quaternion, 4, `targets[${i}].quaternion`, out, at + 5);
    flags |= HAS_QUATERNION;
  }
  if (!flags) throw new Error(`targets[${i}]: needs a position or a quaternion`);
  if (typeof weight !== 'number') throw new Error(`targets[${i}].weight: must be a number`);
  if (typeof enabled !== 'boolean') throw new Error(`targets[${i}].enabled: must be true or false`);
  out[at + 1] = flags | (enabled ? ENABLED : 0);
  out[at + 9] = weight;
}

export function createApi(rawCore) {
  const core = throwingCore(rawCore);
  const STATUS_NAMES = Object.freeze(core.json(() => rawCore._ikplay_status_names()));
  // The per-target calls' path (setTargets, reset, solve: issue 11's goal is at most 3 µs per target beside the solve)
  // reads no property of the Emscripten module, whose dozens of properties (added one by one) make each lookup a slow
  // one: the heap's views are kept here and fetched again only once the memory has grown (growing detaches the old
  // buffer, whose views then have length 0), the call-error flag is read in place (boundary.mjs throws its Error), and
  // the plain exports are called as the WebAssembly functions themselves. The glue's export is a stub until its first call, which
  // replaces it by the function; each entry here is a stub of its own that takes the function after that call.
  let heapF64 = rawCore.HEAPF64;
  let heap32 = rawCore.HEAP32;
  const currentF64 = () => (heapF64.length ? heapF64 : (heapF64 = rawCore.HEAPF64));
  const i32 = () => (heap32.length ? heap32 : (heap32 = rawCore.HEAP32));
  const errorFlag = rawCore._ikplay_call_error_block() >>> 2; // CallError::Block's `pending`, as an index into HEAP32
  // After a plain export: `if (heap32[errorFlag] !== 0) raiseIfFailed()`, one load on the path of a call that
  // succeeded (a view the memory's growth detached reads undefined, and this then looks again in the current view).
  const raiseIfFailed = () => {
    if (i32()[errorFlag] !== 0) core.raise();
  };
  const plain = {};
  for (const [key, name] of [
    ['setGoalsPacked', '_ikplay_solver_set_goals_packed'],
    ['reset', '_ikplay_solver_reset'],
    ['solveInto', '_ikplay_solver_solve_into'],
  ]) {
    plain[key] = (...args) => {
      try {
        return rawCore[name](...args);
      } finally {
        plain[key] = rawCore[name];
      }
    };
  }
  // A core object as the JS face holds it: its address (0 once freed) and the export that frees it.
  const held = (address, free) => ({ address, free });
  const release = (handle) => {
    if (!handle.address) return false;
    handle.free(handle.address);
    handle.address = 0;
    return true;
  };
  // The safety net for scenes and solvers dropped without dispose(): their core objects are freed once the garbage
  // collector has taken the JS object (at some later time, or never before exit), said once in development.
  let toldOfDrop = false;
  const dropped = new FinalizationRegistry((handle) => {
    if (!release(handle)) return;
    if (!toldOfDrop && DEVELOPMENT) {
      toldOfDrop = true;
      console.warn('ikplay: a scene or solver was garbage-collected without dispose(); its memory has been freed now');
    }
  });
  // Read once, now, while the heap is empty: their writers build small JSON documents (whose destructors allocate),
  // which a first call on a full heap could not undo.
  const defaults = core.json(() => rawCore._ikplay_default_solver_options());
  const methods = core.json(() => rawCore._ikplay_solver_methods());
  const jointTypes = core.json(() => rawCore._ikplay_joint_types());

  /** solveMany's batch on the solver at `self` (Scene.solveMany checks it): typed arrays of its results. */
  function solveBatch(self, indices, positions, quaternions, starts, warmStart) {
    const n = core.withArgs(
      [Float64Array.from(indices), positions, quaternions, starts],
      'answering the call',
      '',
      (...args) => core.numbers(() => rawCore._ikplay_solver_solve_many(self, ...args, warmStart ? 1 : 0)),
    );
    let at = 7;
    const take = (i, Type) => {
      const part = n.subarray(at, at + n[i]);
      at += n[i];
      return Type === Float64Array ? part.slice() : Type.from(part);
    };
    return {
      count: n[0],
      poses: take(1, Float64Array),
      statuses: take(2, Uint8Array),
      errors: take(3, Float64Array),
      iterations: take(4, Int32Array),
      positionErrors: take(5, Float64Array),
      orientationErrors: take(6, Float64Array),
    };
  }

  /** An IK problem over a scene: targets, a method with its parameters, and the pose it iterates from. */
  class Solver {
    #scene;
    #handle; // held(): the core object (solver_bindings.cpp, SolverHandle)
    #targets; // as given at construction, or null once setTargets has packed new ones into #packed
    #packed = null; // the targets in force as setTargets packed them (GOAL_STRIDE numbers each)
    #options;
    #start;
    // Targets are packed in JS before they are copied into the heap (a getter of a target's vector may call into the
    // module, which could grow the memory or move this scratch area), into this buffer, which is not #packed: a
    // refused set leaves the targets in force intact. The two swap on success; a set allocates only when the number of
    // targets changes.
    #spare = null;
    #dof;
    #effectorNames; // by index, for the errors a solve reports
    #effectorIndices; // the scene's effector names to their indices, for setTargets
    #self = 0; // the core object's address, for the per-target calls
    #address = 0; // the handle's scratch area (bytes), where packed targets go and results come from
    #capacity = 0; // its size in doubles
    #reasons = []; // reason texts by the index a solve reports, fetched once each

    constructor(scene, { targets, pose, ...options } = {}) {
      const section = scene.sections();
      this.#scene = scene;
      this.#targets = structuredClone(targets ?? section.targets ?? []);
      this.#options = { ...(section.solver ?? {}), ...options };
      this.#start = poseArray(pose, 'pose') ?? scene.defaultPose();
      this.#dof = scene.dof;
      this.#effectorNames = scene.effectors.map((e) => e.name);
      this.#effectorIndices = new Map(this.#effectorNames.map((name, i) => [name, i]));
      this.#rebuild();
    }

    #rebuild() {
      const self = core.withArgs(
        [jsonText(this.targets, 'targets'), jsonText(this.#options, 'solver'), this.#start],
        'building the solver',
        "the solver's targets and options",
        (...args) => rawCore._ikplay_solver_create(this.#scene.handle, ...args),
      );
      const handle = held(self, rawCore._ikplay_solver_delete);
      let address;
      try {
        address = core.raise(rawCore._ikplay_solver_scratch(self, GOAL_STRIDE));
      } catch (error) {
        release(handle); // a full heap: the new solver goes at once (not when it is collected), the old one stays
        throw error;
      }
      if (this.#handle) {
        release(this.#handle);
        dropped.unregister(this);
      }
      this.#handle = handle;
      this.#self = self;
      dropped.register(this, handle, this);
      this.#address = address;
      this.#capacity = GOAL_STRIDE;
      this.#reasons = [];
    }

    /** The core object's address (what the plain exports take). */
    get handle() {
      if (!this.#handle) throw new Error('solver: used after dispose()');
      return this.#self;
    }

    get method() {
      return this.#options.method ?? defaults.method;
    }

    /** The parameters in force: the method's own defaults (lm's time budget, say) overlaid with what was set. */
    get options() {
      const method = methods.find((m) => m.name === this.method);
      const own = Object.fromEntries((method?.parameters ?? []).map((p) => [p.name, p.default]));
      return { ...defaults, ...own, ...this.#options };
    }

    get targets() {
      if (!this.#packed) return structuredClone(this.#targets);
      const p = this.#packed;
      const names = this.#effectorNames;
      const out = [];
      for (let at = 0; at < p.length; at += GOAL_STRIDE) {
        const flags = p[at + 1];
        const target = { effector: names[p[at]] };
        if (flags & HAS_POSITION) target.position = Array.from(p.subarray(at + 2, at + 5));
        if (flags & HAS_QUATERNION) target.quaternion = Array.from(p.subarray(at + 5, at + 9));
        target.weight = p[at + 9];
        target.enabled = (flags & ENABLED) !== 0;
        out.push(target);
      }
      return out;
    }

    /** Exactly one iteration: what it did (errors, step, damping, singular values, joints at limits, status). */
    step() {
      const self = this.handle;
      return reportToJs(core.jsonNumbers(() => rawCore._ikplay_solver_step(self)));
    }

    /**
     * Where the solver stands without iterating (iteration 0 after a reset): errors, error and singular values at the
     * current pose, on the same weighted scale as step()'s reports.
     */
    report() {
      const self = this.handle;
      return reportToJs(core.jsonNumbers(() => rawCore._ikplay_solver_report(self)));
    }

    /**
     * Iterates until a stop (converged, unreachable, stalled, diverged, max-iterations, singular or timeout) and says
     * why in `reason`; `pose` is the closest approach seen, `lastPose` the last iterate.
     */
    solve() {
      // One crossing: the binding packs the result into the scratch area, read here from the current heap view.
      // The area only grows, so the capacity known stays a lower bound when it moves.
      if (!this.#handle) throw new Error('solver: used after dispose()');
      const address = plain.solveInto(this.#self);
      if (heap32[errorFlag] !== 0) raiseIfFailed();
      this.#address = address;
      const heap = heapF64.length ? heapF64 : currentF64();
      const base = address >>> 3;
      const dof = this.#dof;
      // Counts and indices as small integers (`| 0`): read from the heap they are doubles, and an array indexed by a
      // double, or made with a double length, takes the engine's slow path until it has optimised this code.
      const goals = heap[base + 6] | 0;
      const solutions = heap[base + 7] | 0;
      let at = base + RESULT_HEADER;
      // Copies by the typed arrays' own builtins, which cost the same before the engine has optimised this code.
      const pose = heap.slice(at, at + dof);
      const lastPose = heap.slice(at + dof, at + 2 * dof);
      at += 2 * dof;
      const names = this.#effectorNames;
      const errors = new Array(goals);
      for (let g = 0; g < goals; g++, at += 3) {
        errors[g] = { effector: names[heap[at] | 0], position: heap[at + 1], orientation: heap[at + 2] };
      }
      const elbows = new Array(solutions);
      for (let k = 0; k < solutions; k++, at += dof) elbows[k] = heap.slice(at, at + dof);
      const result = {
        status: STATUS_NAMES[heap[base] | 0],
        reason: this.#reason(heap[base + 1] | 0),
        iterations: heap[base + 2],
        restarts: heap[base + 3],
        error: heap[base + 4],
        closestError: heap[base + 5],
        errors,
        pose,
        closestPose: pose.slice(),
        lastPose,
        solutions: elbows,
      };
      if (heap[base + 8]) result.nearestReachable = heap.slice(at, at + 3);
      return result;
    }

    #reason(index) {
      if (index < 0) return this.#reasonText(index);
      return (this.#reasons[index] ??= this.#reasonText(index));
    }

    #reasonText(index) {
      return core.text(() => rawCore._ikplay_solver_reason_text(this.#self, index));
    }

    /** Back to the start pose (or to `pose`, which becomes the start); iteration 0, trace cleared. */
    reset(pose) {
      if (pose === undefined) {
        if (!this.#handle) throw new Error('solver: used after dispose()');
        plain.reset(this.#self); // the core keeps the start pose
        if (heap32[errorFlag] !== 0) raiseIfFailed();
        return;
      }
      this.#start = poseArray(pose, 'pose');
      const self = this.handle;
      core.withArgs([this.#start], 'answering the call', '', (at, count) =>
        rawCore._ikplay_solver_reset_to(self, at, count),
      );
    }

    pose() {
      const self = this.handle;
      return core.numbers(() => rawCore._ikplay_solver_pose(self));
    }

    get status() {
      return STATUS_NAMES[rawCore._ikplay_solver_status(this.handle)];
    }

    get iteration() {
      return rawCore._ikplay_solver_iteration(this.handle);
    }

    errors() {
      const self = this.handle;
      return core.json(() => rawCore._ikplay_solver_errors(self));
    }

    /** New targets; by default the solver goes on from its current pose (a target dragged while playing). */
    setTargets(targets, options) {
      let keepPose = true;
      if (options !== undefined) ({ keepPose = true } = options);
      if (!Array.isArray(targets)) throw new Error('targets: must be an array');
      const count = targets.length;
      const size = count * GOAL_STRIDE;
      let packed = this.#spare;
      if (packed === null || packed.length !== size) packed = new Float64Array(size);
      const indices = this.#effectorIndices;
      for (let i = 0; i < count; i++) packTarget(targets[i], i, indices, packed, i * GOAL_STRIDE);
      if (!this.#handle) throw new Error('solver: used after dispose()');
      if (this.#capacity < size) {
        this.#address = core.raise(rawCore._ikplay_solver_scratch(this.#self, size));
        this.#capacity = size;
      }
      (heapF64.length ? heapF64 : currentF64()).set(packed, this.#address >>> 3);
      plain.setGoalsPacked(this.#self, count, keepPose ? 1 : 0);
      if (heap32[errorFlag] !== 0) raiseIfFailed();
      this.#spare = this.#packed;
      this.#packed = packed;
      this.#targets = null;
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
      const self = this.handle;
      const [j, take] = core.jsonNumbers(() => rawCore._ikplay_solver_jacobian(self));
      j.data = take(j.data);
      j.inverse = take(j.inverse);
      j.singularValues = take(j.singularValues);
      if (j.ellipsoid) {
        j.ellipsoid.center = take(j.ellipsoid.center);
        j.ellipsoid.radii = take(j.ellipsoid.radii);
        j.ellipsoid.axes = take(j.ellipsoid.axes);
      }
      return j;
    }

    /** Every iteration so far: { iteration, error, stepNorm, pose, errors }. */
    trace() {
      const self = this.handle;
      const [trace, take] = core.jsonNumbers(() => rawCore._ikplay_solver_trace(self));
      for (const entry of trace) entry.pose = take(entry.pose);
      return trace;
    }

    dispose() {
      if (this.#handle) release(this.#handle);
      this.#handle = null;
      dropped.unregister(this);
    }
  }
  if (Symbol.dispose) Solver.prototype[Symbol.dispose] = Solver.prototype.dispose;

  class Scene {
    #handle;
    #sections;
    #effectorIndices;
    #batch = null; // { key, solver }: solveMany's solver, kept while its options stay the same
    #address = 0; // the handle's scratch area (bytes): a pose in, its frames out
    #capacity = 0;

    constructor(json) {
      if (json === undefined) throw new Error('scene: new Scene(json) needs the scene (a JSON object or its text)');
      const self = core.withArgs([sceneText(json)], 'building the scene', "the scene's text", (text, length) =>
        rawCore._ikplay_scene_create(text, length),
      );
      this.#handle = held(self, rawCore._ikplay_scene_delete);
      let d;
      try {
        d = core.json(() => rawCore._ikplay_scene_describe(self));
      } catch (error) {
        release(this.#handle); // a full heap: the new scene goes at once, not when it is collected
        throw error;
      }
      dropped.register(this, this.#handle, this);
      this.name = d.name;
      this.dof = d.dof;
      this.isDh = d.isDh;
      this.links = d.linkNames.map((name, i) => ({
        name,
        parent: d.linkParents[i],
        origin: {
          position: d.linkOrigins.slice(i * FRAME, i * FRAME + 3),
          quaternion: d.linkOrigins.slice(i * FRAME + 3, i * FRAME + 7),
        },
        joint: {
          type: d.jointTypes[i],
          axis: d.jointAxes.slice(i * 3, i * 3 + 3),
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
        offset: d.effectorOffsets.slice(i * 3, i * 3 + 3),
      }));
      this.root = { position: d.root.slice(0, 3), quaternion: d.root.slice(3, 7) };
      this.complexJoints = d.complexJoints.map((c) => ({ name: c.name, kind: c.kind, links: c.links }));
    }

    #effectorIndex(effector = 0) {
      if (typeof effector === 'string') {
        const i = this.effectorIndex(effector);
        if (i < 0) throw new Error(`effector: unknown "${effector}"`);
        return i;
      }
      if (!Number.isInteger(effector)) throw new Error('effector: must be a name or an index');
      return effector;
    }

    /** The index of the effector named `name` in `effectors`, or -1. */
    effectorIndex(name) {
      this.#effectorIndices ??= new Map(this.effectors.map((e, i) => [e.name, i]));
      return this.#effectorIndices.get(name) ?? -1;
    }

    /** The scene's `targets` and `solver` sections (parsed once; solvers copy what they keep). */
    sections() {
      const self = this.handle;
      this.#sections ??= core.json(() => rawCore._ikplay_scene_sections_json(self));
      return this.#sections;
    }

    /** The core object's address (what the plain exports take). */
    get handle() {
      if (!this.#handle) throw new Error('scene: used after dispose()');
      return this.#handle.address;
    }

    /** The joints' `value`s from the scene (0 where absent), one per non-fixed joint in scene order. */
    defaultPose() {
      const self = this.handle;
      return core.numbers(() => rawCore._ikplay_scene_default_pose(self));
    }

    /** World frames of every link and effector: Float64Arrays of 7 numbers per frame (x, y, z, qx, qy, qz, qw). */
    forwardKinematics(pose, out) {
      const handle = this.handle;
      const dof = this.dof;
      const links = 7 * this.links.length;
      const size = dof + links + 7 * this.effectors.length;
      if (this.#capacity < size) {
        this.#address = core.raise(rawCore._ikplay_scene_scratch(handle, size));
        this.#capacity = size;
      }
      if (pose === undefined) {
        rawCore.HEAPF64.set(this.defaultPose(), this.#address / 8);
      } else {
        writePose(pose, dof, 'pose', rawCore.HEAPF64, this.#address / 8);
      }
      const base = core.raise(rawCore._ikplay_scene_forward_kinematics_into(handle)) / 8 + dof;
      const heap = rawCore.HEAPF64;
      if (out === undefined) {
        return { links: heap.slice(base, base + links), effectors: heap.slice(base + links, base + size - dof) };
      }
      if (!(out?.links instanceof Float64Array) || out.links.length !== links) {
        throw new Error(`out.links: must be a Float64Array of ${links} numbers (7 per link)`);
      }
      if (!(out.effectors instanceof Float64Array) || out.effectors.length !== size - dof - links) {
        throw new Error(`out.effectors: must be a Float64Array of ${size - dof - links} numbers (7 per effector)`);
      }
      out.links.set(heap.subarray(base, base + links));
      out.effectors.set(heap.subarray(base + links, base + size - dof));
      return out;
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
      const self = this.handle;
      const n = core.withArgs([poseArray(pose, 'pose')], 'answering the call', '', (at, count) =>
        core.numbers(() => rawCore._ikplay_scene_arcs(self, at, count)),
      );
      const arcs = n[0];
      let at = 2;
      const take = (matrices) => n.slice(at, (at += 16 * matrices));
      return {
        root: take(1),
        attachments: take(arcs),
        articulations: take(arcs),
        arcs: take(arcs),
        frames: take(n[1]),
      };
    }

    /** The core's depth-first walk of the tree: [{ kind: 'push' | 'pop', link }], every link pushed and popped once. */
    traversalEvents() {
      const self = this.handle;
      return core.json(() => rawCore._ikplay_scene_traversal_events(self));
    }

    /**
     * The planar two-link arm that moves `effector` (name or index, default the first): { effector, origin, axis,
     * xAxis, l1, l2, inner, outer }, or null when the scene is not one.
     */
    twoLinkArm(effector) {
      const self = this.handle;
      const index = this.#effectorIndex(effector);
      const arm = core.json(() => rawCore._ikplay_scene_two_link_arm(self, index));
      if (arm) for (const key of ['origin', 'axis', 'xAxis']) arm[key] = f64(arm[key]);
      return arm;
    }

    /**
     * How many poses of the two-link arm put `effector` at `target`: { count (0, 1, 2 or Infinity), case, radius,
     * height, inner, outer, poses (both elbow solutions), reached }, or null when the scene is not a two-link arm.
     */
    twoLinkSolutions(target, effector) {
      // Arrays and typed arrays cross as they are (the core checks them); a {x, y, z} object is read here.
      const point = typeof target?.length === 'number' || target === null ? target : readVector(target, 3, 'target');
      if (!Array.isArray(point) && !ArrayBuffer.isView(point)) throw new Error('target: must be 3 numbers');
      const self = this.handle;
      const index = this.#effectorIndex(effector);
      const n = core.withArgs([Float64Array.from(point)], 'answering the call', '', (at, count) =>
        core.json(() => rawCore._ikplay_scene_two_link_solutions(self, at, count, index)),
      );
      if (n) {
        n.poses = n.poses.map(f64);
        n.reached = f64(n.reached);
      }
      return n;
    }

    /**
     * `count` poses drawn uniformly within the joints' ranges (seeded: the same seed gives the same samples), with
     * each effector's position and tool direction (xyz per sample and effector, sample-major) and, per point, 1 where
     * the core's estimate counts it dextrous.
     */
    sampleWorkspace(count, seed = 1) {
      if (!Number.isInteger(count)) throw new Error('count: must be an integer');
      if (!Number.isInteger(seed)) throw new Error('seed: must be an integer');
      const self = this.handle;
      const n = core.numbers(() => rawCore._ikplay_scene_sample_workspace(self, count, seed));
      const points = 3 * n[0];
      return {
        points: n.slice(2, 2 + points),
        directions: n.slice(2 + points, 2 + 2 * points),
        dextrous: Uint8Array.from(n.subarray(2 + 2 * points, 2 + 2 * points + n[1])),
      };
    }

    /**
     * The unit normal of the plane the chain moves in, or null: every moving joint revolute about axes parallel to it
     * or prismatic within the plane, every link and effector in the plane.
     */
    planeNormal() {
      const self = this.handle;
      const normal = core.numbers(() => rawCore._ikplay_scene_plane_normal(self));
      return normal.length ? normal : null;
    }

    /** Joint-space interpolation; continuous revolute joints take the short way round. */
    interpolatePose(from, to, t) {
      if (typeof t !== 'number') throw new Error('t: must be a number');
      const self = this.handle;
      return core.withArgs([poseArray(from, 'from'), poseArray(to, 'to')], 'answering the call', '', (...args) =>
        core.numbers(() => rawCore._ikplay_scene_interpolate(self, ...args, t)),
      );
    }

    /** An IK solver; targets and parameters default to the scene's `targets` and `solver` sections. */
    createSolver(options) {
      return new Solver(this, options);
    }

    /**
     * Solves a batch of targets in one call (the loop runs in the module): `positions` holds 3 numbers per effector
     * per target (target-major), `quaternions` optionally 4, `starts` optionally a start pose per target; `effectors`
     * (names or indices) defaults to every effector of the scene. Options are the solver's, plus `pose` (the start of
     * every target) and `warmStart` (each target from the previous one's result).
     */
    solveMany(targets, options = {}) {
      const batch = batchInput(this, targets);
      const { warmStart = false, ...solverOptions } = options ?? {};
      if (typeof warmStart !== 'boolean') throw new Error('warmStart: must be true or false');
      const out = { dof: this.dof, effectors: batch.names, statusNames: STATUS_NAMES };
      if (batch.count === 0) {
        const none = { count: 0, poses: new Float64Array(0), statuses: new Uint8Array(0), errors: new Float64Array(0) };
        const rest = { iterations: new Int32Array(0), positionErrors: none.errors, orientationErrors: none.errors };
        return { ...none, ...rest, ...out };
      }
      // A batch sets every target's goals and start itself, so a solver made with the same options, goal effectors
      // and parts gives the same results: kept for the next call (a crowd solves one batch per frame, and making
      // the solver cost more than a few hundred of its solves' crossings).
      const key = JSON.stringify([solverOptions, batch.names, batch.quaternions !== undefined]);
      if (this.#batch?.key !== key) {
        const solver = new Solver(this, { ...solverOptions, targets: batch.first });
        this.#batch?.solver.dispose();
        this.#batch = { key, solver };
      }
      const { solver } = this.#batch;
      try {
        const r = solveBatch(solver.handle, batch.indices, batch.positions, batch.quaternions, batch.starts, warmStart);
        return { ...r, ...out };
      } catch (error) {
        // A refused batch keeps nothing allocated.
        solver.dispose();
        this.#batch = null;
        throw error;
      }
    }

    /** The scene as JSON (an object); `JSON.stringify` of it reloads to the same tree. */
    toJSON() {
      const self = this.handle;
      return JSON.parse(core.text(() => rawCore._ikplay_scene_to_json(self)));
    }

    dispose() {
      this.#batch?.solver.dispose();
      this.#batch = null;
      if (this.#handle) release(this.#handle);
      this.#handle = null;
      dropped.unregister(this);
    }
  }
  if (Symbol.dispose) Scene.prototype[Symbol.dispose] = Scene.prototype.dispose;

  /** Checks and converts solveMany's packed targets; `first` is the first target as target objects. */
  function batchInput(scene, targets) {
    if (targets === null || typeof targets !== 'object') throw new Error('targets: must be { positions, ... }');
    const { effectors, positions, quaternions, starts } = targets;
    const names = (effectors ?? scene.effectors.map((e) => e.name)).map((e, i) => {
      if (typeof e === 'number' && scene.effectors[e]) return scene.effectors[e].name;
      if (typeof e === 'string' && scene.effectorIndex(e) >= 0) return e;
      throw new Error(`effectors[${i}]: must name an effector of the scene, got ${JSON.stringify(e)}`);
    });
    if (!names.length) throw new Error('effectors: the scene has no effectors');
    const numbers = (value, field) => {
      if (value === undefined) return undefined;
      if (!(value instanceof Float64Array)) {
        if (typeof value?.length !== 'number')
          throw new Error(`${field}: must be a Float64Array or an array of numbers`);
        value = Float64Array.from(value);
      }
      const bad = value.findIndex((v) => !Number.isFinite(v));
      if (bad >= 0) throw new Error(`${field}[${bad}]: must be a finite number`);
      return value;
    };
    const p = numbers(positions, 'positions');
    if (p === undefined) throw new Error('positions: required (3 numbers per effector per target)');
    const k = names.length;
    if (p.length % (3 * k)) {
      throw new Error(`positions: ${p.length} numbers is not 3 per effector for ${k} effector(s)`);
    }
    const count = p.length / (3 * k);
    const q = numbers(quaternions, 'quaternions');
    if (q !== undefined && q.length !== 4 * k * count) {
      throw new Error(`quaternions: expected ${4 * k * count} numbers (4 per effector per target), got ${q.length}`);
    }
    const first = names.map((effector, g) => ({
      effector,
      position: Array.from(p.subarray(3 * g, 3 * g + 3)),
      ...(q ? { quaternion: Array.from(q.subarray(4 * g, 4 * g + 4)) } : {}),
    }));
    if (q) {
      for (let at = 0; at < q.length; at += 4) {
        if (Math.hypot(q[at], q[at + 1], q[at + 2], q[at + 3]) < 1e-12) {
          throw new Error(`quaternions[${at}..${at + 3}]: must have non-zero length`);
        }
      }
    }
    const indices = Int32Array.from(names, (name) => scene.effectorIndex(name));
    return { names, indices, positions: p, quaternions: q, starts: numbers(starts, 'starts'), count, first };
  }

  const api = {
    Scene,
    Solver,
    /** Solver statuses by their code in solveMany's `statuses`. */
    statusNames: STATUS_NAMES,
    /** The method table: name, label, summary, formulas, supports, parameters with defaults, ranges and docs. */
    get solverMethods() {
      return methods;
    },
    /** The joint types: { name, values, angular, periodic, defaultRange: [lo, hi], parameters } each. */
    get jointTypes() {
      return jointTypes;
    },
    /** Every solver parameter with its default. */
    get solverDefaults() {
      return defaults;
    },
    /** Runs a benchmark set (see README) in the module; returns { summary, solutions } as parsed JSON. */
    runBenchmark(set) {
      const result = core.withArgs([sceneText(set)], 'answering the call', "the benchmark set's text", (text, length) =>
        core.json(() => rawCore._ikplay_run_benchmark(text, length)),
      );
      return { summary: result.summary, solutions: result.solutions.solutions };
    },
    /** Parses and validates a scene (JSON text or object); throws an Error naming the offending field. */
    loadScene: (json) => new Scene(json),
    /** Number of core objects not yet disposed (for leak checks). */
    liveObjects: () => rawCore._ikplay_live_objects(),
    /** Bytes of the module's heap in use (malloc's count): flat over repeated calls when nothing leaks. */
    heapBytes: () => rawCore._ikplay_heap_bytes(),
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
      // The per-target calls once each, so their exports are resolved (createApi's `plain`) before the first loop.
      solver.setTargets([target]);
      solver.reset();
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
