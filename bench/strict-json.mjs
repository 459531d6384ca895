// The benchmark's JSON files (target sets, their index, the tuned options, the real-time scenes) read strictly: a
// repeated key is refused at its path, as the core refuses it (wasm_bindings/strict-json.mjs).
import { readFileSync } from 'node:fs';
import { parseStrictJson } from '../wasm_bindings/strict-json.mjs';

export { parseStrictJson };

/** Reads and parses the JSON file at `path` (a string or file URL), refusing repeated keys; errors name the file. */
export function readStrictJson(path, name = String(path)) {
  return parseStrictJson(readFileSync(path, 'utf8'), name);
}
