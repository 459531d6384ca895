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

# The sanitizer tiers (scripts/sanitize.sh): a selection of the native suite under ASan + UBSan (the files on input,
# error paths, ownership and the solvers' loops: tests/native/CMakeLists.txt; all of it by `npm run sanitize`), then a
# bounded libFuzzer run (longer by `npm run fuzz`).
echo "== sanitized native tests (a selection; clang 14, -O1, ASan + UBSan)"
bash scripts/sanitize.sh tests | tee "$results/sanitized.log" || true
echo "== fuzz (libFuzzer over the readers and solve)"
bash scripts/sanitize.sh fuzz 40 | tee "$results/fuzz.log" || true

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
# The sanitized suite's own line; the fuzz run counts as one test, failed on a crash (or no result line at all).
sanitized_passed=$(grep -oE "^sanitized tests: [0-9]+ passed" "$results/sanitized.log" | grep -oE "[0-9]+" || echo 0)
sanitized_failed=$(grep -oE "^sanitized tests: [0-9]+ passed, [0-9]+ failed" "$results/sanitized.log" |
  grep -oE "[0-9]+ failed" | grep -oE "[0-9]+" || echo 1)
fuzz_failed=1
grep -qE "^fuzz: [0-9]+ inputs in [0-9]+ s, 0 crashes$" "$results/fuzz.log" && fuzz_failed=0
passed=$((native_total - native_failed + $(count "$results/package.tap" pass) + $(count "$results/browser.tap" pass)))
passed=$((passed + sanitized_passed + 1 - fuzz_failed))
failed=$((native_failed + $(count "$results/package.tap" fail) + $(count "$results/browser.tap" fail)))
failed=$((failed + sanitized_failed + fuzz_failed))
passed=$((passed + $(count "$results/packed.tap" pass)))
failed=$((failed + $(count "$results/packed.tap" fail)))
echo "tests: $passed passed, $failed failed"
