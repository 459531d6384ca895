// The benchmark page (bench/run.mjs opens it in headless Chromium): the WebAssembly sets through the package's
// browser entry, and the real-time scenes on the page's thread and in workers. Served from the repository's root.
import * as entry from '../../wasm_bindings/browser.mjs';
import { jsFaceLoop } from '../js-face-loop.mjs';
import { runHundred, runCrowd, runCrowdInPool, crowdTargets } from '../realtime/scenes.mjs';

// The module compiles while the page says it is ready; every call waits for it (a loaded machine may take long).
const loading = entry.loadIkplay();
let ik;
const json = async (path) => (await fetch(path)).json();
const text = async (path) => (await fetch(path)).text();

/** One worker's replies, in order: each call of `next()` resolves with the next message. */
function replies(worker) {
  const waiting = [];
  const arrived = [];
  worker.onmessage = ({ data }) => (waiting.length ? waiting.shift()(data) : arrived.push(data));
  worker.onerror = (e) => {
    throw new Error(`crowd worker: ${e.message}`);
  };
  return () => (arrived.length ? Promise.resolve(arrived.shift()) : new Promise((r) => waiting.push(r)));
}

/** `crowd` with its arms split across `count` workers: per frame, the wall time from posting to the last reply. */
async function crowdInWorkers(spec, sceneJson, count, frames) {
  const scene = ik.loadScene(sceneJson);
  const workers = [];
  try {
    const share = Math.ceil(spec.arms / count);
    for (let w = 0; w < count; w++) {
      const worker = new Worker(new URL('./crowd-worker.mjs', import.meta.url), { type: 'module' });
      const next = replies(worker);
      const [begin, end] = [w * share, Math.min(spec.arms, (w + 1) * share)];
      worker.postMessage({ init: true, spec, scene: sceneJson, begin, end });
      workers.push({ worker, next, begin, end, way: (await next()).way });
    }
    const times = [];
    let reached = 0;
    for (let f = 0; f < frames; f++) {
      const slices = workers.map((w) => crowdTargets(scene, spec, f, w.begin, w.end));
      const started = performance.now();
      workers.forEach((w, i) => w.worker.postMessage({ packed: slices[i] }));
      await Promise.all(workers.map((w) => w.next()));
      times.push(performance.now() - started);
      for (const w of workers) reached += (await w.next()).reached;
    }
    return { arms: spec.arms, frames, times, reached, solves: spec.arms * frames, way: workers[0].way, workers: count };
  } finally {
    for (const w of workers) w.worker.terminate();
    scene.dispose();
  }
}

window.benchPage = {
  userAgent: navigator.userAgent,
  /** Resolves once the module is loaded. */
  async ready() {
    ik = await loading;
  },
  /** `ikplay bench`'s run of one set (a URL under build/bench/sets) with the method and options. */
  async runSet(path, method, options) {
    const set = await json(path);
    const run = ik.runBenchmark({ ...set, scene: { ...set.scene, solver: { ...options, method } } });
    return { summary: run.summary, solutions: run.solutions.map(({ status, pose, us }) => ({ status, pose, us })) };
  },
  /** The JS face's loop against the in-module one on a set (a URL under build/bench), lm (bench/js-face-loop.mjs). */
  async jsFace(path) {
    return jsFaceLoop(ik, await json(path));
  },
  /** `hundred` with the spec's solver section and `method`. */
  async hundred(frames, method) {
    const spec = (await json('../robots/realtime.json')).hundred;
    const withMethod = { ...spec, solver: { ...spec.solver, method } };
    return runHundred(ik, withMethod, await text(`../robots/${spec.scene}`), frames);
  },
  /**
   * `crowd` on the page's thread, or split across `workers` workers; `arms` (default the spec's) for a quick run;
   * `solver` options over the spec's (its tuned row).
   */
  async crowd(frames, workers = 0, arms = undefined, solver = {}) {
    const full = (await json('../robots/realtime.json')).crowd;
    const spec = { ...full, arms: arms ?? full.arms, solver: { ...full.solver, ...solver } };
    const sceneJson = await text(`../robots/${spec.scene}`);
    if (!workers) return runCrowd(ik, spec, sceneJson, { frames });
    // The package's worker pool where it has one, else the page's own workers (bench/browser/crowd-worker.mjs).
    if (!entry.createSolvePool) return crowdInWorkers(spec, sceneJson, workers, frames);
    const pool = entry.createSolvePool({ workers });
    try {
      return await runCrowdInPool(ik, pool, spec, sceneJson, { frames });
    } catch (error) {
      // A pool that fails on the page is reported, and the page's own workers measured instead.
      const run = await crowdInWorkers(spec, sceneJson, workers, frames);
      return { ...run, way: `${run.way} in the page's own workers (the package's pool failed: ${error.message})` };
    } finally {
      pool.terminate();
    }
  },
};
document.body.dataset.ready = 'true';
