#!/usr/bin/env bash
# Builds everything incrementally: the native core, tests and tools; the WebAssembly module; the playground.
set -euo pipefail
cd "$(dirname "$0")/.."

configure() { # dir, configure command...
  local dir=$1
  shift
  [ -f "$dir/build.ninja" ] && return
  mkdir -p "$dir"
  "$@" -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$dir/configure.log" 2>&1 || {
    cat "$dir/configure.log"
    exit 1
  }
}

# Ninja's output only when there was work (or an error), so a build with nothing to do is silent.
build() {
  local out
  out=$(cmake --build "$1" -- --quiet 2>&1) || {
    echo "$out"
    exit 1
  }
  [ -z "$out" ] || grep -v '^ninja: no work to do\.$' <<<"$out" || true
}

configure build/native cmake
build build/native

# emcmake's default test emulator passes a flag that Node 20 rejects.
configure build/wasm emcmake cmake -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node
build build/wasm

npx vite build --config web/vite.config.js --logLevel error
# ikplay/element: <ik-figure> as one ES module beside the .wasm (wasm_bindings/dist/ikplay-element.js).
npx vite build --config web/element/vite.config.js --logLevel error
