// Browser entry: compiles the .wasm beside this file while it downloads (streaming), or the one at
// loadIkplay({ wasmUrl }), or the bytes of ({ wasmBinary }). Vite and webpack 5 emit the file that the
// `new URL(..., import.meta.url)` below names and rewrite the URL; a plain page needs no import map.
import createIkplayCore from './dist/ikplay_core.mjs';
import { createLoader, instantiateModule, wasmLoadError } from './loader.mjs';
import { canShareMemory, createPool } from './solve-pool.mjs';

export { unpackFrames, sphericalJointLinks, universalJointLinks, readVector } from './ikplay.mjs';
export { sceneFromURDF, sceneFromURDFRobot, applyToURDFRobot, URDFScene } from './urdf-browser.mjs';

/** Compiles the module at `url` as it arrives; a server that does not say application/wasm gets a buffered compile. */
async function compileWasm(url) {
  let response;
  try {
    response = await fetch(url, { credentials: 'same-origin' });
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
  } catch (error) {
    throw wasmLoadError(String(url), error);
  }
  if (typeof WebAssembly.compileStreaming === 'function') {
    try {
      return await WebAssembly.compileStreaming(response.clone());
    } catch {
      // Most often a wrong Content-Type; the bytes may still be a module.
    }
  }
  try {
    return await WebAssembly.compile(await response.arrayBuffer());
  } catch (error) {
    throw wasmLoadError(String(url), error);
  }
}

// The default .wasm compiled once per page: the default load instantiates it and every solve pool posts it to its
// workers. A failed compile is not kept (the next call tries again).
let defaultModule;
function compiledDefault() {
  defaultModule ??= compileWasm(new URL('./dist/ikplay_core.wasm', import.meta.url)).catch((error) => {
    defaultModule = undefined;
    throw error;
  });
  return defaultModule;
}

/** Loads the WebAssembly core (once per page without options; a failed load is tried again) and returns the API. */
export const loadIkplay = createLoader(async ({ wasmUrl, wasmBinary }) => {
  if (wasmBinary !== undefined) return createIkplayCore({ wasmBinary });
  return instantiateModule(createIkplayCore, await (wasmUrl === undefined ? compiledDefault() : compileWasm(wasmUrl)));
});

export default loadIkplay;

/**
 * Module Web Workers that split solveMany batches across cores (index.d.ts, SolvePool); terminate() when done. Each
 * worker instantiates the page's compiled default module (posted to it), or loads the .wasm itself if that failed.
 */
export function createSolvePool({ workers = globalThis.navigator?.hardwareConcurrency ?? 2 } = {}) {
  return createPool(
    () => {
      const worker = new Worker(new URL('./solve-worker-browser.mjs', import.meta.url), { type: 'module' });
      return {
        post: (message, transfer) => worker.postMessage(message, transfer),
        listen(onMessage, onError) {
          worker.addEventListener('message', (event) => onMessage(event.data));
          worker.addEventListener('error', (event) => onError(new Error(event.message || 'solve worker failed')));
        },
        terminate: () => worker.terminate(),
        idle: () => {},
      };
    },
    workers,
    compiledDefault(),
    { shared: canShareMemory() },
  );
}
