// What the JS face costs beside the solve (issue 11), alone: bench/js-face-loop.mjs's loop in Node, printed per pass.
// bench/run.mjs runs the same loop in Node and in Chromium for the benchmark of record. Figures are never asserted.
//   node bench/js-face.mjs [SET.json] (default build/bench/n300/sets/ur5.json, written by npm run bench -- --n 300)
//                          [--method lm] [--passes P] [--warmup W]
import { loadIkplay } from '../wasm_bindings/node.mjs';
import { jsFaceLoop } from './js-face-loop.mjs';
import { readStrictJson } from './strict-json.mjs';

const args = process.argv.slice(2);
const flag = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 ? args.splice(at, 2)[1] : fallback;
};
const method = flag('--method', 'lm');
const passes = Number(flag('--passes', 3));
const warmup = Number(flag('--warmup', 200));
const name = args[0] ?? 'build/bench/n300/sets/ur5.json';
let set;
try {
  if (!(Number.isInteger(passes) && passes > 0)) throw new Error('--passes: must be a positive integer');
  if (!(Number.isInteger(warmup) && warmup >= 0)) throw new Error('--warmup: must be a whole number');
  set = readStrictJson(args[0] ?? new URL(`../${name}`, import.meta.url), name);
} catch (error) {
  console.error(`bench/js-face.mjs: ${error.message}`);
  process.exit(2);
}
const ik = await loadIkplay();
const run = jsFaceLoop(ik, set, { method, passes, warmup });
console.log(`${set.scene.name ?? 'set'}, ${method}, ${run.targets} targets after ${warmup} warm-up; µs per target`);
run.passes.forEach((p, i) => {
  const figures = [p.loop, p.inModule, p.overhead].map((v) => v.toFixed(2));
  console.log(`pass ${i + 1}: loop ${figures[0]}, in-module ${figures[1]}, overhead ${figures[2]} (middle means)`);
});
const phases = Object.entries(run.phases).map(([k, v]) => `${k} ${v.toFixed(2)}`);
console.log(`each call timed alone (medians): ${phases.join(', ')}`);
