// Small DOM builders shared by the panels, number fields that accept "pi/2" or "90deg", and the marking of the
// field a validation error names.
import { pathMatches } from './scene-document.js';

/** h('div', { class: 'x', onclick }, child, 'text') → element. */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs ?? {})) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith('on')) el.addEventListener(key.slice(2), value);
    else if (key === 'class') el.className = value;
    else if (key === 'dataset') Object.assign(el.dataset, value);
    else if (key in el && typeof value !== 'string') el[key] = value;
    else el.setAttribute(key, value === true ? '' : value);
  }
  for (const child of children.flat()) if (child !== null && child !== undefined && child !== false) el.append(child);
  return el;
}

/** "0.5", "pi/2", "-pi", "2*pi/3", "90deg" → number; anything else is returned as typed (the core reports it). */
export function parseNumber(text) {
  const s = String(text).trim();
  if (s !== '' && Number.isFinite(Number(s))) return Number(s);
  const deg = /^([-+]?\d*\.?\d+)\s*(deg|°)$/i.exec(s);
  if (deg) return (Number(deg[1]) * Math.PI) / 180;
  const pi = /^([-+]?)(\d*\.?\d*)\s*\*?\s*pi(?:\s*\/\s*(\d*\.?\d+))?$/i.exec(s);
  if (pi) return ((pi[1] === '-' ? -1 : 1) * (pi[2] ? Number(pi[2]) : 1) * Math.PI) / (pi[3] ? Number(pi[3]) : 1);
  return s;
}

/** Short display of a number (full precision stays in the document). */
export function formatNumber(value, digits = 4) {
  if (typeof value !== 'number') return String(value ?? '');
  if (value === 0) return '0';
  if (!Number.isFinite(value)) return String(value);
  if (Math.abs(value) >= 1e5) return value.toExponential(2);
  const fixed = Number(value.toFixed(digits));
  return String(fixed === 0 ? value.toPrecision(2) : fixed);
}

/** A text field for a number at document path `path`; `onValue(parsed, path)` on every keystroke. */
export function numberField(path, value, onValue, attrs = {}) {
  return h('input', {
    class: 'num',
    type: 'text',
    inputmode: 'decimal',
    spellcheck: 'false',
    value: formatNumber(value),
    dataset: { path },
    'aria-label': attrs.label ?? path,
    title: attrs.title,
    oninput: (e) => onValue(parseNumber(e.target.value), path),
  });
}

/** Sets the value at a document path such as "dh.joints[2].limits[0]". */
export function setPath(doc, path, value) {
  const keys = path.match(/[^.[\]]+/g).map((k) => (/^\d+$/.test(k) ? Number(k) : k));
  let node = doc;
  keys.slice(0, -1).forEach((k, i) => {
    if (node[k] === undefined) node[k] = typeof keys[i + 1] === 'number' ? [] : {};
    node = node[k];
  });
  node[keys[keys.length - 1]] = value;
}

/** Marks the inputs under `root` that the error ({ path, message }) names, with the message beside the first. */
export function markErrors(root, error) {
  root.querySelectorAll('.field-error').forEach((el) => el.remove());
  const fields = [...root.querySelectorAll('[data-path]')];
  for (const el of fields) {
    el.classList.remove('invalid');
    el.removeAttribute('aria-invalid');
  }
  if (!error?.path) return null;
  const exact = fields.filter((el) => el.dataset.path === error.path);
  const hits = exact.length ? exact : fields.filter((el) => pathMatches(el.dataset.path, error.path));
  for (const el of hits) {
    el.classList.add('invalid');
    el.setAttribute('aria-invalid', 'true');
    el.title = error.text;
  }
  if (!hits.length) return null;
  const anchor = hits[0].closest('[data-error-anchor]') ?? hits[0];
  anchor.insertAdjacentElement(
    'afterend',
    h('div', { class: 'field-error', role: 'alert' }, `${error.path}: ${error.message}`),
  );
  return hits[0];
}
