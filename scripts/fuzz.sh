#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -DWHET_FUZZ=ON, in build-fuzz/) and runs each for a
# bounded time. Usage: scripts/fuzz.sh [seconds-per-target] [target...]
#   seconds-per-target  default 30 (CI); the issue's acceptance run used 600
#   target              fuzz_obj fuzz_off fuzz_ply fuzz_stl fuzz_scene fuzz_batch
#                       fuzz_volume fuzz_recover (default: all, one after another)
# Fails (exit 1) on any crash, sanitizer report, leak, timeout (> FUZZ_TIMEOUT s, default 60,
# of wall time on one input: the runs are niced, and at nice 19 on a loaded machine an
# input that takes 50 ms can wait 10 s for a core; a hang still trips it) or
# out-of-memory (> 2 GB RSS) in any target; the input that did it is saved in
# build-fuzz/artifacts/<target>/ and its name printed. The seed corpus is
# tests/fuzz/corpus/<target>/ (read-only here); new inputs go to build-fuzz/corpus/<target>/.
# Environment: FUZZ_JOBS_NICE (default 19) is the nice level of the fuzz runs,
# FUZZ_TIMEOUT (default 60) the per-input limit in seconds, FUZZ_SEED (default: none,
# libFuzzer picks one) a fixed -seed= so that a run explores the same inputs every time
# (.ci/run sets it: a CI failure is then reproducible with the same command).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
all=(fuzz_obj fuzz_off fuzz_ply fuzz_stl fuzz_scene fuzz_batch fuzz_volume fuzz_recover)
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all[@]}")
nice_level=${FUZZ_JOBS_NICE:-19}
timeout=${FUZZ_TIMEOUT:-60}
seed=()
[[ -n ${FUZZ_SEED:-} ]] && seed=(-seed="$FUZZ_SEED")

scripts/install_deps.sh
# clang and its libFuzzer runtime (Debian 12: clang, libclang-rt-14-dev), installed like
# the other build dependencies when missing.
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz.sh: installing clang libclang-rt-14-dev" >&2
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq clang libclang-rt-14-dev >/dev/null
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DWHET_FUZZ=ON -DWHET_BUILD_TESTS=OFF "${launcher[@]}" >/dev/null
nice -n "$nice_level" cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
for t in "${targets[@]}"; do
  work=build-fuzz/corpus/$t art=build-fuzz/artifacts/$t
  mkdir -p "$work" "$art"
  max_len=4096
  [[ $t == fuzz_recover ]] && max_len=600
  echo "== $t: ${seconds}s"
  if ! nice -n "$nice_level" "build-fuzz/tests/fuzz/$t" -max_total_time="$seconds" -timeout="$timeout" \
        -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 "${seed[@]}" \
        -artifact_prefix="$art/" "$work" "tests/fuzz/corpus/$t" >"build-fuzz/$t.log" 2>&1; then
    echo "!! $t failed; log build-fuzz/$t.log; artifacts:"; ls -1 "$art"
    grep -m5 -E "ERROR|SUMMARY|finding|deadly|timeout" "build-fuzz/$t.log" || true
    echo "-- last lines of build-fuzz/$t.log:"; tail -n 30 "build-fuzz/$t.log"
    failed+=("$t")
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build-fuzz/$t.log" | tr '\n' ' '; echo
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz.sh: failures in: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz.sh: ${#targets[@]} target(s), ${seconds}s each, no crash, leak or timeout"
