// The benchmark of record (`npm run bench`): every method of the core's table with its DEFAULT options on every
// target set, solved natively (ikplay and Orocos KDL) and in WebAssembly through `ikplay bench` on the same targets;
// tuned options (bench/solver_options.json) only as second rows labelled "tuned"; on the unreachable sets, each
// method's final distance against the best any method reached. The issue's figures are checked and the results
// written to bench/results/ with the machine named. Figures are printed, never asserted.
//   node bench/run.mjs [--n N] [--sets ur5,threelink-far,...] [--out FILE.md]
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { loadIkplay } from '../wasm_bindings/node.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const at = (path) => `${root}${path}`;
const nativeBench = at('build/native/bench/ikplay_bench');
const cli = at('wasm_bindings/cli.mjs');
const setsDir = at('build/bench/sets');
const ARMS = ['ur5', 'puma560', 'iiwa14'];
// The issue's bars: a within-5 % final distance on the unreachable sets.
const DISTANCE_SLACK = 1.05;

function parseArgs(argv) {
  const options = { n: 1000, sets: null, out: null };
  for (let i = 0; i < argv.length; i += 2) {
    const [flag, value] = [argv[i], argv[i + 1]];
    if (value === undefined) throw new Error(`${flag}: needs a value`);
    if (flag === '--n') options.n = Number(value);
    else if (flag === '--sets') options.sets = value.split(',');
    else if (flag === '--out') options.out = value;
    else throw new Error(`unknown option ${flag} (use --n N, --sets a,b, --out FILE.md)`);
  }
  if (!(Number.isInteger(options.n) && options.n > 0)) throw new Error(`--n: must be a positive integer`);
  return options;
}

function native(args) {
  execFileSync(nativeBench, args, { stdio: ['ignore', 'ignore', 'inherit'] });
}

/** `ikplay bench` in WebAssembly on one set with the method and options: the summary and every solution. */
function wasmRun(set, setName, method, options) {
  const file = at(`build/bench/wasm-${setName}-${method}.json`);
  const solutionsFile = at(`build/bench/wasm-${setName}-${method}-solutions.json`);
  writeFileSync(file, JSON.stringify({ ...set, scene: { ...set.scene, solver: { ...options, method } } }));
  const r = spawnSync(process.execPath, [cli, 'bench', file, '--out', solutionsFile], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`ikplay bench ${setName} ${method}: ${r.stderr}`);
  return { summary: JSON.parse(r.stdout), solutions: JSON.parse(readFileSync(solutionsFile, 'utf8')).solutions };
}

/** How many solutions ended with each status. */
function statusCounts(solutions) {
  const counts = {};
  for (const s of solutions) counts[s.status] = (counts[s.status] ?? 0) + 1;
  return counts;
}

/** Per target, the largest distance between a goal's position and its effector at the returned pose (FK). */
function finalDistances(ik, set, solutions) {
  const scene = ik.loadScene(set.scene);
  try {
    const index = new Map(scene.effectors.map((e, i) => [e.name, i]));
    return solutions.map((solution, t) => {
      const goals = [set.targets[t]].flat();
      const effectors = scene.forwardKinematics(solution.pose).effectors;
      return Math.max(
        ...goals.map((g) => {
          const k = 7 * index.get(g.effector);
          return Math.hypot(...g.position.map((v, axis) => v - effectors[k + axis]));
        }),
      );
    });
  } finally {
    scene.dispose();
  }
}

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const half = sorted.length >> 1;
  return sorted.length % 2 ? sorted[half] : 0.5 * (sorted[half - 1] + sorted[half]);
};
const fixed = (v, digits = 1) => (Number.isFinite(v) ? v.toFixed(digits) : '-');
const statusText = (counts) =>
  Object.entries(counts)
    .sort(([a], [b]) => a.localeCompare(b))
    .map(([status, count]) => `${status} ${count}`)
    .join(', ');
const optionsText = (options) =>
  Object.entries(options)
    .map(([k, v]) => `${k} ${v}`)
    .join(', ');
const label = (row) =>
  Object.keys(row.options).length ? `${row.solver} tuned (${optionsText(row.options)})` : row.solver;

/** The rows of one set: wasm rows with their native twin's times, KDL's native rows, methods that do not apply. */
function table(rows) {
  const lines = [
    '| set | solver | success % | median µs | mean µs | p95 µs | median iterations | statuses | native median µs | native mean µs | wasm / native (mean) |',
    '| --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: |',
  ];
  for (const r of rows) {
    if (!r.applies) {
      lines.push(`| ${r.set} | ${label(r)} | does not apply: ${r.reason} | | | | | | | | |`);
      continue;
    }
    const n = r.native;
    const ratio = n && r.runtime === 'wasm' ? fixed(r.mean_us / n.mean_us, 2) : '-';
    lines.push(
      `| ${r.set} | ${label(r)}${r.runtime === 'native' ? ' (native)' : ''} | ${fixed(100 * r.success, 2)} | ` +
        `${fixed(r.median_us)} | ${fixed(r.mean_us)} | ${fixed(r.p95_us)} | ` +
        `${r.runtime === 'wasm' ? r.median_iterations : '-'} | ${statusText(r.statuses)} | ` +
        `${n ? fixed(n.median_us) : '-'} | ${n ? fixed(n.mean_us) : '-'} | ${ratio} |`,
    );
  }
  return lines.join('\n');
}

/** Per unreachable set and method: its final distance over the best any method reached on the same target. */
function distanceRatios(rows, jacobianMethods) {
  const lines = [
    '| set | solver | Jacobian | median ratio | max ratio | targets within 5 % | median distance | statuses |',
    '| --- | --- | --- | ---: | ---: | ---: | ---: | --- |',
  ];
  const findings = [];
  for (const set of [...new Set(rows.map((r) => r.set))]) {
    const ran = rows.filter((r) => r.set === set && r.distances);
    const best = ran[0].distances.map((_, t) => Math.min(...ran.map((r) => r.distances[t])));
    for (const r of ran) {
      const ratios = r.distances.map((d, t) => (best[t] > 0 ? d / best[t] : 1));
      const within = ratios.filter((q) => q <= DISTANCE_SLACK).length / ratios.length;
      const jacobian = jacobianMethods.has(r.solver);
      const worst = Math.max(...ratios);
      r.worst = worst;
      lines.push(
        `| ${set} | ${r.solver} | ${jacobian ? 'yes' : 'no'} | ${fixed(median(ratios), 4)} | ${fixed(worst, 4)} | ` +
          `${fixed(100 * within, 1)} % | ${fixed(median(r.distances), 4)} | ${statusText(r.statuses)} |`,
      );
      const unreachable = r.statuses.unreachable ?? 0;
      if (jacobian)
        findings.push(
          goal(worst <= DISTANCE_SLACK, `${set} ${r.solver} max distance ratio ${fixed(worst, 4)} (goal ≤ 1.05)`),
        );
      findings.push(goal(unreachable === r.n, `${set} ${r.solver} unreachable ${unreachable} of ${r.n}`));
    }
  }
  return { table: lines.join('\n'), findings };
}

/**
 * One line per method (and KDL): its success % with default options on each reachable set (WebAssembly; KDL native),
 * and its largest final-distance ratio on each unreachable set. For the README.
 */
function summary(reachableRows, ratioRows) {
  const reachableSets = [...new Set(reachableRows.map((r) => r.set))];
  const beyondSets = [...new Set(ratioRows.map((r) => r.set))];
  const solvers = [...new Set(reachableRows.concat(ratioRows).map((r) => r.solver))];
  const lines = [
    `| method | ${[...reachableSets.map((s) => `${s} success %`), ...beyondSets.map((s) => `${s} max ratio`)].join(' | ')} |`,
    `| --- | ${[...reachableSets, ...beyondSets].map(() => '---:').join(' | ')} |`,
  ];
  const cell = (rows, set, solver, value) => {
    const r = rows.find((x) => x.set === set && x.solver === solver && !Object.keys(x.options ?? {}).length);
    return !r ? '' : r.applies === false ? 'n/a' : value(r);
  };
  for (const solver of solvers) {
    const cells = [
      ...reachableSets.map((set) => cell(reachableRows, set, solver, (r) => fixed(100 * r.success, 1))),
      ...beyondSets.map((set) => cell(ratioRows, set, solver, (r) => fixed(r.worst, 3))),
    ];
    lines.push(`| ${solver} | ${cells.join(' | ')} |`);
  }
  return lines.join('\n');
}

const goal = (ok, text) => `- ${ok ? 'met' : 'NOT met'}: ${text}`;

/** The issue's success figures on the reachable sets, each with what was measured (WebAssembly, default options). */
function successGoals(rows) {
  const bars = [
    ...ARMS.map((set) => [set, 'lm', 0.999]),
    ...['threelink', 'chain40'].flatMap((set) => ['dls', 'sdls', 'lm'].map((m) => [set, m, 0.99])),
  ];
  const found = (set, m) => rows.find((r) => r.set === set && r.solver === m && !Object.keys(r.options).length);
  const lines = bars
    .filter(([set, m]) => found(set, m))
    .map(([set, m, bar]) => {
      const r = found(set, m);
      return goal(r.success >= bar, `${set} ${m} success ${fixed(100 * r.success, 2)} % (goal ≥ ${100 * bar} %)`);
    });
  // An FK-made target is reachable: no method may call one unreachable.
  for (const r of rows.filter((r) => r.applies && (r.statuses.unreachable ?? 0) > 0))
    lines.push(goal(false, `${r.set} ${label(r)} called ${r.statuses.unreachable} reachable targets unreachable`));
  return lines.join('\n');
}

function machine() {
  const lscpu = execFileSync('lscpu', { encoding: 'utf8' });
  const field = (name) => lscpu.match(new RegExp(`^${name}:\\s*(.*)$`, 'm'))?.[1]?.trim() ?? '?';
  const emcc = execFileSync('emcc', ['--version'], { encoding: 'utf8', env: { ...process.env, EM_LOG: '' } })
    .split('\n')[0]
    .replace(/\s*\(\)$/, '');
  const gxx = execFileSync('g++', ['--version'], { encoding: 'utf8' }).split('\n')[0];
  return (
    `${field('Model name')} (${field('Vendor ID')}), ${field('CPU\\(s\\)')} CPUs (lscpu); Node ${process.versions.node}; ` +
    `${emcc}; ${gxx}, Release build (-O3)`
  );
}

const started = Date.now();
// The machine may be shared: the load when the run began goes into the report beside the times.
const loadAtStart = loadavg().map((v) => v.toFixed(2));
const options = parseArgs(process.argv.slice(2));
const ik = await loadIkplay();
const methods = ik.solverMethods.map((m) => m.name);
const jacobianMethods = new Set(ik.solverMethods.filter((m) => m.supports.jacobian).map((m) => m.name));
const tuned = JSON.parse(readFileSync(at('bench/solver_options.json'), 'utf8'));

mkdirSync(setsDir, { recursive: true });
console.error(`writing target sets (${options.n} targets each) to build/bench/sets`);
native(['--n', String(options.n), '--write-sets', setsDir]);
const index = JSON.parse(readFileSync(`${setsDir}/index.json`, 'utf8'));
const sets = index.filter((s) => !options.sets || options.sets.includes(s.name));
if (!sets.length) throw new Error(`--sets: none of ${options.sets} (sets: ${index.map((s) => s.name)})`);

console.error(`native: ${methods.join(', ')} (defaults, then tuned: ${Object.keys(tuned)}) and KDL`);
const nativeJson = at(`build/bench/native-${options.n}.json`);
native([
  ...['--n', String(options.n), '--sets', sets.map((s) => s.name).join(','), '--solvers', methods.join(',')],
  ...['--tuned', '--json', nativeJson],
]);
const nativeRows = JSON.parse(readFileSync(nativeJson, 'utf8'));

const rows = [];
for (const spec of sets) {
  const set = JSON.parse(readFileSync(`${setsDir}/${spec.name}.json`, 'utf8'));
  for (const n of nativeRows.filter((r) => r.set === spec.name)) {
    if (n.solver.startsWith('KDL') || !n.applies) {
      rows.push({ ...n, runtime: 'native' });
      continue;
    }
    console.error(`wasm: ${spec.name} ${label(n)}`);
    const { summary, solutions } = wasmRun(set, spec.name, n.solver, n.options);
    const row = { ...summary, set: spec.name, options: n.options, applies: true, runtime: 'wasm', native: n };
    row.statuses = statusCounts(solutions);
    if (!spec.reachable) row.distances = finalDistances(ik, set, solutions);
    rows.push(row);
  }
}

const reachable = rows.filter((r) => index.find((s) => s.name === r.set).reachable);
const beyond = rows.filter((r) => !index.find((s) => s.name === r.set).reachable);
const ratios = beyond.length ? distanceRatios(beyond, jacobianMethods) : null;
const minutes = (Date.now() - started) / 60000;
const date = new Date().toISOString().slice(0, 10);
const report = `# Benchmark, ${date}

Machine: ${machine()}; load average at the start ${loadAtStart.join(', ')} (1, 5, 15 min).
Produced by \`npm run bench\` (bench/run.mjs, ${options.n} targets per set, ${fixed(minutes)} minutes). Every method
of the core's table (\`ik.solverMethods\`) with its default options (\`defaultSolverOptions\`, what a scene without a
\`solver\` section gets); the set fixes only the tolerances (1e-5 m and 1e-5 rad) and the time budget (5 ms per target).
Rows labelled "tuned" run the options printed beside them (bench/solver_options.json) and are not the figures of
record. ikplay rows are WebAssembly under Node (\`ikplay bench\`, timed inside the module per target); the "native"
columns are the same method built with g++ on the same targets in the same run. KDL (ChainIkSolverPos_LMA and
ChainIkSolverPos_NR_JL) is native. Success: the returned pose is inside the limits and forward kinematics puts every
effector within tolerance (the same check for KDL). "statuses" counts how each solve ended; KDL's codes only say
converged or not (shown as max-iterations). A method the table says cannot take a set's goals (orientation, several
effectors), or that the core refuses (analytic2 off a two-link arm), is listed as not applying.

Sets (bench/robots/README.md): UR5, PUMA 560, iiwa 14: full-pose targets by forward kinematics of poses uniform within
the published limits, from the mid-limit pose. chain40 (40 joints) and tree4 (4 effectors solved together): position
targets, from the mid-limit pose. threelink: the lecture's three-link planar arm (unit links, base ±3.14, the others
continuous), position targets by forward kinematics of random poses, from the straight pose. The "-far" sets:
position targets at 1.2 to 3 times the chain's reach bound from its first moving joint (in the plane for threelink),
which no pose reaches.

## Summary

Default options; success on the reachable sets (WebAssembly; KDL native), and on the unreachable sets the largest
ratio of a method's final distance to the best any method reached on the same target (1 is the best; n/a: the method
does not take the set).

${summary(
  reachable,
  beyond.filter((r) => r.distances || r.applies === false),
)}

## Reachable targets

${table(reachable)}

The issue's figures (WebAssembly, default options):
${successGoals(reachable)}
${
  ratios
    ? `
## Unreachable targets

Per target, a method's final distance (forward kinematics of the pose it returns) divided by the smallest final
distance any method reached on that target; every status should be \`unreachable\`.

${ratios.table}

${ratios.findings.join('\n')}

Times and iterations on the unreachable sets:

${table(beyond)}
`
    : ''
}`;

const out = options.out ?? at(`bench/results/${date}.md`);
writeFileSync(out, report);
console.log(report);
console.error(`written to ${out}`);
