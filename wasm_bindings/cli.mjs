#!/usr/bin/env node
// The `ikplay` command line: batch forward kinematics and IK over scene files, on the WebAssembly build.
import { readFileSync, writeFileSync } from 'node:fs';
import { setFlagsFromString } from 'node:v8';
import { loadIkplay } from './node.mjs';

// Each command's synopsis and what it does; --help adds the method table for the commands that take --solver.
const SYNOPSES = {
  fk: {
    usage: 'ikplay fk SCENE.json [--pose v1,v2,...]',
    does: "prints the world frames of every link and effector at the pose (default: the joints' values)",
  },
  solve: {
    usage: 'ikplay solve SCENE.json [--solver NAME] [--trace]',
    does: "solves the scene's targets from its default pose; prints status, reason, iterations, pose, effectors, trace",
    solvers: true,
  },
  bench: {
    usage: 'ikplay bench SET.json [--solver NAME] [--out SOLUTIONS.json]',
    does: 'solves every target of the set from its seed (default solver lm); prints one summary line',
    solvers: true,
  },
};
const usage = (lines) => `usage: ${lines.join('\n       ')}`;
const USAGE = usage(Object.values(SYNOPSES).map((c) => c.usage));
const WIDTH = 100;

function version() {
  return JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')).version;
}

/** `lead` then `items` two spaces apart, wrapped at WIDTH with every further line indented to the lead's width. */
function wrap(lead, items) {
  const lines = [lead];
  for (const item of items) {
    const last = lines.length - 1;
    const empty = lines[last].length === lead.length;
    if (!empty && lines[last].length + 2 + item.length > WIDTH) lines.push(' '.repeat(lead.length) + item);
    else lines[last] += (empty ? '' : '  ') + item;
  }
  return lines.join('\n');
}

/** `name=value` for each [name, value], strings as they are and other values as JSON. */
const assignments = (pairs) =>
  pairs.map(([name, value]) => `${name}=${typeof value === 'string' ? value : JSON.stringify(value)}`);

/**
 * The methods of the core's table with their labels and the parameters each reads, with defaults: the parameters
 * every method reads once (with the plain defaults), then per method its own and those whose default is its own.
 */
function solversHelp(ik) {
  const methods = ik.solverMethods;
  const common = methods[0].parameters
    .map((p) => p.name)
    .filter((name) => methods.every((m) => m.parameters.some((p) => p.name === name)));
  const plain = ik.solverDefaults;
  const every = 'every method:';
  const lead = (name) => `  ${name}`.padEnd(Math.max(every.length, ...methods.map((m) => m.name.length)) + 4);
  const parts = [
    'solvers (--solver NAME or the scene\'s solver.method; parameters go in the scene\'s "solver" section),',
    'with the parameters each reads and their defaults:',
    wrap(lead(every), assignments(common.map((name) => [name, plain[name]]))),
  ];
  for (const method of methods) {
    const own = method.parameters.filter(
      (p) => !common.includes(p.name) || JSON.stringify(p.default) !== JSON.stringify(plain[p.name]),
    );
    parts.push(lead(method.name) + method.label);
    if (own.length) parts.push(wrap(lead(''), assignments(own.map((p) => [p.name, p.default]))));
  }
  return parts.join('\n');
}

/** `ikplay --help` (every command) or `ikplay COMMAND --help`. */
async function help(command) {
  const chosen = command ? [SYNOPSES[command]] : Object.values(SYNOPSES);
  const lines = [
    usage([...chosen.map((c) => c.usage), ...(command ? [] : ['ikplay --version', 'ikplay [COMMAND] --help'])]),
    '',
    ...chosen.map((c) => `${c.usage.split(' ')[1].padEnd(6)} ${c.does}`),
    'Bad input: one line on stderr naming the field, exit status 2.',
  ];
  if (chosen.some((c) => c.solvers)) lines.push('', solversHelp(await loadIkplay()));
  return `${lines.join('\n')}\n`;
}

class UsageError extends Error {}

function parseArgs(argv, spec) {
  const positional = [];
  const flags = {};
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (!arg.startsWith('--')) {
      positional.push(arg);
      continue;
    }
    const [key, inline] = arg.slice(2).split(/=(.*)/s, 2);
    if (!(key in spec)) throw new UsageError(`unknown option --${key}`);
    if (spec[key] === 'boolean') flags[key] = true;
    else {
      const value = inline ?? argv[++i];
      if (value === undefined) throw new UsageError(`--${key}: needs a value`);
      flags[key] = value;
    }
  }
  return { positional, flags };
}

function readText(path, field) {
  try {
    return readFileSync(path, 'utf8');
  } catch (e) {
    throw new UsageError(`${field}: cannot read ${path}: ${e.code === 'ENOENT' ? 'no such file' : e.message}`);
  }
}

function parseNumberList(text, field) {
  if (text.trim() === '') return [];
  return text.split(',').map((part, i) => {
    const v = Number(part);
    if (part.trim() === '' || !Number.isFinite(v))
      throw new UsageError(`${field}[${i}]: "${part}" is not a finite number`);
    return v;
  });
}

function parseJson(text, field) {
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new UsageError(`${field}: invalid JSON: ${e.message}`);
  }
}

function isObject(v) {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

function oneScene(positional, command) {
  if (positional.length !== 1) throw new UsageError(`${command}: expected one SCENE.json, got ${positional.length}`);
  return positional[0];
}

const commands = {
  async fk(argv) {
    const { positional, flags } = parseArgs(argv, { pose: 'string' });
    const path = oneScene(positional, 'fk');
    const ik = await loadIkplay();
    const scene = ik.loadScene(readText(path, 'scene'));
    try {
      const pose = flags.pose === undefined ? scene.defaultPose() : parseNumberList(flags.pose, '--pose');
      return scene.frames(pose);
    } finally {
      scene.dispose();
    }
  },

  async solve(argv) {
    const { positional, flags } = parseArgs(argv, { solver: 'string', trace: 'boolean' });
    const path = oneScene(positional, 'solve');
    const ik = await loadIkplay();
    const scene = ik.loadScene(readText(path, 'scene'));
    let solver;
    try {
      const options = { recordTrace: Boolean(flags.trace) };
      if (flags.solver !== undefined) options.method = flags.solver;
      solver = scene.createSolver(options);
      const result = solver.solve();
      const errors = new Map(result.errors.map((e) => [e.effector, e]));
      const out = {
        status: result.status,
        reason: result.reason,
        iterations: result.iterations,
        pose: Array.from(result.pose),
        effectors: scene.frames(result.pose).effectors.map((frame) => {
          const e = errors.get(frame.name);
          return { ...frame, error: { position: e?.position ?? 0, orientation: e?.orientation ?? 0 } };
        }),
        trace: solver.trace().map((t) => ({ iteration: t.iteration, error: t.error, stepNorm: t.stepNorm })),
      };
      if (solver.method === 'analytic2') out.solutions = result.solutions.map((p) => Array.from(p));
      return out;
    } finally {
      solver?.dispose();
      scene.dispose();
    }
  },

  async bench(argv) {
    const { positional, flags } = parseArgs(argv, { solver: 'string', out: 'string' });
    if (positional.length !== 1) throw new UsageError(`bench: expected one SET.json, got ${positional.length}`);
    const set = parseJson(readText(positional[0], 'set'), 'set');
    if (!isObject(set)) throw new UsageError('set: must be a JSON object');
    if (!isObject(set.scene)) throw new UsageError('scene: must be an object');
    const section = isObject(set.scene.solver) ? set.scene.solver : {};
    const method = flags.solver ?? section.method ?? 'lm';
    const ik = await loadIkplay();
    const { summary, solutions } = ik.runBenchmark({ ...set, scene: { ...set.scene, solver: { ...section, method } } });
    if (flags.out !== undefined) {
      try {
        writeFileSync(flags.out, `${JSON.stringify({ solutions })}\n`);
      } catch (e) {
        throw new UsageError(`--out: cannot write ${flags.out}: ${e.message}`);
      }
    }
    return summary;
  },
};

async function main(argv) {
  // Batch work: compile the module with V8's optimising compiler up front instead of tiering up while solving,
  // which otherwise puts compile pauses into the first solves' times.
  setFlagsFromString('--no-liftoff');
  setFlagsFromString('--no-wasm-lazy-compilation');
  const [command, ...rest] = argv;
  if (command === undefined) {
    process.stdout.write(`${USAGE}\n`);
    return 2;
  }
  const asksHelp = (arg) => arg === '--help' || arg === '-h';
  if (asksHelp(command)) {
    process.stdout.write(await help());
    return 0;
  }
  if (command === '--version') {
    process.stdout.write(`${version()}\n`);
    return 0;
  }
  if (!(command in commands)) throw new UsageError(`unknown command "${command}"\n${USAGE}`);
  if (rest.some(asksHelp)) {
    process.stdout.write(await help(command));
    return 0;
  }
  const result = await commands[command](rest);
  process.stdout.write(`${JSON.stringify(result)}\n`);
  return 0;
}

main(process.argv.slice(2)).then(
  (code) => {
    process.exitCode = code;
  },
  (error) => {
    // Bad input of any kind: one line on stderr naming the problem, exit status 2.
    process.stderr.write(`ikplay: ${String(error.message).split('\n')[0]}\n`);
    process.exitCode = 2;
  },
);
