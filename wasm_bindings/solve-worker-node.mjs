// The solve pool's worker under Node (worker_threads): instantiates the module its pool posts first (the process's
// compiled default module, whose code the threads share), or loads the .wasm itself when sent none; then batches from
// the pool's port, or through the memory it shares (the thread blocks in Atomics.wait between them).
import { parentPort } from 'node:worker_threads';
import createIkplayCore from './dist/ikplay_core.mjs';
import { apiOnModule } from './loader.mjs';
import { loadIkplay } from './node.mjs';
import { serveWorker } from './solve-pool.mjs';

serveWorker(
  (module) => (module ? apiOnModule(createIkplayCore, module) : loadIkplay()),
  (handler) => parentPort.on('message', handler),
  (message, transfer) => parentPort.postMessage(message, transfer),
);
