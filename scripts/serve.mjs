#!/usr/bin/env node
// Serves the built playground (web/dist: the page, the lessons, the figure's module) with the security headers a
// static host should send (README, "Security headers"): a Content-Security-Policy without inline or eval'd script
// ('wasm-unsafe-eval' lets the page compile its WebAssembly), nosniff, and frame-ancestors for the embed mode.
//   node scripts/serve.mjs [--port 8080] [--host 127.0.0.1] [--root web/dist]
// FRAME_ANCESTORS (environment) sets who may embed the page in a frame: a CSP source list, default * (any page may
// embed it; the postMessage API answers only the origins its allow-origin parameter lists). With 'self' or 'none'
// the matching X-Frame-Options is sent too, for browsers that predate frame-ancestors.
import { createServer } from 'node:http';
import { open } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
};

/**
 * The Content-Security-Policy of every page: scripts, styles, fonts and the .wasm from this origin only; style
 * attributes allowed (KaTeX sets the size of each glyph box in one), stylesheets only as files; scene JSON may be
 * fetched from any https origin (the `scene` URL parameter: data, checked by the core, never run); workers from this
 * origin or a blob made by its own script.
 */
export function contentSecurityPolicy(frameAncestors = '*') {
  return [
    "default-src 'self'",
    "script-src 'self' 'wasm-unsafe-eval'",
    "style-src 'self'",
    "style-src-attr 'unsafe-inline'",
    "img-src 'self' data: blob:",
    "font-src 'self' data:",
    "connect-src 'self' https:",
    "worker-src 'self' blob:",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
    `frame-ancestors ${frameAncestors}`,
  ].join('; ');
}

/** The headers sent with every response. */
export function securityHeaders(frameAncestors = '*') {
  const headers = {
    'content-security-policy': contentSecurityPolicy(frameAncestors),
    'x-content-type-options': 'nosniff',
    'referrer-policy': 'no-referrer',
  };
  if (frameAncestors === "'self'") headers['x-frame-options'] = 'SAMEORIGIN';
  if (frameAncestors === "'none'") headers['x-frame-options'] = 'DENY';
  return headers;
}

/** A server of the files under `root` with the security headers; a directory serves its index.html. */
export function createStaticServer(root, { frameAncestors = '*' } = {}) {
  const base = resolve(root);
  const headers = securityHeaders(frameAncestors);
  return createServer(async (req, res) => {
    const send = (status, type, body) => {
      res.writeHead(status, { ...headers, 'content-type': type });
      res.end(body);
    };
    if (req.method !== 'GET' && req.method !== 'HEAD') return send(405, TYPES['.txt'], 'method not allowed\n');
    let path;
    try {
      path = decodeURIComponent(new URL(req.url, 'http://host').pathname);
    } catch {
      return send(400, TYPES['.txt'], 'bad request\n');
    }
    let file = join(base, normalize(path));
    if (file !== base && !file.startsWith(base + sep)) return send(404, TYPES['.txt'], 'not found\n');
    if (path.endsWith('/')) file = join(file, 'index.html');
    let handle;
    try {
      handle = await open(file);
      const stat = await handle.stat();
      if (stat.isDirectory()) {
        res.writeHead(301, { ...headers, location: `${new URL(req.url, 'http://host').pathname}/` });
        return res.end();
      }
      const body = req.method === 'HEAD' ? '' : await handle.readFile();
      send(200, TYPES[extname(file)] ?? 'application/octet-stream', body);
    } catch {
      send(404, TYPES['.txt'], 'not found\n');
    } finally {
      await handle?.close();
    }
  });
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const arg = (name, fallback) => {
    const i = process.argv.indexOf(`--${name}`);
    return i > 0 && process.argv[i + 1] ? process.argv[i + 1] : fallback;
  };
  const root = arg('root', fileURLToPath(new URL('../web/dist/', import.meta.url)));
  const port = Number(arg('port', process.env.PORT ?? 8080));
  const host = arg('host', process.env.HOST ?? '127.0.0.1');
  const server = createStaticServer(root, { frameAncestors: process.env.FRAME_ANCESTORS ?? '*' });
  server.on('error', (error) => {
    console.error(`serve: ${error.message}`);
    process.exit(2);
  });
  server.listen(port, host, () => console.log(`ikplay playground: http://${host}:${port}/`));
}
