// Node entry: reads the .wasm beside the glue with fs (the 3.1.6 glue cannot locate it under Node by itself).
import { readFile } from 'node:fs/promises';
import createIkplayCore from './dist/ikplay_core.mjs';
import { createApi } from './ikplay.mjs';

export { unpackFrames, sphericalJointLinks, universalJointLinks } from './ikplay.mjs';
export { sceneFromURDF, sceneFromURDFRobot, applyToURDFRobot, URDFScene } from './urdf-node.mjs';

let loaded;

/** Loads the WebAssembly core once per process and returns the API. */
export function loadIkplay() {
  loaded ??= readFile(new URL('./dist/ikplay_core.wasm', import.meta.url))
    .then((wasmBinary) => createIkplayCore({ wasmBinary }))
    .then(createApi);
  return loaded;
}

export default loadIkplay;
