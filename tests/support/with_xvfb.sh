#!/usr/bin/env bash
# Runs a command with DISPLAY on a private Xvfb server, and returns the command's exit code.
# (xvfb-run sometimes fails its own clean-up with exit 5 when a command ends within moments.)
set -euo pipefail
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$fifo" 2>/dev/null &
server=$!
read -r display <"$fifo"
rm -f "$fifo"
trap 'kill "$server" 2>/dev/null; wait "$server" 2>/dev/null || true' EXIT
set +e
DISPLAY=":$display" "$@"
code=$?
exit "$code"
