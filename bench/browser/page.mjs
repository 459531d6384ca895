// The benchmark page (bench/run.mjs opens it in headless Chromium): the WebAssembly sets through the package's
// browser entry, and the real-time scenes on the page's thread and in workers. Served from the repository's root.
import { loadIkplay } from '../../wasm_bindings/browser.mjs';
import { runHundred, runCrowd, crowdTargets } from '../realtime/scenes.mjs';

const ik = await loadIkplay();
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
  /** `ikplay bench`'s run of one set (a URL under build/bench/sets) with the method and options. */
  async runSet(path, method, options) {
    const set = await json(path);
    const run = ik.runBenchmark({ ...set, scene: { ...set.scene, solver: { ...options, method } } });
    return { summary: run.summary, solutions: run.solutions.map(({ status, pose, us }) => ({ status, pose, us })) };
  },
  /** `hundred` with the spec's solver section and `method`. */
  async hundred(frames, method) {
    const spec = (await json('../robots/realtime.json')).hundred;
    const withMethod = { ...spec, solver: { ...spec.solver, method } };
    return runHundred(ik, withMethod, await text(`../robots/${spec.scene}`), frames);
  },
  /** `crowd` on the page's thread, or split across `workers` workers; `arms` (default the spec's) for a quick run. */
  async crowd(frames, workers = 0, arms = undefined) {
    const full = (await json('../robots/realtime.json')).crowd;
    const spec = { ...full, arms: arms ?? full.arms };
    const sceneJson = await text(`../robots/${spec.scene}`);
    return workers ? crowdInWorkers(spec, sceneJson, workers, frames) : runCrowd(ik, spec, sceneJson, { frames });
  },
};
document.body.dataset.ready = 'true';
