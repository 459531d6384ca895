// The playground as `npm start` serves it (scripts/serve.mjs, with its security headers), and a second origin for the
// page that embeds it, with Chromium from the harness. Console errors, Content-Security-Policy violations and failed
// requests are collected per page.
import { before, after } from 'node:test';
import { createServer } from 'node:http';
import { fileURLToPath } from 'node:url';
import { startBrowser } from './harness.mjs';
import { createStaticServer } from '../../scripts/serve.mjs';

const dist = fileURLToPath(new URL('../../web/dist/', import.meta.url));
const listen = (server) =>
  new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(`http://127.0.0.1:${server.address().port}`)));

/** A page of another origin that embeds the playground: plain HTML, its script comes from the test. */
const PARENT_PAGE = '<!doctype html><meta charset="utf-8"><title>lesson</title><body style="margin:0"></body>';

/**
 * Starts the playground's server (`origin`), the embedding page's (`parentOrigin`) and Chromium before a file's
 * tests; hands { origin, parentOrigin, context, open(url, viewport) } to `onStart`.
 */
export function useServedPages(onStart, { root = dist } = {}) {
  let browser;
  const servers = [];
  before(async () => {
    const site = createStaticServer(root);
    const parent = createServer((req, res) => {
      res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
      res.end(PARENT_PAGE);
    });
    servers.push(site, parent);
    const [origin, parentOrigin] = await Promise.all([listen(site), listen(parent)]);
    browser = await startBrowser();
    await onStart({ origin, parentOrigin, context: browser.context, open });
  });
  after(async () => {
    await browser?.close();
    for (const server of servers) server.close();
  });

  async function open(url, viewport = { width: 1280, height: 800 }, { ready = true } = {}) {
    const page = await browser.context.newPage();
    page.consoleErrors = [];
    page.on('console', (m) => m.type() === 'error' && page.consoleErrors.push(m.text()));
    page.on('pageerror', (e) => page.consoleErrors.push(String(e.stack ?? e)));
    page.on('response', (r) => r.status() >= 400 && page.consoleErrors.push(`HTTP ${r.status()} ${r.url()}`));
    page.on('requestfailed', (r) => page.consoleErrors.push(`failed ${r.url()}: ${r.failure()?.errorText}`));
    await page.setViewportSize(viewport);
    page.mainResponse = await page.goto(url);
    if (ready) await page.waitForSelector('body[data-ready=true]', { timeout: 30000 });
    return page;
  }
}
