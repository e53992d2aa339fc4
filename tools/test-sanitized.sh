#!/usr/bin/env bash
# The whole suite again, built by clang with AddressSanitizer and UndefinedBehaviorSanitizer and
# instrumented for libFuzzer, in build-asan/; then each fuzz target for a fixed number of
# inputs on its seed corpus (docs/hardening.md). CI runs it after tools/test.sh. Safe to run again.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash tools/install-deps.sh
# -O1 and line tables only, as the sanitizers' docs advise: stacks keep their files and lines,
# and the build takes 30 % less time than -O2 -g (clang 14 on mesh_test.cpp: 15.4 s, 22.0 s).
flags="-O1 -gline-tables-only -DNDEBUG"
CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMGR_FUZZ=ON -DMGR_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" >/dev/null
cmake --build build-asan --parallel "$(nproc)"
[ -d data/mricron ] || bash tools/fetch-data.sh
# Leaks inside Mesa's llvmpipe, X, fontconfig, ITK and OpenMesh are theirs
# (tools/sanitizers/lsan.supp). A sanitized MGR keeps the GL driver loaded until
# LeakSanitizer has looked (runtime/gl/context.cpp), so the driver's allocations keep their names.
# intercept_tls_get_addr=0: clang 14's LeakSanitizer can mistake a dynamic TLS block of glibc
# 2.36 for glibc 2.19's layout and crash scanning a bogus range (google/sanitizers#1322); seen
# once OpenImageIO's libraries came in by dlopen (runtime/io/oiio/). Dynamic TLS goes unscanned,
# which can only add leak reports, not hide them.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The two tests that fit slabs at two grids, to measure the locus's turning, and the one that
# fits an atlas tube at grids near its size repeat the fitting code the other medial tests run
# here, at 3 to 4 times their cost: they run in the plain suite only (docs/hardening.md, CI time).
ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" -E "medial locus is smooth|atlas slab's locus holds|a sized fit that folds"
