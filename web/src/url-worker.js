// Compresses a Share-link state off the page's thread (url-state.js, writeUrlState): lz-string over a 10,000-link
// scene's JSON took seconds, and the page writes the state into its address bar after every pose change. Also
// decompresses the link's state the page starts from ({ packed }: readHashOffThread), to its text or null.
import LZString from 'lz-string';

self.onmessage = ({ data: { id, json, packed } }) => {
  if (packed === undefined) return self.postMessage({ id, packed: LZString.compressToEncodedURIComponent(json) });
  let text = null;
  try {
    text = LZString.decompressFromEncodedURIComponent(packed);
  } catch {
    // null: the link is truncated or altered (url-state.js says so)
  }
  self.postMessage({ text });
};
