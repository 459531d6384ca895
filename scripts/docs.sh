#!/usr/bin/env bash
# Generates the API reference (docs/api/*.md) from the TypeScript declarations: api-extractor reads each entry's .d.ts
# (ikplay, ikplay/three, ikplay/element) into a doc model and api-documenter writes Markdown from the models.
set -euo pipefail
cd "$(dirname "$0")/.."
models=build/api
rm -rf "$models" docs/api
mkdir -p "$models"
for entry in index three element; do
  npx --no-install api-extractor run --local -c "scripts/docs/api-extractor.$entry.json" >"$models/$entry.log" ||
    { cat "$models/$entry.log"; exit 1; }
done
# Every model is of the package "ikplay"; the entries ikplay/three and ikplay/element are named ikplay-three and
# ikplay-element in their models (package names) and ikplay/three and ikplay/element in the text.
for entry in three element; do
  node -e '
    const fs = require("fs");
    const [file, name] = process.argv.slice(1);
    const text = fs.readFileSync(file, "utf8").replaceAll("\"ikplay!", `"${name}!`);
    const model = JSON.parse(text);
    model.name = name;
    fs.writeFileSync(file, JSON.stringify(model));
  ' "$models/$entry.api.json" "ikplay-$entry"
done
npx --no-install api-documenter markdown -i "$models" -o docs/api >"$models/documenter.log"
# The entries' names in the pages' text (links keep the file names).
sed -i -E 's/\[ikplay-(three|element)\]/[ikplay\/\1]/g; s/ikplay-(three|element) package/ikplay\/\1 entry/g' docs/api/*.md
