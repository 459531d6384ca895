// Vite builds and serves the playground from web/; `ikplay` resolves to the package's browser entry, as it would for
// an outside project that installed the package.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { LESSONS } from './lessons/pages.js';

const here = (path) => fileURLToPath(new URL(path, import.meta.url));

// The pages: the playground, and the lessons' index with one page per lesson (web/lessons/pages.js lists them).
const pages = {
  main: here('index.html'),
  lessons: here('lessons/index.html'),
  ...Object.fromEntries(LESSONS.map(({ slug }) => [slug, here(`lessons/${slug}.html`)])),
};

export default defineConfig({
  root: here('.'),
  base: './',
  resolve: { alias: { ikplay: here('../wasm_bindings/browser.mjs') } },
  build: { outDir: here('dist'), emptyOutDir: true, chunkSizeWarningLimit: 2000, rollupOptions: { input: pages } },
  // Module workers (the package's solve pool, the crowd preset's) are bundled as ES modules: they import and await.
  worker: { format: 'es' },
  server: { fs: { allow: [here('..')] } },
});
