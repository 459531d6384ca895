// The benchmark of record (`npm run bench`): the same target sets solved natively (ikplay and Orocos KDL) and in
// WebAssembly through `ikplay bench`, one table with both, the goals checked, results written to
// bench/results/ with the machine named. Figures are printed, never asserted.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const at = (path) => `${root}${path}`;
const nativeBench = at('build/native/bench/ikplay_bench');
const cli = at('wasm_bindings/cli.mjs');
const setsDir = at('build/bench/sets');
const ARMS = ['ur5', 'puma560', 'iiwa14'];
const SETS = [...ARMS, 'chain40', 'tree4'];
const SOLVERS = ['lm', 'dls', 'sdls', 'pinv', 'pinv-svd', 'transpose', 'ccd', 'fabrik'];

function parseArgs(argv) {
  const options = { n: 10000, nAll: 1000, out: null };
  for (let i = 0; i < argv.length; i += 2) {
    const [flag, value] = [argv[i], argv[i + 1]];
    if (flag === '--n') options.n = Number(value);
    else if (flag === '--n-all') options.nAll = Number(value);
    else if (flag === '--out') options.out = value;
    else throw new Error(`unknown option ${flag} (use --n N, --n-all N, --out FILE.md)`);
  }
  return options;
}

function native(args) {
  execFileSync(nativeBench, args, { stdio: ['ignore', 'ignore', 'inherit'] });
}

/** Native rows (ikplay's solvers and KDL's) for some sets and solvers at n targets. */
function nativeRows(n, sets, solvers) {
  const json = at(`build/bench/native-${n}.json`);
  native(['--n', String(n), '--sets', sets.join(','), '--solvers', solvers.join(','), '--json', json]);
  return JSON.parse(readFileSync(json, 'utf8'));
}

/** One `ikplay bench` run in WebAssembly on the first n targets of a set, with the method's bench options. */
function wasmRow(setName, solver, n) {
  const set = JSON.parse(readFileSync(`${setsDir}/${setName}.json`, 'utf8'));
  const options = JSON.parse(readFileSync(at('bench/solver_options.json'), 'utf8'));
  set.targets = set.targets.slice(0, n);
  set.scene.solver = { ...(options[solver] ?? options.default), method: solver };
  const file = at(`build/bench/wasm-${setName}-${solver}.json`);
  writeFileSync(file, JSON.stringify(set));
  const r = spawnSync(process.execPath, [cli, 'bench', file], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`ikplay bench ${setName} ${solver}: ${r.stderr}`);
  return { set: setName, ...JSON.parse(r.stdout) };
}

const fixed = (v, digits = 1) => (Number.isFinite(v) ? v.toFixed(digits) : '-');

function table(rows, nativeBySolver) {
  const lines = [
    '| set | solver | success % | median µs | mean µs | p95 µs | median iterations | native median µs | native mean µs | wasm / native (mean) |',
    '| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
  ];
  for (const r of rows) {
    const n = nativeBySolver(r.set, r.solver);
    const ratio = n && r.runtime === 'wasm' ? fixed(r.mean_us / n.mean_us, 2) : '-';
    lines.push(
      `| ${r.set} | ${r.label ?? r.solver} | ${fixed(100 * r.success, 2)} | ${fixed(r.median_us)} | ${fixed(r.mean_us)} | ` +
        `${fixed(r.p95_us)} | ${r.runtime === 'wasm' ? r.median_iterations : '-'} | ${n ? fixed(n.median_us) : '-'} | ` +
        `${n ? fixed(n.mean_us) : '-'} | ${ratio} |`,
    );
  }
  return lines.join('\n');
}

function machine() {
  const cpu = cpus()[0]?.model ?? 'unknown CPU';
  const emcc = execFileSync('emcc', ['--version'], { encoding: 'utf8', env: { ...process.env, EM_LOG: '' } })
    .split('\n')[0]
    .replace(/\s*\(\)$/, '');
  return `${cpus().length} cores, ${cpu}; Node ${process.versions.node}; ${emcc}; g++ Release build (-O3)`;
}

/** The goals for lm in WebAssembly, each with its measured figure. */
function goals(wasmLm, nativeLm, kdl) {
  const lines = [];
  for (const arm of ARMS) {
    const w = wasmLm.find((r) => r.set === arm);
    const nat = nativeLm.find((r) => r.set === arm);
    const k = kdl.find((r) => r.set === arm);
    const check = (ok, text) => lines.push(`- ${ok ? 'met' : 'NOT met'}: ${arm} ${text}`);
    check(w.success >= 0.999, `success ${fixed(100 * w.success, 2)} % (goal ≥ 99.9 %)`);
    check(w.median_us <= k.median_us / 4, `median ${fixed(w.median_us)} µs vs KDL LMA ${fixed(k.median_us)} µs / 4`);
    check(w.mean_us <= 40, `mean ${fixed(w.mean_us)} µs (goal ≤ 40 µs)`);
    check(w.mean_us <= 1.3 * nat.mean_us, `wasm / native mean ${fixed(w.mean_us / nat.mean_us, 2)} (goal ≤ 1.3)`);
  }
  return lines.join('\n');
}

const options = parseArgs(process.argv.slice(2));
mkdirSync(setsDir, { recursive: true });
console.error(`writing target sets (${options.n} targets each) to build/bench/sets`);
native(['--n', String(options.n), '--write-sets', setsDir]);

console.error(`lm, ${options.n} targets per arm: native and KDL`);
const nativeMain = nativeRows(options.n, ARMS, ['lm']);
console.error('lm in WebAssembly');
const wasmMain = ARMS.map((arm) => wasmRow(arm, 'lm', options.n));

console.error(`every solver, ${options.nAll} targets per set: native and KDL`);
const nativeAll = nativeRows(options.nAll, SETS, SOLVERS);
console.error('every solver in WebAssembly');
const wasmAll = [];
for (const set of SETS) {
  for (const solver of SOLVERS) {
    if (solver === 'fabrik' && ARMS.includes(set)) continue; // position goals only
    wasmAll.push(wasmRow(set, solver, options.nAll));
  }
}

const lookup = (rows) => (set, solver) => rows.find((r) => r.set === set && r.solver === solver);
/** The wasm rows of each set followed by KDL's native rows on the same targets. */
const withKdl = (wasm, nat) =>
  [...new Set(wasm.map((w) => w.set))].flatMap((set) => [
    ...wasm.filter((w) => w.set === set).map((w) => ({ ...w, runtime: 'wasm' })),
    ...nat
      .filter((r) => r.set === set && r.solver.startsWith('KDL'))
      .map((k) => ({ ...k, label: `${k.solver} (native)`, runtime: 'native' })),
  ]);

const date = new Date().toISOString().slice(0, 10);
const report = `# Benchmark, ${date}

Machine: ${machine()}.
Produced by \`npm run bench\` (bench/run.mjs). Targets: forward kinematics of poses uniform within the joint limits
(fixed seed), solved from the mid-limit pose; full pose (position and orientation) on the arms at tolerance 1e-5 m and
1e-5 rad, position only on chain40 and tree4 (4 effectors at once); 5 ms budget per target. Success: the returned pose
is inside the limits and forward kinematics puts every effector within tolerance (the same check for KDL). ikplay rows
are WebAssembly under Node (\`ikplay bench\`, timed inside the module per target); "native" columns are the same
solver built with g++ on the same targets in the same run. KDL: ChainIkSolverPos_LMA and ChainIkSolverPos_NR_JL,
native. Method options: bench/solver_options.json.

## lm, ${options.n} targets per arm

${table(withKdl(wasmMain, nativeMain), lookup(nativeMain))}

Goals (issue 3):
${goals(
  wasmMain,
  nativeMain,
  nativeMain.filter((r) => r.solver === 'KDL LMA'),
)}

## Every solver, ${options.nAll} targets per set

${table(withKdl(wasmAll, nativeAll), lookup(nativeAll))}
`;

const out = options.out ?? at(`bench/results/${date}.md`);
writeFileSync(out, report);
console.log(report);
console.error(`written to ${out}`);
