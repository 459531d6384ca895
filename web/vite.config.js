// Vite builds and serves the playground from web/; `ikplay` resolves to the package's browser entry, as it would for
// an outside project that installed the package.
import { readdirSync, readFileSync } from 'node:fs';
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

// The lessons' scene files (<ik-figure scene="scenes/NAME.json">, one file for figures side by side) are fetched by
// the figure at run time, so no import brings them into the build: they are copied as they are. The dev server
// serves them from web/lessons/scenes/ itself.
const lessonScenes = {
  name: 'lesson-scenes',
  generateBundle() {
    for (const file of readdirSync(here('lessons/scenes')).filter((f) => f.endsWith('.json')))
      this.emitFile({
        type: 'asset',
        fileName: `lessons/scenes/${file}`,
        source: readFileSync(here(`lessons/scenes/${file}`)),
      });
  },
};

export default defineConfig({
  root: here('.'),
  base: './',
  resolve: { alias: { ikplay: here('../wasm_bindings/browser.mjs') } },
  build: { outDir: here('dist'), emptyOutDir: true, chunkSizeWarningLimit: 2000, rollupOptions: { input: pages } },
  // Module workers (the package's solve pool, the crowd preset's) are bundled as ES modules: they import and await.
  worker: { format: 'es' },
  plugins: [lessonScenes],
  server: { fs: { allow: [here('..')] } },
});
