// The benchmark of record (`npm run bench`): every method of the core's table with its DEFAULT options on every
// target set, solved natively (ikplay and Orocos KDL), in WebAssembly under Node (`ik.runBenchmark`, what `ikplay bench` runs) and in
// WebAssembly in headless Chromium (bench/browser/), on the same targets; the JavaScript peers closed-chain-ik and
// three.js's CCDIKSolver (bench/peers.mjs) on the sets they take, scored by the same forward-kinematics check; the
// real-time scenes (bench/robots/realtime.json) per frame in Node and in Chromium. Tuned options
// (bench/solver_options.json) only as second rows labelled "tuned"; on the unreachable sets, each method's final
// distance against the best any method reached. The issues' figures are checked and the results written to
// bench/results/ with the machine named. Figures are printed, never asserted.
//   node bench/run.mjs [--n N] [--sets ur5,threelink-far,...] [--methods lm,dls,...] [--frames F] [--arms A]
//                      [--no-browser] [--out FILE.md]
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import * as entry from '../wasm_bindings/node.mjs';
import { PEERS } from './peers.mjs';
import { readStrictJson } from './strict-json.mjs';
import { jsFaceLoop } from './js-face-loop.mjs';
import { runCrowd, runCrowdInPool, runHundred } from './realtime/scenes.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const at = (path) => `${root}${path}`;
const nativeBench = at('build/native/bench/ikplay_bench');
const ARMS = ['ur5', 'puma560', 'iiwa14'];
// The issue's bars: a within-5 % final distance on the unreachable sets.
const DISTANCE_SLACK = 1.05;

function parseArgs(argv) {
  const options = { n: 1000, sets: null, methods: null, out: null, frames: null, arms: null, browser: true };
  for (let i = 0; i < argv.length; i += 2) {
    const [flag, value] = [argv[i], argv[i + 1]];
    if (flag === '--no-browser') {
      options.browser = false;
      i--;
      continue;
    }
    if (value === undefined) throw new Error(`${flag}: needs a value`);
    if (flag === '--n') options.n = Number(value);
    else if (flag === '--sets') options.sets = value.split(',');
    else if (flag === '--methods') options.methods = value.split(',');
    else if (flag === '--frames') options.frames = Number(value);
    else if (flag === '--arms') options.arms = Number(value);
    else if (flag === '--out') options.out = value;
    else
      throw new Error(
        `unknown option ${flag} (use --n N, --sets a,b, --methods a,b, --frames F, --arms A, --no-browser, --out FILE.md)`,
      );
  }
  if (!(Number.isInteger(options.n) && options.n > 0)) throw new Error(`--n: must be a positive integer`);
  for (const key of ['frames', 'arms'])
    if (options[key] !== null && !(Number.isInteger(options[key]) && options[key] > 0))
      throw new Error(`--${key}: must be a positive integer`);
  return options;
}

function native(args) {
  execFileSync(nativeBench, args, { stdio: ['ignore', 'ignore', 'inherit'] });
}

/**
 * One set in WebAssembly under Node with the method and options: `ik.runBenchmark`, what `ikplay bench` runs, in this
 * process (as the Chromium page runs every row in one page): the summary and every solution.
 */
function wasmRun(set, method, options) {
  const run = ik.runBenchmark({ ...set, scene: { ...set.scene, solver: { ...options, method } } });
  return { summary: run.summary, solutions: run.solutions };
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

/**
 * The rows of one set: WebAssembly rows (Node, with their native twin's and Chromium's times), KDL's native rows, the
 * JavaScript peers' rows (Node), methods that do not apply.
 */
function table(rows) {
  const lines = [
    '| set | solver | success % | median µs | mean µs | p95 µs | median iterations | statuses | native median µs | native mean µs | Node wasm / native (mean) | Chromium success % | Chromium median µs | Chromium mean µs | Chromium / native (mean) |',
    '| --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
  ];
  const where = { native: ' (native)', js: ' (JS, Node)' };
  for (const r of rows) {
    if (!r.applies) {
      lines.push(
        `| ${r.set} | ${label(r)}${where[r.runtime] ?? ''} | does not apply: ${r.reason} | | | | | | | | | | | | |`,
      );
      continue;
    }
    const [n, c] = [r.native, r.chromium];
    const ratio = (x) => (n && x ? fixed(x.mean_us / n.mean_us, 2) : '-');
    lines.push(
      `| ${r.set} | ${label(r)}${where[r.runtime] ?? ''} | ${fixed(100 * r.success, 2)} | ` +
        `${fixed(r.median_us)} | ${fixed(r.mean_us)} | ${fixed(r.p95_us)} | ` +
        `${r.runtime === 'wasm' ? r.median_iterations : '-'} | ${statusText(r.statuses)} | ` +
        `${n ? fixed(n.median_us) : '-'} | ${n ? fixed(n.mean_us) : '-'} | ${r.runtime === 'wasm' ? ratio(r) : '-'} | ` +
        `${c ? fixed(100 * c.success, 2) : '-'} | ${c ? fixed(c.median_us) : '-'} | ${c ? fixed(c.mean_us) : '-'} | ${ratio(c)} |`,
    );
  }
  return lines.join('\n');
}

/** Nearest-rank quantile. */
const quantile = (values, q) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.max(0, Math.ceil(q * sorted.length) - 1)];
};

/**
 * The rule `ikplay bench` applies to our poses, for a peer's: within the scene's limits (`slack` radians over them: a
 * peer that keeps its joint values in float32 rounds a limit outward by up to 3e-8) and every goal's effector within
 * the set's tolerances, by the package's forward kinematics.
 */
function reachesGoals(scene, set, pose, goals, slack) {
  const within = scene.joints.every(
    (j, i) => !j.limits || (pose[i] >= j.limits[0] - slack && pose[i] <= j.limits[1] + slack),
  );
  if (!within) return false;
  const index = new Map(scene.effectors.map((e, i) => [e.name, i]));
  const fk = scene.forwardKinematics(pose).effectors;
  return goals.every((g) => {
    const k = 7 * index.get(g.effector);
    if (Math.hypot(...g.position.map((v, axis) => v - fk[k + axis])) > set.tolerance.position) return false;
    if (set.positionOnly || !g.quaternion) return true;
    const dot = g.quaternion.reduce((sum, v, c) => sum + v * fk[k + 3 + c], 0);
    return 2 * Math.acos(Math.min(1, Math.abs(dot))) <= set.tolerance.orientation;
  });
}

/** A JavaScript peer (an entry of PEERS) on one set: its summary row, scored by reachesGoals. */
function peerRow(ik, setName, set, peer) {
  const scene = ik.loadScene(set.scene);
  try {
    const run = peer.run(scene, set);
    const row = { set: setName, solver: peer.name, options: peer.options, runtime: 'js', applies: run.applies };
    row.reason = run.reason;
    if (!run.applies) return row;
    const us = run.solutions.map((s) => s.us);
    const ok = run.solutions.filter((s, t) => reachesGoals(scene, set, s.pose, [set.targets[t]].flat(), 1e-6));
    return {
      ...row,
      n: us.length,
      success: ok.length / us.length,
      median_us: median(us),
      mean_us: us.reduce((a, b) => a + b, 0) / us.length,
      p95_us: quantile(us, 0.95),
      statuses: statusCounts(run.solutions),
    };
  } finally {
    scene.dispose();
  }
}

/** Median and p99 of per-frame times (ms), and how many frames or arm-frames reached their targets. */
function realtimeLine(scene, runtime, way, run, count) {
  return (
    `| ${scene} | ${runtime} | ${way} | ${fixed(median(run.times), 3)} | ${fixed(quantile(run.times, 0.99), 3)} | ` +
    `${fixed(Math.max(...run.times), 3)} | ${run.reached} of ${count} |`
  );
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

/**
 * Median µs per target on each reachable set, default options: lm natively, in WebAssembly under Node and in Chromium,
 * KDL's LMA, the sweeps (ccd, fabrik) under Node, and each peer (median over all its targets, solved or not). For
 * the README.
 */
function speedSummary(rows) {
  const find = (set, solver, runtime) =>
    rows.find((r) => r.set === set && r.solver === solver && r.runtime === runtime && !Object.keys(r.options).length);
  const cell = (r, pick = (x) => x) => {
    if (!r) return '';
    if (!r.applies) return 'n/a';
    return pick(r) ? fixed(pick(r).median_us) : '-';
  };
  const lines = [
    '| set | lm native | lm Node wasm | lm Chromium | KDL LMA | ccd Node wasm | fabrik Node wasm | closed-chain-ik | three CCDIKSolver |',
    '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
  ];
  for (const set of [...new Set(rows.map((r) => r.set))]) {
    const lm = find(set, 'lm', 'wasm');
    lines.push(
      `| ${set} | ${cell(lm, (r) => r.native)} | ${cell(lm)} | ${cell(lm, (r) => r.chromium)} | ` +
        `${cell(find(set, 'KDL LMA', 'native'))} | ${cell(find(set, 'ccd', 'wasm'))} | ${cell(find(set, 'fabrik', 'wasm'))} | ` +
        `${cell(find(set, 'closed-chain-ik', 'js'))} | ${cell(find(set, 'three CCDIKSolver', 'js'))} |`,
    );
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
  const vm = /\bhypervisor\b/.test(field('Flags')) ? 'a virtual machine (the CPU flags say hypervisor), ' : '';
  const os = readFileSync('/etc/os-release', 'utf8').match(/^PRETTY_NAME="?([^"\n]*)/m)?.[1] ?? '?';
  return (
    `${field('Model name')} (${field('Vendor ID')}), ${field('CPU\\(s\\)')} CPUs (lscpu), ${vm}${os}; Node ${process.versions.node}; ` +
    `${browser ? `${browser.version}, headless; ` : ''}${emcc}; ${gxx}, Release build (-O3)`
  );
}

/** The issue's real-time, peer, browser and WebAssembly figures (issue 11's goals), each with what was measured. */
/** The JS face's loop against the in-module one, per runtime and pass (bench/js-face-loop.mjs). */
function jsFaceTable(jsFace) {
  const lines = [
    '| runtime | pass | loop µs per target | in-module µs per target | overhead µs per target |',
    '| --- | ---: | ---: | ---: | ---: |',
  ];
  for (const run of jsFace)
    run.passes.forEach((p, i) => {
      const cells = [p.loop, p.inModule, p.overhead].map((v) => fixed(v, 2));
      lines.push(`| ${run.runtime} | ${i + 1} | ${cells.join(' | ')} |`);
    });
  const phases = (run) => Object.entries(run.phases).map(([k, v]) => `\`${k}\` ${fixed(v, 2)} µs`);
  return [
    lines.join('\n'),
    '',
    // Chromium's timer counts in 5 µs steps: a call timed alone there says 0 or 5, not what it costs.
    ...jsFace
      .filter((run) => run.runtime !== 'Chromium')
      .map((run) => `Each call timed alone in ${run.runtime} (medians): ${phases(run).join(', ')}.`),
  ].join('\n');
}

function jsFaceGoals(jsFace) {
  const lines = [];
  for (const run of jsFace) {
    const overhead = median(run.passes.map((p) => p.overhead));
    lines.push(
      goal(
        overhead <= 3,
        `the JS face in ${run.runtime}: ${fixed(overhead, 2)} µs per target beside the in-module solve (${run.method}, the median of ${run.passes.length} passes) (goal ≤ 3 µs)`,
      ),
    );
  }
  const [node, chromium] = ['Node', 'Chromium'].map((r) => jsFace.find((run) => run.runtime === r));
  if (node && chromium) {
    const ratio = chromium.passes[0].loop / node.passes[0].loop;
    lines.push(
      goal(
        ratio <= 1.2,
        `the JS face's loop, first pass after a ${chromium.warmup}-target warm-up: Chromium ${fixed(chromium.passes[0].loop, 2)} µs per target, ${fixed(ratio, 2)} × Node's ${fixed(node.passes[0].loop, 2)} µs (goal ≤ 1.2 ×)`,
      ),
    );
  }
  return lines;
}

function realtimeGoals(rows, realtime, jsFace) {
  const lines = [];
  const find = (set, solver, runtime = 'wasm') =>
    rows.find((r) => r.set === set && r.solver === solver && r.runtime === runtime && !Object.keys(r.options).length);
  for (const set of [...new Set(rows.map((r) => r.set))]) {
    const [lm, kdl] = [find(set, 'lm'), find(set, 'KDL LMA', 'native')];
    if (lm?.applies && kdl?.applies)
      lines.push(
        goal(
          lm.median_us <= 0.25 * kdl.median_us,
          `${set} lm median ${fixed(lm.median_us)} µs (Node wasm) = ${fixed(lm.median_us / kdl.median_us, 2)} × KDL LMA's ${fixed(kdl.median_us)} µs (native) (goal ≤ 0.25 ×)`,
        ),
      );
  }
  const tree = find('tree4', 'lm');
  if (tree?.applies)
    lines.push(
      goal(
        tree.success >= 0.999 && tree.mean_us <= 100,
        `tree4 lm success ${fixed(100 * tree.success, 2)} %, mean ${fixed(tree.mean_us)} µs (Node wasm) (goal ≥ 99.9 %, ≤ 100 µs)`,
      ),
    );
  for (const set of ['chain40', 'snake40']) {
    const three = find(set, 'three CCDIKSolver', 'js');
    for (const [method, bar] of [
      ['fabrik', 0.995],
      ['ccd', 0.99],
    ]) {
      const r = find(set, method);
      if (!r?.applies) continue;
      lines.push(
        goal(r.success >= bar, `${set} ${method} success ${fixed(100 * r.success, 2)} % (goal ≥ ${100 * bar} %)`),
      );
      if (three?.applies)
        lines.push(
          goal(
            three.median_us >= 20 * r.median_us,
            `${set} ${method} median ${fixed(r.median_us)} µs (Node wasm) is ${fixed(three.median_us / r.median_us, 1)} × faster than three's CCDIKSolver's ${fixed(three.median_us)} µs (goal ≥ 20 ×)`,
          ),
        );
    }
  }
  const hundred = realtime.find((r) => r.scene === 'hundred' && r.runtime === 'Chromium' && r.method === 'lm');
  if (hundred)
    lines.push(
      goal(
        median(hundred.run.times) <= 0.5 && quantile(hundred.run.times, 0.99) <= 2,
        `hundred (lm, to 1e-4) in Chromium: median ${fixed(median(hundred.run.times), 3)} ms, p99 ${fixed(quantile(hundred.run.times, 0.99), 3)} ms per frame (goal ≤ 0.5 ms, ≤ 2 ms)`,
      ),
    );
  const [one, two] = [1, 2].map((w) =>
    realtime.find((r) => r.scene === 'crowd' && r.runtime === 'Chromium' && r.workers === w && !r.tuned),
  );
  if (one)
    lines.push(
      goal(
        median(one.run.times) <= 8,
        `crowd on one thread in Chromium: median ${fixed(median(one.run.times), 2)} ms per frame for ${one.run.arms} arms, ${one.run.way} (goal ≤ 8 ms)`,
      ),
    );
  if (one && two)
    lines.push(
      goal(
        median(one.run.times) / median(two.run.times) >= 1.8,
        `crowd with 2 workers in Chromium: median ${fixed(median(two.run.times), 2)} ms per frame, ${fixed(median(one.run.times) / median(two.run.times), 2)} × one thread's throughput (goal ≥ 1.8 ×)`,
      ),
    );
  lines.push(...jsFaceGoals(jsFace));
  // WebAssembly against native, per set: the largest ratio of means over the methods with default options.
  for (const runtime of ['wasm', 'chromium']) {
    for (const set of [...new Set(rows.map((r) => r.set))]) {
      const ratios = rows
        .filter((r) => r.set === set && r.runtime === 'wasm' && r.applies && r.native && !Object.keys(r.options).length)
        .map((r) => [(runtime === 'wasm' ? r : r.chromium)?.mean_us / r.native.mean_us, r.solver])
        .filter(([q]) => Number.isFinite(q));
      if (!ratios.length) continue;
      const [worst, solver] = ratios.reduce((a, b) => (b[0] > a[0] ? b : a));
      lines.push(
        goal(
          worst <= 1.3,
          `${set}: ${runtime === 'wasm' ? 'Node' : 'Chromium'} WebAssembly at most ${fixed(worst, 2)} × native (mean, ${solver}) (goal ≤ 1.3 ×)`,
        ),
      );
    }
  }
  return lines.join('\n');
}

const started = Date.now();
// The machine may be shared: the load when the run began goes into the report beside the times.
const loadAtStart = loadavg().map((v) => v.toFixed(2));
let options;
try {
  options = parseArgs(process.argv.slice(2));
} catch (error) {
  console.error(`bench/run.mjs: ${error.message}`);
  process.exit(2);
}
/** A JSON file of the run, read strictly (strict-json.mjs); a refused one ends the run in one line, exit status 2. */
function readJson(path, name) {
  try {
    return readStrictJson(path, name);
  } catch (error) {
    console.error(`bench/run.mjs: ${error.message}`);
    process.exit(2);
  }
}
const ik = await entry.loadIkplay();
// A run's files (sets, inputs and solutions) under build/bench/n<N>/: a smaller run (the smoke test) beside a full one
// does not overwrite its sets.
const workDir = at(`build/bench/n${options.n}`);
const setsPath = `build/bench/n${options.n}/sets`;
const setsDir = at(setsPath);
const methods = ik.solverMethods.map((m) => m.name).filter((m) => !options.methods || options.methods.includes(m));
if (!methods.length)
  throw new Error(`--methods: none of ${options.methods} (methods: ${ik.solverMethods.map((m) => m.name)})`);
const jacobianMethods = new Set(ik.solverMethods.filter((m) => m.supports.jacobian).map((m) => m.name));
const tuned = readJson(at('bench/solver_options.json'), 'bench/solver_options.json');
const realtimeSpec = readJson(at('bench/robots/realtime.json'), 'bench/robots/realtime.json');
const robot = (file) => readFileSync(at(`bench/robots/${file}`), 'utf8');
// The real-time scenes' methods: the spec's, and the two sweeps issue 11 asks to be real-time.
const HUNDRED_METHODS = [realtimeSpec.hundred.solver.method, 'fabrik', 'ccd'].filter((m) => methods.includes(m));
// A smaller crowd (--arms) for a quick run; the report says how many.
if (options.arms) realtimeSpec.crowd.arms = options.arms;

mkdirSync(setsDir, { recursive: true });
console.error(`writing target sets (${options.n} targets each) to ${setsDir}`);
native(['--n', String(options.n), '--write-sets', setsDir]);
const index = readJson(`${setsDir}/index.json`, `${setsPath}/index.json`);
const sets = index.filter((s) => !options.sets || options.sets.includes(s.name));
if (!sets.length) throw new Error(`--sets: none of ${options.sets} (sets: ${index.map((s) => s.name)})`);

// The JS face's loop first, on a module that has run nothing else (as in Chromium below): its first pass is what a
// page's first solves after a 200-target warm-up cost. On UR5's set (written whatever --sets says) when lm is run.
const JS_FACE_SET = 'ur5';
const jsFace = [];
if (index.some((s) => s.name === JS_FACE_SET) && methods.includes('lm')) {
  console.error(`JS face, Node: ${JS_FACE_SET} lm`);
  const set = readJson(`${setsDir}/${JS_FACE_SET}.json`, `${setsPath}/${JS_FACE_SET}.json`);
  jsFace.push({ runtime: 'Node', ...jsFaceLoop(ik, set) });
}

console.error(`native: ${methods.join(', ')} (defaults, then tuned: ${Object.keys(tuned)}) and KDL`);
const nativeJson = `${workDir}/native.json`;
native([
  ...['--n', String(options.n), '--sets', sets.map((s) => s.name).join(','), '--solvers', methods.join(',')],
  ...['--tuned', '--json', nativeJson],
]);
const nativeRows = readJson(nativeJson, `build/bench/n${options.n}/native.json`);

const rows = [];
const setJson = new Map();
for (const spec of sets) {
  const set = readJson(`${setsDir}/${spec.name}.json`, `${setsPath}/${spec.name}.json`);
  setJson.set(spec.name, set);
  for (const n of nativeRows.filter((r) => r.set === spec.name)) {
    if (n.solver.startsWith('KDL') || !n.applies) {
      rows.push({ ...n, runtime: 'native' });
      continue;
    }
    console.error(`wasm: ${spec.name} ${label(n)}`);
    const { summary, solutions } = wasmRun(set, n.solver, n.options);
    const row = { ...summary, set: spec.name, options: n.options, applies: true, runtime: 'wasm', native: n };
    row.statuses = statusCounts(solutions);
    if (!spec.reachable) row.distances = finalDistances(ik, set, solutions);
    rows.push(row);
  }
  if (spec.reachable) {
    for (const peer of PEERS) {
      console.error(`JS peer: ${spec.name} ${label({ solver: peer.name, options: peer.options })}`);
      rows.push(peerRow(ik, spec.name, set, peer));
    }
  }
}

const realtime = [];
const frames = (scene) => options.frames ?? realtimeSpec[scene].frames;
const hundredSpec = (method) => ({ ...realtimeSpec.hundred, solver: { ...realtimeSpec.hundred.solver, method } });
for (const method of HUNDRED_METHODS) {
  console.error(`real time, Node: hundred ${method}`);
  const run = runHundred(ik, hundredSpec(method), robot(realtimeSpec.hundred.scene), frames('hundred'));
  realtime.push({ scene: 'hundred', runtime: 'Node', method, run });
}
// The crowd with lm's defaults, then (a second, labelled row) with the spec's tuned options.
const crowdRuns = [
  { spec: realtimeSpec.crowd, tuned: null },
  ...(realtimeSpec.crowd.tuned
    ? [
        {
          spec: { ...realtimeSpec.crowd, solver: { ...realtimeSpec.crowd.solver, ...realtimeSpec.crowd.tuned } },
          tuned: realtimeSpec.crowd.tuned,
        },
      ]
    : []),
];
for (const { spec, tuned: crowdTuned } of crowdRuns) {
  const label = crowdTuned ? ` (tuned: ${optionsText(crowdTuned)})` : '';
  console.error(`real time, Node: crowd on one thread${label}`);
  realtime.push({
    scene: 'crowd',
    runtime: 'Node',
    workers: 1,
    tuned: crowdTuned,
    run: runCrowd(ik, spec, robot(spec.scene), { frames: frames('crowd') }),
  });
  // With the package's worker pool (worker_threads), where it has one.
  if (entry.createSolvePool) {
    console.error(`real time, Node: crowd in 2 workers${label}`);
    const pool = entry.createSolvePool({ workers: 2 });
    try {
      const run = await runCrowdInPool(ik, pool, spec, robot(spec.scene), { frames: frames('crowd') });
      realtime.push({ scene: 'crowd', runtime: 'Node', workers: 2, tuned: crowdTuned, run });
    } finally {
      pool.terminate();
    }
  }
}

let browser = null;
if (options.browser) {
  const { openBenchPage, chromiumVersion } = await import('./chromium.mjs');
  const page = await openBenchPage();
  browser = { version: chromiumVersion() };
  try {
    if (jsFace.length) {
      console.error(`JS face, Chromium: ${JS_FACE_SET} lm`);
      jsFace.push({ runtime: 'Chromium', ...(await page.call('jsFace', `../../${setsPath}/${JS_FACE_SET}.json`)) });
    }
    // The page's module tiers up while it runs: one set solved first, not timed, so no row pays for compilation.
    await page.call('runSet', `../../${setsPath}/${sets[0].name}.json`, 'lm', {});
    for (const row of rows.filter((r) => r.runtime === 'wasm')) {
      console.error(`Chromium: ${row.set} ${label(row)}`);
      const { summary } = await page.call('runSet', `../../${setsPath}/${row.set}.json`, row.solver, row.options);
      row.chromium = summary;
    }
    for (const method of HUNDRED_METHODS) {
      console.error(`real time, Chromium: hundred ${method}`);
      const run = await page.call('hundred', frames('hundred'), method);
      realtime.push({ scene: 'hundred', runtime: 'Chromium', method, run });
    }
    for (const { tuned: crowdTuned } of crowdRuns) {
      for (const workers of [1, 2]) {
        const label = `${workers === 1 ? 'one thread' : `${workers} workers`}${crowdTuned ? ` (tuned: ${optionsText(crowdTuned)})` : ''}`;
        console.error(`real time, Chromium: crowd, ${label}`);
        const arms = realtimeSpec.crowd.arms;
        const run = await page.call('crowd', frames('crowd'), workers === 1 ? 0 : workers, arms, crowdTuned ?? {});
        realtime.push({ scene: 'crowd', runtime: 'Chromium', workers, tuned: crowdTuned, run });
      }
    }
    const errors = page.errors();
    if (errors.length) throw new Error(`the bench page reported errors: ${errors.join('; ')}`);
  } finally {
    await page.close();
  }
}

const reachable = rows.filter((r) => index.find((s) => s.name === r.set).reachable);
const beyond = rows.filter((r) => !index.find((s) => s.name === r.set).reachable);
const ratios = beyond.length ? distanceRatios(beyond, jacobianMethods) : null;
const realtimeRows = realtime.map((r) =>
  r.scene === 'hundred'
    ? realtimeLine('hundred', r.runtime, `${r.method}, 1 thread`, r.run, `${r.run.frames} frames`)
    : realtimeLine(
        'crowd',
        r.runtime,
        `lm${r.tuned ? ` tuned (${optionsText(r.tuned)})` : ''}, ${r.workers === 1 ? '1 thread' : `${r.workers} workers`}: ${r.run.way}`,
        r.run,
        `${r.run.solves} arm-frames`,
      ),
);
const minutes = (Date.now() - started) / 60000;
const date = new Date().toISOString().slice(0, 10);
const { hundred, crowd } = realtimeSpec;
const report = `# Benchmark, ${date}

Machine: ${machine()}; load average at the start ${loadAtStart.join(', ')} (1, 5, 15 min).
Produced by \`npm run bench\` (bench/run.mjs, ${options.n} targets per set, ${fixed(minutes)} minutes). Every method
of the core's table (\`ik.solverMethods\`) with its default options (\`defaultSolverOptions\`, what a scene without a
\`solver\` section gets); the set fixes only the tolerances (1e-5 m and 1e-5 rad) and the time budget (5 ms per target).
Rows labelled "tuned" run the options printed beside them (bench/solver_options.json) and are not the figures of
record. ikplay rows are WebAssembly under Node (\`ik.runBenchmark\`, what \`ikplay bench\` runs, in one process,
timed inside the module per target), with the same method built natively with g++ and the same WebAssembly module in headless Chromium
(bench/browser/, the package's browser entry, \`ik.runBenchmark\` on the same set, one page for every row after one
untimed set) on the same targets in the same run. KDL (ChainIkSolverPos_LMA and ChainIkSolverPos_NR_JL on the arms'
full poses; on the position-only serial chains its LMA with the orientation rows weighted 0) is native. The
JavaScript peers run under Node (bench/peers.mjs) on the chain built from the scene as the package reads it, from the
same seed, with the same 5 ms budget: closed-chain-ik's Solver with its defaults but its convergence thresholds set to
the set's tolerances, its \`solve()\` (5 iterations) called again until it converges or the budget is spent; three.js's
CCDIKSolver (single effector, position only) with one \`iteration\` per \`update()\`, called again until three.js puts
the effector within tolerance or the budget is spent. Success: the returned pose is inside the limits and forward
kinematics (the package's, for every solver and peer) puts every effector within tolerance; a peer's float32 joint
values may exceed a limit by 1e-6 rad. "statuses" counts how each solve ended; KDL's codes only say converged or not
(shown as max-iterations); a peer's are converged (by its own test) or timeout. A method the table says cannot take a
set's goals (orientation, several effectors), or that the core refuses (analytic2 off a two-link arm), is listed as
not applying.

Sets (bench/robots/README.md): UR5, PUMA 560, iiwa 14: full-pose targets by forward kinematics of poses uniform within
the published limits, from the mid-limit pose. chain40 and snake40 (40 joints each) and tree4 (4 effectors solved
together): position targets, from the mid-limit pose. threelink: the lecture's three-link planar arm (unit links, base
±3.14, the others continuous), position targets by forward kinematics of random poses, from the straight pose. The
"-far" sets: position targets at 1.2 to 3 times the chain's reach bound from its first moving joint (in the plane for
threelink), which no pose reaches.

## Summary

Default options; success on the reachable sets (WebAssembly under Node; KDL native; the peers in JavaScript under
Node), and on the unreachable sets the largest ratio of a method's final distance to the best any method reached on the
same target (1 is the best; n/a: the method does not take the set).

${summary(
  reachable,
  beyond.filter((r) => r.distances || r.applies === false),
)}

Median µs per target, default options (the peers with theirs, as above; their medians include unsolved targets,
which run to the budget):

${speedSummary(reachable)}

## Real-time scenes

bench/robots/realtime.json, bench/realtime/. \`hundred\`: ${hundred.about}; ${frames('hundred')} frames at ${hundred.fps}
frames per second of target motion, position tolerance ${hundred.solver.positionTolerance}, the method's defaults
otherwise. \`crowd\`: ${crowd.about}; ${frames('crowd')} frames, tolerances ${crowd.solver.positionTolerance} m and
${crowd.solver.orientationTolerance} rad, lm's defaults otherwise${crowd.tuned ? ` (rows labelled tuned: ${optionsText(crowd.tuned)}, ${crowd.tunedAbout})` : ''}. Each target is the forward kinematics of a hidden
pose moving smoothly inside the limits (bench/realtime/motion.mjs), so every target is reachable. Timed per frame: the
solve alone (hundred: \`setTargets\` + \`solve\`; crowd: every arm's \`setTargets\` + \`reset\` to its last pose +
\`solve\`, or one \`scene.solveMany\` where the package has it), not making the targets; with workers, from posting the
frame's targets to the last worker's reply (the package's pool: after one untimed batch that loads the workers' modules
and scene; each worker keeps its arms' last poses, \`fromLast\`). "reached": frames (arm-frames) whose returned pose puts every effector
within tolerance by forward kinematics.

| scene | runtime | solver | median ms per frame | p99 ms | max ms | reached |
| --- | --- | --- | ---: | ---: | ---: | --- |
${realtimeRows.join('\n')}

${
  jsFace.length
    ? `## The JS face

bench/js-face-loop.mjs: the loop a user writes through the package, \`setTargets\` + \`reset()\` + \`solve()\` per target
(${JS_FACE_SET}, lm's defaults, from the set's seed), after a ${jsFace[0].warmup}-target warm-up on a module that had run
nothing else; each pass alternates with the in-module loop (\`runBenchmark\`, timed inside the module: \`reset\` +
\`solve\`, its \`setGoals\` untimed) on the same targets, in chunks of ${jsFace[0].chunk} targets. Per target, the mean
of the middle half of the targets' times (robust to the few targets lm restarts on and to preemption; it averages
Chromium's 5 µs timer steps out); overhead: the same mean of the loop's time minus the in-module time, target by
target.

${jsFaceTable(jsFace)}

`
    : ''
}## Issue 11's goals

${realtimeGoals(rows, realtime, jsFace)}

## Reachable targets

${table(reachable)}

The issue's figures (WebAssembly, default options):
${successGoals(reachable.filter((r) => r.runtime !== 'js'))}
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
