// What the playground's modules import from 'ikplay', in the element's bundle: the package's pure JS helpers and its
// URDF reader. Not browser.mjs: the element loads its one module instance itself (core.js), and browser.mjs' solve
// pool would bundle a second copy of everything as a worker.
export { unpackFrames, sphericalJointLinks, universalJointLinks } from '../../wasm_bindings/ikplay.mjs';
export { sceneFromURDF, sceneFromURDFRobot, applyToURDFRobot, URDFScene } from '../../wasm_bindings/urdf-browser.mjs';
