// A pool of workers that splits a solveMany batch across cores: contiguous slices of the targets go to the workers (one
// message each, its typed arrays transferred) and their packed results are joined in order. The entries supply how a
// worker is started (worker_threads in Node, Web Workers in browsers) and the compiled module every worker
// instantiates (posted once: the workers share its code, so none compiles the .wasm again or runs on the baseline
// tier while the main thread's copy is optimised); the workers run serveWorker's loop. With `fromLast` each worker
// keeps its slice's result poses, so a crowd followed frame by frame sends only its targets; a worker is sent the
// scene's text only when it changes.

const SLICED = { positions: 3, quaternions: 4 }; // numbers per effector per target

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

/** Numbers [from, to) of `values` as a Float64Array of their own (one copy, so its buffer can be transferred). */
function sliceOf(values, from, to) {
  if (values instanceof Float64Array) return values.slice(from, to);
  return Float64Array.from(Array.prototype.slice.call(values, from, to));
}

/**
 * A pool of `workers` started by `spawn()`, each `{ post(message, transfer), listen(onMessage, onError), terminate(),
 * idle(isIdle) }`; `module` resolves to the WebAssembly.Module each worker instantiates (rejected or null: each worker
 * loads the .wasm itself).
 */
export function createPool(spawn, workers, module = null) {
  if (!Number.isInteger(workers) || workers < 1) throw new Error('workers: must be a positive integer');
  let nextId = 1;
  const pending = new Map(); // id -> { resolve, reject, worker }
  const pool = Array.from({ length: workers }, () => {
    const worker = spawn();
    worker.listen(
      ({ id, result, error }) => {
        const call = pending.get(id);
        if (!call) return;
        pending.delete(id);
        settleIdle();
        if (error !== undefined) call.reject(new Error(error));
        else call.resolve(result);
      },
      (error) => {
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
  // A Node process may exit while the pool waits for work, not while a batch is out.
  const settleIdle = () => pool.forEach((w) => w.idle(![...pending.values()].some((c) => c.worker === w)));
  settleIdle();

  // Every worker's first message is the module; a batch asked for before it is known waits, so it arrives after it.
  let started = false;
  const starting = Promise.resolve(module)
    .catch(() => null) // the workers' own loads then report what failed, per batch
    .then((compiled) => {
      if (!closed) pool.forEach((w) => w.post({ module: compiled ?? null }, []));
      started = true;
    });
  const sentText = new Map(); // worker -> the scene text it was last sent
  const call = (worker, { sceneText, ...message }, transfer) =>
    new Promise((resolve, reject) => {
      const id = nextId++;
      pending.set(id, { resolve, reject, worker });
      worker.idle(false);
      const post = () => {
        if (closed) return; // terminate() rejected it
        // The same text as the last batch's is not sent again (a crowd sends one scene every frame).
        const same = sentText.get(worker) === sceneText;
        sentText.set(worker, sceneText);
        worker.post({ id, ...message, ...(same ? {} : { sceneText }) }, transfer);
      };
      if (started) post();
      else starting.then(post);
    });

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
      const slices = [];
      for (let p = 0; p < parts; p++) {
        // An even split: the first count % parts slices take one target more.
        const from = p * Math.floor(count / parts) + Math.min(p, count % parts);
        const to = from + Math.floor(count / parts) + (p < count % parts ? 1 : 0);
        const part = { ...targets };
        for (const [key, width] of Object.entries(SLICED)) {
          if (targets[key] !== undefined)
            part[key] = sliceOf(targets[key], from * width * effectors, to * width * effectors);
        }
        if (targets.starts !== undefined) {
          const dof = targets.starts.length / Math.max(count, 1);
          part.starts = sliceOf(targets.starts, from * dof, to * dof);
        }
        if (p === parts - 1 && count * 3 * effectors !== positions.length)
          part.positions = Float64Array.from(positions); // let the worker name the bad length
        const transfer = ['positions', 'quaternions', 'starts']
          .filter((key) => part[key]?.buffer)
          .map((key) => part[key].buffer);
        // The slice's place keys the poses the worker keeps: a different split starts afresh.
        const keep = fromLast ? `${parts}:${p}:${from}:${to}` : undefined;
        slices.push(call(pool[p], { sceneText, targets: part, options: solveOptions, keep }, transfer));
      }
      const results = await Promise.all(slices);
      return joinResults(results);
    },
    /** Stops the workers; pending batches reject. */
    terminate() {
      closed = true;
      for (const [id, c] of pending) {
        pending.delete(id);
        c.reject(new Error('pool: terminated'));
      }
      pool.forEach((w) => w.terminate());
    },
  };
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

/** The workers' results, one per slice in order, as one solveMany result. */
function joinResults(results) {
  const [first] = results;
  const join = (key, Type) => {
    const out = new Type(results.reduce((n, r) => n + r[key].length, 0));
    let at = 0;
    for (const r of results) {
      out.set(r[key], at);
      at += r[key].length;
    }
    return out;
  };
  return {
    ...first,
    count: results.reduce((n, r) => n + r.count, 0),
    poses: join('poses', Float64Array),
    statuses: join('statuses', Uint8Array),
    errors: join('errors', Float64Array),
    iterations: join('iterations', Int32Array),
    positionErrors: join('positionErrors', Float64Array),
    orientationErrors: join('orientationErrors', Float64Array),
  };
}

/**
 * A worker's loop: the first message is the module (`{ module }`: a compiled WebAssembly.Module, or null), which
 * `load(module)` turns into the API; then it solves each batch it is sent (scenes kept by their text, the last few,
 * each with the result poses of its `keep` slices; a batch without `sceneText` has the previous batch's) and posts
 * the packed results back, their buffers transferred. Batches that arrive while the module loads wait for it; a
 * failed load is each batch's error. `listen(handler)` and `post(message, transfer)` are the environment's.
 */
export function serveWorker(load, listen, post) {
  const scenes = new Map(); // text -> { scene, kept: Map(keep -> poses) }
  let ik;
  let failed;
  let lastText;
  let waiting = null; // batches that came while the module loaded
  const solve = ({ id, sceneText = lastText, targets, options, keep }) => {
    try {
      if (failed) throw failed;
      lastText = sceneText;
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
      const last = keep === undefined ? undefined : kept.get(keep);
      const count = targets.positions.length / (3 * (targets.effectors?.length ?? scene.effectors.length));
      const from = last !== undefined && last.length === count * scene.dof ? { ...targets, starts: last } : targets;
      const result = scene.solveMany(from, options);
      // The kept poses are a copy: the result's buffers go back to the pool.
      if (keep !== undefined) kept.set(keep, result.poses.slice());
      const buffers = ['poses', 'statuses', 'errors', 'iterations', 'positionErrors', 'orientationErrors'].map(
        (key) => result[key].buffer,
      );
      post({ id, result }, [...new Set(buffers)]);
    } catch (error) {
      post({ id, error: String(error?.message ?? error) }, []);
    }
  };
  listen((message) => {
    if (ik || failed) return solve(message);
    if (waiting) return waiting.push(message);
    waiting = [];
    const settle = () => waiting.splice(0).forEach(solve);
    Promise.resolve()
      .then(() => load(message.module ?? null))
      .then(
        (api) => ((ik = api), settle()),
        (error) => ((failed = error instanceof Error ? error : new Error(String(error))), settle()),
      );
  });
}
