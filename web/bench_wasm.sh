#!/usr/bin/env bash
# The benchmark's rows in headless Chromium (wasm32, one thread): tests/cli/wasm_bench.rs, the same
# `shimmy_cli::bench` rows as `shimmy bench` natively, timed with performance.now(). A measurement
# for docs/performance.md, not a test: web/test.sh (CI) does not run it. About 2 minutes of work
# after the build on the 2-core development machine.
#   bash web/bench_wasm.sh                  every row (release profile)
#   SHIMMY_BENCH_PROFILE=web bash web/...   with the page's own profile (fat LTO, "z" outside the numerics)
#   bash web/bench_wasm.sh sweep            only the tests whose name contains "sweep"
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
SHIMMY_NEED_BROWSER=1 bash web/setup.sh
profile="${SHIMMY_BENCH_PROFILE:-release}"
export WASM_BINDGEN_TEST_TIMEOUT="${WASM_BINDGEN_TEST_TIMEOUT:-900}"
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
  CHROMEDRIVER="$(command -v chromedriver)" WASM_BINDGEN_TEST_ONLY_WEB=1 \
  cargo test -p shimmy-cli --profile "$profile" --target wasm32-unknown-unknown --locked \
  --test wasm_bench -- --nocapture "$@" 2>&1 | awk '/^shimmy bench \(wasm32/ { show = 1 } show && /^$/ { show = 0; print ""; next } show || /^test result/ { print }' | awk '!seen[$0]++ || /^$/'
