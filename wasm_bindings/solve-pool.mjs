// A pool of workers, each with its own module, that splits a solveMany batch across cores: contiguous slices of the
// targets go to the workers and their packed results are joined in order. The entries supply how a worker is started
// (worker_threads in Node, Web Workers in browsers); the workers run solve-worker.mjs's loop.

const SLICED = { positions: 3, quaternions: 4 }; // numbers per effector per target

function sceneTextOf(scene) {
  if (typeof scene === 'string') return scene;
  if (scene && typeof scene.toJSON === 'function') return JSON.stringify(scene.toJSON());
  if (scene && typeof scene === 'object') return JSON.stringify(scene);
  throw new Error('scene: must be a Scene, a scene JSON object or its text');
}

/**
 * A pool of `workers` started by `spawn()`, each `{ post(message, transfer), listen(onMessage, onError), terminate(),
 * idle(isIdle) }`.
 */
export function createPool(spawn, workers) {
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

  const call = (worker, message, transfer) =>
    new Promise((resolve, reject) => {
      const id = nextId++;
      pending.set(id, { resolve, reject, worker });
      worker.idle(false);
      worker.post({ id, ...message }, transfer);
    });

  return {
    size: workers,
    /**
     * scene.solveMany(targets, options) across the workers (options.workers of them, default all): each solves a
     * contiguous slice, so with warmStart each slice starts from options.pose. Resolves to solveMany's results.
     */
    async solveMany(scene, targets, options = {}) {
      if (closed) throw new Error('pool: used after terminate()');
      const { workers: wanted = workers, ...solveOptions } = options ?? {};
      if (!Number.isInteger(wanted) || wanted < 1) throw new Error('workers: must be a positive integer');
      const sceneText = sceneTextOf(scene);
      const k = targets?.effectors?.length;
      const positions = targets?.positions;
      if (positions === undefined || typeof positions.length !== 'number') {
        throw new Error('positions: required (3 numbers per effector per target)');
      }
      // The effector count decides the slicing; without `effectors` a worker takes every effector of the scene
      // (a Denavit-Hartenberg scene without an effectors section has one, its tool).
      const effectors = k ?? scene.effectors?.length ?? effectorCount(JSON.parse(sceneText));
      const count = effectors ? Math.floor(positions.length / (3 * effectors)) : 0;
      const parts = Math.max(1, Math.min(wanted, workers, count));
      const per = Math.ceil(count / parts);
      const slices = [];
      for (let p = 0; p < parts; p++) {
        const from = p * per;
        const to = p === parts - 1 ? count : Math.min(count, from + per);
        const part = { ...targets };
        for (const [key, width] of Object.entries(SLICED)) {
          if (targets[key] !== undefined)
            part[key] = Float64Array.from(targets[key]).slice(from * width * effectors, to * width * effectors);
        }
        if (targets.starts !== undefined) {
          const dof = targets.starts.length / Math.max(count, 1);
          part.starts = Float64Array.from(targets.starts).slice(from * dof, to * dof);
        }
        if (p === parts - 1 && count * 3 * effectors !== positions.length)
          part.positions = Float64Array.from(positions); // let the worker name the bad length
        const transfer = ['positions', 'quaternions', 'starts']
          .filter((key) => part[key]?.buffer)
          .map((key) => part[key].buffer);
        slices.push(call(pool[p], { sceneText, targets: part, options: solveOptions }, transfer));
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

function effectorCount(json) {
  return json.effectors?.length ?? (json.dh ? 1 : 0);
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
 * A worker's loop: solves each batch it is sent with `ik` (scenes kept by their text, the last few) and posts the
 * packed results back, their buffers transferred. `listen(handler)` and `post(message, transfer)` are the
 * environment's.
 */
export function serveBatches(ik, listen, post) {
  const scenes = new Map();
  listen(({ id, sceneText, targets, options }) => {
    try {
      let scene = scenes.get(sceneText);
      if (!scene) {
        scene = ik.loadScene(sceneText);
        scenes.set(sceneText, scene);
        if (scenes.size > 8) {
          const [oldest] = scenes.keys();
          scenes.get(oldest).dispose();
          scenes.delete(oldest);
        }
      }
      const result = scene.solveMany(targets, options);
      const buffers = ['poses', 'statuses', 'errors', 'iterations', 'positionErrors', 'orientationErrors'].map(
        (key) => result[key].buffer,
      );
      post({ id, result }, [...new Set(buffers)]);
    } catch (error) {
      post({ id, error: String(error?.message ?? error) }, []);
    }
  });
}
