#!/usr/bin/env bash
# Configures and builds MGR into build/ (Ninja, RelWithDebInfo). Safe to run again.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
# -O2 with line tables (-g1): stack traces and profiles name files and lines; full debug
# information (-g, for a debugger's variables) costs 30 % more compile time:
#   CXXFLAGS_MGR="-O2 -g -DNDEBUG" bash tools/build.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-RelWithDebInfo}" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${CXXFLAGS_MGR:--O2 -g1 -DNDEBUG}" >/dev/null
cmake --build build --parallel "$(nproc)"
