#!/usr/bin/env bash
# The full quality run behind issue 7's figures (docs/quality.md): every set the sessions
# compare, with the default options, written as the files bench/results holds.
#
#   bench/full_quality_runs.sh [-b BUILD_DIR] [-o OUT_DIR] [--sweep] [--inputs-table] [-- RECOVER_FLAGS...]
#
# OUT_DIR (default /tmp/whet_full) gets, one .jsonl and one .md each (quality_harness --out):
#   quality_methods        bundled models, mc64 / rounded64 / noise64, input, bilateral30, recover
#   quality_surface_nets   bundled models, sn64, input, bilateral30, recover
#   quality_unseen         bench/models_unseen, the four variants, input, bilateral30, recover
#   quality_random         `whet make-models --set random --count 12 --seed 1`, input, recover
#   quality_random_s2..s4  the same with seeds 2-4
# --inputs-table adds quality (the input rows at 100 000 samples, mc64/mc128/rounded64/noise64:
# the table of docs/quality.md); --sweep adds OUT_DIR/sweep/sweep.jsonl (bench/other_samplers.sh,
# every bundled model and variant). RECOVER_FLAGS go to the sweep's `whet recover` only: the
# harness always runs the defaults.
#
# 260 recover rows in all (33 + 11 + 24 + 4 x 48). Every file is written to OUT_DIR, never
# into bench/results: to refresh the committed results, copy them there after comparing.
# Compare two runs set by set with bench/harness_compare.py OLD/F.jsonl NEW/F.jsonl and
# summarise one with bench/harness_summary.py F.jsonl (printed at the end for every file).
# 36 minutes on the 2-core development VM without the sweep (session 29, with a build running
# beside it; the sweep, not timed then, takes longer).
# Optional tooling: the build and the tests never need it.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build"; out=/tmp/whet_full; sweep=0; inputs_table=0; recover_flags=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -b) build=$(cd "$2" && pwd); shift 2 ;;
    -o) out=$2; shift 2 ;;
    --sweep) sweep=1; shift ;;
    --inputs-table) inputs_table=1; shift ;;
    --) shift; recover_flags=("$@"); break ;;
    -h|--help) sed -n '2,/^# Optional tooling/p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "full_quality_runs.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
harness="$build/bench/quality_harness"
whet="$build/apps/whet/whet"
for b in "$harness" "$whet"; do
  [[ -x "$b" ]] || { echo "full_quality_runs.sh: $b is missing: cmake --build $build --target whet quality_harness sampler_variants" >&2; exit 1; }
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$here"  # the harness reads models/ relative to the working folder
run() {  # PREFIX ARGS...: one harness run, timed, its table kept beside the jsonl
  local prefix=$1; shift
  local t0=$SECONDS
  echo "== $prefix: quality_harness $*" >&2
  nice -n 10 "$harness" "$@" --out "$out/$prefix" >/dev/null
  echo "   $((SECONDS - t0)) s" >&2
}
run quality_methods --variants mc64,rounded64,noise64 --methods input,bilateral30,recover --samples 20000
run quality_surface_nets --variants sn64 --methods input,bilateral30,recover --samples 20000
run quality_unseen --models-dir bench/models_unseen --variants mc64,rounded64,noise64,sn64 \
  --methods input,bilateral30,recover --samples 20000
for seed in 1 2 3 4; do
  models="$out/random_models/s$seed"
  rm -rf "$models"
  "$whet" make-models --set random --count 12 --seed "$seed" -o "$models" >/dev/null
  prefix=quality_random
  [[ $seed -gt 1 ]] && prefix=quality_random_s$seed
  run "$prefix" --models-dir "$models" --variants mc64,rounded64,noise64,sn64 --methods input,recover --samples 20000
done
if [[ $inputs_table -eq 1 ]]; then
  run quality --variants mc64,mc128,rounded64,noise64 --methods input --samples 100000
fi
if [[ $sweep -eq 1 ]]; then
  echo "== sweep: bench/other_samplers.sh" >&2
  nice -n 10 bench/other_samplers.sh -b "$build" -o "$out/sweep" ${recover_flags[@]+-- "${recover_flags[@]}"} >/dev/null
fi
for f in "$out"/quality_*.jsonl; do
  echo "== $(basename "$f")"
  python3 bench/harness_summary.py "$f"
done
