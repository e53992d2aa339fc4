#!/usr/bin/env bash
# Runs one fuzz target (ctest's fuzz.* tests) for a fixed number of inputs from seed 1, so a
# commit meets the same inputs on every machine. Seeds: its own corpus folder and the
# repository's files of its kind. Limits: 10 s per input (1 s in long campaigns, where nothing
# else shares the cores), 2 GiB of RSS, 600 s in all as a guard. New inputs go to a scratch
# folder, not the repository. A crash, leak, timeout or sanitizer report fails the test and
# leaves the input in build-asan/tests/fuzz-findings/.
#   run_fuzz.sh TARGET RUNS SEED_DIR...
set -euo pipefail
target=${1:?usage: run_fuzz.sh TARGET RUNS SEED_DIR...}
runs=${2:?}
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings="$(dirname "$target")/../fuzz-findings"
mkdir -p "$findings"
"$target" -seed=1 -runs="$runs" -max_total_time=600 -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$findings/$(basename "$target")-" -print_final_stats=1 "$work" "$@" 2>&1 | tail -25
