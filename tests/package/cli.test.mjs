// The `ikplay` command line: exact output shapes, full-precision numbers, and bad input as exit 2 with one line.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { loadIkplay } from 'ikplay';
import { badScenes, robot, robotScene, twoLink } from './fixtures.mjs';

const cli = fileURLToPath(new URL('../../wasm_bindings/cli.mjs', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'ikplay-cli-'));
let files = 0;

function file(content) {
  const path = join(dir, `scene${files++}.json`);
  writeFileSync(path, typeof content === 'string' ? content : JSON.stringify(content));
  return path;
}

function ikplay(...args) {
  const r = spawnSync(process.execPath, [cli, ...args], { encoding: 'utf8' });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function expectBadInput(result, pattern) {
  assert.equal(result.code, 2, `exit status (stderr: ${result.stderr})`);
  assert.equal(result.stdout, '');
  const lines = result.stderr.split('\n').filter(Boolean);
  assert.equal(lines.length, 1, `one line on stderr: ${result.stderr}`);
  assert.match(lines[0], pattern);
}

test('fk prints links and effectors with positions and quaternions in world coordinates', () => {
  const r = ikplay('fk', file(twoLink()));
  assert.equal(r.code, 0, r.stderr);
  const out = JSON.parse(r.stdout);
  assert.deepEqual(Object.keys(out), ['links', 'effectors']);
  assert.deepEqual(
    out.links.map((l) => l.name),
    ['upper', 'fore'],
  );
  for (const frame of [...out.links, ...out.effectors])
    assert.deepEqual(Object.keys(frame), ['name', 'position', 'quaternion']);
  const hand = out.effectors[0];
  assert.equal(hand.name, 'hand');
  assert.ok(Math.abs(hand.position[0] - (Math.cos(0.3) + 0.7 * Math.cos(0.3))) < 1e-15);
});

test('fk --pose overrides the joint values, and printed numbers round-trip at full precision', () => {
  const r = ikplay('fk', file(twoLink()), '--pose', '0.1,0.2');
  const hand = JSON.parse(r.stdout).effectors[0].position;
  const expected = Math.cos(0.1) + 0.7 * Math.cos(0.1 + 0.2);
  assert.ok(Math.abs(hand[0] - expected) < 1e-15);
  assert.match(r.stdout, /\d\.\d{15,}/, 'numbers are printed with all their digits');
});

test('fk of a dh scene reports the effector "tool" at the published PUMA 560 position', () => {
  const ref = robot('puma560.json');
  const c = ref.cases.find((x) => x.label === 'q1..6');
  const r = ikplay('fk', file(robotScene('puma560.json')), '--pose', c.q.join(','));
  const tool = JSON.parse(r.stdout).effectors.find((e) => e.name === 'tool');
  tool.position.forEach((v, i) => assert.ok(Math.abs(v - c.position[i]) < ref.tolerance));
});

for (const [label, scene, message] of badScenes()) {
  test(`fk: ${label} exits 2 with one line naming the field`, () => {
    expectBadInput(ikplay('fk', file(scene)), new RegExp(`^ikplay: ${message.source.slice(1)}`));
  });
}

test('fk: a pose of the wrong length, a non-number pose value and a missing file exit 2', () => {
  expectBadInput(ikplay('fk', file(twoLink()), '--pose', '1,2,3'), /^ikplay: pose: /);
  expectBadInput(ikplay('fk', file(twoLink()), '--pose', '1,abc'), /^ikplay: --pose\[1\]: /);
  expectBadInput(ikplay('fk', file(twoLink()), '--pose', '1e308,0'), /^ikplay: pose\[0\]: must be finite/);
  expectBadInput(ikplay('fk', file(twoLink()), '--pose'), /^ikplay: --pose: needs a value/);
  expectBadInput(ikplay('fk', join(dir, 'missing.json')), /^ikplay: scene: cannot read .*no such file/);
  expectBadInput(ikplay('fk'), /^ikplay: fk: expected one SCENE.json/);
  expectBadInput(ikplay('fk', file(twoLink()), '--bogus'), /^ikplay: unknown option --bogus/);
  expectBadInput(ikplay('teleport'), /^ikplay: unknown command "teleport"/);
});

const reachable = () => ({ ...twoLink(), targets: [{ effector: 'hand', position: [0.9, 0.8, 0] }] });

test('solve prints status, iterations, pose, effectors with errors, and a trace with --trace', () => {
  const r = ikplay('solve', file(reachable()), '--solver', 'dls', '--trace');
  assert.equal(r.code, 0, r.stderr);
  const out = JSON.parse(r.stdout);
  assert.deepEqual(Object.keys(out), ['status', 'reason', 'iterations', 'pose', 'effectors', 'trace']);
  assert.equal(out.status, 'converged');
  assert.match(out.reason, /within tolerance/);
  assert.equal(out.trace.length, out.iterations);
  for (const t of out.trace) assert.deepEqual(Object.keys(t), ['iteration', 'error', 'stepNorm']);
  const hand = out.effectors[0];
  assert.deepEqual(Object.keys(hand), ['name', 'position', 'quaternion', 'error']);
  assert.ok(hand.error.position < 1e-5);
  const [a, b] = out.pose;
  assert.ok(Math.hypot(Math.cos(a) + 0.7 * Math.cos(a + b) - 0.9, Math.sin(a) + 0.7 * Math.sin(a + b) - 0.8) < 1e-5);
});

test('solve --solver analytic2 adds both elbow solutions, pose being the first', () => {
  const out = JSON.parse(ikplay('solve', file(reachable()), '--solver', 'analytic2').stdout);
  assert.equal(out.solutions.length, 2);
  assert.deepEqual(out.pose, out.solutions[0]);
  assert.notDeepEqual(out.solutions[0], out.solutions[1]);
});

test('solve: an unknown solver or a bad target exits 2 with one line naming the field', () => {
  expectBadInput(ikplay('solve', file(reachable()), '--solver', 'magic'), /^ikplay: solver\.method: .*magic/);
  const bad = { ...twoLink(), targets: [{ effector: 'hand', quaternion: [0, 0, 0, 0] }] };
  expectBadInput(ikplay('solve', file(bad)), /^ikplay: targets\[0\]\.quaternion: /);
});

test('bench solves every target from the seed and prints one summary line; --out writes the solutions', () => {
  const scene = robotScene('puma560.json');
  const poses = [
    [0.1, -0.3, 0.4, 0.2, -0.5, 0.3],
    [-0.8, 0.6, -0.2, 1.0, 0.4, -1.2],
    [1.2, -1.0, 0.9, -0.7, 0.8, 0.5],
  ];
  const targets = poses.map((q) => {
    const out = JSON.parse(ikplay('fk', file(scene), '--pose', q.join(',')).stdout).effectors[0];
    return { effector: 'tool', position: out.position, quaternion: out.quaternion };
  });
  const set = { scene, seed: [0, 0, 0, 0, 0, 0], targets, budgetMs: 2000 };
  const solutions = join(dir, 'solutions.json');
  const r = ikplay('bench', file(set), '--solver', 'lm', '--out', solutions);
  assert.equal(r.code, 0, r.stderr);
  assert.equal(r.stdout.trim().split('\n').length, 1);
  const summary = JSON.parse(r.stdout);
  assert.deepEqual(Object.keys(summary), [
    'solver',
    'n',
    'success',
    'median_us',
    'mean_us',
    'p95_us',
    'median_iterations',
  ]);
  assert.equal(summary.solver, 'lm');
  assert.equal(summary.n, 3);
  assert.equal(summary.success, 1);
  const written = JSON.parse(readFileSync(solutions, 'utf8')).solutions;
  assert.equal(written.length, 3);
  written.forEach((s, i) => {
    assert.deepEqual(Object.keys(s), ['status', 'pose', 'us']);
    const reached = JSON.parse(ikplay('fk', file(scene), '--pose', s.pose.join(',')).stdout).effectors[0].position;
    assert.ok(Math.hypot(...reached.map((v, k) => v - targets[i].position[k])) < 1e-5);
  });
});

test('bench: a malformed set exits 2 with one line naming the field', () => {
  expectBadInput(ikplay('bench', file('{"scene":')), /^ikplay: set: invalid JSON/);
  const scene = robotScene('puma560.json');
  expectBadInput(ikplay('bench', file({ scene, seed: [0, 0], targets: [] })), /^ikplay: seed: /);
  expectBadInput(
    ikplay('bench', file({ scene, seed: [0, 0, 0, 0, 0, 0], targets: [{ effector: 'tool', position: [0, 'x', 0] }] })),
    /^ikplay: targets\[0\]\.position/,
  );
  // JSON.parse would keep the second "seed" (a valid one) without a word; the core's reader refuses the repeat.
  const seedTwice = `{"scene": ${JSON.stringify(scene)}, "seed": [0], "seed": [0, 0, 0, 0, 0, 0], "targets": []}`;
  expectBadInput(ikplay('bench', file(seedTwice)), /^ikplay: set: seed: duplicate key$/m);
});

/** The `name=value` pairs of a help text's lines, by the method (or "every method") whose block they are in. */
function helpBlocks(text, names) {
  const blocks = new Map();
  let block = null;
  for (const line of text.split('\n')) {
    const head = /^ {2}(\S.*?):? {2,}/.exec(line)?.[1];
    if (head === 'every method' || names.includes(head)) blocks.set((block = head), { line, values: new Map() });
    if (block === null) continue;
    for (const [, key, value] of line.matchAll(/(\w+)=(\S+)/g)) blocks.get(block).values.set(key, value);
  }
  return blocks;
}

for (const args of [['--help'], ['solve', '--help'], ['bench', '-h']]) {
  test(`${args.join(' ')} lists every method of the table with its label and its parameters' defaults, exit 0`, async () => {
    const ik = await loadIkplay();
    const r = ikplay(...args);
    assert.equal(r.code, 0, r.stderr);
    assert.equal(r.stderr, '');
    assert.match(
      r.stdout,
      args[0] === '--help' ? /^usage: ikplay fk .*\n.*ikplay solve .*\n.*ikplay bench /s : /^usage: ikplay /,
    );
    const blocks = helpBlocks(
      r.stdout,
      ik.solverMethods.map((m) => m.name),
    );
    const every = blocks.get('every method').values;
    for (const method of ik.solverMethods) {
      const block = blocks.get(method.name);
      assert.ok(block, `${method.name} is listed`);
      assert.ok(block.line.endsWith(method.label), `${method.name}'s label: ${block.line}`);
      for (const p of method.parameters) {
        const shown = block.values.get(p.name) ?? every.get(p.name);
        const expected = typeof p.default === 'string' ? p.default : JSON.stringify(p.default);
        assert.equal(shown, expected, `${method.name}.${p.name}`);
      }
      const read = new Set(method.parameters.map((p) => p.name));
      for (const key of block.values.keys())
        assert.ok(read.has(key), `${method.name} lists only what it reads: ${key}`);
    }
  });
}

test('fk --help shows its usage only; --version prints the package version', () => {
  const r = ikplay('fk', '--help');
  assert.equal(r.code, 0);
  assert.match(r.stdout, /^usage: ikplay fk SCENE\.json/);
  assert.doesNotMatch(r.stdout, /solve|dls/);
  const version = ikplay('--version');
  assert.equal(version.code, 0);
  const pkg = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8'));
  assert.equal(version.stdout, `${pkg.version}\n`);
});
