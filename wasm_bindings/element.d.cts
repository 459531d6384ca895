// ikplay/element for CommonJS-compiled consumers (a bundler turns their `require('ikplay/element')` into the ES
// module): the types of element.d.ts (and so its HTMLElementTagNameMap entry), and the class as a value and as a type
// (a local export hides the type that `export type *` would give the same name).
import type * as Esm from './element.js' with { 'resolution-mode': 'import' };
export type * from './element.js' with { 'resolution-mode': 'import' };

export declare const IkFigure: typeof Esm.IkFigure;
export type IkFigure = Esm.IkFigure;
