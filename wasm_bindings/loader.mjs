// What both entries share about loading: the options, the one cached default load per process or page, and a retry
// after a failed load (a failure is not cached). Each entry supplies how it instantiates the core.
import { createApi } from './ikplay.mjs';

const OPTIONS = ['wasmUrl', 'wasmBinary'];

/**
 * loadIkplay for an entry: `instantiate({ wasmUrl, wasmBinary })` resolves to the Emscripten module. Without options
 * the load is made once and shared; with `wasmUrl` or `wasmBinary` each call makes its own module.
 */
export function createLoader(instantiate) {
  let shared;
  const load = async (options) => createApi(await instantiate(options));
  return function loadIkplay(options = {}) {
    if (options === null || typeof options !== 'object') {
      return Promise.reject(new TypeError('loadIkplay(options): options must be an object'));
    }
    const unknown = Object.keys(options).find((key) => !OPTIONS.includes(key));
    if (unknown) {
      return Promise.reject(new TypeError(`loadIkplay: unknown option "${unknown}" (allowed: ${OPTIONS.join(', ')})`));
    }
    const { wasmUrl, wasmBinary } = options;
    if (wasmBinary !== undefined && !(wasmBinary instanceof ArrayBuffer) && !ArrayBuffer.isView(wasmBinary)) {
      return Promise.reject(
        new TypeError('loadIkplay: wasmBinary must be an ArrayBuffer or a typed array (Uint8Array)'),
      );
    }
    if (wasmUrl !== undefined && typeof wasmUrl !== 'string' && !(wasmUrl instanceof URL)) {
      return Promise.reject(new TypeError('loadIkplay: wasmUrl must be a string or a URL'));
    }
    if (wasmUrl !== undefined || wasmBinary !== undefined) return load({ wasmUrl, wasmBinary });
    shared ??= load({}).catch((error) => {
      shared = undefined; // the next call tries again
      throw error;
    });
    return shared;
  };
}

/**
 * The Emscripten module made by `createCore` (the glue) from an already compiled WebAssembly.Module; rejects (instead
 * of waiting for ever) when instantiating fails. The default load and the solve pool's workers instantiate one
 * compiled module this way: a module posted to a worker shares its compiled and optimised code, so a worker neither
 * compiles the .wasm again nor starts on the baseline tier.
 */
export function instantiateModule(createCore, module) {
  return new Promise((resolve, reject) => {
    createCore({
      instantiateWasm(imports, receive) {
        WebAssembly.instantiate(module, imports).then((instance) => receive(instance, module), reject);
        return {};
      },
    }).then(resolve, reject);
  });
}

/** The API on a compiled WebAssembly.Module (what a solve-pool worker runs on the module its pool sent it). */
export const apiOnModule = async (createCore, module) => createApi(await instantiateModule(createCore, module));

/** The Error for a module that could not be fetched or read, saying what to pass instead. */
export function wasmLoadError(where, cause) {
  return new Error(
    `ikplay: cannot load the WebAssembly module from ${where}: ${cause?.message ?? cause} ` +
      '(if a bundler moved or left out ikplay_core.wasm, pass loadIkplay({ wasmUrl }) or loadIkplay({ wasmBinary }))',
    { cause },
  );
}
