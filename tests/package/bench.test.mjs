// bench/run.mjs end to end on a tiny run (lm on 3 targets of the three-link set, 2 frames of each real-time scene with
// a crowd of 20, no browser): the report has rows for lm, KDL and the JavaScript peers, the real-time table, the JS
// face's loop and the goals.
// The benchmark itself (`npm run bench`) is not part of the tests; no figure here is asserted.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const run = fileURLToPath(new URL('../../bench/run.mjs', import.meta.url));
const bench = (args) => spawnSync(process.execPath, [run, ...args], { encoding: 'utf8' });

test('a tiny benchmark run reports lm, KDL, the peers and the real-time scenes', () => {
  const out = join(tmpdir(), `ikplay-bench-${process.pid}.md`);
  try {
    const r = bench([
      ...['--n', '3', '--sets', 'threelink', '--methods', 'lm', '--frames', '2', '--arms', '20'],
      ...['--no-browser', '--out', out],
    ]);
    assert.equal(r.status, 0, r.stderr);
    const report = readFileSync(out, 'utf8');
    const summary = report.slice(report.indexOf('## Summary'), report.indexOf('## Real-time scenes'));
    // The summary's rows: a success % (or n/a) per method, KDL's LMA and each peer, on the one set run.
    for (const name of ['lm', 'KDL LMA', 'closed-chain-ik', 'three CCDIKSolver'])
      assert.match(summary, new RegExp(`^\\| ${name} \\| (n/a|\\d+\\.\\d) \\|$`, 'm'), name);
    assert.match(report, /^\| threelink \| closed-chain-ik tuned \(stallThreshold 1e-9\) \(JS, Node\) \| /m);
    for (const line of [
      /^\| hundred \| Node \| lm, 1 thread \| [\d.]+ \| [\d.]+ \| [\d.]+ \| \d of 2 frames \|$/m,
      /^\| crowd \| Node \| lm, 1 thread: .+ \| [\d.]+ \| [\d.]+ \| [\d.]+ \| \d+ of 40 arm-frames \|$/m,
      // The tuned rows come second and say their options; the pool keeps the arms' poses in its workers.
      /^\| crowd \| Node \| lm tuned \(damping 0\.001\), 2 workers: .+ with fromLast\) \| [\d.]+ \| .+ of 40 arm-frames \|$/m,
    ])
      assert.match(report, line);
    assert.match(report, /^- (met|NOT met): threelink lm success /m);
    // The JS face's loop on UR5's set (written whatever --sets says), five passes in Node.
    for (const pass of [1, 2, 3, 4, 5])
      assert.match(report, new RegExp(`^\\| Node \\| ${pass} (\\| -?[\\d.]+ ){3}\\|$`, 'm'));
    assert.match(report, /^- (met|NOT met): the JS face in Node: -?[\d.]+ µs per target beside the in-module solve/m);
  } finally {
    rmSync(out, { force: true });
  }
});

test('bench/run.mjs refuses a bad option in one line, exit status 2', () => {
  const r = bench(['--n', '0']);
  assert.equal(r.status, 2);
  assert.equal(r.stderr.trim(), 'bench/run.mjs: --n: must be a positive integer');
});
