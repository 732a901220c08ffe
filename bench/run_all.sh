#!/usr/bin/env bash
# Runs the performance benchmarks of docs/performance.md and writes every result into
# bench/results/ (and the scaling plot into bench/results/scaling.png). Run it on an idle
# machine: the figures are wall-clock medians. Usage:
#
#   bench/run_all.sh [--quick]
#
# --quick: 3 repeats, scaling up to 250k triangles, sampling up to 128^3 (a smoke run).
# Environment: BUILD_DIR (default build-bench), REPEATS (default 5), REPEATS_1M (default
# 3: the 1M-triangle runs take ~a minute each), SIZES (default "10000 25000 50000 100000
# 250000 500000 1000000"), THREADS (default "1 2").
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BUILD_DIR=${BUILD_DIR:-build-bench}
REPEATS=${REPEATS:-5}
REPEATS_1M=${REPEATS_1M:-3}
SIZES=${SIZES:-"10000 25000 50000 100000 250000 500000 1000000"}
THREADS=${THREADS:-"1 2"}
MAX_RES=256
if [[ "${1:-}" == "--quick" ]]; then
  REPEATS=3; REPEATS_1M=1; SIZES="10000 25000 100000 250000"; MAX_RES=128
fi
OUT=$ROOT/bench/results
mkdir -p "$OUT" "$ROOT/docs/images"

cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWHET_BUILD_TESTS=OFF \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
cmake --build "$BUILD_DIR" -j2 --target bench_perf bench_plot bench_sampling
B=$BUILD_DIR/bench

machine() {
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)  commit: $(git rev-parse --short HEAD 2>/dev/null || echo none)"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  lscpu | grep -E '^(Model name|CPU\(s\)|Thread|Core|Socket|L2|L3)' || true
}

echo "== Table 1 (threads: all cores, then 1)"
{
  echo "# Table 1 reproduction: median of $REPEATS runs, wall-clock seconds"
  machine | sed 's/^/# /'
  echo
  echo "## all cores (--threads 0)"
  "$B/bench_perf" table1 --repeats "$REPEATS" --threads 0
  echo
  echo "## 1 thread"
  "$B/bench_perf" table1 --repeats "$REPEATS" --threads 1
} | tee "$OUT/table1.md"

echo "== scaling series (one child process per size and thread count: clean peak memory)"
{
  machine | sed 's/^/# /'
  printf '# target\ttriangles\tres\tthreads\trepeats\tmedian_s\tus_per_tri\tpeak_mb\tbytes_per_tri\trecognition_s\tgeometry_s\tsharpen_s\tslice_collapse_s\n'
  for n in $SIZES; do
    for t in $THREADS; do
      r=$REPEATS
      [[ $n -ge 1000000 ]] && r=$REPEATS_1M
      "$B/bench_perf" size "$n" --repeats "$r" --threads "$t"
    done
  done
} | tee "$OUT/scaling.tsv"
"$B/bench_plot" "$OUT/scaling.tsv" "$OUT/scaling.png"

echo "== sampling (signed distance + marching cubes, 35k-triangle input)"
{
  machine | sed 's/^/# /'
  "$B/bench_sampling" --repeats "$REPEATS" --max-res "$MAX_RES" --threads 0
} | tee "$OUT/sampling.txt"

echo "== bundled models (the whole batch)"
{
  echo "# bundled models at 64 cells, median of $REPEATS runs"
  machine | sed 's/^/# /'
  echo
  "$B/bench_perf" bundled --repeats "$REPEATS" --threads 0
} | tee "$OUT/bundled.md"
echo "results in $OUT; plot in $OUT/scaling.png"
