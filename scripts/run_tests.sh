#!/usr/bin/env bash
# Builds whetstone (installing missing Debian packages) and runs the test suite through
# CTest. Usage: scripts/run_tests.sh [release|sanitize|tsan]
#   release   (default) the whole suite
#   sanitize  the whole suite under ASan + UBSan (-O1), except the install test
#   tsan      under ThreadSanitizer: the tests of the parallel code (thread-count
#             determinism, perf/parallel tests, batch workers) and every recover test
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-release}
# Sanitizer builds skip the benchmarks (not run by CTest).
if [[ $mode == release ]]; then scripts/build.sh "$mode"; else scripts/build.sh "$mode" whet_tests whet; fi
dir=build
select=()
# The install test rebuilds the example against the installed tree: once, in release, is enough.
case "$mode" in
  sanitize) dir=build-asan; select=(-E '^package\.') ;;
  tsan) dir=build-tsan; select=(-E '^package\.' -R '^(perf|parallel|recover|batch|compare|bilateral|render|sampling: signed)|thread') ;;
esac
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan.supp}
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" "${select[@]}"
