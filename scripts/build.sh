#!/usr/bin/env bash
# Builds everything incrementally: the native core, tests and tools; the WebAssembly module; the playground.
set -euo pipefail
cd "$(dirname "$0")/.."

configure() { # dir, configure command...
  local dir=$1
  shift
  [ -f "$dir/build.ninja" ] || "$@" -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
}

configure build/native cmake
cmake --build build/native -- --quiet

# emcmake's default test emulator passes a flag that Node 20 rejects.
configure build/wasm emcmake cmake -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node
cmake --build build/wasm -- --quiet

npx vite build --config web/vite.config.js --logLevel error
