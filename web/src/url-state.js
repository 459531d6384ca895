// The page's URL carries the scene (and the pose shown), compressed with lz-string, so a link reproduces it.
import LZString from 'lz-string';

const KEY = 'scene';

/** The state in the current URL's hash, or null. */
export function readUrlState(hash = location.hash) {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const packed = params.get(KEY);
  if (!packed) return null;
  try {
    const state = JSON.parse(LZString.decompressFromEncodedURIComponent(packed));
    return state && typeof state === 'object' && state.scene ? state : null;
  } catch {
    return null;
  }
}

/** A URL (of this page) that reproduces `state` = { scene, pose, mode }. */
export function urlFor(state) {
  const url = new URL(location.href);
  url.hash = `${KEY}=${LZString.compressToEncodedURIComponent(JSON.stringify(state))}`;
  return url.href;
}

let pending = 0;

/** Writes `state` into the address bar (replacing the entry), at most a few times a second. */
export function writeUrlState(state) {
  clearTimeout(pending);
  pending = setTimeout(() => history.replaceState(null, '', urlFor(state)), 250);
}
