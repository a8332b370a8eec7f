#!/usr/bin/env bash
# The native app in a real window: starts target/<profile>/shimmy-explorer under Xvfb (Mesa's
# llvmpipe through wgpu's Vulkan or GL backend), waits, takes screenshots of the screen and checks
# that the window shows the app (many colours, not a blank or black screen) and is still running.
#   web/native_smoke.sh [binary] [seconds]
# The screenshot goes to web/screenshots/native-window.png.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/target/debug/shimmy-explorer}"
wait_s="${2:-40}"
shots="$root/web/screenshots"
mkdir -p "$shots"
for tool in Xvfb import; do
  command -v "$tool" >/dev/null || { echo "native_smoke: $tool missing (web/setup.sh installs xvfb, imagemagick)"; exit 1; }
done
if [ ! -x "$bin" ]; then
  (cd "$root" && cargo build --locked --bin shimmy-explorer) || { echo "native_smoke: cannot build the app"; exit 1; }
  bin="$root/target/debug/shimmy-explorer"
fi
display=":$((90 + RANDOM % 100))"
Xvfb "$display" -screen 0 1280x860x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$app" "$xvfb" 2>/dev/null' EXIT
sleep 2
export DISPLAY="$display" XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
# a fresh storage directory: the window opens with the default state, not a saved one
HOME="$(mktemp -d)" RUST_LOG=warn "$bin" > "$root/target/native-window.log" 2>&1 &
app=$!
# at least `wait_s` seconds, then a screenshot every 3 s until the window shows the app (at most 60 s)
sleep "$wait_s"
waited="$wait_s"
while :; do
  if ! kill -0 "$app" 2>/dev/null; then
    echo "native_smoke: the app exited early:"; tail -20 "$root/target/native-window.log"; exit 1
  fi
  import -window root "$shots/native-window.png"
  colours=$(convert "$shots/native-window.png" -format %k info:)
  [ "$colours" -gt 50 ] || [ "$waited" -ge 60 ] && break
  sleep 3
  waited=$((waited + 3))
done
echo "native window: $colours colours after ${waited} s ($(grep -o 'backend: [A-Za-z]*' "$root/target/native-window.log" | head -1))"
[ "$colours" -gt 50 ]
