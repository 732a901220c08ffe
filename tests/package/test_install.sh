#!/bin/sh
# Installs a built whetstone tree into a temporary prefix, then configures, builds and runs
# the downstream example examples/cae_postprocess against it (find_package(whetstone)):
# density field -> iso-surface -> recovered sharp edges -> binary STL.
#
#   tests/package/test_install.sh SOURCE_DIR BUILD_DIR
#
# Exit 0 when everything works; the temporary prefix is removed afterwards.
set -eu
if [ $# -ne 2 ]; then
  echo "usage: $0 SOURCE_DIR BUILD_DIR" >&2
  exit 2
fi
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/whet-install-test.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM

generator=""
if command -v ninja >/dev/null 2>&1; then generator="-G Ninja"; fi

echo "== install $build into $work/prefix"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/lib/cmake/whetstone/whetstoneConfig.cmake" || {
  # Debian multiarch or lib64 layouts.
  ls "$work"/prefix/lib*/cmake/whetstone/whetstoneConfig.cmake >/dev/null 2>&1 || {
    echo "no whetstoneConfig.cmake installed" >&2; exit 1; }
}
test -f "$work/prefix/include/whetstone/recover/recover_sharp_edges.h"
"$work/prefix/bin/whet" --version

echo "== configure and build examples/cae_postprocess against the installed package"
# shellcheck disable=SC2086
cmake -S "$src/examples/cae_postprocess" -B "$work/build" $generator \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" \
  || { cat "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" -j2 >"$work/build.log" || { cat "$work/build.log" >&2; exit 1; }

echo "== run it on tests/data/batch/bracket_density.vtk"
"$work/build/cae_postprocess" "$src/tests/data/batch/bracket_density.vtk" "$work/bracket.stl" 0.5
# A binary STL is 84 bytes of header and count, then 50 bytes per triangle.
size=$(wc -c <"$work/bracket.stl")
if [ "$size" -le 84 ] || [ $(( (size - 84) % 50 )) -ne 0 ]; then
  echo "bad STL output: $size bytes" >&2
  exit 1
fi

echo "== ok: $(( (size - 84) / 50 )) triangles"
