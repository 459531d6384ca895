// Builds ikplay/element: web/element/index.js as one ES module, wasm_bindings/dist/ikplay-element.js, beside the
// package's .wasm (which it fetches at run time; it is not inlined).
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = (path) => fileURLToPath(new URL(path, import.meta.url));

/**
 * The figure styles its shadow DOM itself (CSS imported `?inline`), so the stylesheets the playground's modules
 * import for the page (KaTeX's, uPlot's) are left out: they would land in a separate file the element never loads.
 */
const pageCssOut = {
  name: 'ikplay-element-page-css-out',
  enforce: 'pre',
  resolveId(source, importer) {
    if (/\.css$/.test(source) && importer && !importer.includes('/web/element/')) return '\0empty-css';
    return null;
  },
  load(id) {
    return id === '\0empty-css' ? 'export default "";' : null;
  },
};

/** The Emscripten glue's fallback `new URL("ikplay_core.wasm", import.meta.url)` would make Vite inline the .wasm. */
const wasmNotInlined = {
  name: 'ikplay-element-wasm-not-inlined',
  transform(code, id) {
    if (!id.endsWith('ikplay_core.mjs')) return null;
    return code.replace(
      'new URL("ikplay_core.wasm",import.meta.url)',
      'new URL(["ikplay_core.wasm"][0],import.meta.url)',
    );
  },
};

export default defineConfig({
  root: here('.'),
  publicDir: false,
  resolve: { alias: { ikplay: here('package-face.js') } },
  plugins: [pageCssOut, wasmNotInlined],
  build: {
    outDir: here('../../wasm_bindings/dist'),
    emptyOutDir: false,
    chunkSizeWarningLimit: 3000,
    // Library mode leaves an ES module's whitespace and names for the consumer's bundler; this file is served as is.
    rollupOptions: { output: { minify: true } },
    lib: { entry: here('index.js'), formats: ['es'], fileName: () => 'ikplay-element.js' },
  },
});
