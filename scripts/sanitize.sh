#!/usr/bin/env bash
# The whole test suite again in an AddressSanitizer + UndefinedBehaviorSanitizer
# build with the engine's invariant checks (DEBOND_ASSERT) on.
#   scripts/sanitize.sh [BUILD_DIR]      (default build-sanitize)
# -O1 keeps the build and the instrumented tests quick on two cores; any
# sanitizer report fails the test that triggered it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build-sanitize}
jobs=$(nproc)
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DDEBOND_SANITIZE=ON -DDEBOND_ASSERTS=ON -DDEBOND_BUILD_BENCH=OFF "${launcher[@]}" \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs"
# detect_stack_use_after_return stays off (the default): with GCC 12 its fake
# stack frames hand a bad source address to a string append of a 64-byte-aligned
# record, a crash of the instrumentation, not of the code (clean without it).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:exitcode=86:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=87
export LSAN_OPTIONS=suppressions=$root/tests/lsan-suppressions.txt:print_suppressions=0
# Run.check_shipped builds every shipped specimen (minutes of packing, six
# times slower instrumented) and tests no code that the packing and scenario
# tests do not already run here; the Release suite runs it.
cd "$build" && ctest --output-on-failure -j "$jobs" --timeout 900 -E '^Run\.check_shipped$'
