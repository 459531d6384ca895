#!/usr/bin/env node
// The `ikplay` command line: batch forward kinematics and IK over scene files, on the WebAssembly build.
import { readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { setFlagsFromString } from 'node:v8';
import { loadIkplay, sceneFromURDF } from './node.mjs';
import { parseStrictJson } from './strict-json.mjs';

// Each command's synopsis and what it does; --help adds the method table for the commands that take --solver.
const SYNOPSES = {
  fk: {
    usage: 'ikplay fk SCENE.json|ROBOT.urdf [--pose v1,v2,...]',
    does: "prints the world frames of every link and effector at the pose (default: the joints' values)",
  },
  solve: {
    usage: 'ikplay solve SCENE.json|ROBOT.urdf [--target EFFECTOR:x,y,z[,qx,qy,qz,qw]]... [--solver NAME] [--trace]',
    does:
      "solves the scene's targets (or the --target ones) from its default pose; prints status, reason, iterations, " +
      'pose, effectors, trace. A scene may be a .urdf, or {"urdf": "ROBOT.urdf", "effectors", "targets", "solver"}',
    solvers: true,
  },
  bench: {
    usage: 'ikplay bench SET.json [--solver NAME] [--out SOLUTIONS.json]',
    does:
      "solves every target of the set from its seed (default solver lm); prints one summary line. The set's scene " +
      'may name a URDF: "ROBOT.urdf" or {"urdf": "ROBOT.urdf", "effectors": [...]}',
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
      flags[key] = spec[key] === 'list' ? [...(flags[key] ?? []), value] : value;
    }
  }
  return { positional, flags };
}

// The most one input file may hold: the core's limit on one document (cpp/ikplay/limits.hpp, kMaxDocumentBytes).
const MAX_FILE_BYTES = 32 * 1024 * 1024;

/** A regular file's text, refusing what could block or never end (a FIFO, /dev/zero) and files past the limit. */
function readText(path, field) {
  try {
    const stat = statSync(path);
    if (!stat.isFile()) throw new UsageError(`${field}: ${path} is not a regular file`);
    if (stat.size > MAX_FILE_BYTES) {
      throw new UsageError(`${field}: ${path} is ${stat.size} bytes, more than the ${MAX_FILE_BYTES >> 20} MiB limit`);
    }
    return readFileSync(path, 'utf8');
  } catch (e) {
    if (e instanceof UsageError) throw e;
    throw new UsageError(`${field}: cannot read ${path}: ${e.code === 'ENOENT' ? 'no such file' : e.message}`);
  }
}

const DECIMAL = /^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*$/;

function parseNumberList(text, field) {
  if (text.trim() === '') return [];
  return text.split(',').map((part, i) => {
    const v = Number(part);
    // Decimal numbers only: Number() would also read "0x10" and "0b11" as 16 and 3.
    if (!DECIMAL.test(part) || !Number.isFinite(v))
      throw new UsageError(`${field}[${i}]: ${JSON.stringify(part.slice(0, 40))} is not a finite decimal number`);
    return v;
  });
}

/** JSON looked at in JS before the core reads it; a repeated key is refused as the core's reader refuses it. */
function parseJson(text, field) {
  try {
    return parseStrictJson(text, field);
  } catch (e) {
    throw new UsageError(e.message);
  }
}

function isObject(v) {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

/** `EFFECTOR:x,y,z[,qx,qy,qz,qw]` as a target (the effector's name may hold colons: the last one separates). */
function parseTarget(text, i) {
  const field = `--target[${i}]`;
  const colon = text.lastIndexOf(':');
  if (colon <= 0) throw new UsageError(`${field}: must be EFFECTOR:x,y,z[,qx,qy,qz,qw], got "${text}"`);
  const v = parseNumberList(text.slice(colon + 1), field);
  if (v.length !== 3 && v.length !== 7) {
    throw new UsageError(`${field}: needs 3 numbers (x,y,z) or 7 (x,y,z,qx,qy,qz,qw), got ${v.length}`);
  }
  return { effector: text.slice(0, colon), position: v.slice(0, 3), ...(v.length === 7 && { quaternion: v.slice(3) }) };
}

const URDF_WRAPPER = ['urdf', 'effectors', 'targets', 'solver'];

/** A scene from a URDF: `source` is a .urdf path or a wrapper { urdf, effectors, targets, solver }, paths from `dir`. */
function urdfScene(source, dir, field) {
  const wrapper = typeof source === 'string' ? { urdf: source } : source;
  const unknown = Object.keys(wrapper).find((key) => !URDF_WRAPPER.includes(key));
  if (unknown) throw new UsageError(`${field}.${unknown}: unknown key (allowed: ${URDF_WRAPPER.join(', ')})`);
  if (typeof wrapper.urdf !== 'string') throw new UsageError(`${field}.urdf: must be the path of a .urdf file`);
  const path = resolve(dir, wrapper.urdf);
  const { scene } = sceneFromURDF(readText(path, `${field}.urdf`), { effectors: wrapper.effectors });
  if (wrapper.targets !== undefined) scene.targets = wrapper.targets;
  if (wrapper.solver !== undefined) scene.solver = wrapper.solver;
  return scene;
}

/** What `ik.loadScene` takes for a scene argument: the file's text, or the scene of the URDF it is or names. */
function readScene(path) {
  const text = readText(path, 'scene');
  if (/\.urdf$/i.test(path)) return sceneFromURDF(text).scene;
  let json;
  try {
    json = JSON.parse(text);
  } catch {
    return text; // the core names the JSON error with its line and column
  }
  return isObject(json) && 'urdf' in json ? urdfScene(json, dirname(path), 'scene') : text;
}

/**
 * `solve`'s line: `out`'s fields, then the trace, then analytic2's solutions, as one JSON object. The trace goes out
 * in slices, so its text is never one string (the core bounds its length: cpp/ikplay/limits.hpp, kMaxTraceValues).
 */
function writeSolveOutput(out, trace, solutions) {
  const SLICE = 1000;
  process.stdout.write(`${JSON.stringify(out).slice(0, -1)},"trace":[`);
  for (let i = 0; i < trace.length; i += SLICE) {
    const slice = trace
      .slice(i, i + SLICE)
      .map((t) => ({ iteration: t.iteration, error: t.error, stepNorm: t.stepNorm }));
    process.stdout.write((i > 0 ? ',' : '') + JSON.stringify(slice).slice(1, -1));
  }
  process.stdout.write(`]${solutions ? `,"solutions":${JSON.stringify(solutions)}` : ''}}\n`);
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
    const scene = ik.loadScene(readScene(path));
    try {
      const pose = flags.pose === undefined ? scene.defaultPose() : parseNumberList(flags.pose, '--pose');
      return scene.frames(pose);
    } finally {
      scene.dispose();
    }
  },

  async solve(argv) {
    const { positional, flags } = parseArgs(argv, { solver: 'string', trace: 'boolean', target: 'list' });
    const path = oneScene(positional, 'solve');
    const targets = flags.target?.map(parseTarget);
    const ik = await loadIkplay();
    const scene = ik.loadScene(readScene(path));
    let solver;
    try {
      const options = { recordTrace: Boolean(flags.trace) };
      if (flags.solver !== undefined) options.method = flags.solver;
      if (targets) options.targets = targets;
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
      };
      const solutions = solver.method === 'analytic2' ? result.solutions.map((p) => Array.from(p)) : undefined;
      writeSolveOutput(out, solver.trace(), solutions);
      return undefined;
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
    // A set's scene may be a URDF: its path, or a wrapper naming it (paths from the set's folder).
    if (typeof set.scene === 'string' || (isObject(set.scene) && 'urdf' in set.scene)) {
      set.scene = urdfScene(set.scene, dirname(positional[0]), 'scene');
    }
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
  if (result !== undefined) process.stdout.write(`${JSON.stringify(result)}\n`);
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
