// ikplay/element: defines <ik-figure> (one self-contained module: three.js and the package's JS face bundled in, the
// .wasm fetched from beside this file or from the first figure's `wasm` attribute).
import { IkFigure } from './ik-figure.js';

if (!customElements.get('ik-figure')) customElements.define('ik-figure', IkFigure);

export { IkFigure };
