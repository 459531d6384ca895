// Vite builds and serves the playground from web/; `ikplay` resolves to the package's browser entry, as it would for
// an outside project that installed the package.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = (path) => fileURLToPath(new URL(path, import.meta.url));

export default defineConfig({
  root: here('.'),
  base: './',
  resolve: { alias: { ikplay: here('../wasm_bindings/browser.mjs') } },
  build: { outDir: here('dist'), emptyOutDir: true, chunkSizeWarningLimit: 2000 },
  // Module workers (the package's solve pool, the crowd preset's) are bundled as ES modules: they import and await.
  worker: { format: 'es' },
  server: { fs: { allow: [here('..')] } },
});
