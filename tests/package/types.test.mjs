// The hand-written TypeScript declarations compile against a usage file, as a TypeScript user would see them.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

test('index.d.ts type-checks the usage file with tsc --noEmit', () => {
  const tsc = fileURLToPath(new URL('../../node_modules/typescript/bin/tsc', import.meta.url));
  const project = fileURLToPath(new URL('./tsconfig.json', import.meta.url));
  const r = spawnSync(process.execPath, [tsc, '--noEmit', '-p', project], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stdout + r.stderr);
});

test('the declared SolverOptions are exactly the parameters the core knows', async () => {
  const { loadIkplay } = await import('ikplay');
  const ik = await loadIkplay();
  const text = readFileSync(new URL('../../wasm_bindings/index.d.ts', import.meta.url), 'utf8');
  const body = text.match(/export interface SolverOptions \{([^}]*)\}/)[1];
  const declared = [...body.matchAll(/^\s*(\w+)\?:/gm)].map((m) => m[1]).sort();
  assert.deepEqual(declared, Object.keys(ik.solverDefaults).sort());
});
