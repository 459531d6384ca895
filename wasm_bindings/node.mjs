// Node entry: reads the .wasm beside the glue with fs (the 3.1.6 glue cannot locate it under Node by itself), or from
// loadIkplay({ wasmUrl }) (a path, a file: URL or an http(s) URL) or ({ wasmBinary }).
import { readFile } from 'node:fs/promises';
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import createIkplayCore from './dist/ikplay_core.mjs';
import { createLoader, instantiateModule, wasmLoadError } from './loader.mjs';
import { canShareMemory, createPool, threadPort } from './solve-pool.mjs';

export { unpackFrames, sphericalJointLinks, universalJointLinks, readVector } from './ikplay.mjs';
export { sceneFromURDF, sceneFromURDFRobot, applyToURDFRobot, URDFScene } from './urdf-node.mjs';

async function readWasm(wasmUrl = new URL('./dist/ikplay_core.wasm', import.meta.url)) {
  const url = wasmUrl instanceof URL ? wasmUrl : URL.canParse(wasmUrl) ? new URL(wasmUrl) : null;
  try {
    if (url && (url.protocol === 'http:' || url.protocol === 'https:')) {
      const response = await fetch(url);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      return new Uint8Array(await response.arrayBuffer());
    }
    return await readFile(url ?? wasmUrl);
  } catch (error) {
    throw wasmLoadError(String(wasmUrl), error);
  }
}

// The default .wasm compiled once per process: the default load instantiates it and every solve pool posts it to its
// workers (a worker thread given the module shares its compiled code). A failed compile is not kept.
let defaultModule;
function compiledDefault() {
  defaultModule ??= readWasm()
    .then((bytes) =>
      WebAssembly.compile(bytes).catch((error) => {
        throw wasmLoadError(String(new URL('./dist/ikplay_core.wasm', import.meta.url)), error);
      }),
    )
    .catch((error) => {
      defaultModule = undefined;
      throw error;
    });
  return defaultModule;
}

/** Loads the WebAssembly core (once per process without options; a failed load is tried again) and returns the API. */
export const loadIkplay = createLoader(async ({ wasmUrl, wasmBinary }) =>
  wasmUrl === undefined && wasmBinary === undefined
    ? instantiateModule(createIkplayCore, await compiledDefault())
    : createIkplayCore({ wasmBinary: wasmBinary ?? (await readWasm(wasmUrl)) }),
);

export default loadIkplay;

/**
 * Worker threads that split solveMany batches across cores (index.d.ts, SolvePool); terminate() when done. Each
 * worker instantiates the process's compiled default module (posted to it), or loads the .wasm itself if that failed.
 */
export function createSolvePool({ workers = availableParallelism() } = {}) {
  return createPool(
    () => threadPort(new Worker(new URL('./solve-worker-node.mjs', import.meta.url))),
    workers,
    compiledDefault(),
    { shared: canShareMemory() },
  );
}
