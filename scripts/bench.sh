#!/usr/bin/env bash
# Solver benchmarks, native and WebAssembly, on the same targets; see bench/run.mjs (--n, --sets, --out).
set -euo pipefail
cd "$(dirname "$0")/.."
exec node bench/run.mjs "$@"
