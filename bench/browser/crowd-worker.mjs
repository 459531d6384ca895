// A worker of the benchmark page's crowd: solves its slice of the arms per frame, replies with the time it took, then
// with how many of its arms reached their targets (checked after the reply, so the check is not timed).
import { loadIkplay } from '../../wasm_bindings/browser.mjs';
import { CrowdSlice } from '../realtime/scenes.mjs';

let slice;
self.onmessage = async ({ data }) => {
  if (data.init) {
    slice = new CrowdSlice(await loadIkplay(), data.spec, data.scene, data.begin, data.end);
    self.postMessage({ way: slice.way });
    return;
  }
  self.postMessage({ ms: slice.solve(data.packed) });
  self.postMessage({ reached: slice.reached(data.packed) });
};
