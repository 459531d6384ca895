#!/usr/bin/env bash
# Runs every test tier: native (GoogleTest through ctest), package (node --test on the built wasm), browser (Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/format.sh --check

echo "== native tests"
ctest --test-dir build/native --output-on-failure -j2

echo "== package tests"
node --test --test-reporter=dot tests/package/

echo "== browser tests"
node --test --test-reporter=dot --test-concurrency=1 tests/browser/
