#!/usr/bin/env bash
# The main job on the bundled default model: a two-material block with a bar of a third
# material, sampled by multi-material marching cubes at 64^3 (models/inputs/default_64.obj),
# whose sharp edges and junction curves came out chamfered. Installs missing packages,
# builds, then:
#   1. whet info     — the patches, common vertices and topology of the input;
#   2. whet recover  — recovers single-wide sharp edges, writes out/default_sharp.obj and a
#                      JSON report;
#   3. whet compare  — measures input and result against the exact ground truth.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
whet=build/apps/whet/whet
mkdir -p out
echo "== whet info models/inputs/default_64.obj"
"$whet" info models/inputs/default_64.obj
echo "== whet recover models/inputs/default_64.obj -o out/default_sharp.obj --report out/default_report.json"
"$whet" recover models/inputs/default_64.obj -o out/default_sharp.obj --report out/default_report.json
echo "== whet compare (input vs ground truth, then result vs ground truth)"
"$whet" compare models/inputs/default_64.obj models/gt/default.obj --samples 20000
"$whet" compare out/default_sharp.obj models/gt/default.obj --samples 20000 --input models/inputs/default_64.obj
echo "== done: out/default_sharp.obj, out/default_report.json"
