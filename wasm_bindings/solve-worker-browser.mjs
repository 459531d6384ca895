// The solve pool's worker in browsers (a module Web Worker): instantiates the module its pool posts first (the page's
// compiled default module, whose code the workers share), or loads the .wasm itself when sent none; then batches by
// postMessage or, on a cross-origin isolated page, through the memory the pool shares (Atomics.wait between them). No top-level await: bundlers build workers as classic scripts by default (Vite's worker.format 'iife').
import createIkplayCore from './dist/ikplay_core.mjs';
import { apiOnModule } from './loader.mjs';
import { loadIkplay } from './browser.mjs';
import { serveWorker } from './solve-pool.mjs';

serveWorker(
  (module) => (module ? apiOnModule(createIkplayCore, module) : loadIkplay()),
  (handler) => (self.onmessage = (event) => handler(event.data)),
  (message, transfer) => self.postMessage(message, transfer),
);
