// loadIkplay's options in Node: wasmBinary and wasmUrl (a path, a file: URL) each make their own module, a failed load
// says what to pass and is not kept, so the next call loads; bad options are TypeErrors. The browser entry's plain
// page is in tests/browser/loading.test.mjs.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { loadIkplay } from 'ikplay';
import { createLoader } from '../../wasm_bindings/loader.mjs';
import { twoLink } from './fixtures.mjs';

const wasm = new URL('../../wasm_bindings/dist/ikplay_core.wasm', import.meta.url);

/** The hand's x at the zero pose of the two-link arm (1 + 0.7), through `ik`. */
function handX(ik) {
  const scene = ik.loadScene(twoLink());
  const x = scene.forwardKinematics([0, 0]).effectors[0];
  scene.dispose();
  return x;
}

test('wasmBinary, wasmUrl as a path and as a file: URL each load a module of their own', async () => {
  const shared = await loadIkplay();
  assert.equal(await loadIkplay(), shared, 'the default load is made once');
  for (const options of [{ wasmBinary: await readFile(wasm) }, { wasmUrl: fileURLToPath(wasm) }, { wasmUrl: wasm }]) {
    const ik = await loadIkplay(options);
    assert.notEqual(ik, shared);
    assert.ok(Math.abs(handX(ik) - 1.7) < 1e-12);
  }
});

test('a load that fails names the file and what to pass, and the next call loads', async () => {
  await assert.rejects(loadIkplay({ wasmUrl: '/nowhere/ikplay_core.wasm' }), (e) => {
    assert.match(e.message, /^ikplay: cannot load the WebAssembly module from \/nowhere\/ikplay_core\.wasm: ENOENT/);
    assert.match(e.message, /loadIkplay\(\{ wasmUrl \}\) or loadIkplay\(\{ wasmBinary \}\)/);
    return true;
  });
  await assert.rejects(loadIkplay({ wasmBinary: new Uint8Array([0, 97, 115, 109, 9, 9, 9, 9]) }));
  // The shared load forgets a failure: an entry whose first instantiation fails loads on the next call.
  let calls = 0;
  const bytes = await readFile(wasm);
  const { default: createIkplayCore } = await import('../../wasm_bindings/dist/ikplay_core.mjs');
  const load = createLoader(async () => {
    calls += 1;
    if (calls === 1) throw new Error('network down');
    return createIkplayCore({ wasmBinary: bytes });
  });
  await assert.rejects(load(), /network down/);
  const ik = await load();
  assert.equal(await load(), ik);
  assert.equal(calls, 2);
  assert.ok(Math.abs(handX(ik) - 1.7) < 1e-12);
});

test('bad options are TypeErrors naming them', async () => {
  await assert.rejects(loadIkplay({ wasmPath: 'x' }), /^TypeError: loadIkplay: unknown option "wasmPath"/);
  await assert.rejects(loadIkplay({ wasmBinary: 'bytes' }), /^TypeError: loadIkplay: wasmBinary must be/);
  await assert.rejects(loadIkplay({ wasmUrl: 7 }), /^TypeError: loadIkplay: wasmUrl must be/);
});
