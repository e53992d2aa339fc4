#!/usr/bin/env bash
# A real GLFW window under Xvfb renders the same picture as the headless EGL context.
set -euo pipefail
# One private X server (Xvfb) for the whole test.
if [ -z "${DISPLAY:-}" ]; then exec "$(dirname "$0")/../support/with_xvfb.sh" bash "$0" "$@"; fi
mgr=${1:?usage: window_test.sh PATH/TO/mgr}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$mgr" render scenes/phantom_pelvis.yaml -o "$work/window.png" --size 160x160 --window
"$mgr" render scenes/phantom_pelvis.yaml -o "$work/headless.png" --size 160x160
result=$("$mgr" compare "$work/window.png" "$work/headless.png")
echo "$result"
ssim=$(echo "$result" | awk '{print $2}')
awk -v s="$ssim" 'BEGIN { exit !(s > 0.99) }'
