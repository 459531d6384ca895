// What the JS face costs beside the solve (issue 11), alone: bench/js-face-loop.mjs's loop in Node, printed per pass,
// with a third loop that does the same work through the module's plain exports without the JS face ("bare": targets
// packed before the loop, no result object), so each pass splits the overhead into the JS face's own work (loop minus
// bare) and the core's work the in-module loop does not time (bare minus in-module: its setGoals, the result's
// packing). bench/run.mjs runs the same loop in Node and in Chromium for the benchmark of record. Figures are never
// asserted; say the machine's load (uptime) beside them.
//   nice -n -20 node bench/js-face.mjs [SET.json] (default build/bench/n300/sets/ur5.json, written by npm run bench --
//                          --n 300) [--method lm] [--passes P] [--warmup W] [--chunk C]
import { readFile } from 'node:fs/promises';
import createIkplayCore from '../wasm_bindings/dist/ikplay_core.mjs';
import { throwingCore } from '../wasm_bindings/boundary.mjs';
import { createApi, ENABLED, GOAL_STRIDE, HAS_POSITION, HAS_QUATERNION } from '../wasm_bindings/ikplay.mjs';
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
const chunk = Number(flag('--chunk', 25));
const name = args[0] ?? 'build/bench/n300/sets/ur5.json';
let set;
try {
  if (!(Number.isInteger(passes) && passes > 0)) throw new Error('--passes: must be a positive integer');
  if (!(Number.isInteger(warmup) && warmup >= 0)) throw new Error('--warmup: must be a whole number');
  if (!(Number.isInteger(chunk) && chunk > 0)) throw new Error('--chunk: must be a positive integer');
  set = readStrictJson(args[0] ?? new URL(`../${name}`, import.meta.url), name);
} catch (error) {
  console.error(`bench/js-face.mjs: ${error.message}`);
  process.exit(2);
}
// The core loaded here rather than through loadIkplay, so the bare loop can reach its plain exports.
const wasm = await readFile(new URL('../wasm_bindings/dist/ikplay_core.wasm', import.meta.url));
const core = await createIkplayCore({ wasmBinary: wasm });
const ik = createApi(core);

// Targets packed as wasm_bindings/ikplay.mjs packs them (its layout constants; solver_bindings.cpp reads them).
function bare(solver, scene, targets) {
  const packed = targets.map((goals) => {
    const p = new Float64Array(goals.length * GOAL_STRIDE);
    goals.forEach((g, k) => {
      const at = k * GOAL_STRIDE;
      p[at] = g.effector === undefined ? 0 : scene.effectorIndex(g.effector);
      p[at + 1] =
        (g.position ? HAS_POSITION : 0) | (g.quaternion ? HAS_QUATERNION : 0) | (g.enabled === false ? 0 : ENABLED);
      if (g.position) p.set(g.position, at + 2);
      if (g.quaternion) p.set(g.quaternion, at + 5);
      p[at + 9] = g.weight ?? 1;
    });
    return p;
  });
  const self = solver.handle; // the core object's address
  const flag = core._ikplay_call_error_block() >>> 2;
  const checked = throwingCore(core); // its raise() throws the refused call's own message
  let address = checked.raise(core._ikplay_solver_scratch(self, GOAL_STRIDE)); // where the last solve left the scratch area (bytes)
  let f64 = core.HEAPF64;
  let i32 = core.HEAP32;
  const { _ikplay_solver_set_goals_packed: setGoals, _ikplay_solver_reset: reset } = core;
  const solveInto = core._ikplay_solver_solve_into;
  return (goals, i) => {
    if (!f64.length) [f64, i32] = [core.HEAPF64, core.HEAP32]; // the memory grew
    f64.set(packed[i], address >>> 3);
    setGoals(self, goals.length, 1);
    reset(self);
    address = solveInto(self);
    if (i32[flag]) checked.raise();
  };
}

const run = jsFaceLoop(ik, set, { method, passes, warmup, chunk, bare });
console.log(
  `${set.scene.name ?? 'set'}, ${method}, ${run.targets} targets after ${warmup} warm-up, in chunks of ${chunk}; ` +
    'µs per target (middle means)',
);
run.passes.forEach((p, i) => {
  const f = (v) => v.toFixed(2);
  console.log(
    `pass ${i + 1}: loop ${f(p.loop)}, in-module ${f(p.inModule)}, overhead ${f(p.overhead)} ` +
      `(bare ${f(p.bare)}: JS face ${f(p.face)}, core beside the in-module loop ${f(p.core)})`,
  );
});
const phases = Object.entries(run.phases).map(([k, v]) => `${k} ${v.toFixed(2)}`);
console.log(`each call timed alone (medians): ${phases.join(', ')}`);
