#!/usr/bin/env bash
# One command: every test of Shimmy Explorer. Installs what is missing first (web/setup.sh).
#   web/test.sh            everything
#   SHIMMY_SKIP_BROWSER=1  skip the wasm-in-browser and end-to-end suites
# Each section heading shows the seconds since the start; ends with "total N s" and then one line
# "N passed, N failed" summing all suites; exits non-zero on any failure.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
logs="$root/target/test-logs"
mkdir -p "$logs"
# every build here is from scratch on a clean clone: incremental compilation's bookkeeping only
# costs time then (set CARGO_INCREMENTAL=1 to keep it for repeated local runs)
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
passed=0
failed=0
status=0
t_start=$(date +%s)
# A section's heading, with the seconds since the start (so a CI log shows where the time goes).
step() { printf '\n=== [%d s] %s\n' "$(( $(date +%s) - t_start ))" "$*"; }

# Adds the "test result:" counts of a cargo/wasm-bindgen log to the totals.
count_cargo() {
  local p f
  read -r p f < <(awk '/^test result: /{ for (i = 1; i <= NF; i++) { if ($(i+1) ~ /^passed/) p += $i; if ($(i+1) ~ /^failed/) f += $i } } END { print p + 0, f + 0 }' "$1")
  passed=$((passed + p))
  failed=$((failed + f))
}
# Runs a check that is one test (fmt, clippy, ...): pass or fail.
one() {
  local name="$1"; shift
  if "$@" > "$logs/$name.log" 2>&1; then
    passed=$((passed + 1)); echo "ok   $name"
  else
    failed=$((failed + 1)); status=1; echo "FAIL $name (log: target/test-logs/$name.log)"; tail -30 "$logs/$name.log"
  fi
}
suite() {
  local name="$1"; shift
  # (no `|| true` after the pipeline: with pipefail it would run when the suite fails and reset
  # PIPESTATUS, and a suite that crashed before its "test result" lines would count as passed)
  "$@" 2>&1 | tee "$logs/$name.log" | grep -E '^(test result|test .* FAILED|failures:|error)'
  local rc=${PIPESTATUS[0]}
  count_cargo "$logs/$name.log"
  if [ "$rc" != 0 ]; then
    status=1
    if ! grep -qE '^test result: .* [1-9][0-9]* failed' "$logs/$name.log"; then failed=$((failed + 1)); echo "FAIL $name (did not complete: target/test-logs/$name.log)"; tail -30 "$logs/$name.log"; fi
  fi
}

# Runs a node script that ends with a line "NAME: N passed, N failed" and adds its counts (a script
# that dies before that line counts as one failure); any further arguments are VAR=value for it.
node_suite() {
  local name="$1" script="$2" line rc
  shift 2
  env "$@" node "$script" 2>&1 | tee "$logs/$name.log"
  rc=${PIPESTATUS[0]}
  line=$(grep -E "^$name: [0-9]+ passed, [0-9]+ failed" "$logs/$name.log" | tail -1)
  if [ -n "$line" ]; then
    passed=$((passed + $(echo "$line" | sed -E 's/.*: ([0-9]+) passed.*/\1/')))
    failed=$((failed + $(echo "$line" | sed -E 's/.* ([0-9]+) failed/\1/')))
  else
    failed=$((failed + 1))
  fi
  [ "$rc" = 0 ] || status=1
}

step "tools"
need_browser=1; [ "${SHIMMY_SKIP_BROWSER:-0}" = 1 ] && need_browser=0
SHIMMY_NEED_BROWSER=$need_browser bash web/setup.sh || { echo "setup failed"; echo "0 passed, 1 failed"; exit 1; }

# The page's two release builds run in the background from here (their fat-LTO links keep one core
# busy each for minutes, the tests fill the other), in a target folder of their own so that neither
# waits for the other's lock (they share no artifact with the tests: profile `web`); the end-to-end
# tests below wait for them.
# Clippy lints the workspace's crates while they are compiled for what they are compiled for
# anyway (clippy's own driver as the workspace's compiler, what `cargo clippy` does in check mode;
# its warnings, and the compiler's, are errors): natively for the tests below; for wasm32 in the
# page's two builds (the app with each of wgpu's web backends) and in the core's browser tests
# (shimmy-core, shimmy-cli). Only the crates cargo is asked for by name are linted (the primary
# packages), the same as `cargo clippy -p`. No separate `cargo clippy` compiles the whole stack
# once more.
lint_env=(env RUSTC_WORKSPACE_WRAPPER="$(rustc --print sysroot)/bin/clippy-driver" CLIPPY_ARGS="-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__")
if [ "$need_browser" = 1 ]; then
  rm -f "$logs/build-dist.rc"
  ( "${lint_env[@]}" CARGO_TARGET_DIR="$root/target/page" bash web/build.sh > "$logs/build-dist.log" 2>&1; echo $? > "$logs/build-dist.rc" ) &
  build_pid=$!
fi

step "format and lints"
one fmt cargo fmt --all -- --check
# natively: the same lints over the same targets as `cargo clippy --workspace --all-targets -D
# warnings` (there are no benches or examples), while the tests compile
native_env=("${lint_env[@]}")
one clippy-native "${native_env[@]}" cargo test --workspace --tests --locked --no-run

step "the layers"
# the compiler keeps shimmy-core free of the UI (it is its own crate); this says so in the log
one core-has-no-ui-deps bash -c '! cargo tree -p shimmy-core -e normal --prefix none --locked | grep -E "^(egui|eframe|wgpu|web-sys|winit|wasm-bindgen|clap) "'
one cli-has-no-ui-deps bash -c '! cargo tree -p shimmy-cli -e normal --prefix none --locked | grep -E "^(egui|eframe|wgpu|web-sys|winit) "'
# (the same features and flags as the build above, so nothing is compiled again)
one no-import-cycles "${native_env[@]}" cargo test --workspace --test app --locked -- module_graph

step "every crate natively (core, cli, app): each test once"
# (--tests: every target with tests; the app's library and binary have none of their own, so they
# are compiled once, not again as test harnesses: Cargo.toml `test = false`)
suite native-tests "${native_env[@]}" cargo test --workspace --tests --locked

if [ "$need_browser" = 1 ]; then
  # the page's builds first: on a loaded machine chromedriver gives up on a renderer that has not
  # answered for 30 s (the benchmarks' rows in the browser are web/bench_wasm.sh, not run here)
  wait "$build_pid"
  step "the core in headless Chromium (wasm-bindgen-test)"
  # the runner's limit covers the whole suite (its default, 20 s, is shorter than the golden cases
  # take on a loaded 2-core machine) and every single wait on the blocked page
  export WASM_BINDGEN_TEST_TIMEOUT="${WASM_BINDGEN_TEST_TIMEOUT:-600}"
  # wasm-bindgen-cli's own test runner drives Debian's chromedriver (what `wasm-pack test --headless
  # --chrome` does, without installing wasm-pack)
  # (-p shimmy-core: the core is linted for wasm32 too; it has no test of that name)
  suite wasm-tests "${lint_env[@]}" CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
    CHROMEDRIVER="$(command -v chromedriver)" WASM_BINDGEN_TEST_ONLY_WEB=1 \
    cargo test -p shimmy-cli -p shimmy-core --release --target wasm32-unknown-unknown --locked --test wasm_core -- --nocapture

  step "the page in headless Chromium (end to end)"
  if [ "$(cat "$logs/build-dist.rc" 2>/dev/null)" = 0 ]; then
    passed=$((passed + 1)); echo "ok   build-dist (both page builds, in the background since the start)"
  else
    failed=$((failed + 1)); status=1; echo "FAIL build-dist (log: target/test-logs/build-dist.log)"; tail -30 "$logs/build-dist.log"
  fi
  grep -E '^\[build [0-9]+ s\] (cargo build|wasm-opt|.* build ready)' "$logs/build-dist.log" || true
  # every check on the WebGPU build (Chromium with SwiftShader's WebGPU adapter), the first page's
  # on the WebGL2 one (Chromium without a WebGPU adapter)
  node_suite e2e web/e2e.mjs SHIMMY_E2E_BUILD=webgpu
  node_suite e2e-webgl web/e2e.mjs SHIMMY_E2E_BUILD=webgl SHIMMY_E2E_SMOKE=1 SHIMMY_E2E_LABEL=e2e-webgl
  echo "screenshots: web/screenshots/ (and web/screenshots/webgl/)"

  step "the page on a throttled 10 Mbit/s connection (time to the first chart)"
  node_suite throttle web/throttle.mjs

  step "the native app in a window (Xvfb)"
  one native-window bash web/native_smoke.sh "$root/target/debug/shimmy-explorer" 15
  grep -h '^native window' "$logs/native-window.log" || true
fi

[ "$failed" = 0 ] || status=1
echo
echo "total $(( $(date +%s) - t_start )) s"
echo "$passed passed, $failed failed"
exit $status
