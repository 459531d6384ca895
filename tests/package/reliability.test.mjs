// Reliability of the package and its command line: no leak on any error path (heap flat over thousands of failed
// calls), a refused change changes nothing, errors are one bounded line naming the field (NaN as NaN), and the CLI
// refuses input that could block or never end.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { loadIkplay } from 'ikplay';
import { twoLink } from './fixtures.mjs';

const ik = await loadIkplay();

// Enough failures that the old leak (about 1.2 kB per failed call, a refused solver's whole state) would show as
// megabytes, few enough to run in a second or two. FAILURES=1000000 measures the README's figure.
const FAILURES = Number(process.env.IKPLAY_RELIABILITY_FAILURES ?? 3000);

/** Heap bytes in use after `count` calls of `fail`, each of which must throw an Error, minus those before. */
function heapGrowth(fail, count = FAILURES) {
  const once = () => assert.throws(fail, Error);
  for (let i = 0; i < 100; i++) once(); // first failures size the error channel's message buffer
  const live = ik.liveObjects();
  const before = ik.heapBytes();
  for (let i = 0; i < count; i++) {
    try {
      fail();
    } catch {
      // expected: every call is refused
    }
  }
  assert.equal(ik.liveObjects(), live, 'no object left alive');
  return ik.heapBytes() - before;
}

// A 60-link chain whose last link names a parent that does not exist: parsed and half built before it is refused.
function invalidScene() {
  const links = Array.from({ length: 60 }, (_, i) => ({
    name: `l${i}`,
    parent: i ? `l${i - 1}` : null,
    origin: { xyz: [0.1, 0, 0] },
    joint: { type: 'revolute', axis: [0, 0, 1] },
  }));
  links.push({ name: 'stray', parent: 'nowhere', joint: { type: 'revolute', axis: [0, 0, 1] } });
  return JSON.stringify({ format: 'ikplay-scene', version: 1, links });
}

test('the heap stays flat over failed calls of every kind', () => {
  const scene = ik.loadScene(twoLink());
  const solver = scene.createSolver({ method: 'analytic2', targets: [{ position: [1.2, 0.5, 0] }] });
  const text = invalidScene();
  const cases = {
    'loadScene of an invalid scene': () => ik.loadScene(text),
    'loadScene of invalid JSON': () => ik.loadScene('{"format": "ikplay-scene", "links": [1, 2,'),
    'a refused solver (analytic2 without targets)': () => scene.createSolver({ method: 'analytic2', targets: [] }),
    'a refused solver (an unknown method)': () => scene.createSolver({ method: 'bogus' }),
    'a refused setTargets': () => solver.setTargets([]),
    'a refused setOptions': () => solver.setOptions({ maxIterations: -5 }),
    'forwardKinematics with a wrong-length pose': () => scene.forwardKinematics([1, 2, 3]),
    'reset to a pose out of range': () => solver.reset([1e300, 0]),
    'sampleWorkspace with too many samples': () => scene.sampleWorkspace(2e6),
  };
  for (const [name, fail] of Object.entries(cases)) {
    const growth = heapGrowth(fail);
    assert.ok(growth < 64 * 1024, `${name}: the heap grew by ${growth} bytes over ${FAILURES} failures`);
  }
  assert.equal(solver.solve().status, 'converged', 'the module is usable after all of them');
  solver.dispose();
  scene.dispose();
});

test('a refused setTargets is not applied: the solver goes on solving the targets it had', () => {
  const scene = ik.loadScene(twoLink());
  const solver = scene.createSolver({ method: 'analytic2', targets: [{ effector: 'hand', position: [1.2, 0.5, 0] }] });
  assert.throws(() => solver.setTargets([]), /^Error: targets: analytic2 needs exactly one enabled target$/);
  assert.equal(solver.targets.length, 1);
  const step = solver.step();
  assert.equal(step.status, 'converged');
  const hand = scene.frames(solver.pose()).effectors[0].position;
  assert.ok(Math.hypot(hand[0] - 1.2, hand[1] - 0.5, hand[2]) < 1e-9, `the old target reached: ${hand}`);
  solver.dispose();
  scene.dispose();
});

test('a set refused half-way, in JS or in the core, leaves the targets read back as they were', () => {
  const scene = ik.loadScene(twoLink());
  const solver = scene.createSolver({ targets: [{ effector: 'hand', position: [1, 1, 0] }] });
  const first = [{ effector: 'hand', position: [1.2, 0.5, 0], weight: 1, enabled: true }];
  const second = [{ effector: 'hand', position: [0.5, 1.2, 0], weight: 2, enabled: true }];
  solver.setTargets(first);
  solver.setTargets(second); // packed targets held, and a spare buffer the next set packs into
  const refusals = [
    // refused in JS by the second target, after the first is packed
    [
      { effector: 'hand', position: [9, 9, 0] },
      { effector: 'hand', position: [1, 'x', 0] },
    ],
    // packed whole, refused by the core (a zero quaternion cannot be normalised)
    [
      { effector: 'hand', position: [7, 7, 0] },
      { effector: 'hand', quaternion: [0, 0, 0, 0] },
    ],
  ];
  for (const targets of refusals) {
    assert.throws(() => solver.setTargets(targets), /^Error: targets\[1\]\./);
    assert.deepEqual(solver.targets, second);
  }
  solver.setTargets(first);
  assert.deepEqual(solver.targets, first);
  solver.dispose();
  scene.dispose();
});

test('non-finite numbers are named as what they are, by their field', () => {
  const scene = ik.loadScene(twoLink());
  assert.throws(
    () => scene.createSolver({ targets: [{ position: [1, NaN, 0] }] }),
    /^Error: targets\[0\]\.position\[1\]: must be a finite number, got NaN$/,
  );
  assert.throws(
    () => scene.createSolver({ damping: Infinity }),
    /^Error: solver\.damping: must be a finite number, got Infinity$/,
  );
  assert.throws(
    () => ik.loadScene({ ...twoLink(), root: { position: [0, 0, -Infinity] } }),
    /^Error: root\.position\[2\]: must be a finite number, got -Infinity$/,
  );
  scene.dispose();
});

test('errors stay one bounded line: huge inputs are echoed in excerpts, deep nesting is refused by level', () => {
  const scene = ik.loadScene(twoLink());
  const huge = 'x'.repeat(10_000_000);
  for (const fail of [
    () => scene.createSolver({ method: huge }),
    () => ik.loadScene({ ...twoLink(), name: 5, [huge]: 1 }),
    () => ik.loadScene({ ...twoLink(), effectors: [{ name: 'e', link: huge }] }),
  ]) {
    const error = assert.throws(fail, Error) ?? captured(fail);
    assert.ok(error.message.length <= 1003, `message of ${error.message.length} characters`);
    assert.ok(!error.message.includes('\n'));
  }
  let deep = {};
  for (let i = 0; i < 100000; i++) deep = { a: deep };
  assert.throws(() => ik.loadScene(deep), /^Error: scene: nested deeper than a document may \(64 levels\)$/);
  assert.throws(() => ik.loadScene('['.repeat(100000)), /nested deeper than 64 levels$/);
  scene.dispose();
});

function captured(fail) {
  try {
    fail();
  } catch (e) {
    return e;
  }
  assert.fail('expected an error');
}

test('limits of one request are refused with the field named', () => {
  const scene = ik.loadScene(twoLink());
  const targets = Array.from({ length: 101 }, () => ({ position: [1, 1, 0] }));
  assert.throws(() => scene.createSolver({ targets }), /^Error: targets: at most 100 targets, got 101$/);
  assert.throws(
    () => scene.createSolver({ maxIterations: 1e9 }),
    /^Error: solver\.maxIterations: must be a finite number >= 1 and <= 1000000$/,
  );
  const links = Array.from({ length: 100001 }, (_, i) => ({ name: `l${i}` }));
  assert.throws(
    () => ik.loadScene({ format: 'ikplay-scene', version: 1, links }),
    /^Error: links: at most 100000 links, got 100001$/,
  );
  scene.dispose();
});

test('a start pose outside the joint limits is moved into them, and the solve says so', () => {
  const scene = ik.loadScene(twoLink()); // upper: limits [-3.14, 3.14]
  const solver = scene.createSolver({ method: 'dls', pose: [4, 0.2], targets: [{ position: [1, 1, 0] }] });
  assert.ok(Math.abs(solver.pose()[0] - (4 - 2 * Math.PI)) < 1e-15, 'a whole turn back, inside [-3.14, 3.14]');
  const result = solver.solve();
  assert.ok(Math.abs(result.pose[0]) <= 3.14);
  assert.match(result.reason, /; the start pose was outside the joint limits and was moved into them \(pose\[0\]\)$/);
  solver.dispose();
  scene.dispose();
});

// --- the command line

const cli = fileURLToPath(new URL('../../wasm_bindings/cli.mjs', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'ikplay-reliability-'));

function ikplay(...args) {
  const r = spawnSync(process.execPath, [cli, ...args], { encoding: 'utf8', timeout: 60000 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

function expectBadInput(result, pattern) {
  assert.equal(result.code, 2, `exit status (stderr: ${result.stderr})`);
  assert.equal(result.stdout, '');
  const lines = result.stderr.split('\n').filter(Boolean);
  assert.equal(lines.length, 1, `one line on stderr: ${result.stderr}`);
  assert.match(lines[0], pattern);
}

test('the CLI reads regular files only, up to the size limit', () => {
  expectBadInput(ikplay('fk', '/dev/zero'), /^ikplay: scene: \/dev\/zero is not a regular file$/);
  const fifo = join(dir, 'fifo');
  spawnSync('mkfifo', [fifo]);
  expectBadInput(ikplay('fk', fifo), /is not a regular file$/);
  expectBadInput(ikplay('fk', dir), /is not a regular file$/);
  const big = join(dir, 'big.json');
  writeFileSync(big, ' '.repeat(32 * 1024 * 1024 + 1));
  expectBadInput(ikplay('fk', big), /^ikplay: scene: .* is 33554433 bytes, more than the 32 MiB limit$/);
});

test('the CLI reads --pose values as decimal numbers only', () => {
  const path = join(dir, 'two-link.json');
  writeFileSync(path, JSON.stringify(twoLink()));
  expectBadInput(
    ikplay('fk', path, '--pose', '0x10,0b11'),
    /^ikplay: --pose\[0\]: "0x10" is not a finite decimal number$/,
  );
  expectBadInput(ikplay('fk', path, '--pose', '1,0o7'), /^ikplay: --pose\[1\]: "0o7" is not a finite decimal number$/);
  assert.equal(ikplay('fk', path, '--pose', '-1.5e-1,.25').code, 0);
});

test('solve --trace streams a trace bounded by the core', () => {
  // 200 joints and two targets 2 apart for the one effector, which no pose reaches: only the trace can stop the solve.
  const links = Array.from({ length: 200 }, (_, i) => ({
    name: `l${i}`,
    parent: i ? `l${i - 1}` : null,
    origin: { xyz: [0.01, 0, 0] },
    joint: { type: 'revolute', axis: [0, 0, 1] },
  }));
  const scene = {
    format: 'ikplay-scene',
    version: 1,
    links,
    effectors: [{ name: 'tip', link: 'l199' }],
    targets: [
      { effector: 'tip', position: [1, 0.5, 0] },
      { effector: 'tip', position: [-1, 0.5, 0] },
    ],
    solver: { method: 'transpose', maxIterations: 1000000, stallIterations: 1000000 },
  };
  const path = join(dir, 'conflict.json');
  writeFileSync(path, JSON.stringify(scene));
  const r = ikplay('solve', path, '--trace');
  assert.equal(r.code, 0, r.stderr);
  const out = JSON.parse(r.stdout);
  assert.deepEqual(Object.keys(out), ['status', 'reason', 'iterations', 'pose', 'effectors', 'trace']);
  assert.equal(out.status, 'max-iterations');
  assert.match(out.reason, /^the trace is full/);
  assert.equal(out.trace.length, out.iterations);
  const perEntry = 2 * 200 + 2 * 2 + 3;
  assert.ok(out.trace.length * perEntry >= 4000000 && (out.trace.length - 1) * perEntry < 4000000);
});
