// What the JS face costs beside the solve (issue 11): the loop a user writes, setTargets + reset + solve per target
// through the package, against the same targets solved by the in-module loop (runBenchmark), per target and as
// medians over three passes. Figures are printed, never asserted.
//   node bench/js-face.mjs [SET.json] (default build/bench/sets/ur5.json, written by npm run bench) [--method lm]
import { loadIkplay } from '../wasm_bindings/node.mjs';
import { readStrictJson } from './strict-json.mjs';

const args = process.argv.slice(2);
const methodAt = args.indexOf('--method');
const method = methodAt >= 0 ? args.splice(methodAt, 2)[1] : 'lm';
const file = args[0] ?? new URL('../build/bench/sets/ur5.json', import.meta.url);
let set;
try {
  set = readStrictJson(file, args[0] ?? 'build/bench/sets/ur5.json');
} catch (error) {
  console.error(`bench/js-face.mjs: ${error.message}`);
  process.exit(2);
}
const ik = await loadIkplay();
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
const median = (values) => [...values].sort((a, b) => a - b)[values.length >> 1];
console.log(`${set.scene.name ?? 'set'}, ${method}, ${targets.length} targets; times in µs (medians per target)`);
for (let pass = 1; pass <= 3; pass++) {
  const inModule = ik.runBenchmark({ ...set, scene: { ...set.scene, solver: { method } } }).solutions;
  const phases = { setTargets: [], reset: [], solve: [] };
  const overhead = [];
  targets.forEach((t, i) => {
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
    overhead.push(1000 * (d - a) - inModule[i].us);
  });
  const line = Object.entries(phases).map(([k, v]) => `${k} ${median(v).toFixed(2)}`);
  console.log(
    `pass ${pass}: ${line.join(', ')}; in-module ${median(inModule.map((s) => s.us)).toFixed(2)};` +
      ` overhead (JS loop minus in-module, same target) ${median(overhead).toFixed(2)}`,
  );
}
solver.dispose();
scene.dispose();
