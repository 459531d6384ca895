#!/usr/bin/env node
// The `ikplay` command line: batch forward kinematics and IK over scene files, on the WebAssembly build.
import { readFileSync, writeFileSync } from 'node:fs';
import { setFlagsFromString } from 'node:v8';
import { loadIkplay } from './node.mjs';

const USAGE = `usage: ikplay fk SCENE.json [--pose v1,v2,...]
       ikplay solve SCENE.json [--solver NAME] [--trace]
       ikplay bench SET.json [--solver NAME] [--out SOLUTIONS.json]`;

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
  const [command, ...rest] = argv;
  if (command === undefined || command === '--help' || command === '-h') {
    process.stdout.write(`${USAGE}\n`);
    return command === undefined ? 2 : 0;
  }
  if (!(command in commands)) throw new UsageError(`unknown command "${command}"\n${USAGE}`);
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
