#!/usr/bin/env bash
# One formatter per language: clang-format for C++, prettier for JS, HTML and CSS. --check only reports.
set -euo pipefail
cd "$(dirname "$0")/.."

mapfile -t cpp < <(git ls-files --cached --others --exclude-standard 'cpp/*.cpp' 'cpp/*.hpp' 'wasm_bindings/*.cpp' \
  'wasm_bindings/*.hpp' 'tests/*.cpp' 'bench/*.cpp' 'bench/*.hpp')
if [ "${1:-}" = "--check" ]; then
  clang-format --dry-run --Werror "${cpp[@]}"
  npx prettier --check --log-level warn .
else
  clang-format -i "${cpp[@]}"
  npx prettier --write --log-level warn .
fi
