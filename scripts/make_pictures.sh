#!/usr/bin/env bash
# Regenerates EVERY picture of the docs and the README (docs/images/), from the bundled
# models only, with `whet` itself:
#   for every model M in models/*.json (docs/models.md):
#     input    models/inputs/default_64.obj for `default` (the README's main job), else
#              `whet sample models/M.json --res 64` (multi-material marching cubes at 64^3)
#     regions  `whet detect` on the input, drawn with `whet render --color regions`
#                -> docs/images/models/M_regions.png   (800x600)
#     result   `whet recover` on the input; input and result side by side
#                -> docs/images/models/M_result.png    (1200x450)
#     error    distance to the ground truth models/gt/M.obj, input and result side by
#              side with one colour range
#                -> docs/images/models/M_error.png     (1200x450)
#   the README's before/after picture (mm_l_bracket)  -> docs/images/before_after.png
#   the colour schemes of docs/render.md              -> docs/images/render/*.png
# Builds `whet` first when it is missing or out of date (build/, Release). Deterministic:
# the same sources give the same PNG bytes (the script checks by rendering one picture
# twice; a second run of the whole script gives the same bytes for every picture).
# Intermediate meshes go to build/pictures/ (or $WHET_PICTURES_WORK). The new
# pictures are made in a temporary folder and replace docs/images/ only when all of them
# were made, so a failed run leaves the old pictures; no picture the script does not make
# survives. At the end every picture referenced by README.md and docs/*.md is checked to
# exist and every picture made is checked to be referenced. Prints how long it took
# (85-116 s measured on the shared 2-core machine; `nice` it when others are working).
#
# Usage: scripts/make_pictures.sh [MODEL ...]   (default: every bundled model; with a
# list, only those models' pictures are remade and the others are kept)
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)

# ---- build whet if needed ----
if [[ ! -f build/build.ninja && ! -f build/Makefile ]]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  gen=()
  command -v ninja >/dev/null && gen=(-G Ninja)
  cmake -S . -B build "${gen[@]}" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
fi
cmake --build build --target whet -j2 >/dev/null
whet=build/apps/whet/whet

work=${WHET_PICTURES_WORK:-build/pictures}
mkdir -p "$work"
new=$(mktemp -d "$work/images_new.XXXXXX")
trap 'rm -rf "$new"' EXIT
mkdir -p "$new/models" "$new/render"

if [[ $# -gt 0 ]]; then
  models=("$@")
  cp -r docs/images/. "$new/"          # keep the pictures of the models not named
else
  models=()
  for f in models/*.json; do models+=("$(basename "$f" .json)"); done
fi

# A view per model where the default iso view hides what matters (az,el in degrees).
view_of() {
  case "$1" in
    forming_plate) echo "30,55" ;;     # from higher up: pockets, bosses and holes
    mm_sandwich) echo "40,25" ;;
    *) echo "iso" ;;
  esac
}

step() {  # step LABEL COMMAND...: runs the command quietly, prints the label and seconds
  local label=$1 t0 t1
  shift
  t0=$(date +%s.%N)
  if ! out=$("$@" 2>&1); then
    echo "FAILED: $label" >&2
    echo "$out" >&2
    exit 1
  fi
  t1=$(date +%s.%N)
  printf '  %-44s %6.1f s\n' "$label" "$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b-a}')"
}

for m in "${models[@]}"; do
  [[ -f models/$m.json && -f models/gt/$m.obj ]] || { echo "no bundled model '$m' (models/$m.json, models/gt/$m.obj)" >&2; exit 2; }
  echo "== $m"
  view=$(view_of "$m")
  if [[ $m == default ]]; then
    input=models/inputs/default_64.obj
  else
    input=$work/${m}_64.obj
    step "sample 64^3" "$whet" sample "models/$m.json" --res 64 -o "$input"
  fi
  step "detect" "$whet" detect "$input" -o "$work/${m}_regions.ply"
  step "recover" "$whet" recover "$input" -o "$work/${m}_sharp.obj" --report "$work/${m}_report.json" -q
  step "render regions" "$whet" render "$work/${m}_regions.ply" -o "$new/models/${m}_regions.png" \
    --color regions --size 800x600 --view "$view"
  step "render input | result" "$whet" render "$input" -o "$new/models/${m}_result.png" \
    --side-by-side "$work/${m}_sharp.obj" --size 1200x450 --view "$view"
  step "render error map input | result" "$whet" render "$input" -o "$new/models/${m}_error.png" \
    --color error --against "models/gt/$m.obj" --side-by-side "$work/${m}_sharp.obj" --size 1200x450 --view "$view"
done

# ---- a noisy input (noise sigma 0.2 mean edge, seed 1): recognition and recovery ----
if printf '%s\n' "${models[@]}" | grep -qx default; then
  echo "== noisy default model"
  mkdir -p "$new/noisy"
  n_in=$work/default_noise_64.obj
  step "sample 64^3 + noise 0.2" "$whet" sample models/default.json --res 64 --noise 0.2 --seed 1 -o "$n_in"
  step "detect (noisy)" "$whet" detect "$n_in" -o "$work/default_noise_regions.ply"
  step "recover (noisy)" "$whet" recover "$n_in" -o "$work/default_noise_sharp.obj" -q
  step "render regions (noisy)" "$whet" render "$work/default_noise_regions.ply" \
    -o "$new/noisy/default_noise_regions.png" --color regions --size 800x600
  step "render input | result (noisy)" "$whet" render "$n_in" -o "$new/noisy/default_noise_result.png" \
    --side-by-side "$work/default_noise_sharp.obj" --size 1200x450
fi

# ---- the README's before/after and the render page (from mm_l_bracket's files) ----
if printf '%s\n' "${models[@]}" | grep -qx mm_l_bracket; then
  echo "== README and docs/render.md (mm_l_bracket)"
  b_in=$work/mm_l_bracket_64.obj b_out=$work/mm_l_bracket_sharp.obj
  step "before/after (README)" "$whet" render "$b_in" -o "$new/before_after.png" \
    --side-by-side "$b_out" --size 1200x500
  # Determinism: the same picture again, on one thread, must be the same bytes.
  step "before/after again (determinism check)" "$whet" render "$b_in" \
    -o "$work/before_after_again.png" --side-by-side "$b_out" --size 1200x500 --threads 1
  cmp -s "$new/before_after.png" "$work/before_after_again.png" || { echo "render is not deterministic" >&2; exit 1; }
  step "render --color patch" "$whet" render "$b_in" -o "$new/render/patch.png" --color patch --size 600x450
  step "render --color sharp" "$whet" render "$b_in" -o "$new/render/sharp.png" --color sharp --size 600x450
  step "render --edges all --shading smooth" "$whet" render "$b_out" -o "$new/render/edges_all.png" \
    --edges all --shading smooth --size 600x450 --view 20,30
fi

# ---- replace docs/images, then check the links both ways ----
rm -rf docs/images
mv "$new" docs/images
trap - EXIT
chmod 755 docs/images docs/images/*/ 2>/dev/null || true
find docs/images -name '*.png' -exec chmod 644 {} +

status=0
referenced=$(grep -ohE '\]\((docs/)?images/[^) ]+\.png' README.md docs/*.md | sed -E 's/^\]\(//; s#^images/#docs/images/#' | sort -u)
for p in $referenced; do
  [[ -f $p ]] || { echo "MISSING: $p is referenced but was not made" >&2; status=1; }
done
while IFS= read -r p; do
  grep -qxF "$p" <<<"$referenced" || { echo "UNREFERENCED: $p is made but no page shows it" >&2; status=1; }
done < <(find docs/images -name '*.png' | sort)

count=$(find docs/images -name '*.png' | wc -l)
size=$(du -sh docs/images | cut -f1)
echo "== $count pictures in docs/images ($size) in $(( $(date +%s) - start )) s"
exit $status
