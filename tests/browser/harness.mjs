// Shared set-up for the browser tests: a static server over the built playground (web/dist) and headless Chromium
// launched as TOOLCHAIN.md says, with console errors collected per page.
import { before, after } from 'node:test';
import { createServer } from 'node:http';
import { readFile, mkdtemp, mkdir, rm } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = fileURLToPath(new URL('../../web/dist/', import.meta.url));
export const artifacts = fileURLToPath(new URL('../artifacts/', import.meta.url));

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.mjs': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
};

function serve(dir) {
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    try {
      const body = await readFile(join(dir, path.endsWith('/') ? `${path}index.html` : path));
      res.writeHead(200, {
        'content-type': TYPES[extname(path)] ?? (path.endsWith('/') ? TYPES['.html'] : 'application/octet-stream'),
      });
      res.end(body);
    } catch {
      res.writeHead(404);
      res.end('not found');
    }
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

/**
 * Serves every response of the browser's `context` cross-origin isolated (COOP and COEP headers), as a page that
 * wants SharedArrayBuffer and 5 µs timers must be (the bench page; the solve pool's shared-memory transport).
 */
export async function isolate(context) {
  await context.route('**/*', async (route) => {
    const response = await route.fetch();
    const headers = {
      ...response.headers(),
      'cross-origin-opener-policy': 'same-origin',
      'cross-origin-embedder-policy': 'require-corp',
    };
    await route.fulfill({ response, headers });
  });
}

/**
 * Starts the server (over `root`, by default the built playground) and the browser; returns { url, open(path,
 * viewport), close() }.
 */
export async function startBrowser({ root: dir = root } = {}) {
  const server = await serve(dir);
  const url = `http://127.0.0.1:${server.address().port}/`;
  const profile = await mkdtemp(join(tmpdir(), 'ikplay-chromium-'));
  await mkdir(artifacts, { recursive: true });
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
    ],
  });
  return {
    url,
    context,
    /** A page at `path` (hash included) once the playground is ready; page.consoleErrors collects errors. */
    async open(path = '', viewport = { width: 1280, height: 800 }) {
      const page = await context.newPage();
      page.consoleErrors = [];
      page.on('console', (m) => m.type() === 'error' && page.consoleErrors.push(m.text()));
      page.on('pageerror', (e) => page.consoleErrors.push(String(e.stack ?? e)));
      // A missing asset (a KaTeX font, say) counts as an error too, with its URL.
      page.on('response', (r) => r.status() >= 400 && page.consoleErrors.push(`HTTP ${r.status()} ${r.url()}`));
      page.on('requestfailed', (r) => page.consoleErrors.push(`failed ${r.url()}: ${r.failure()?.errorText}`));
      await page.setViewportSize(viewport);
      await page.goto(url + path);
      await page.waitForSelector('body[data-ready=true]', { timeout: 20000 });
      return page;
    },
    async close() {
      await context.close();
      server.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/** Starts the server and Chromium before a file's tests (handing them to `onStart`) and closes both after. */
export function usePlayground(onStart) {
  let browser;
  before(async () => {
    browser = await startBrowser();
    await onStart(browser);
  });
  after(() => browser?.close());
}

/** Fraction of canvas pixels that differ from the clear colour: more than a few percent means something is drawn. */
export async function drawnFraction(page) {
  const data = await canvasPixels(page);
  const [r0, g0, b0] = [0x12, 0x16, 0x1c];
  let drawn = 0;
  for (let i = 0; i < data.length; i += 4)
    if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 30) drawn++;
  return drawn / (data.length / 4);
}

/** Waits for the next two animation frames (the page renders on demand in its frame loop). */
export const frames = (page) =>
  page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** The canvas scaled down to 160×100, as RGBA bytes (to compare two renderings). */
export function canvasPixels(page) {
  return page.evaluate(() => {
    const src = document.querySelector('#viewport canvas');
    const c = document.createElement('canvas');
    c.width = 160;
    c.height = 100;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0, c.width, c.height);
    return Array.from(g.getImageData(0, 0, c.width, c.height).data);
  });
}
