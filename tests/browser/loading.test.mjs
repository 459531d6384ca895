// The browser entry on a plain page (no bundler, no import map): the default load, wasmUrl, wasmBinary, and a missing
// .wasm that fails with a message before the default load succeeds.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { startBrowser } from './harness.mjs';

let browser;
before(async () => {
  browser = await startBrowser({ root: fileURLToPath(new URL('../..', import.meta.url)) });
});
after(() => browser?.close());

test('a plain page loads the package from its files, by default, by wasmUrl and by wasmBinary', async () => {
  const page = await browser.open('tests/browser/pages/plain-loading.html');
  const result = await page.evaluate(() => window.result);
  assert.match(result.missing, /^ikplay: cannot load the WebAssembly module from missing\.wasm: HTTP 404/);
  assert.equal(result.byDefault, 2);
  assert.equal(result.sameModule, true);
  assert.equal(result.byUrl, 2);
  assert.equal(result.byBinary, 2);
  // The one 404 is the missing file asked for on purpose.
  assert.deepEqual(
    page.consoleErrors.filter((e) => !e.includes('missing.wasm') && !e.includes('404 (Not Found)')),
    [],
  );
});
