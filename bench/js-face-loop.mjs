// What the JS face costs beside the solve (issue 11's goal: at most 3 µs per target; Chromium within 1.2 × of Node
// from the first pass after a 200-target warm-up): the loop a user writes, `setTargets` + `reset` + `solve` per
// target through the package, against the same targets solved by the in-module loop (`runBenchmark`, timed inside
// the module), alternating pass by pass so both see the same machine. Run by bench/run.mjs in Node and on the
// bench page in Chromium (bench/browser/page.mjs), and alone by bench/js-face.mjs. Nothing here is asserted.

const median = (values) => [...values].sort((a, b) => a - b)[values.length >> 1];
/**
 * The mean of the middle half: robust to the few targets lm restarts on (its restarts draw from the solver's own random
 * sequence, so the two loops may take different times on them) and to preemption, and, unlike a median, it averages
 * Chromium's 5 µs timer steps (jittered) out over the targets.
 */
const middleMean = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.slice(sorted.length >> 2, sorted.length - (sorted.length >> 2));
  return middle.reduce((sum, v) => sum + v, 0) / middle.length;
};

/**
 * `set`: a benchmark set (its scene, seed, targets, tolerance, budget). Returns { targets, warmup, method, passes:
 * [{ loop, inModule, overhead }], phases: { setTargets, reset, solve } } in µs per target. Per pass: `loop` and
 * `inModule` are the middle means of each target's time (the loop's from one performance.now() between targets, about
 * 0.05 µs in Node), `overhead` the middle mean of their difference target by target. `phases`: the median of each call
 * timed alone, in one more pass (in Chromium in 5 µs steps).
 */
export function jsFaceLoop(ik, set, { method = 'lm', warmup = 200, passes = 5 } = {}) {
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
    const out = [];
    const stamps = new Float64Array(targets.length + 1);
    for (let pass = 0; pass < passes; pass++) {
      const inModule = ik.runBenchmark(inModuleSet).solutions.map((s) => s.us);
      stamps[0] = performance.now();
      for (let i = 0; i < targets.length; i++) {
        solveOne(targets[i]);
        stamps[i + 1] = performance.now();
      }
      const loop = inModule.map((_, i) => 1000 * (stamps[i + 1] - stamps[i]));
      out.push({
        loop: middleMean(loop),
        inModule: middleMean(inModule),
        overhead: middleMean(loop.map((t, i) => t - inModule[i])),
      });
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
      passes: out,
      phases: Object.fromEntries(Object.entries(phases).map(([k, v]) => [k, median(v)])),
    };
  } finally {
    solver.dispose();
    scene.dispose();
  }
}
