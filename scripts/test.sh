#!/usr/bin/env bash
# Runs every test tier: native (GoogleTest through ctest), package (node --test on the built wasm), browser (Chromium),
# then prints one closing line with the counts of all three.
set -euo pipefail
cd "$(dirname "$0")/.."
results=build/test-results
mkdir -p "$results"

bash scripts/format.sh --check

echo "== native tests"
ctest --test-dir build/native --output-on-failure -j2 | tee "$results/native.log" | grep -v "^ *Start \|Test *#"

node_tier() { # name, node --test arguments...
  local name=$1
  shift
  echo "== $name tests"
  node --test --test-reporter=dot --test-reporter-destination=stdout \
    --test-reporter=tap --test-reporter-destination="$results/$name.tap" "$@"
}
node_tier package tests/package/
node_tier browser --test-concurrency=1 tests/browser/
# The packed tier: the npm tarball installed into fresh projects, where examples/ run (tests/packed/).
node_tier packed --test-concurrency=1 tests/packed/

count() { # tap-file, pass|fail
  grep -E "^# $2 [0-9]+$" "$1" | awk '{print $3}'
}
native_total=$(grep -oE "out of [0-9]+" "$results/native.log" | awk '{print $3}')
native_failed=$(grep -oE "[0-9]+ tests failed" "$results/native.log" | awk '{print $1}')
passed=$((native_total - native_failed + $(count "$results/package.tap" pass) + $(count "$results/browser.tap" pass)))
failed=$((native_failed + $(count "$results/package.tap" fail) + $(count "$results/browser.tap" fail)))
passed=$((passed + $(count "$results/packed.tap" pass)))
failed=$((failed + $(count "$results/packed.tap" fail)))
echo "tests: $passed passed, $failed failed"
