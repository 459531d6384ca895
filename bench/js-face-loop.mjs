// What the JS face costs beside the solve (issue 11's goal: at most 3 µs per target; Chromium within 1.2 × of Node
// from the first pass after a 200-target warm-up): the loop a user writes, `setTargets` + `reset` + `solve` per
// target through the package, against the same targets solved by the in-module loop (`runBenchmark`, timed inside
// the module). Run by bench/run.mjs in Node and on the bench page in Chromium (bench/browser/page.mjs), and alone by
// bench/js-face.mjs. Nothing here is asserted.
//
// What is compared, exactly. The in-module loop times `reset()` + `solve()` per target; it calls `setGoals` before
// each, outside its timed region. The JS loop's time per target is its three calls and one performance.now() (about
// 0.06 µs in Node): the JS face's own work (packing the targets, the crossings, the result object) and the core's
// `setGoals` (its checks of the targets and its reach evidence, about 0.4 µs for one UR5 target in Node), which the
// goal counts (setTargets + reset + solve minus the in-module solve). Both run the same solver from the same start
// with the same options; lm's restarts draw from a sequence `reset` reseeds, so only targets that hit the time
// budget can take other paths (the middle mean below leaves them out).
//
// The two loops alternate in chunks of `chunk` targets (the order flipped chunk by chunk), not pass by pass: on a
// machine shared with other work (2 cores at load 4-10 when this was written), a whole pass of one loop and then of
// the other saw different loads, and their difference swung by ±10 µs from pass to pass while the JS face's work was
// about 1 µs. Each chunk's in-module run has its own untimed warm-up on the chunk's targets (runBenchmark's).

const median = (values) => [...values].sort((a, b) => a - b)[values.length >> 1];
/**
 * The mean of the middle half: robust to the few targets lm restarts on (the time budget may cut them at other
 * points in the two loops) and to preemption, and, unlike a median, it averages Chromium's 5 µs timer steps (jittered)
 * out over the targets.
 */
const middleMean = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.slice(sorted.length >> 2, sorted.length - (sorted.length >> 2));
  return middle.reduce((sum, v) => sum + v, 0) / middle.length;
};

/**
 * `set`: a benchmark set (its scene, seed, targets, tolerance, budget). Returns { targets, warmup, method, chunk,
 * passes: [{ loop, inModule, overhead }], phases: { setTargets, reset, solve } } in µs per target. Per pass: `loop` and
 * `inModule` are the middle means of each target's time, `overhead` the middle mean of their difference target by
 * target. `phases`: the median of each call timed alone, in one more pass (in Chromium in 5 µs steps).
 *
 * `bare(solver, scene, targets)`, when given (bench/js-face.mjs in Node), returns a function of (target, index) doing
 * the loop's work for targets[index] through the module's plain exports without the JS face. It runs in each chunk
 * too, and each pass then also has `bare` (its middle mean), `face` (the middle mean of the loop minus it, target by
 * target: the JS face's own work) and `core` (the same of it minus the in-module time: the module's work per target
 * that the in-module loop does not time).
 */
export function jsFaceLoop(ik, set, { method = 'lm', warmup = 200, passes = 5, chunk = 25, bare } = {}) {
  const targets = set.targets.map((t) => [t].flat());
  const scene = ik.loadScene(set.scene);
  const solver = scene.createSolver({
    method,
    pose: set.seed,
    targets: targets[0],
    positionTolerance: set.tolerance?.position ?? 1e-5,
    orientationTolerance: set.tolerance?.orientation ?? 1e-5,
    timeBudgetMs: set.budgetMs ?? 5,
  });
  const inModuleSet = { ...set, scene: { ...set.scene, solver: { method } } };
  const solveOne = (t) => {
    solver.setTargets(t);
    solver.reset();
    solver.solve();
  };
  try {
    for (let i = 0; i < warmup; i++) solveOne(targets[i % targets.length]);
    const bareOne = bare?.(solver, scene, targets);
    const n = targets.length;
    const out = [];
    for (let pass = 0; pass < passes; pass++) {
      const loop = new Float64Array(n);
      const inModule = new Float64Array(n);
      const bareTimes = new Float64Array(n);
      const timeLoop = (one, times, from, to) => {
        let last = performance.now();
        for (let i = from; i < to; i++) {
          one(targets[i], i);
          const now = performance.now();
          times[i] = 1000 * (now - last);
          last = now;
        }
      };
      for (let from = 0, k = 0; from < n; from += chunk, k++) {
        const to = Math.min(n, from + chunk);
        const runInModule = () =>
          ik
            .runBenchmark({ ...inModuleSet, targets: set.targets.slice(from, to) })
            .solutions.forEach((s, i) => (inModule[from + i] = s.us));
        if (k % 2 === 0) runInModule();
        timeLoop(solveOne, loop, from, to);
        if (bareOne) timeLoop(bareOne, bareTimes, from, to);
        if (k % 2 === 1) runInModule();
      }
      const row = {
        loop: middleMean(loop),
        inModule: middleMean(inModule),
        overhead: middleMean(loop.map((t, i) => t - inModule[i])),
      };
      if (bareOne) {
        row.bare = middleMean(bareTimes);
        row.face = middleMean(loop.map((t, i) => t - bareTimes[i]));
        row.core = middleMean(bareTimes.map((t, i) => t - inModule[i]));
      }
      out.push(row);
    }
    const phases = { setTargets: [], reset: [], solve: [] };
    for (const t of targets) {
      const a = performance.now();
      solver.setTargets(t);
      const b = performance.now();
      solver.reset();
      const c = performance.now();
      solver.solve();
      const d = performance.now();
      phases.setTargets.push(1000 * (b - a));
      phases.reset.push(1000 * (c - b));
      phases.solve.push(1000 * (d - c));
    }
    return {
      targets: targets.length,
      warmup,
      method,
      chunk,
      passes: out,
      phases: Object.fromEntries(Object.entries(phases).map(([k, v]) => [k, median(v)])),
    };
  } finally {
    solver.dispose();
    scene.dispose();
  }
}
