// JSON read in JavaScript as strictly as the core's reader reads it (cpp/ikplay/json_reader.cpp): JSON.parse keeps the
// last of two equal keys without a word, so a set edited by hand with `"seed"` twice would run with whichever came
// last. Here a repeated key is refused where it stands, named by its path in the core's words ("targets[2].position:
// duplicate key"). Used where JSON must be looked at in JS before the core sees it: the CLI's `bench` (a set may name
// a URDF) and the benchmark scripts (bench/strict-json.mjs).

/** "a.b" / "b" at the top, as the core's member(). */
const member = (path, key) => (path ? `${path}.${key}` : key);

/**
 * Throws `<name>: <path>: duplicate key` for the first key repeated within one object of `text`, which must already
 * be valid JSON (JSON.parse accepted it). Iterative: a deep document cannot overflow the stack.
 */
function checkDuplicateKeys(text, name) {
  // One entry per open object or array: { array, index, keys, path, key }.
  const levels = [];
  const valuePath = () => {
    const top = levels.at(-1);
    if (!top) return '';
    return top.array ? `${top.path}[${top.index}]` : member(top.path, top.key);
  };
  let expectKey = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (c === '"') {
      let end = i + 1;
      while (text[end] !== '"') end += text[end] === '\\' ? 2 : 1;
      const top = levels.at(-1);
      if (expectKey && top && !top.array) {
        const key = JSON.parse(text.slice(i, end + 1)); // decoded, as the core compares keys ("\u0061" is "a")
        if (top.keys.has(key)) throw new Error(`${name}: ${member(top.path, key)}: duplicate key`);
        top.keys.add(key);
        top.key = key;
        expectKey = false;
      }
      i = end;
    } else if (c === '{' || c === '[') {
      levels.push({ array: c === '[', index: 0, keys: new Set(), key: '', path: valuePath() });
      expectKey = c === '{';
    } else if (c === '}' || c === ']') {
      levels.pop();
    } else if (c === ',') {
      const top = levels.at(-1);
      if (top.array) top.index++;
      else expectKey = true;
    }
  }
}

/** Parses `text` (the document `name`, a file's path say) as JSON, refusing repeated keys. */
export function parseStrictJson(text, name) {
  let value;
  try {
    value = JSON.parse(text);
  } catch (error) {
    throw new Error(`${name}: invalid JSON: ${error.message}`);
  }
  checkDuplicateKeys(text, name);
  return value;
}
