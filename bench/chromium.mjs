// The benchmark page (bench/browser/) in headless Chromium (/usr/bin/chromium through playwright-core, as the browser
// tests launch it), served from the repository's root: what bench/run.mjs measures in the browser.
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { isolate, startBrowser } from '../tests/browser/harness.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));

/** Chromium's version line, for the report's machine line. */
export const chromiumVersion = () =>
  execFileSync('/usr/bin/chromium', ['--version'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();

/**
 * Opens the page; returns { call(name, ...args): the page's benchPage[name](...args), errors(), close() }. Every
 * response is served cross-origin isolated (COOP and COEP headers): only then does Chromium time with 5 µs steps rather
 * than 100 µs ones, and the solves it times take 3 µs and more.
 */
export async function openBenchPage() {
  const browser = await startBrowser({ root });
  try {
    await isolate(browser.context);
    const page = await browser.open('bench/browser/index.html');
    await page.evaluate(() => window.benchPage.ready());
    if (!(await page.evaluate(() => window.crossOriginIsolated)))
      throw new Error('the bench page is not cross-origin isolated (its times would be in 100 µs steps)');
    return {
      call: (name, ...args) => page.evaluate(([n, a]) => window.benchPage[n](...a), [name, args]),
      errors: () => page.consoleErrors,
      close: () => browser.close(),
    };
  } catch (error) {
    await browser.close();
    throw error;
  }
}
