#!/usr/bin/env bash
# Builds the static site into dist/ (relative paths only: any static file server works).
#   web/build.sh                       cargo profile `web` (Cargo.toml), wasm-opt -O2 (npm binaryen 132; never Debian's 108)
#   SHIMMY_WASM_OPT=0 web/build.sh     skip wasm-opt (faster)
#   SHIMMY_WASM_OPT_LEVEL=-O3 web/build.sh   another wasm-opt level
#   SHIMMY_FEATURES=webgpu web/build.sh      also compile wgpu's WebGPU backend (the page then honours `?webgpu`)
#
# Size (issue 12; the .wasm in dist/, raw and gzip -9; README "Download size" has each lever):
#   before: profile `release` (thin LTO, 4 codegen units), all of wgpu's backends, -O2: 9.45 MB (3.38 MB gz)
#   now:    profile `web` (Cargo.toml): fat LTO, 1 codegen unit; opt-level "z" for the GPU, shader,
#           text-shaping and serialisation crates (wgpu*, naga, harfrust, skrifa, epaint, eframe,
#           egui_plot, ron, ...), 3 for shimmy, the numeric crates (nalgebra, simba, rustfft, libm,
#           num-*, ...) and egui/vello_cpu/fearless_simd (they grow at "z"); wgpu's WebGL2 backend
#           only (the page asks for GL unless `?webgpu`); -O2: 6.92 MB (2.65 MB gz); then the app's
#           own subset fonts (src/app/fonts.rs) and no eframe persistence (ron): 5.99 MB (2.26 MB gz);
#           with the tyre page and classroom panels: 6.31 MB (2.38 MB gz)
# index.html gets the .wasm's size (meta shimmy-wasm-bytes): its loading indicator's total when a
# server sends the .wasm gzip-encoded.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="${SHIMMY_DIST:-$root/dist}"
profile="${SHIMMY_PROFILE:-web}"
features=()
[ -n "${SHIMMY_FEATURES:-}" ] && features=(--features "$SHIMMY_FEATURES")
log() { printf '[build] %s\n' "$*" >&2; }
log "cargo build --profile $profile --target wasm32-unknown-unknown --bin shimmy-explorer ${features[*]}"
cargo build --profile "$profile" --target wasm32-unknown-unknown --bin shimmy-explorer "${features[@]}"
mkdir -p "$out"
log "wasm-bindgen → $out"
wasm-bindgen --target web --no-typescript --out-dir "$out" --out-name shimmy_explorer \
  "target/wasm32-unknown-unknown/$profile/shimmy-explorer.wasm"
if [ "${SHIMMY_WASM_OPT:-1}" != 0 ]; then
  opt="$root/web/node_modules/.bin/wasm-opt"
  level="${SHIMMY_WASM_OPT_LEVEL:--O2}"
  if [ -x "$opt" ]; then
    log "wasm-opt $level ($("$opt" --version))"
    "$opt" "$level" --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types \
      "$out/shimmy_explorer_bg.wasm" -o "$out/shimmy_explorer_bg.wasm"
  else
    log "wasm-opt not installed (run web/setup.sh): skipping"
  fi
fi
size=$(stat -c %s "$out/shimmy_explorer_bg.wasm")
gz=$(gzip -9 -c "$out/shimmy_explorer_bg.wasm" | wc -c)
# the loading indicator's total when a server sends the .wasm compressed (index.html's meta)
sed "s|<meta name=\"shimmy-wasm-bytes\" content=\"[0-9]*\">|<meta name=\"shimmy-wasm-bytes\" content=\"$size\">|" index.html > "$out/index.html"
grep -q "shimmy-wasm-bytes\" content=\"$size\"" "$out/index.html" || { log "index.html has no shimmy-wasm-bytes meta"; exit 1; }
mkdir -p "$out/assets" && cp assets/icon.svg "$out/assets/"
log "dist ready: shimmy_explorer_bg.wasm $((size / 1024)) KiB ($((gz / 1024)) KiB gzipped)"
