// libFuzzer target: the volume readers (io/volume_io.h read_volume) for VTK legacy,
// NumPy .npy (with an optional NAME.npy.json sidecar) and raw + JSON sidecar. The first
// byte picks the format; for two-file formats the rest is split at the first "#--#"
// into the JSON sidecar and the binary file. An accepted small grid also goes through
// marching cubes.
#include <cstdint>
#include <cstdio>

#include "io/volume_io.h"
#include "kernel/errors.h"
#include "kernel/marching_cubes.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  namespace fz = whet::fuzz;
  const std::string_view rest = fz::as_text(data + 1, size - 1);
  const std::size_t sep = rest.find("#--#");
  const std::string_view first = rest.substr(0, sep);
  const std::string_view second = sep == std::string_view::npos ? std::string_view{} : rest.substr(sep + 4);
  std::filesystem::path path;
  std::error_code ec;
  switch (data[0] % 3) {
    case 0:
      path = fz::write_scratch("v.vtk", rest);
      break;
    case 1:
      path = fz::write_scratch("v.npy", second.empty() ? rest : second);
      if (sep != std::string_view::npos) fz::write_scratch("v.npy.json", first);
      else std::filesystem::remove(fz::scratch_dir() / "v.npy.json", ec);
      break;
    default:
      fz::write_scratch("v.raw", second);
      path = fz::write_scratch("v.json", first);
      break;
  }
  whet::ScalarGrid grid;
  try {
    grid = whet::read_volume(path);
  } catch (const whet::IoError&) {
    return 0;
  }
  if (grid.spec.num_nodes() <= 4096) {
    const whet::MeshSoup soup = whet::marching_cubes(grid, 0.0);
    fz::check_soup_contract(soup);
    const whet::BuildReport built = fz::build_and_validate(soup);
    // marching_cubes promises a two-manifold, consistently oriented surface.
    if (built.nonmanifold_edges != 0 || built.nonmanifold_vertices != 0 || built.orientation_cuts != 0) {
      std::fprintf(stderr, "fuzz finding: marching cubes output is not two-manifold\n");
      std::abort();
    }
  }
  return 0;
}
