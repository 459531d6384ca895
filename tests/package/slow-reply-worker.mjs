// The package's Node solve worker, except that after posting an error it stalls its thread for 300 ms before going
// on: what a worker thread descheduled on a busy machine right after its postMessage does. solve-pool.test.mjs uses
// it to check that a batch the pool writes into the region meanwhile is not lost.
import { parentPort } from 'node:worker_threads';
import createIkplayCore from '../../wasm_bindings/dist/ikplay_core.mjs';
import { apiOnModule } from '../../wasm_bindings/loader.mjs';
import { loadIkplay } from '../../wasm_bindings/node.mjs';
import { serveWorker } from '../../wasm_bindings/solve-pool.mjs';

const pause = new Int32Array(new SharedArrayBuffer(4));
serveWorker(
  (module) => (module ? apiOnModule(createIkplayCore, module) : loadIkplay()),
  (handler) => parentPort.on('message', handler),
  (message, transfer) => {
    parentPort.postMessage(message, transfer);
    if (message.error !== undefined) Atomics.wait(pause, 0, 0, 300);
  },
);
