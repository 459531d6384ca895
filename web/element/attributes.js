// The attributes of <ik-figure> read into values, each checked where it enters: a bad value is an Error whose
// message starts with the attribute's name (`target: must be three numbers "x,y,z"`), as the core names its fields.
import { VIEWS } from './figure-view.js';

export const MODES = ['fk', 'ik', 'interp'];
export const CONTROLS = [
  'step',
  'play',
  'solve',
  'reset',
  'sliders',
  'scrubber',
  'plot',
  'status',
  'jacobian',
  'formula',
];
/** Without a `controls` attribute: what the mode needs to be worked with, and its state in words. */
export const DEFAULT_CONTROLS = {
  fk: ['sliders', 'status'],
  ik: ['step', 'play', 'reset', 'status'],
  interp: ['play', 'scrubber', 'status'],
};
export const THEMES = ['light', 'dark'];

const oneOf = (name, value, allowed) => {
  if (!allowed.includes(value)) throw new Error(`${name}: "${value}" is not one of ${allowed.join(', ')}`);
  return value;
};

export const parseMode = (value) => oneOf('mode', value.trim(), MODES);
export const parseView = (value) => oneOf('view', value.trim(), VIEWS);
export const parseTheme = (value) => oneOf('theme', value.trim(), THEMES);

/** "step play, plot" → ['step', 'play', 'plot']. */
export function parseControls(value) {
  const names = value.split(/[\s,]+/).filter(Boolean);
  for (const name of names) oneOf('controls', name, CONTROLS);
  return names;
}

/** "0.5, 1, 0" → [0.5, 1, 0]. */
export function parseTarget(value) {
  const parts = value.split(',').map((s) => s.trim());
  const xyz = parts.map(Number);
  if (parts.length !== 3 || parts.some((s) => s === '') || !xyz.every(Number.isFinite))
    throw new Error(`target: must be three numbers "x,y,z" (got "${value}")`);
  return xyz;
}

/** Iterations per second while playing. */
export function parseRate(value) {
  const rate = Number(value);
  if (!(rate > 0) || !Number.isFinite(rate))
    throw new Error(`rate: must be a positive number of iterations per second (got "${value}")`);
  return rate;
}

/** "320" (pixels) or any CSS length ("20rem", "40vh"). */
export function parseHeight(value) {
  const text = value.trim();
  if (/^\d+(\.\d+)?$/.test(text)) return `${text}px`;
  if (CSS.supports('height', text) && !/^(auto|inherit|initial|unset|revert)/.test(text)) return text;
  throw new Error(`height: must be a length such as 320 or 20rem (got "${value}")`);
}

/** JSON text of an attribute or the inline script; `name` heads the message. */
export function parseJson(name, text) {
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new Error(`${name}: not valid JSON (${error.message})`);
  }
}

/** The solver-params object. */
export function parseSolverParams(text) {
  const params = parseJson('solver-params', text);
  if (params === null || typeof params !== 'object' || Array.isArray(params))
    throw new Error('solver-params: must be a JSON object such as {"damping": 0.1}');
  return params;
}
