// The solve pool's worker under Node (worker_threads): one module per worker, batches from the pool's port.
import { parentPort } from 'node:worker_threads';
import { loadIkplay } from './node.mjs';
import { serveBatches } from './solve-pool.mjs';

const ik = await loadIkplay();
serveBatches(
  ik,
  (handler) => parentPort.on('message', handler),
  (message, transfer) => parentPort.postMessage(message, transfer),
);
