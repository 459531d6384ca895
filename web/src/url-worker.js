// Compresses a Share-link state off the page's thread (url-state.js, writeUrlState): lz-string over a 10,000-link
// scene's JSON took seconds, and the page writes the state into its address bar after every pose change.
import LZString from 'lz-string';

self.onmessage = ({ data: { id, json } }) => {
  self.postMessage({ id, packed: LZString.compressToEncodedURIComponent(json) });
};
