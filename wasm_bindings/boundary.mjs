// Where the core's calls cross into JS. A failed call in the core returns a default value and raises a flag with its
// message (js_interop.hpp, CallError) instead of throwing through C++, which would skip the cleanup of its arguments
// and frames and leak on every error; here, after the call has returned and freed everything, the flag becomes a JS
// Error. The message is read from the heap as it stands (a static block): reading it allocates nothing in the module,
// whose heap may be full when the error is an allocation failure.

// Methods embind puts on every class' prototype, which never fail in the core.
const HANDLE_METHODS = new Set(['constructor', 'clone', 'delete', 'deleteLater', 'isAliasOf', 'isDeleted']);

/** What a call's text arguments are, for the message when they do not fit the heap. */
const TEXT_ARGUMENTS = {
  SceneModel: "the scene's text",
  SolverHandle: "the solver's targets and options",
  runBenchmark: "the benchmark set's text",
};

const utf8 = new TextDecoder();

/** The core with every call that can fail throwing its Error. */
export function throwingCore(core) {
  const block = core.callErrorBlock(); // CallError::Block: int pending, int length, then the UTF-8 text
  const raise = (result) => {
    if (core.HEAP32[block >> 2] !== 0) {
      const length = core.HEAP32[(block >> 2) + 1];
      core.HEAP32[block >> 2] = 0;
      throw new Error(utf8.decode(core.HEAPU8.subarray(block + 8, block + 8 + length)));
    }
    return result;
  };
  /**
   * Makes sure the heap has room for the copies embind makes of the string arguments before it makes them: its
   * malloc for each is not checked, and on a full heap a string written through the null pointer would corrupt the
   * module for good. Each is held until all fit, then freed; embind's own allocations, made next with no other in
   * between, get the same room.
   */
  const roomForText = (args, name) => {
    let held = null;
    for (const a of args) {
      if (typeof a !== 'string') continue;
      const bytes = 3 * a.length + 5; // the most UTF-8 bytes a JS string takes, with embind's length and terminator
      const address = core._malloc(bytes);
      held ??= [];
      if (address) {
        held.push(address);
        continue;
      }
      for (const p of held) core._free(p);
      const what = TEXT_ARGUMENTS[name] ?? `the text for ${name}`;
      // >>> (unsigned): a 2 GiB heap's 2^31 bytes shift to -2048 under >>.
      throw new Error(
        `out of memory while passing ${what} (${a.length} characters) to the module (the module's heap is ${
          core.HEAPU8.length >>> 20
        } MiB and could not grow; README, "Reliability", lists the limits of one request)`,
      );
    }
    if (held) for (const p of held) core._free(p);
  };
  const checked = (call, name) =>
    function (...args) {
      roomForText(args, name);
      return raise(call.apply(this, args));
    };
  const isClass = (value) => typeof value === 'function' && typeof value.prototype?.delete === 'function';
  const wrapped = {};
  for (const key of Object.keys(core)) {
    const value = core[key];
    if (key.startsWith('_') || typeof value !== 'function') continue;
    if (!isClass(value)) {
      wrapped[key] = checked(value, key);
      continue;
    }
    const proto = value.prototype;
    for (const name of Object.getOwnPropertyNames(proto)) {
      if (!HANDLE_METHODS.has(name) && typeof proto[name] === 'function') proto[name] = checked(proto[name], name);
    }
    // A refused construction returns no object: the flag is read before anything uses it.
    wrapped[key] = function (...args) {
      roomForText(args, key);
      return raise(new value(...args));
    };
  }
  // `raise` checks a plain export's call (solver_bindings.cpp: the per-target calls) the way every call here is checked.
  return Object.assign(Object.create(core), wrapped, { raise });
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
