#!/usr/bin/env bash
# Sweep of recovery over inputs made by other samplers, resolutions and grid placements
# (issue 7: "the same targets will be checked on inputs made by other samplers").
# docs/quality.md "Other samplers and grid placements".
#
#   bench/other_samplers.sh [-b BUILD_DIR] [-o OUT_DIR] [-d MODELS_DIR] [-m model1,model2] [-v var1,var2] [-- RECOVER_FLAGS...]
#
# For every bundled model (models/gt/*.obj; -d DIR takes DIR/gt/*.obj instead, e.g. a folder
# `whet make-models --set random -o DIR` or bench/models_unseen) and variant it makes the input with
# build/bench/sampler_variants (the ground-truth mesh's signed distance, our extractors) or
# bench/skimage_mc.py (scikit-image's Lewiner marching cubes on the same field), runs
# `whet recover`, and `whet compare` on the input and on the result against the (rotated)
# ground truth. One JSON line per (model, variant) goes to OUT_DIR/sweep.jsonl; the table
# comes from bench/other_samplers_table.py OUT_DIR/sweep.jsonl.
# Variants (name: what):
#   mc64      our marching cubes at 64, grid centred on the box (the reference of the others)
#   mc48 mc96 other resolutions
#   mc64s     grid shifted by (0.37, 0.21, 0.5) cells
#   mc64r     model rotated 17 degrees about (1, 2, 3)
#   sn48      multi-label surface nets at 48
#   rd48      rounded marching cubes at 48
#   sn64r rd64r  surface nets / rounded at 64, model rotated as mc64r
#   nz64r     the rotated mc64 with Gaussian noise of 0.2 mean edges (the noise64 targets)
#   sk64 sk64r  scikit-image marching_cubes (Lewiner) at 64, centred / rotated (single-material
#             models only; skipped with a message when python3-skimage is missing)
# Optional tooling: the build and the tests never need it.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build"; out=/tmp/other_samplers; models_dir="$here/models"; models=""; variants="mc64,mc48,mc96,mc64s,mc64r,sn48,rd48,sn64r,rd64r,nz64r,sk64,sk64r"
while [[ $# -gt 0 ]]; do
  case "$1" in
    -b) build=$2; shift 2;; -o) out=$2; shift 2;; -d) models_dir=$(cd "$2" && pwd); shift 2;; -m) models=$2; shift 2;; -v) variants=$2; shift 2;;
    --) shift; break;;
    *) echo "other_samplers.sh: unknown argument $1" >&2; exit 2;;
  esac
done
recover_flags=("$@")
sv="$build/bench/sampler_variants"; whet="$build/apps/whet/whet"
for t in "$sv" "$whet"; do [[ -x $t ]] || { echo "other_samplers.sh: $t missing (build targets whet sampler_variants)" >&2; exit 2; }; done
# the first Python that has scikit-image (a pyenv or venv python3 may hide Debian's)
have_skimage=0; py=""
for p in python3 /usr/bin/python3; do
  if command -v "$p" > /dev/null && "$p" -c "import skimage" 2>/dev/null; then have_skimage=1; py=$p; break; fi
done
[[ $have_skimage == 1 ]] || echo "other_samplers.sh: python3-skimage is not installed: the sk* variants are skipped (apt-get install python3-skimage)" >&2
mkdir -p "$out"; : > "$out/sweep.jsonl"
[[ -n $models ]] || models=$(cd "$models_dir/gt" && ls *.obj | sed 's/\.obj$//' | paste -sd,)
IFS=, read -ra model_list <<< "$models"; IFS=, read -ra variant_list <<< "$variants"
for m in "${model_list[@]}"; do
  gt="$models_dir/gt/$m.obj"
  single=0; [[ $(grep -c '^g ' "$gt") -eq 1 ]] && single=1
  for v in "${variant_list[@]}"; do
    stem="$out/${m}_$v"; in="$stem.obj"
    case $v in
      mc64) args=(--res 64);; mc48) args=(--res 48);; mc96) args=(--res 96);;
      mc64s) args=(--res 64 --shift 0.37,0.21,0.5);; mc64r) args=(--res 64 --rotate 1,2,3,17);;
      sn48) args=(--res 48 --method sn);; rd48) args=(--res 48 --rounded);;
      sn64r) args=(--res 64 --rotate 1,2,3,17 --method sn);; rd64r) args=(--res 64 --rotate 1,2,3,17 --rounded);;
      nz64r) args=(--res 64 --rotate 1,2,3,17 --noise 0.2 --seed 1);;
      sk64) args=(--res 64 --field);; sk64r) args=(--res 64 --rotate 1,2,3,17 --field);;
      *) echo "other_samplers.sh: unknown variant $v" >&2; exit 2;;
    esac
    if [[ $v == sk* ]]; then
      [[ $have_skimage == 1 && $single == 1 ]] || continue
      "$sv" "$gt" "${stem}_sdf" "${args[@]}" > /dev/null
      mv "${stem}_sdf_gt.obj" "${stem}_gt.obj"; rm -f "${stem}_sdf.obj" "${stem}_sdf.mtl"
      "$py" "$here/bench/skimage_mc.py" "${stem}_sdf_field.npy" "$in" > /dev/null
    else
      "$sv" "$gt" "$stem" "${args[@]}" > /dev/null
    fi
    res="${stem}_rec.obj"
    if ! "$whet" recover "$in" -o "$res" -q "${recover_flags[@]}" 2> "$stem.err"; then
      echo "{\"model\":\"$m\",\"variant\":\"$v\",\"error\":\"recover failed\"}" >> "$out/sweep.jsonl"; continue
    fi
    fin=$("$whet" compare "$in" "${stem}_gt.obj" --json --no-self-intersections)
    fres=$("$whet" compare "$res" "${stem}_gt.obj" --input "$in" --json)
    echo "{\"model\":\"$m\",\"variant\":\"$v\",\"input\":$fin,\"result\":$fres}" >> "$out/sweep.jsonl"
    echo "$m $v done" >&2
  done
done
echo "$out/sweep.jsonl"
