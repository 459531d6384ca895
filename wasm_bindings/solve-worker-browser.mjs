// The solve pool's worker in browsers (a module Web Worker): one module per worker, batches by postMessage. Messages
// that arrive while the module loads wait for it.
import { loadIkplay } from './browser.mjs';
import { serveBatches } from './solve-pool.mjs';

const early = [];
self.onmessage = (event) => early.push(event.data);
// No top-level await: bundlers build workers as classic scripts by default (Vite's worker.format 'iife').
loadIkplay().then(
  (ik) =>
    serveBatches(
      ik,
      (handler) => {
        self.onmessage = (event) => handler(event.data);
        early.splice(0).forEach(handler);
      },
      (message, transfer) => self.postMessage(message, transfer),
    ),
  (error) =>
    setTimeout(() => {
      throw error; // the worker's error event, as a failed top-level await raised it
    }),
);
