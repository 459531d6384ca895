// A pool of workers that splits a solveMany batch across cores: contiguous slices of the targets go to the workers and
// their packed results are joined in order. The entries supply how a worker is started (worker_threads in Node, Web
// Workers in browsers) and the compiled module every worker instantiates (posted once: the workers share its code, so
// none compiles the .wasm again or runs on the baseline tier while the main thread's copy is optimised); the workers
// run serveWorker's loop. With `fromLast` each worker keeps its slice's result poses, so a crowd followed frame by
// frame sends only its targets; a worker is sent the scene's text only when it changes.
//
// Two transports. Messages: a batch is posted (its typed arrays transferred) and the results are posted back. Shared
// memory, where the entry says it can be used (Node's worker threads; a cross-origin isolated page): each worker has
// control words and a data region the pool and it both see; once a worker has been sent them and has solved a batch
// of the same scene, options, effectors and slice by message, the next such batch is written into its region and the
// workers, blocked in Atomics.wait on a bell word they share, are woken by one Atomics.notify; each solves from its
// region, writes its results there and notifies its own word, on which the pool waits with Atomics.waitAsync. Every
// other batch (another scene or options, a region too small: regrown and posted) goes by message. A frame of a
// followed crowd then has no structured clone and no message event either way.

const SLICED = { positions: 3, quaternions: 4 }; // numbers per effector per target
const INPUTS = ['positions', 'quaternions', 'starts']; // the targets' arrays, in their order in a shared region

// A worker's control words (Int32): its state, then the batch the pool wrote and the results the worker wrote.
const STATE = 0;
const ID = 1; // the batch's id, for a reply that comes by message
const LENGTHS = 2; // 3 words: the lengths of positions, quaternions and starts in the region (-1: not given)
const COUNT = 5; // the result's count
const ARRAYS = 6; // how many typed arrays the result has; their lengths follow
const MAX_ARRAYS = 16;
const CONTROL_WORDS = ARRAYS + 1 + MAX_ARRAYS;
// The states. The pool writes RUN (a batch is in the region), LEAVE (stop waiting: a message follows) and STOP; the
// worker writes DONE (results in the region), POSTED (the reply comes by message: an error, or results that did not
// fit) and IDLE (it left, on LEAVE). A worker waits while the state is IDLE, DONE or POSTED; the pool, while RUN.
const IDLE = 0;
const RUN = 1;
const DONE = 2;
const POSTED = 3;
const LEAVE = 4;
const STOP = 5;

/**
 * Whether this thread can share memory with workers and wait for them without blocking: SharedArrayBuffer can be
 * posted (always in Node; in browsers only when the page is cross-origin isolated) and Atomics.waitAsync exists.
 */
export function canShareMemory() {
  return (
    typeof SharedArrayBuffer === 'function' &&
    typeof Atomics?.waitAsync === 'function' &&
    globalThis.crossOriginIsolated !== false
  );
}

// A Scene's text, made once per Scene object (a scene does not change once loaded): stringifying it per call cost
// more than a small batch's solve.
const sceneTexts = new WeakMap();

function sceneTextOf(scene) {
  if (typeof scene === 'string') return scene;
  if (scene && typeof scene.toJSON === 'function') {
    let text = sceneTexts.get(scene);
    if (text === undefined) sceneTexts.set(scene, (text = JSON.stringify(scene.toJSON())));
    return text;
  }
  if (scene && typeof scene === 'object') return JSON.stringify(scene);
  throw new Error('scene: must be a Scene, a scene JSON object or its text');
}

/**
 * A worker's error about a number of its slice (`positions[30]: …`) with that number's index in the caller's arrays,
 * as one thread's solveMany names it; any other error as it is.
 */
function inWholeBatch(error, part) {
  const match = /^(\w+)\[(\d+)\]/.exec(error?.message ?? '');
  if (!match || !(match[1] in part.offsets)) return error;
  const index = Number(match[2]) + part.offsets[match[1]];
  return new Error(`${match[1]}[${index}]${error.message.slice(match[0].length)}`);
}

/** Numbers [from, to) of `values` as a Float64Array of their own (one copy, so its buffer can be transferred). */
function sliceOf(values, from, to) {
  if (values instanceof Float64Array) return values.slice(from, to);
  return Float64Array.from(Array.prototype.slice.call(values, from, to));
}

/** Numbers [from, to) of `values` without a copy where they are a Float64Array, to be written into a region. */
function viewOf(values, from, to) {
  if (values instanceof Float64Array) return values.subarray(from, to);
  return Array.prototype.slice.call(values, from, to);
}

// A text that two option (or effector) values share only when the worker treats them alike: JSON, with what JSON
// would drop or merge (undefined, NaN, Infinity, BigInt) kept apart and strings marked, so a batch is not solved
// with a worker's earlier options that only looked the same.
const keyText = (value) =>
  JSON.stringify(value ?? null, (key, v) => {
    if (typeof v === 'string') return `s${v}`;
    if (typeof v === 'number' && !Number.isFinite(v)) return `n${v}`;
    if (typeof v === 'bigint') return `b${v}`;
    return v === undefined ? 'u' : v;
  });

const align8 = (bytes) => Math.ceil(bytes / 8) * 8;

/** A Node worker_threads Worker as the pool's port (its process may exit while the worker is idle). */
export function threadPort(worker) {
  return {
    post: (message, transfer) => worker.postMessage(message, transfer),
    listen(onMessage, onError) {
      worker.on('message', onMessage);
      worker.on('error', onError);
    },
    terminate: () => worker.terminate(),
    idle: (isIdle) => (isIdle ? worker.unref() : worker.ref()),
  };
}

/**
 * A pool of `workers` started by `spawn()`, each `{ post(message, transfer), listen(onMessage, onError), terminate(),
 * idle(isIdle) }`; `module` resolves to the WebAssembly.Module each worker instantiates (rejected or null: each worker
 * loads the .wasm itself). With `shared` (canShareMemory(), and real threads that may block) batches go through
 * shared memory where they can.
 */
export function createPool(spawn, workers, module = null, { shared = false } = {}) {
  if (!Number.isInteger(workers) || workers < 1) throw new Error('workers: must be a positive integer');
  let nextId = 1;
  const pending = new Map(); // id -> { resolve, reject, worker, byMessage }
  const pool = Array.from({ length: workers }, () => {
    const port = spawn();
    const worker = {
      port,
      busy: null, // while a call uses the worker: a promise settled when it no longer does
      sentText: undefined, // the scene text it was last sent
      // What the worker solved its last message batch with ({ text, key }: scene text; options, effectors and
      // slice), once it succeeded, and that result's shape: a shared batch is solved with them.
      header: null,
      shape: null, // shapeOf(that result)
      control: shared ? new Int32Array(new SharedArrayBuffer(4 * CONTROL_WORDS)) : null,
      data: null, // its region (SharedArrayBuffer), with a Float64Array over it
      numbers: null,
      sentData: null, // the region it was last sent
      waiting: false, // in its Atomics.wait loop (it was sent a region and has replied since)
    };
    port.listen(
      ({ id, result, error }) => {
        const call = pending.get(id);
        if (!call) return;
        pending.delete(id);
        if (call.byMessage) {
          // After a message batch a worker that has a region waits on its control word.
          worker.waiting = worker.sentData !== null;
          if (error === undefined && result.count > 0) {
            worker.header = call.header;
            worker.shape = shapeOf(result);
          }
        }
        settleIdle();
        if (error !== undefined) call.reject(new Error(error));
        else call.resolve(result);
      },
      (error) => {
        if (worker.control) {
          // A worker's uncaught error ends its loop (and, in Node, the worker): it is sent messages from now on,
          // and the pool's wait on its word ends.
          worker.waiting = false;
          worker.header = null;
          Atomics.store(worker.control, STATE, IDLE);
          Atomics.notify(worker.control, STATE);
        }
        for (const [id, call] of pending) {
          if (call.worker !== worker) continue;
          pending.delete(id);
          call.reject(error instanceof Error ? error : new Error(String(error?.message ?? error)));
        }
        settleIdle();
      },
    );
    return worker;
  });
  let closed = false;
  // The workers wait on one word, the bell, which the pool rings once a call has written every slice: a single
  // Atomics.notify wakes them all (woken one by one, the pool's thread may lose its core after the first, on a busy
  // machine, for the length of that worker's solve). Each then reads its own state.
  const bell = shared ? new Int32Array(new SharedArrayBuffer(4)) : null;
  const ring = () => {
    Atomics.add(bell, 0, 1);
    Atomics.notify(bell, 0);
  };
  // A Node process may exit while the pool waits for work, not while a batch is out.
  const settleIdle = () => pool.forEach((w) => w.port.idle(![...pending.values()].some((c) => c.worker === w)));
  settleIdle();

  // Every worker's first message is the module; a batch asked for before it is known waits, so it arrives after it.
  const starting = Promise.resolve(module)
    .catch(() => null) // the workers' own loads then report what failed, per batch
    .then((compiled) => {
      if (!closed) pool.forEach((w) => w.port.post({ module: compiled ?? null }, []));
      pool.forEach((w) => w.busy === starting && (w.busy = null));
    });
  pool.forEach((w) => (w.busy = starting));

  /** Posts slice `part` to `worker` as a message; its reply settles call `id`. */
  const byMessage = (worker, id, part) => {
    const { port, control } = worker;
    if (worker.waiting) {
      // A worker blocked in Atomics.wait reads no messages: it leaves its loop first.
      Atomics.store(control, STATE, LEAVE);
      ring();
      worker.waiting = false;
    }
    const arrays = {};
    for (const key of INPUTS) if (part.inputs[key]) arrays[key] = part.inputs[key].copy();
    if (part.whole) arrays.positions = part.whole;
    let regions;
    if (control) {
      // A region for the next batches like this one: its inputs, and results sized as the last ones were.
      const inputBytes = INPUTS.reduce((n, key) => n + 8 * (arrays[key]?.length ?? 0), 0);
      const need = 2 * inputBytes + (worker.shape?.bytesPerTarget ?? 0) * part.count + 1024;
      if (worker.data === null || worker.data.byteLength < need) {
        worker.data = new SharedArrayBuffer(Math.max(1 << 16, align8(1.5 * need)));
        worker.numbers = new Float64Array(worker.data);
      }
      if (worker.sentData !== worker.data) regions = { bell: bell.buffer, control: control.buffer, data: worker.data };
    }
    // What the worker solves with changes now; it is known again when the reply says the batch was solved.
    worker.header = null;
    worker.shape = null;
    Object.assign(pending.get(id), { byMessage: true, header: part.header });
    // The same text as the last batch's is not sent again (a crowd sends one scene every frame).
    const same = worker.sentText === part.header.text;
    const transfer = Object.values(arrays).map((a) => a.buffer);
    port.post(
      {
        id,
        targets: { ...part.rest, ...arrays },
        options: part.options,
        keep: part.keep,
        ...(same ? {} : { sceneText: part.header.text }),
        ...(regions ? { regions } : {}),
      },
      transfer,
    );
    // What the worker has, once it was posted.
    worker.sentText = part.header.text;
    if (regions) worker.sentData = regions.data;
  };

  /** Whether slice `part` can go through `worker`'s region, and the bytes it needs there. */
  const fitsShared = (worker, part) => {
    const { header, shape } = worker;
    if (!worker.waiting || part.whole || !header || !shape) return false;
    if (header.text !== part.header.text || header.key !== part.header.key) return false;
    let bytes = 8 * shape.arrayCount + shape.bytesPerTarget * part.count;
    for (const key of INPUTS) bytes += 8 * (part.inputs[key]?.length ?? 0);
    return bytes <= worker.data.byteLength;
  };

  /**
   * Writes slice `part` into `worker`'s region; returns what marks it ready (RUN, before the bell is rung), after
   * which the state the worker writes settles call `id`.
   */
  const byMemory = (worker, id, part) => {
    const { control, numbers, shape } = worker;
    let at = 0; // in numbers
    for (const [i, key] of INPUTS.entries()) {
      const input = part.inputs[key];
      if (input) input.writeTo(numbers, at);
      control[LENGTHS + i] = input ? input.length : -1;
      at += input ? input.length : 0;
    }
    control[ID] = id;
    return () => {
      Atomics.store(control, STATE, RUN);
      waitWhileRunning(control).then(settle);
    };
    function settle() {
      const call = pending.get(id);
      // POSTED: the worker's message settles the call; STOP: terminate() rejected it.
      if (!call || Atomics.load(control, STATE) !== DONE) return;
      pending.delete(id);
      settleIdle();
      if (control[ARRAYS] !== shape.arrayCount) {
        const wrote = `${control[ARRAYS]} result arrays`;
        call.reject(new Error(`pool: a worker wrote ${wrote}, its last reply had ${shape.arrayCount}`));
        return;
      }
      // The members in the reply's order; the arrays are views of the region, which joinResults copies before the
      // worker is given another batch.
      const base = structuredClone(shape.base);
      const result = {};
      let bytes = 8 * at;
      let i = 0;
      for (const [key, Type] of shape.members) {
        if (key === 'count') result.count = control[COUNT];
        else if (Type === null) result[key] = base[key];
        else {
          bytes = align8(bytes);
          result[key] = new Type(worker.data, bytes, control[ARRAYS + 1 + i++]);
          bytes += result[key].byteLength;
        }
      }
      call.resolve(result);
    }
  };

  return {
    size: workers,
    /**
     * scene.solveMany(targets, options) across the workers (options.workers of them, default all): each solves a
     * contiguous slice, so with warmStart each slice starts from options.pose. With options.fromLast each target
     * starts from its result in the previous fromLast call of this scene with the same count and workers (kept in
     * the workers; the first such call starts from targets.starts or options.pose). Resolves to solveMany's results.
     */
    async solveMany(scene, targets, options = {}) {
      if (closed) throw new Error('pool: used after terminate()');
      const { workers: wanted = workers, fromLast = false, ...solveOptions } = options ?? {};
      if (!Number.isInteger(wanted) || wanted < 1) throw new Error('workers: must be a positive integer');
      const sceneText = sceneTextOf(scene);
      const k = targets?.effectors?.length;
      const positions = targets?.positions;
      if (positions === undefined || typeof positions.length !== 'number') {
        throw new Error('positions: required (3 numbers per effector per target)');
      }
      // The effector count decides the slicing; without `effectors` a worker takes every effector of the scene
      // (a Denavit-Hartenberg scene without an effectors section has one, its tool).
      const effectors = k ?? scene.effectors?.length ?? effectorCount(sceneText);
      const count = effectors ? Math.floor(positions.length / (3 * effectors)) : 0;
      if (typeof fromLast !== 'boolean') throw new Error('fromLast: must be true or false');
      if (fromLast && solveOptions.warmStart) throw new Error('fromLast: cannot be combined with warmStart');
      const parts = Math.max(1, Math.min(wanted, workers, count));
      const rest = { ...targets };
      for (const key of INPUTS) delete rest[key];
      const key = keyText([solveOptions, rest]);
      const dof = targets.starts === undefined ? 0 : targets.starts.length / Math.max(count, 1);
      // The slices first (what may throw, before any is sent), then each sent: its inputs written into its
      // worker's region or posted.
      const used = pool.slice(0, parts);
      const split = used.map((worker, p) => {
        // An even split: the first count % parts slices take one target more.
        const from = p * Math.floor(count / parts) + Math.min(p, count % parts);
        const to = from + Math.floor(count / parts) + (p < count % parts ? 1 : 0);
        // A worker another call still uses is given copies, made now (the caller may change its arrays after).
        const copied = worker.busy !== null;
        const inputs = {};
        const offsets = {}; // where the slice's numbers start in the caller's arrays, for its errors
        for (const name of INPUTS) {
          if (targets[name] === undefined) continue;
          const width = name === 'starts' ? dof : SLICED[name] * effectors;
          offsets[name] = from * width;
          const values = targets[name];
          const copy = copied ? sliceOf(values, from * width, to * width) : null;
          const view = copy ?? viewOf(values, from * width, to * width);
          inputs[name] = {
            length: view.length,
            copy: () => copy ?? sliceOf(values, from * width, to * width),
            writeTo: (numbers, at) => numbers.set(view, at),
          };
        }
        // A positions length that is not whole targets goes whole, for the worker to name it.
        const whole =
          p === parts - 1 && count * 3 * effectors !== positions.length ? Float64Array.from(positions) : null;
        if (whole) offsets.positions = 0;
        // The slice's place keys the poses the worker keeps: a different split starts afresh.
        const keep = fromLast ? `${parts}:${p}:${from}:${to}` : undefined;
        return {
          worker,
          copied,
          count: to - from,
          offsets,
          inputs,
          rest,
          options: solveOptions,
          keep,
          header: { text: sceneText, key: `${key}\u0000${keep}` },
          whole,
        };
      });
      const wakes = []; // of the slices written into regions: marked ready once all are written, then the bell
      const slices = split.map(
        (part) =>
          new Promise((resolve, reject) => {
            const { worker } = part;
            const id = nextId++;
            pending.set(id, { resolve, reject, worker, byMessage: false });
            worker.port.idle(false);
            // Returns what marks the slice ready when it went into its worker's region.
            const send = () => {
              if (!pending.has(id)) return undefined; // terminate() rejected it
              try {
                if (fitsShared(worker, part)) return byMemory(worker, id, part);
                byMessage(worker, id, part);
              } catch (error) {
                pending.delete(id);
                settleIdle();
                reject(error);
              }
              return undefined;
            };
            if (part.copied) {
              worker.busy.then(() => {
                const wake = send();
                if (!wake) return;
                wake();
                ring();
              });
            } else {
              const wake = send();
              if (wake) wakes.push(wake);
            }
          }),
      );
      for (const wake of wakes) wake();
      if (wakes.length) ring();
      // Each worker's next batch waits until this one's results are joined (they may be views of its region).
      let release;
      const hold = new Promise((resolve) => (release = resolve));
      for (const w of used) w.busy = hold;
      const settled = await Promise.allSettled(slices);
      for (const w of used) if (w.busy === hold) w.busy = null;
      release();
      const failed = settled.findIndex((s) => s.status === 'rejected');
      if (failed >= 0) throw inWholeBatch(settled[failed].reason, split[failed]);
      return joinResults(settled.map((s) => s.value));
    },
    /** Stops the workers; pending batches reject. */
    terminate() {
      closed = true;
      for (const [id, c] of pending) {
        pending.delete(id);
        c.reject(new Error('pool: terminated'));
      }
      for (const w of pool) {
        if (!w.control) continue;
        // Ends the pool's own wait on the word, and (the bell rung) a worker's blocked in Atomics.wait.
        Atomics.store(w.control, STATE, STOP);
        Atomics.notify(w.control, STATE);
      }
      if (bell) ring();
      pool.forEach((w) => w.port.terminate());
    },
  };
}

/** Resolves once `control`'s state is no longer RUN. */
async function waitWhileRunning(control) {
  while (Atomics.load(control, STATE) === RUN) {
    const wait = Atomics.waitAsync(control, STATE, RUN);
    if (wait.async) await wait.value;
  }
}

/** What a message reply tells of the next results like it: their other members, their arrays, bytes per target. */
function shapeOf(result) {
  const base = {};
  const members = []; // [key, the array's constructor or null]
  let arrays = 0;
  let bytes = 0;
  for (const [key, value] of Object.entries(result)) {
    const array = ArrayBuffer.isView(value);
    members.push([key, array ? value.constructor : null]);
    if (array) {
      arrays++;
      bytes += value.byteLength;
    } else if (key !== 'count') base[key] = value;
  }
  if (arrays > MAX_ARRAYS) return null;
  return { base, members, arrayCount: arrays, bytesPerTarget: Math.ceil(bytes / result.count) };
}

// The effector count of the last scene text seen: a crowd passes the same text every frame, and parsing it per frame
// cost more than slicing the frame's targets.
let counted = { text: undefined, count: 0 };
function effectorCount(text) {
  if (counted.text !== text) {
    const json = JSON.parse(text);
    counted = { text, count: json.effectors?.length ?? (json.dh ? 1 : 0) };
  }
  return counted.count;
}

/** The workers' results, one per slice in order, as one solveMany result (every typed array joined, a copy). */
function joinResults(results) {
  const [first] = results;
  const joined = { ...first, count: results.reduce((n, r) => n + r.count, 0) };
  for (const [key, value] of Object.entries(first)) {
    if (!ArrayBuffer.isView(value)) continue;
    const out = new value.constructor(results.reduce((n, r) => n + r[key].length, 0));
    let at = 0;
    for (const r of results) {
      out.set(r[key], at);
      at += r[key].length;
    }
    joined[key] = out;
  }
  return joined;
}

/**
 * A worker's loop: the first message is the module (`{ module }`: a compiled WebAssembly.Module, or null), which
 * `load(module)` turns into the API; then it solves each batch it is sent (scenes kept by their text, the last few,
 * each with the result poses of its `keep` slices; a batch without `sceneText` has the previous batch's) and posts
 * the packed results back, their buffers transferred. Batches that arrive while the module loads wait for it; a
 * failed load is each batch's error. A batch may bring `regions` (a control word and a data region, shared): after
 * every message the worker then waits on the pool's bell with Atomics.wait and solves each batch the pool writes
 * into the region with the last message batch's scene, options, effectors and slice, until the pool asks it to leave
 * (a message follows) or stop. `listen(handler)` and `post(message, transfer)` are the environment's.
 */
export function serveWorker(load, listen, post) {
  const scenes = new Map(); // text -> { scene, kept: Map(keep -> poses) }
  let ik;
  let failed;
  let last = {}; // the last message batch's { sceneText, rest (its targets without their arrays), options, keep }
  let bell = null; // the pool's bell, this worker's control words and its region, once sent
  let control = null;
  let data = null;
  let waiting = null; // batches that came while the module loaded

  const solve = (sceneText, targets, options, keep) => {
    if (failed) throw failed;
    let entry = scenes.get(sceneText);
    if (!entry) {
      entry = { scene: ik.loadScene(sceneText), kept: new Map() };
      scenes.set(sceneText, entry);
      if (scenes.size > 8) {
        const [oldest] = scenes.keys();
        scenes.get(oldest).scene.dispose();
        scenes.delete(oldest);
      }
    }
    const { scene, kept } = entry;
    const poses = keep === undefined ? undefined : kept.get(keep);
    const count = targets.positions.length / (3 * (targets.effectors?.length ?? scene.effectors.length));
    const from = poses !== undefined && poses.length === count * scene.dof ? { ...targets, starts: poses } : targets;
    const result = scene.solveMany(from, options);
    // The kept poses are a copy: the result's buffers go back to the pool.
    if (keep !== undefined) kept.set(keep, result.poses.slice());
    return result;
  };

  const reply = (id, result) => {
    const buffers = Object.values(result)
      .filter((v) => ArrayBuffer.isView(v))
      .map((v) => v.buffer);
    post({ id, result }, [...new Set(buffers)]);
  };

  const fromMessage = ({ id, sceneText = last.sceneText, targets, options, keep, regions }) => {
    if (regions) {
      bell = new Int32Array(regions.bell);
      control = new Int32Array(regions.control);
      data = regions.data;
    }
    const rest = { ...targets };
    for (const key of INPUTS) delete rest[key];
    last = { sceneText, rest, options, keep };
    try {
      reply(id, solve(sceneText, targets, options, keep));
    } catch (error) {
      post({ id, error: String(error?.message ?? error) }, []);
    }
  };

  // A batch written into the region: its inputs first, its results after them.
  const fromMemory = () => {
    const id = control[ID];
    let state = POSTED;
    let send = null; // the reply by message, posted once the state is written
    try {
      const targets = { ...last.rest };
      let at = 0; // bytes
      for (const [i, key] of INPUTS.entries()) {
        const length = control[LENGTHS + i];
        if (length < 0) continue;
        targets[key] = new Float64Array(data, at, length);
        at += 8 * length;
      }
      const result = solve(last.sceneText, targets, last.options, last.keep);
      const arrays = Object.values(result).filter((v) => ArrayBuffer.isView(v));
      let end = at;
      for (const a of arrays) end = align8(end) + a.byteLength;
      if (arrays.length > MAX_ARRAYS || end > data.byteLength) send = () => reply(id, result);
      else {
        for (const [i, a] of arrays.entries()) {
          at = align8(at);
          new a.constructor(data, at, a.length).set(a);
          control[ARRAYS + 1 + i] = a.length;
          at += a.byteLength;
        }
        control[ARRAYS] = arrays.length;
        control[COUNT] = result.count;
        state = DONE;
      }
    } catch (error) {
      send = () => post({ id, error: String(error?.message ?? error) }, []);
    }
    // Not over STOP, which terminate() may have written meanwhile. Written before a reply is posted: once the pool
    // has the reply it may write the next batch and RUN, which a POSTED written after would overwrite, that batch
    // never solved.
    Atomics.compareExchange(control, STATE, RUN, state);
    Atomics.notify(control, STATE);
    send?.();
  };

  // Blocks this thread between batches (a worker's own thread: nothing else runs in it) until LEAVE or STOP.
  const serveShared = () => {
    for (;;) {
      // The bell's count before the state is read: a batch written after that has rung it again, so the wait
      // returns at once.
      const rung = Atomics.load(bell, 0);
      const state = Atomics.load(control, STATE);
      if (state === RUN) fromMemory();
      else if (state === LEAVE) return Atomics.compareExchange(control, STATE, LEAVE, IDLE);
      else if (state === STOP) return;
      else Atomics.wait(bell, 0, rung);
    }
  };

  listen((message) => {
    if (ik || failed) {
      fromMessage(message);
      if (control) serveShared();
      return;
    }
    if (waiting) return waiting.push(message);
    waiting = [];
    const settle = () => {
      waiting.splice(0).forEach(fromMessage);
      if (control) serveShared();
    };
    Promise.resolve()
      .then(() => load(message.module ?? null))
      .then(
        (api) => ((ik = api), settle()),
        (error) => ((failed = error instanceof Error ? error : new Error(String(error))), settle()),
      );
  });
}
