#!/usr/bin/env bash
# Serves web/dist (from web/build.sh) on http://127.0.0.1:PORT/ (default 8080).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
port=${1:-8080}
[[ -f web/dist/index.html ]] || { echo "serve: web/dist is empty; run web/build.sh first" >&2; exit 1; }
echo "serve: http://127.0.0.1:$port/ (Ctrl-C to stop)"
exec python3 -m http.server --bind 127.0.0.1 --directory web/dist "$port"
