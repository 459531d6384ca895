#!/usr/bin/env bash
# The sanitizer tiers, on a build of their own (build/sanitize: clang 14, -O1, AddressSanitizer, UndefinedBehavior-
# Sanitizer, libFuzzer's coverage): `sanitize.sh tests` runs the native GoogleTest suite in it, `sanitize.sh fuzz
# SECONDS` runs libFuzzer over the readers and solve (tests/fuzz) from the seed corpus for that long. Each builds
# first (incrementally) and prints one result line: "sanitized tests: N passed, M failed", "fuzz: N inputs in S s,
# C crashes".
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build/sanitize
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
flags+=" -fsanitize=fuzzer-no-link"

build() {
  if [ ! -f "$dir/build.ninja" ]; then
    mkdir -p "$dir"
    # A build type of its own, so CMake adds no -O3 after the flags.
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS="$flags" -DIKPLAY_FUZZ=ON >"$dir/configure.log" 2>&1 || {
      cat "$dir/configure.log"
      exit 1
    }
  fi
  local out
  out=$(cmake --build "$dir" --target ikplay_tests ikplay_fuzz -- --quiet 2>&1) || {
    echo "$out"
    exit 1
  }
}

# Leaks are reported by LeakSanitizer at exit; UBSan stops at the first finding.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

case "${1:-}" in
  tests)
    build
    log=$dir/tests.log
    status=0
    "$dir/tests/native/ikplay_tests" --gtest_brief=1 >"$log" 2>&1 || status=$?
    total=$(grep -oE "^\[==========\] [0-9]+ tests? from" "$log" | grep -oE "[0-9]+" | head -1 || true)
    # --gtest_brief prints one "[  FAILED  ] Suite.Name (N ms)" line per failed test.
    failed=$(grep -cE "^\[  FAILED  \] [^ ]+ \([0-9]+ ms\)$" "$log" || true)
    # A sanitizer abort ends the run early: everything not reported passed counts as failed.
    if [ "$status" -ne 0 ] && [ "$failed" -eq 0 ]; then
      tail -30 "$log"
      failed=${total:-1}
    elif [ "$failed" -ne 0 ]; then
      grep -E "^\[  FAILED  \]|Failure|ERROR: " "$log" | head -40
    fi
    echo "sanitized tests: $((${total:-0} - failed)) passed, $failed failed"
    ;;
  fuzz)
    seconds=${2:?usage: sanitize.sh fuzz SECONDS}
    build
    mkdir -p "$dir/fuzz-corpus" "$dir/fuzz-artifacts"
    log=$dir/fuzz.log
    status=0
    # New inputs go to the build's corpus; the repository's seeds are read, never written.
    "$dir/tests/fuzz/ikplay_fuzz" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$dir/fuzz-artifacts/" "$dir/fuzz-corpus" tests/fuzz/corpus \
      >"$log" 2>&1 || status=$?
    runs=$(grep -oE "^stat::number_of_executed_units: [0-9]+" "$log" | grep -oE "[0-9]+$" || echo 0)
    crashes=0
    if [ "$status" -ne 0 ]; then
      crashes=1
      grep -E "ERROR|SUMMARY|fuzz finding|Test unit written" "$log" | head -20
    fi
    echo "fuzz: ${runs:-0} inputs in $seconds s, $crashes crashes"
    [ "$crashes" -eq 0 ]
    ;;
  *)
    echo "usage: sanitize.sh tests | fuzz SECONDS" >&2
    exit 2
    ;;
esac
