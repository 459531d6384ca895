#!/usr/bin/env bash
# The sanitizer tiers, on a build of their own (build/sanitize: clang 14, -O1, AddressSanitizer, UndefinedBehavior-
# Sanitizer, libFuzzer's coverage in the core): `sanitize.sh tests` runs the selection of the native GoogleTest suite
# that `npm test` runs (tests/native/CMakeLists.txt says which files and why), `sanitize.sh tests all` the whole suite
# (`npm run sanitize`), `sanitize.sh fuzz SECONDS` runs libFuzzer over the readers and solve (tests/fuzz) from the
# seed corpus for that long. Each builds first (incrementally, the fuzz target always) and prints one result line:
# "sanitized tests: N passed, M failed", "fuzz: N inputs in S s, C crashes".
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build/sanitize
# Line tables, not full debug info: the reports' stack traces keep file and line, and the core compiles in a quarter
# less CPU (426 -> 328 s).
# Coverage for libFuzzer is added to the core and the fuzz target only (IKPLAY_FUZZ, CMakeLists.txt).
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"

build() { # targets...
  # Configured again when the flags above changed since (CMake keeps a build's first CMAKE_CXX_FLAGS).
  if [ ! -f "$dir/build.ninja" ] || ! grep -qxF "CMAKE_CXX_FLAGS:STRING=$flags" "$dir/CMakeCache.txt"; then
    mkdir -p "$dir"
    # A build type of its own, so CMake adds no -O3 after the flags.
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS="$flags" -DIKPLAY_FUZZ=ON >"$dir/configure.log" 2>&1 || {
      cat "$dir/configure.log"
      exit 1
    }
  fi
  local out
  out=$(cmake --build "$dir" --target "$@" ikplay_fuzz -- --quiet 2>&1) || {
    echo "$out"
    exit 1
  }
}

# Leaks are reported by LeakSanitizer at exit; UBSan stops at the first finding.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

case "${1:-}" in
  tests)
    case "${2:-selection}" in
      selection) target=ikplay_tests_selection ;;
      all) target=ikplay_tests ;;
      *)
        echo "usage: sanitize.sh tests [selection | all]" >&2
        exit 2
        ;;
    esac
    build "$target"
    # One GoogleTest shard per core, each its own process: a sanitizer abort ends only its shard. GoogleTest gives
    # shard i the tests i, i + shards, ... of the list, so an aborted shard's count is known without its summary.
    shards=$(nproc)
    listed=$("$dir/tests/native/$target" --gtest_list_tests | grep -c "^  " || true)
    total=0
    failed=0
    for ((i = 0; i < shards; i++)); do
      GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i "$dir/tests/native/$target" --gtest_brief=1 \
        >"$dir/tests-$i.log" 2>&1 &
      pids[i]=$!
    done
    for ((i = 0; i < shards; i++)); do
      log=$dir/tests-$i.log
      status=0
      wait "${pids[i]}" || status=$?
      n=$(grep -oE "^\[==========\] [0-9]+ tests? from" "$log" | grep -oE "[0-9]+" | head -1 || true)
      # --gtest_brief prints one "[  FAILED  ] Suite.Name (N ms)" line per failed test.
      f=$(grep -cE "^\[  FAILED  \] [^ ]+ \([0-9]+ ms\)$" "$log" || true)
      # A sanitizer abort ends the shard early: its tests count as failed (--gtest_brief reports no passes).
      if [ "$status" -ne 0 ] && [ "$f" -eq 0 ]; then
        tail -30 "$log"
        n=$(((listed - i + shards - 1) / shards))
        f=$n
      elif [ "$f" -ne 0 ]; then
        grep -E "^\[  FAILED  \]|Failure|ERROR: " "$log" | head -40
      fi
      total=$((total + ${n:-0}))
      failed=$((failed + f))
    done
    echo "sanitized tests: $((total - failed)) passed, $failed failed"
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
    echo "usage: sanitize.sh tests [selection | all] | fuzz SECONDS" >&2
    exit 2
    ;;
esac
