// ikplay/three for CommonJS consumers (`require('ikplay/three')` loads the ES module in Node 20.19 and later): the
// types of three.d.ts re-exported, and each value declared by a type query on it, as index.d.cts does for the main
// entry (tests/package/types.test.mjs checks these against the runtime's exports). A class is declared twice, as a
// value and as a type: a local export hides the type that `export type *` would give the same name.
import type * as Esm from './three.js' with { 'resolution-mode': 'import' };
export type * from './three.js' with { 'resolution-mode': 'import' };

export declare const IKSolver: typeof Esm.IKSolver;
export type IKSolver = Esm.IKSolver;
export declare const Object3DScene: typeof Esm.Object3DScene;
export type Object3DScene = Esm.Object3DScene;
export declare const sceneFromObject3D: typeof Esm.sceneFromObject3D;
export declare const applyPose: typeof Esm.applyPose;
