#!/usr/bin/env bash
# Serves the built playground; prints its URL. PORT (default 8080) and HOST (default 127.0.0.1) choose where.
set -euo pipefail
cd "$(dirname "$0")/.."
exec npx vite preview --config web/vite.config.js --port "${PORT:-8080}" --strictPort --host "${HOST:-127.0.0.1}"
