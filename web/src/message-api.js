// window.ikplay over postMessage, so that a page on another origin can drive the playground in its iframe. A request
// is { type: 'ikplay-call', id, method, args }; its answer, posted back to the sender only, is
// { type: 'ikplay-result', id, result } or { type: 'ikplay-error', id, error: { message, path } }. Only the origins
// the `allow-origin` URL parameter lists (and the page's own) are served; any other gets an error answer naming the
// parameter, and nothing of the page's state. Once ready the page announces itself with { type: 'ikplay-ready',
// methods } to each allowed origin (postMessage delivers it only to a parent of that origin).
import { splitError } from './scene-document.js';

export const CALL = 'ikplay-call';

/** Answers the messages of allowed origins with `api`'s calls; returns a function that stops listening. */
export function installMessageApi(api, allowOrigins, { target = window } = {}) {
  const allowed = new Set([location.origin, ...allowOrigins]);
  const methods = Object.keys(api).filter((k) => typeof api[k] === 'function');
  // An opaque origin ("null": a sandboxed frame) cannot be addressed, so it gets no answer.
  const answer = (event, body) =>
    event.origin !== 'null' && event.source?.postMessage({ id: event.data.id, ...body }, event.origin);
  const fail = (event, error, path) =>
    answer(event, { type: 'ikplay-error', error: path ? { message: error.message, path } : splitErrorPlain(error) });

  async function onMessage(event) {
    const message = event.data;
    if (!message || typeof message !== 'object' || message.type !== CALL) return; // not ours (devtools, extensions)
    if (!allowed.has(event.origin))
      return fail(
        event,
        new Error(`allow-origin: ${event.origin} may not drive this page (not listed)`),
        'allow-origin',
      );
    const { method, args = [] } = message;
    if (typeof method !== 'string' || !methods.includes(method))
      return fail(event, new Error(`method: unknown ${JSON.stringify(method)}; one of ${methods.join(', ')}`));
    if (!Array.isArray(args)) return fail(event, new Error('args: must be an array'));
    try {
      const result = await api[method](...args);
      answer(event, { type: 'ikplay-result', result: result === undefined ? null : result });
    } catch (error) {
      fail(event, error);
    }
  }

  target.addEventListener('message', onMessage);
  if (window.parent !== window)
    for (const origin of allowed) window.parent.postMessage({ type: 'ikplay-ready', methods }, origin);
  return () => target.removeEventListener('message', onMessage);
}

/** { message, path } of an error (its field path first when the core named one), plain data for postMessage. */
function splitErrorPlain(error) {
  const { path, text } = splitError(error);
  return { message: text, path };
}
