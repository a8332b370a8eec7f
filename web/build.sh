#!/usr/bin/env bash
# Builds the static site into dist/ (relative paths only: any static file server works).
#   web/build.sh                       both builds of the page (below), cargo profile `web` (Cargo.toml),
#                                      wasm-opt -O1 (npm binaryen 132; never Debian's 108)
#   SHIMMY_BUILDS=webgl web/build.sh   only one of them (a developer's quicker loop; index.html then
#                                      falls back to the one that exists only if it is the WebGL2 one)
#   SHIMMY_WASM_OPT=0 web/build.sh     skip wasm-opt (faster)
#   SHIMMY_WASM_OPT_LEVEL=-O3 web/build.sh   another wasm-opt level
#
# Two builds of the same app, one per wgpu web backend (cargo features `webgpu` and `webgl`):
#   shimmy_explorer_webgpu{.js,_bg.wasm}  WebGPU: the browser compiles the WGSL shaders itself, so
#                                         the build has no naga, wgpu-core or wgpu-hal (the smaller one)
#   shimmy_explorer_webgl{.js,_bg.wasm}   WebGL2: wgpu-core + naga translate WGSL to GLSL
# index.html loads the WebGPU build where the browser gives it a WebGPU adapter, the WebGL2 one
# elsewhere (and with `?webgl` in the URL).
#
# Size (issue 12; the .wasm in dist/, raw and gzip -9; README "Download size" has each lever):
#   before: profile `release` (thin LTO, 4 codegen units), all of wgpu's backends, -O2: 9.45 MB (3.38 MB gz)
#   then:   profile `web` (Cargo.toml): fat LTO, 1 codegen unit; opt-level "z" for the GPU, shader,
#           text-shaping and serialisation crates (wgpu*, naga, harfrust, skrifa, epaint, eframe,
#           egui_plot, ron, ...), 3 for shimmy-core, the numeric crates (nalgebra, simba, rustfft, libm,
#           num-*, ...) and egui/vello_cpu/fearless_simd (they grow at "z"); wgpu's WebGL2 backend
#           only; -O2: 6.92 MB (2.65 MB gz); then the app's own subset fonts (src/app/widgets/fonts.rs) and
#           no eframe persistence (ron): 5.99 MB (2.26 MB gz); with the tyre page, classroom panels
#           and orbit branches: 6.35 MB (2.39 MB gz)
#   then:   the WebGPU build 4.70 MB (1.75 MB gz), the WebGL2 build 6.35 MB (2.39 MB gz); with the
#           worker pool and issues 21-23's features 5.81 MB (2.11 MB gz) and 7.47 MB (2.75 MB gz)
#   now:    the app crate (shimmy) at "z" instead of 3 (shimmy-core's numerics stay at 3): WebGPU
#           4.72 MB (1.85 MB gz), WebGL2 6.36 MB (2.47 MB gz)
# index.html gets each .wasm's size (meta shimmy-wasm-bytes-<build>): its loading indicator's total
# when a server sends the .wasm gzip-encoded.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="${SHIMMY_DIST:-$root/dist}"
profile="${SHIMMY_PROFILE:-web}"
builds="${SHIMMY_BUILDS:-webgpu webgl}"
t0=$(date +%s)
# each line with the seconds since the start (a CI log shows where the background builds' time goes)
log() { printf '[build %d s] %s\n' "$(( $(date +%s) - t0 ))" "$*" >&2; }
mkdir -p "$out"
cp index.html "$out/index.html.tmp"
for build in $builds; do
  case "$build" in webgpu|webgl) ;; *) log "unknown build '$build' (webgpu or webgl)"; exit 1 ;; esac
  name="shimmy_explorer_$build"
  # -p shimmy: the app's own features only (the CLI's `schemars` on shimmy-core is not compiled in)
  log "cargo build -p shimmy --profile $profile --target wasm32-unknown-unknown --bin shimmy-explorer --no-default-features --features $build"
  cargo build -p shimmy --profile "$profile" --target wasm32-unknown-unknown --bin shimmy-explorer --no-default-features --features "$build"
  log "wasm-bindgen → $out/$name.js"
  wasm-bindgen --target web --no-typescript --out-dir "$out" --out-name "$name" \
    "${CARGO_TARGET_DIR:-$root/target}/wasm32-unknown-unknown/$profile/shimmy-explorer.wasm"
  wasm="$out/${name}_bg.wasm"
  if [ "${SHIMMY_WASM_OPT:-1}" != 0 ]; then
    opt="$root/web/node_modules/.bin/wasm-opt"
    # -O1, not -O2: the same size gzipped (2105 against 2108 KB, the WebGPU build at 3d0bdbb; raw
    # 5.84 against 5.77 MB) in 42 s instead of 71 s (single-threaded, on each build); V8 compiles
    # the code itself, and the core's wasm benchmark (no wasm-opt at all) runs at native speed
    level="${SHIMMY_WASM_OPT_LEVEL:--O1}"
    if [ -x "$opt" ]; then
      log "wasm-opt $level ($("$opt" --version))"
      "$opt" "$level" --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals --enable-reference-types \
        "$wasm" -o "$wasm"
    else
      log "wasm-opt not installed (run web/setup.sh): skipping"
    fi
  fi
  size=$(stat -c %s "$wasm")
  gz=$(gzip -9 -c "$wasm" | wc -c)
  # the loading indicator's total when a server sends the .wasm compressed (index.html's meta)
  meta="shimmy-wasm-bytes-$build"
  sed -i "s|<meta name=\"$meta\" content=\"[0-9]*\">|<meta name=\"$meta\" content=\"$size\">|" "$out/index.html.tmp"
  grep -q "$meta\" content=\"$size\"" "$out/index.html.tmp" || { log "index.html has no $meta meta"; exit 1; }
  log "$build build ready: ${name}_bg.wasm $((size / 1024)) KiB ($((gz / 1024)) KiB gzipped)"
done
rm -f "$out/shimmy_explorer.js" "$out/shimmy_explorer_bg.wasm"   # the single build's names before issue 12's split
mv "$out/index.html.tmp" "$out/index.html"
mkdir -p "$out/assets" && cp assets/icon.svg "$out/assets/"
# the worker pool's script (src/app/platform/web_pool.rs)
cp web/worker.js "$out/worker.js"
log "dist ready: $(ls "$out" | tr '\n' ' ')"
