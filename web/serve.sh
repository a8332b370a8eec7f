#!/usr/bin/env bash
# One command: install what is missing, build the site, serve it on http://127.0.0.1:8080
#   web/serve.sh [PORT]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
port="${1:-${PORT:-8080}}"
SHIMMY_NEED_BROWSER=0 bash "$root/web/setup.sh"
bash "$root/web/build.sh"
echo "[serve] Shimmy Explorer on http://127.0.0.1:$port/  (dist/ works from any static file server; Ctrl-C stops)"
cd "$root/dist"
exec python3 -m http.server "$port" --bind 127.0.0.1
