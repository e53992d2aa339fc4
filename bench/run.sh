#!/usr/bin/env bash
# Builds and runs the benchmarks. Numbers, not verdicts: see docs/benchmarks.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash tools/build.sh >/dev/null
./build/bench/mgr_bench_runtime "${1:-3}"
./build/bench/mgr_bench_catalog "${1:-3}"
./build/bench/mgr_bench_fit
