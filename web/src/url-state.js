// The page's URL: the query holds the parameters a link or an embedding page sets (preset, scene, mode, solver,
// target, panels, embed, allow-origin), the hash the state a Share link reproduces (the scene, the pose shown and the
// mode), compressed with lz-string. Everything read here is checked before the page uses it: a bad field is reported
// as { path, message } (the field named) and dropped, so the page starts with what is valid.
import LZString from 'lz-string';

const KEY = 'scene';
export const MODES = ['fk', 'ik', 'interp'];
/** The sidebar's tabs, in their order; `panels` lists the ones to show. */
export const PANELS = ['chain', 'pose', 'solver', 'jacobian'];
/** The core's bound on every number it reads (kMaxMagnitude in cpp/ikplay/model.hpp). */
const MAX_MAGNITUDE = 1e9;
/**
 * The longest `#scene=` the page decodes: a 10,000-link chain (the core's kMaxLinks) compresses to about 95 kB, so
 * this leaves room for any scene the core accepts while a pasted megabyte of text is refused before decoding.
 */
export const MAX_HASH_CHARS = 2_000_000;

/**
 * The most links a scene from a link (Share hash or `scene` URL) may have in the playground: the core takes 100,000,
 * but the page builds a label and a slider per link and draws every one, and at 20,000 links it froze for half a
 * minute. Bigger scenes load through the package.
 */
export const PAGE_MAX_LINKS = 10_000;

/** Throws `links: at most ...` (or `dh.joints: ...`) for a scene too big for the page. */
export function checkPageSize(scene) {
  const [path, count] = Array.isArray(scene?.links)
    ? ['links', scene.links.length]
    : ['dh.joints', Array.isArray(scene?.dh?.joints) ? scene.dh.joints.length : 0];
  if (count > PAGE_MAX_LINKS)
    throw new Error(
      `${path}: at most ${PAGE_MAX_LINKS} links in the playground, got ${count} (the package takes up to 100000)`,
    );
}

/** The query parameters the page reads; the state ones are dropped from the URL once the hash carries the state. */
const STATE_PARAMS = ['preset', 'scene', 'mode', 'solver', 'target'];
const VIEW_PARAMS = ['panels', 'embed', 'allow-origin'];

const describe = (value) => {
  const text = typeof value === 'string' ? JSON.stringify(value) : String(value);
  return text.length > 40 ? `${text.slice(0, 40)}\u2026` : text;
};
const oneOf = (list) => list.map((v) => `"${v}"`).join(', ');

/** An `x,y,z` target: three finite numbers within the core's range, or an error message. */
function readPoint(text) {
  const parts = text.split(',');
  if (parts.length !== 3) return { error: `must be x,y,z (three numbers), got ${describe(text)}` };
  const point = parts.map((p) => (p.trim() === '' ? NaN : Number(p)));
  const bad = point.findIndex((v) => !Number.isFinite(v) || Math.abs(v) > MAX_MAGNITUDE);
  if (bad >= 0)
    return { error: `value ${bad + 1} must be a finite number of magnitude at most 1e9, got ${describe(parts[bad])}` };
  return { point };
}

/** An origin such as `https://lessons.example.org` (scheme, host, port; no path), or null. */
function readOrigin(text) {
  try {
    const url = new URL(text);
    return url.origin !== 'null' && url.href.replace(/\/$/, '') === url.origin ? url.origin : null;
  } catch {
    return null;
  }
}

/**
 * The query parameters of `search`, checked: { params, errors }. `presets`: the preset ids; `methods`: the solver
 * method names. `params` has only valid values: preset, sceneUrl (absolute URL), mode, solver, target ([x, y, z]),
 * panels (tab names, or null for all), embed (boolean), allowOrigins (origins).
 */
export function readQuery(search, { presets, methods }) {
  const query = new URLSearchParams(search);
  const params = { panels: null, embed: false, allowOrigins: [] };
  const errors = [];
  const fail = (path, message) => errors.push({ path, message });
  const known = [...STATE_PARAMS, ...VIEW_PARAMS];
  for (const key of new Set(query.keys())) {
    if (!known.includes(key)) fail(key, `unknown URL parameter; the page reads ${oneOf(known)}`);
    else if (query.getAll(key).length > 1) fail(key, 'given more than once');
  }
  const get = (key) => (query.has(key) ? query.get(key) : null);

  const preset = get('preset');
  if (preset !== null) {
    if (presets.includes(preset)) params.preset = preset;
    else fail('preset', `unknown preset ${describe(preset)}; one of ${oneOf(presets)}`);
  }
  const scene = get('scene');
  if (scene !== null) {
    let url = null;
    try {
      url = new URL(scene, location.href);
    } catch {
      /* reported below */
    }
    if (!url || !['http:', 'https:'].includes(url.protocol))
      fail('scene', `must be the http(s) URL of a scene JSON file, got ${describe(scene)}`);
    else if (params.preset) fail('scene', 'give either preset or scene, not both');
    else params.sceneUrl = url.href;
  }
  const mode = get('mode');
  if (mode !== null) {
    if (MODES.includes(mode)) params.mode = mode;
    else fail('mode', `unknown mode ${describe(mode)}; one of ${oneOf(MODES)}`);
  }
  const solver = get('solver');
  if (solver !== null) {
    if (methods.includes(solver)) params.solver = solver;
    else fail('solver', `unknown method ${describe(solver)}; one of ${oneOf(methods)}`);
  }
  const target = get('target');
  if (target !== null) {
    const { point, error } = readPoint(target);
    if (error) fail('target', error);
    else params.target = point;
  }
  const panels = get('panels');
  if (panels !== null) {
    const names = panels === '' || panels === 'none' ? [] : panels.split(',').map((p) => p.trim());
    const unknown = names.find((n) => !PANELS.includes(n));
    if (unknown !== undefined)
      fail('panels', `unknown panel ${describe(unknown)}; a list of ${oneOf(PANELS)}, or none`);
    else params.panels = names;
  }
  const embed = get('embed');
  if (embed !== null) {
    if (embed === '1' || embed === '0') params.embed = embed === '1';
    else fail('embed', `must be 1 or 0, got ${describe(embed)}`);
  }
  const allow = get('allow-origin');
  if (allow !== null) {
    for (const text of allow.split(/[\s,]+/).filter(Boolean)) {
      const origin = readOrigin(text);
      if (origin) params.allowOrigins.push(origin);
      else fail('allow-origin', `must be origins such as https://example.org (no path, no *), got ${describe(text)}`);
    }
  }
  return { params, errors };
}

/**
 * The state a Share link carries, from `hash`: { state, errors } where state is null or { scene, pose?, mode? } with
 * each field checked as far as it can be without the core (the pose's length is checked once the scene loaded, by
 * checkPose). An undecodable hash is an error, never silently the default scene.
 */
export function readHash(hash) {
  const packed = packedState(hash);
  return stateOf(packed, readable(packed) ? decompress(packed) : null);
}

/**
 * readHash() with a long state (a scene of thousands of links: WORKER_FROM_HASH_CHARS) decompressed in a worker
 * (url-worker.js), not on the page's thread, where lz-string took a 10,000-link link a tenth of a second or more.
 */
export async function readHashOffThread(hash) {
  const packed = packedState(hash);
  if (!readable(packed) || packed.length < WORKER_FROM_HASH_CHARS || typeof Worker === 'undefined')
    return readHash(hash);
  return stateOf(packed, await decompressOffThread(packed));
}

/** Compressed states longer than this are decompressed in a worker when the page starts from them. */
const WORKER_FROM_HASH_CHARS = 50_000;

const packedState = (hash) => new URLSearchParams(hash.replace(/^#/, '')).get(KEY);
const readable = (packed) => packed !== null && packed.length <= MAX_HASH_CHARS;

/** The text of a compressed state, or null when it does not decode. */
function decompress(packed) {
  try {
    return LZString.decompressFromEncodedURIComponent(packed);
  } catch {
    return null;
  }
}

/** decompress() in a worker of its own, ended once it answers (on the page's thread if the worker fails). */
function decompressOffThread(packed) {
  return new Promise((resolve) => {
    const decoder = new Worker(new URL('./url-worker.js', import.meta.url), { type: 'module' });
    const done = (text) => (decoder.terminate(), resolve(text));
    decoder.onmessage = ({ data }) => done(data.text);
    decoder.onerror = () => done(decompress(packed));
    decoder.postMessage({ packed });
  });
}

/** The state of a link's hash from its compressed form `packed` (null: none) and the text it decoded to. */
function stateOf(packed, text) {
  if (packed === null) return { state: null, errors: [] };
  const fail = (path, message) => ({ state: null, errors: [{ path, message }] });
  if (packed.length > MAX_HASH_CHARS)
    return fail('#scene', `the link is ${packed.length} characters long, above the page's limit of ${MAX_HASH_CHARS}`);
  if (!text) return fail('#scene', 'could not be decoded: the link is truncated or altered');
  let state;
  try {
    state = JSON.parse(text);
  } catch (error) {
    return fail('#scene', `decoded to invalid JSON (${error.message})`);
  }
  if (!state || typeof state !== 'object' || Array.isArray(state))
    return fail('#scene', 'must decode to an object { scene, pose, mode }');
  if (!state.scene || typeof state.scene !== 'object' || Array.isArray(state.scene))
    return fail('#scene.scene', 'must be a scene object');
  const errors = [];
  const out = { scene: state.scene };
  for (const key of Object.keys(state))
    if (!['scene', 'pose', 'mode'].includes(key))
      errors.push({ path: `#scene.${key}`, message: 'unknown field; a Share link has "scene", "pose" and "mode"' });
  if (state.pose !== undefined) {
    const bad = Array.isArray(state.pose) ? state.pose.findIndex((v) => typeof v !== 'number') : -1;
    if (!Array.isArray(state.pose)) errors.push({ path: '#scene.pose', message: 'must be an array of numbers' });
    else if (bad >= 0)
      errors.push({ path: `#scene.pose[${bad}]`, message: `must be a number, got ${describe(state.pose[bad])}` });
    else out.pose = state.pose;
  }
  if (state.mode !== undefined) {
    if (MODES.includes(state.mode)) out.mode = state.mode;
    else errors.push({ path: '#scene.mode', message: `unknown mode ${describe(state.mode)}; one of ${oneOf(MODES)}` });
  }
  return { state: out, errors };
}

/** A URL (of this page) that reproduces `state` = { scene, pose, mode }, keeping the view parameters. */
export function urlFor(state) {
  const url = new URL(location.href);
  for (const key of STATE_PARAMS) url.searchParams.delete(key);
  url.hash = `${KEY}=${LZString.compressToEncodedURIComponent(JSON.stringify(state))}`;
  return url.href;
}

let pending = 0;
/** States whose JSON is longer than this are compressed in a worker (url-worker.js), not on the page's thread. */
const WORKER_FROM_CHARS = 100_000;
let worker = null;
let latest = 0; // the id of the last state handed to the worker: an older reply is dropped

/** The address of this page with `packed` (a compressed state) as its hash, keeping the view parameters. */
function urlWithPacked(packed) {
  const url = new URL(location.href);
  for (const key of STATE_PARAMS) url.searchParams.delete(key);
  url.hash = `${KEY}=${packed}`;
  return url.href;
}

/**
 * Writes `state` into the address bar now (the Share button) and returns its URL: a write that writeUrlState still
 * holds back (a scene changed less than its 250 ms ago) or a big state still in the worker is older, and would
 * otherwise replace this one in the address bar after it was shared.
 */
export function writeUrlStateNow(state) {
  clearTimeout(pending);
  latest++;
  const url = urlFor(state);
  history.replaceState(null, '', url);
  return url;
}

/**
 * Writes `state` into the address bar (replacing the entry), at most a few times a second. A big state (a scene of
 * thousands of links) is compressed in a worker, so that showing a pose never waits for it.
 */
export function writeUrlState(state) {
  clearTimeout(pending);
  pending = setTimeout(() => {
    const json = JSON.stringify(state);
    if (json.length < WORKER_FROM_CHARS || typeof Worker === 'undefined') {
      latest++; // a bigger state still in the worker is older than this one
      return history.replaceState(null, '', urlWithPacked(LZString.compressToEncodedURIComponent(json)));
    }
    if (!worker) {
      worker = new Worker(new URL('./url-worker.js', import.meta.url), { type: 'module' });
      worker.onmessage = ({ data: { id, packed } }) => {
        if (id === latest) history.replaceState(null, '', urlWithPacked(packed));
      };
    }
    worker.postMessage({ id: ++latest, json });
  }, 250);
}
