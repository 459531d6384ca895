// The API reference (docs/api, `npm run docs`) is generated from the declarations: it has a page for every value the
// package's entries export at run time, so a new export without a regenerated reference fails here.
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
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
