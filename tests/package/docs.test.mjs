// The API reference (docs/api, `npm run docs`) is generated from the declarations: it has a page for every value the
// package's entries export at run time, so a new export without a regenerated reference fails here.
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { test } from 'node:test';

for (const [entry, prefix] of [
  ['ikplay', 'ikplay'],
  ['ikplay/three', 'ikplay-three'],
]) {
  test(`docs/api has a page for each export of ${entry}`, async () => {
    const names = Object.keys(await import(entry)).filter((name) => name !== 'default');
    const missing = names.filter(
      (name) => !existsSync(new URL(`../../docs/api/${prefix}.${name.toLowerCase()}.md`, import.meta.url)),
    );
    assert.deepEqual(missing, [], `run npm run docs: no page for ${missing.join(', ')}`);
  });
}

// ikplay/element defines a custom element on import, which Node cannot: its values are read from element.d.ts, which
// tests/packed/examples.test.mjs checks against the built element's exports in Chromium.
test('docs/api has a page for each value ikplay/element declares', async () => {
  const text = await readFile(new URL('../../wasm_bindings/element.d.ts', import.meta.url), 'utf8');
  const names = [...text.matchAll(/^export declare (?:class|function|const) (\w+)/gm)].map((m) => m[1]);
  assert.ok(names.includes('IkFigure'), `element.d.ts declares ${names}`);
  const missing = names.filter(
    (name) => !existsSync(new URL(`../../docs/api/ikplay-element.${name.toLowerCase()}.md`, import.meta.url)),
  );
  assert.deepEqual(missing, [], `run npm run docs: no page for ${missing.join(', ')}`);
});
