#!/usr/bin/env bash
# Generates the API reference (docs/api/*.md) from the TypeScript declarations: api-extractor reads each entry's .d.ts
# (ikplay, ikplay/three) into a doc model and api-documenter writes Markdown from the models.
set -euo pipefail
cd "$(dirname "$0")/.."
models=build/api
rm -rf "$models" docs/api
mkdir -p "$models"
for entry in index three; do
  npx --no-install api-extractor run --local -c "scripts/docs/api-extractor.$entry.json" >"$models/$entry.log" ||
    { cat "$models/$entry.log"; exit 1; }
done
# Both models are of the package "ikplay"; the second is the entry ikplay/three, named
# ikplay-three in the model (a package name) and ikplay/three in the text.
node -e '
  const fs = require("fs");
  const file = process.argv[1];
  const text = fs.readFileSync(file, "utf8").replaceAll("\"ikplay!", "\"ikplay-three!");
  const model = JSON.parse(text);
  model.name = "ikplay-three";
  fs.writeFileSync(file, JSON.stringify(model));
' "$models/three.api.json"
npx --no-install api-documenter markdown -i "$models" -o docs/api >"$models/documenter.log"
# The entry's name in the pages' text (links keep the file names).
sed -i -E 's/\[ikplay-three\]/[ikplay\/three]/g; s/ikplay-three package/ikplay\/three entry/g' docs/api/*.md
