#!/usr/bin/env bash
# Installs what a fresh machine of this kind (Debian 12, rustup rustc 1.95) lacks to build, serve and
# test Shimmy Explorer. Idempotent: each step is skipped when its tool is already there at the pinned
# version. Sources: Debian apt, crates.io, npm only (see shared/toolchain/WEB-TOOLCHAIN.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
WASM_BINDGEN_VERSION=0.2.130   # must equal Cargo.lock's wasm-bindgen
need_browser="${SHIMMY_NEED_BROWSER:-1}"

log() { printf '[setup] %s\n' "$*" >&2; }

if ! rustup target list --installed 2>/dev/null | grep -q '^wasm32-unknown-unknown$'; then
  log "adding rustup target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WASM_BINDGEN_VERSION" ]; then
  log "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (about 2 min)"
  # --locked fails for this version on this index (webpki-roots 1.0.11 missing): see WEB-TOOLCHAIN.md.
  # --force: the binary may be missing while cargo still lists it as installed
  cargo install --force wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
fi

if [ "$need_browser" = 1 ] && { ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; }; then
  log "installing Debian chromium and chromium-driver"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium chromium-driver >/dev/null
fi

# the native window's smoke test: Xvfb, ImageMagick's import, Mesa's software Vulkan/GL for wgpu
if [ "$need_browser" = 1 ] && { ! command -v Xvfb >/dev/null || ! command -v import >/dev/null; }; then
  log "installing Xvfb, ImageMagick and Mesa's software drivers (native window test)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq xvfb xauth imagemagick mesa-vulkan-drivers libgl1-mesa-dri >/dev/null
fi

# npm tools (binaryen's wasm-opt 132, playwright-core), pinned by web/package-lock.json.
if [ ! -x "$here/node_modules/.bin/wasm-opt" ] || [ ! -d "$here/node_modules/playwright-core" ]; then
  log "installing npm tools from web/package-lock.json"
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
fi
log "tools ready"
