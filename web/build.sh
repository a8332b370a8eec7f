#!/usr/bin/env bash
# Builds the static site into dist/ (relative paths only: any static file server works).
#   web/build.sh            release build, wasm-opt -O2 (npm binaryen 132; never Debian's 108)
#   SHIMMY_WASM_OPT=0 web/build.sh   skip wasm-opt (faster)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="${SHIMMY_DIST:-$root/dist}"
log() { printf '[build] %s\n' "$*" >&2; }
log "cargo build --release --target wasm32-unknown-unknown --bin shimmy-explorer"
cargo build --release --target wasm32-unknown-unknown --bin shimmy-explorer
mkdir -p "$out"
log "wasm-bindgen → $out"
wasm-bindgen --target web --no-typescript --out-dir "$out" --out-name shimmy_explorer \
  target/wasm32-unknown-unknown/release/shimmy-explorer.wasm
if [ "${SHIMMY_WASM_OPT:-1}" != 0 ]; then
  opt="$root/web/node_modules/.bin/wasm-opt"
  if [ -x "$opt" ]; then
    log "wasm-opt -O2 ($("$opt" --version))"
    "$opt" -O2 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types \
      "$out/shimmy_explorer_bg.wasm" -o "$out/shimmy_explorer_bg.wasm"
  else
    log "wasm-opt not installed (run web/setup.sh): skipping"
  fi
fi
cp index.html "$out/"
mkdir -p "$out/assets" && cp assets/icon.svg "$out/assets/"
size=$(stat -c %s "$out/shimmy_explorer_bg.wasm")
gz=$(gzip -9 -c "$out/shimmy_explorer_bg.wasm" | wc -c)
log "dist ready: shimmy_explorer_bg.wasm $((size / 1024)) KiB ($((gz / 1024)) KiB gzipped)"
