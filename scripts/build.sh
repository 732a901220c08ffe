#!/usr/bin/env bash
# Configures and builds whetstone. Usage: scripts/build.sh [release|sanitize|tsan] [target...]
#   release  (default) optimised build in build/
#   sanitize AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/, at -O1 -g1 with
#            frame pointers (asserts on): the whole suite fits in CI (Debug -O0 took 727 s
#            of test time; see docs/hardening.md for the -O1 figure)
#   tsan     ThreadSanitizer in build-tsan/, -O1 -g1 (the parallel code and the recover tests)
# -g1 (line tables) is enough for the sanitizers' stack traces (file:line of every frame)
# and compiles much faster than -g: both builds are CI steps (.ci/hardening).
# With targets, only those are built (default: everything). ccache is used when installed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
mode=${1:-release}
shift || true
o1=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1")
case "$mode" in
  release) dir=build; args=(-DCMAKE_BUILD_TYPE=Release) ;;
  sanitize) dir=build-asan; args=("${o1[@]}" -DWHET_SANITIZE=ON) ;;
  tsan) dir=build-tsan; args=("${o1[@]}" -DWHET_TSAN=ON) ;;
  *) echo "usage: $0 [release|sanitize|tsan] [target...]" >&2; exit 2 ;;
esac
command -v ccache >/dev/null && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$dir" -G Ninja "${args[@]}" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
