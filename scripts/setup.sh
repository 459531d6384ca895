#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks for building and testing ikplay; silent when nothing is missing.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ emscripten libglm-dev libeigen3-dev nlohmann-json3-dev libgtest-dev
  liborocos-kdl-dev chromium clang-format clang-14 libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "ikplay setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# npm ci only when the lock file changed since the last install, remembered by a copy kept in node_modules.
if ! cmp -s package-lock.json node_modules/.ikplay-installed-lock.json 2>/dev/null; then
  echo "ikplay setup: npm ci"
  npm ci --silent --no-audit --no-fund >/dev/null
  cp package-lock.json node_modules/.ikplay-installed-lock.json
fi
