#!/usr/bin/env bash
# Builds whetstone (installing missing Debian packages) and runs the whole test suite
# through CTest. Usage: scripts/run_tests.sh [release|sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-release}
scripts/build.sh "$mode"
dir=build
exclude=()
# The install test rebuilds the example against the installed tree: once, in release, is enough.
[[ $mode == sanitize ]] && { dir=build-asan; exclude=(-E '^package\.'); }
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" "${exclude[@]}"
