#!/usr/bin/env bash
# Runs one fuzz target on its seed corpus for a fixed time (ctest's fuzz.* tests), with the
# limits of docs/hardening.md: 1 s per input, 2 GiB of RSS. New inputs go to a scratch corpus,
# not the committed one. A crash, leak, timeout or sanitizer report fails the test and leaves
# the input in build-asan/fuzz-findings/.
set -euo pipefail
target=${1:?usage: run_fuzz.sh TARGET CORPUS SECONDS}
corpus=${2:?}
seconds=${3:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings="$(dirname "$target")/../fuzz-findings"
mkdir -p "$findings"
"$target" -seed=1 -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$findings/$(basename "$target")-" -print_final_stats=1 "$work" "$corpus" 2>&1 | tail -25
