// Browser entry: the glue fetches its .wasm from beside itself (bundlers such as Vite rewrite that URL).
import createIkplayCore from './dist/ikplay_core.mjs';
import { createApi } from './ikplay.mjs';

export { unpackFrames, sphericalJointLinks, universalJointLinks } from './ikplay.mjs';
export { sceneFromURDF, sceneFromURDFRobot, applyToURDFRobot, URDFScene } from './urdf-browser.mjs';

let loaded;

/** Loads the WebAssembly core once per page and returns the API. */
export function loadIkplay() {
  loaded ??= createIkplayCore().then(createApi);
  return loaded;
}

export default loadIkplay;
