#!/usr/bin/env bash
# Runs one fuzz target for a fixed time (ctest's fuzz.* tests) from its seeds: its own corpus
# folder and the repository's files of its kind, with the limits of docs/hardening.md: 1 s per
# input, 2 GiB of RSS. New inputs go to a scratch folder, not the repository. A crash, leak,
# timeout or sanitizer report fails the test and leaves the input in build-asan/tests/fuzz-findings/.
#   run_fuzz.sh TARGET SECONDS SEED_DIR...
set -euo pipefail
target=${1:?usage: run_fuzz.sh TARGET SECONDS SEED_DIR...}
seconds=${2:?}
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings="$(dirname "$target")/../fuzz-findings"
mkdir -p "$findings"
"$target" -seed=1 -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$findings/$(basename "$target")-" -print_final_stats=1 "$work" "$@" 2>&1 | tail -25
