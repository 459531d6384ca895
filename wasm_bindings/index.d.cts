// Declarations for CommonJS consumers: `require('ikplay')` loads the ES module in Node 20.19 and later. A CommonJS
// declaration file cannot re-export an ES module's values, so it re-exports the types of index.d.ts and declares each
// value by a type query on it (tests/package/types.test.mjs checks that these are exactly the runtime's exports).
type Esm = typeof import('./index.js', { with: { 'resolution-mode': 'import' } });
export type * from './index.js' with { 'resolution-mode': 'import' };

export declare const loadIkplay: Esm['loadIkplay'];
declare const loadIkplayDefault: Esm['default'];
export default loadIkplayDefault;
export declare const readVector: Esm['readVector'];
export declare const unpackFrames: Esm['unpackFrames'];
export declare const sphericalJointLinks: Esm['sphericalJointLinks'];
export declare const universalJointLinks: Esm['universalJointLinks'];
export declare const sceneFromURDF: Esm['sceneFromURDF'];
export declare const sceneFromURDFRobot: Esm['sceneFromURDFRobot'];
export declare const applyToURDFRobot: Esm['applyToURDFRobot'];
export declare const URDFScene: Esm['URDFScene'];
// The class as a type too: this local export hides the type `export type *` would give the same name.
export type URDFScene = import('./index.js', { with: { 'resolution-mode': 'import' } }).URDFScene;
export declare const createSolvePool: Esm['createSolvePool'];
