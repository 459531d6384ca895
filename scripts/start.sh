#!/usr/bin/env bash
# Serves the built playground with its security headers (scripts/serve.mjs); prints its URL. PORT (default 8080) and
# HOST (default 127.0.0.1) choose where, FRAME_ANCESTORS (default *) who may embed it in a frame.
set -euo pipefail
cd "$(dirname "$0")/.."
exec node scripts/serve.mjs --port "${PORT:-8080}" --host "${HOST:-127.0.0.1}"
