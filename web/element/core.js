// One WebAssembly instance for every figure on the page: the first figure's load fetches the .wasm (from its `wasm`
// attribute, else from beside this module), the others wait for the same promise.
import createIkplayCore from '../../wasm_bindings/dist/ikplay_core.mjs';
import { createApi } from '../../wasm_bindings/ikplay.mjs';

// A variable, not a literal in `new URL(...)`, so that the bundler leaves the URL to be resolved at run time.
const WASM_FILE = 'ikplay_core.wasm';
let loaded = null;

/** The package's API over the page's one module instance. */
export function loadCore(wasmUrl) {
  const url = new URL(wasmUrl ?? WASM_FILE, wasmUrl ? document.baseURI : import.meta.url).href;
  loaded ??= createIkplayCore({ locateFile: (file) => (file.endsWith('.wasm') ? url : file) }).then(createApi);
  return loaded;
}
