// Where the core's calls cross into JS. A failed call in the core returns a default value and raises a flag with its
// message (js_interop.hpp, CallError) instead of throwing through C++, which would skip the cleanup of its arguments
// and frames and leak on every error; here, after the call has returned and freed everything, the flag becomes a JS
// Error. The message is read from the heap as it stands (a static block): reading it allocates nothing in the module,
// whose heap may be full when the error is an allocation failure. Results cross as numbers, addresses and the
// module's JSON text: the module is built without embind (wasm_bindings/CMakeLists.txt says why).

const utf8 = new TextDecoder();
const encoder = new TextEncoder();

// JSON text from the module writes NaN as this string (a lone surrogate, which no UTF-8 text decodes to:
// json_text.hpp); JSON has no literal for it.
const NAN_MARK = '\ud800';
const reviveNaN = (key, value) => (value === NAN_MARK ? NaN : value);

/** The module's JSON text as a value (the NaN mark read back only when the text has one). */
const parseJson = (text) => (text.includes('"\\ud800"') ? JSON.parse(text, reviveNaN) : JSON.parse(text));

/**
 * The core's plain exports (wasm_bindings/*.cpp) with every call that can fail throwing its Error: `raise(result)`
 * after a call, `text`, `json`, `jsonNumbers` and `numbers` for a call that leaves a structured result in the module's
 * output block
 * (copied out, then freed in the module), and `withArgs` for the texts and number arrays a call reads from the heap.
 */
export function throwingCore(raw) {
  const block = raw._ikplay_call_error_block(); // CallError::Block: int pending, int length, then the UTF-8 text
  const output = raw._ikplay_output_block() >>> 2; // Output::Block: text, its length, numbers, their count
  const raise = (result) => {
    if (raw.HEAP32[block >> 2] !== 0) {
      const length = raw.HEAP32[(block >> 2) + 1];
      raw.HEAP32[block >> 2] = 0;
      throw new Error(utf8.decode(raw.HEAPU8.subarray(block + 8, block + 8 + length)));
    }
    return result;
  };
  // >>> (unsigned): a 2 GiB heap's 2^31 bytes shift to -2048 under >>.
  const outOfMemory = (work) =>
    new Error(
      `out of memory while ${work} (the module's heap is ${
        raw.HEAPU8.length >>> 20
      } MiB and could not grow; README, "Reliability", lists the limits of one request)`,
    );
  /** The text the call `run` left in the output block (a failed call throws its Error and leaves none). */
  const text = (run) => {
    run();
    raise();
    const heap = raw.HEAP32;
    const at = heap[output] >>> 0;
    const value = utf8.decode(raw.HEAPU8.subarray(at, at + (heap[output + 1] >>> 0)));
    raw._ikplay_output_release();
    return value;
  };
  /**
   * The JSON value the call `run` left in the output block with the numbers beside it: [value, take], where
   * take({ at, count }) copies the list a JsonText with a numbers sink wrote there (json_text.hpp) as a Float64Array.
   */
  const jsonNumbers = (run) => {
    run();
    raise();
    const heap = raw.HEAP32;
    const at = heap[output] >>> 0;
    const text = utf8.decode(raw.HEAPU8.subarray(at, at + (heap[output + 1] >>> 0)));
    const from = (heap[output + 2] >>> 0) >>> 3;
    const numbers = raw.HEAPF64.slice(from, from + (heap[output + 3] >>> 0));
    raw._ikplay_output_release();
    return [parseJson(text), (list) => numbers.slice(list.at, list.at + list.count)];
  };
  /** The numbers the call `run` left in the output block, as a Float64Array of their own. */
  const numbers = (run) => {
    run();
    raise();
    const heap = raw.HEAP32;
    const at = (heap[output + 2] >>> 0) >>> 3;
    const value = raw.HEAPF64.slice(at, at + (heap[output + 3] >>> 0));
    raw._ikplay_output_release();
    return value;
  };
  /**
   * Calls `call` with an address and a count for each of `args`: a string's UTF-8 bytes, a Float64Array's numbers,
   * or (for undefined) 0 and -1; each is in memory malloc'd for the call and freed after it. When the heap has no room
   * for one, the call is not made: the Error names the work (`work`, or for a text `passing <texts> (<n> characters)
   * to the module`).
   */
  const withArgs = (args, work, texts, call) => {
    const held = [];
    let result;
    try {
      const passed = [];
      for (const a of args) {
        if (a === undefined) {
          passed.push(0, -1);
          continue;
        }
        const isText = typeof a === 'string';
        const bytes = isText ? encoder.encode(a) : a;
        const size = isText ? bytes.length : 8 * bytes.length;
        const address = size ? raw._malloc(size) : 0;
        if (size && !address) {
          throw outOfMemory(isText ? `passing ${texts} (${a.length} characters) to the module` : work);
        }
        if (address) held.push(address);
        if (isText) raw.HEAPU8.set(bytes, address);
        else raw.HEAPF64.set(bytes, address >>> 3);
        passed.push(address, bytes.length);
      }
      result = call(...passed);
    } finally {
      for (const p of held) raw._free(p);
    }
    return raise(result);
  };
  return { raw, raise, text, json: (run) => parseJson(text(run)), jsonNumbers, numbers, withArgs };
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
