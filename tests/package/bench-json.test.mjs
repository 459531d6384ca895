// The benchmark reads its JSON files (sets, their index, the tuned options, the real-time scenes) strictly
// (bench/strict-json.mjs): a repeated key is refused with its path, as the core's reader refuses it, where JSON.parse
// kept the last one silently. The oracle is the core itself: ik.runBenchmark reads a set's text with the core's JSON
// reader (cpp/ikplay/json_reader.cpp), which names the same path.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadIkplay } from '../../wasm_bindings/node.mjs';
import { parseStrictJson } from '../../bench/strict-json.mjs';

const ik = await loadIkplay();
const ur5 = readFileSync(new URL('../../bench/robots/ur5.json', import.meta.url), 'utf8');
// A benchmark set's text as the native bench writes it (one target, the seed, tolerance and budget), pretty-printed.
const setText = JSON.stringify(
  {
    scene: JSON.parse(ur5),
    seed: [0, 0, 0, 0, 0, 0],
    targets: [{ effector: 'tool', position: [0.3, 0.1, 0.4], quaternion: [0, 0, 0, 1] }],
    tolerance: { position: 1e-5, orientation: 1e-5 },
    budgetMs: 5,
  },
  null,
  2,
);

/** The core's word on `text` as a set: its message, or null when it read it. */
function coreSays(text) {
  try {
    ik.runBenchmark(text);
    return null;
  } catch (error) {
    return error.message;
  }
}

/** bench's word on `text`: its message without the document's name, or null when it read it. */
function benchSays(text) {
  try {
    parseStrictJson(text, 'set');
    return null;
  } catch (error) {
    return error.message.replace(/^set: /, '');
  }
}

test('a key repeated in any object of a set is refused at its path, as the core refuses it', () => {
  // Every object of the set in turn gets its first key again, at its end (the value of the repeat is a copy, so
  // JSON.parse would read the same document and say nothing).
  const starts = [...setText.matchAll(/\{\s*"([^"]+)": /g)];
  assert.ok(starts.length > 10, 'objects at every level: the set, its scene, each DH row, the targets');
  for (const match of starts) {
    const text = `${setText.slice(0, match.index)}{ "${match[1]}": 0, ${setText.slice(match.index + 1)}`;
    const core = coreSays(text);
    assert.match(core ?? 'accepted', /: duplicate key$/, `the core on the repeat of "${match[1]}"`);
    assert.equal(benchSays(text), core);
  }
});

test('keys that only look alike, or repeat in different objects or inside strings, are read', () => {
  const texts = [
    setText,
    '{"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]}',
    '{"a": "\\"a\\": 1, {\\"b\\": [", "b": "}"}',
    '{"ab": 1, "a\\\\b": 2, "A": 3, "a": 4}',
    '[{"x": 1}, {"x": 1, "y": 2}]',
  ];
  for (const text of texts) assert.deepEqual(parseStrictJson(text, 'doc'), JSON.parse(text), text);
  // The same key escaped differently is the same key: the core compares decoded keys, and so does bench.
  const escaped = '{"scene": {}, "seed": [], "s\\u0065ed": []}';
  assert.equal(coreSays(escaped), 'seed: duplicate key');
  assert.equal(benchSays(escaped), 'seed: duplicate key');
});

test('invalid JSON is refused with the document named', () => {
  assert.throws(
    () => parseStrictJson('{"a": 1,}', 'bench/solver_options.json'),
    /^Error: bench\/solver_options\.json: invalid JSON: /,
  );
});

test('bench/js-face.mjs refuses a set with a repeated key in one line, exit status 2', () => {
  const file = join(tmpdir(), `ikplay-dup-set-${process.pid}.json`);
  const text = setText.replace('"budgetMs": 5', '"budgetMs": 5,\n  "seed": [1, 1, 1, 1, 1, 1]');
  assert.notEqual(text, setText);
  writeFileSync(file, text);
  try {
    const script = fileURLToPath(new URL('../../bench/js-face.mjs', import.meta.url));
    const r = spawnSync(process.execPath, [script, file], { encoding: 'utf8' });
    assert.equal(r.status, 2, r.stderr);
    assert.equal(r.stderr.trim(), `bench/js-face.mjs: ${file}: seed: duplicate key`);
    assert.equal(r.stdout, '');
  } finally {
    rmSync(file, { force: true });
  }
});
