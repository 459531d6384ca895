// Where the core's calls cross into JS. A failed call in the core returns a default value and raises a flag with its
// message (js_interop.hpp, CallError) instead of throwing through C++, which would skip the cleanup of its arguments
// and frames and leak on every error; here, after the call has returned and freed everything, the flag becomes a JS
// Error.

// Methods embind puts on every class' prototype, which never fail in the core.
const HANDLE_METHODS = new Set(['constructor', 'clone', 'delete', 'deleteLater', 'isAliasOf', 'isDeleted']);

/** The core with every call that can fail throwing its Error. */
export function throwingCore(core) {
  const flag = core.callErrorFlag() >> 2;
  const raise = (result) => {
    if (core.HEAP32[flag] !== 0) throw new Error(core.takeCallError());
    return result;
  };
  const checked = (call) =>
    function (...args) {
      return raise(call.apply(this, args));
    };
  const isClass = (value) => typeof value === 'function' && typeof value.prototype?.delete === 'function';
  const wrapped = {};
  for (const key of Object.keys(core)) {
    const value = core[key];
    if (key.startsWith('_') || typeof value !== 'function') continue;
    if (!isClass(value)) {
      wrapped[key] = checked(value);
      continue;
    }
    const proto = value.prototype;
    for (const name of Object.getOwnPropertyNames(proto)) {
      if (!HANDLE_METHODS.has(name) && typeof proto[name] === 'function') proto[name] = checked(proto[name]);
    }
    // A refused construction returns no object: the flag is read before anything uses it.
    wrapped[key] = function (...args) {
      return raise(new value(...args));
    };
  }
  return Object.assign(Object.create(core), wrapped);
}

/**
 * Throws for the first number in `value` that is not finite, by its field path ("targets[0].position[1]: must be a
 * finite number, got NaN"): JSON.stringify would send it as null, and the core would name a null nobody wrote.
 * `root` is the document's name ("" for a scene, whose fields are named bare). Iterative, so any depth is safe.
 */
export function checkFinite(value, root) {
  const pending = [[value, root]];
  const seen = new Set();
  while (pending.length) {
    const [v, path] = pending.pop();
    if (typeof v === 'number') {
      if (!Number.isFinite(v)) throw new Error(`${path || 'value'}: must be a finite number, got ${v}`);
      continue;
    }
    if (v === null || typeof v !== 'object' || seen.has(v)) continue;
    seen.add(v);
    const entries = Array.isArray(v) || ArrayBuffer.isView(v) ? Array.from(v, (x, i) => [`[${i}]`, x]) : [];
    if (!entries.length && !Array.isArray(v) && !ArrayBuffer.isView(v)) {
      for (const [k, x] of Object.entries(v)) entries.push([path ? `.${k}` : k, x]);
    }
    for (let i = entries.length - 1; i >= 0; i--) pending.push([entries[i][1], path + entries[i][0]]);
  }
}
