// cae_postprocess DENSITY OUT.stl [ISO]: a topology-optimisation density field (VTK, .npy
// or raw + JSON sidecar; 1 = material, 0 = void) -> iso-surface at ISO (default 0.5) ->
// sharp edges recovered -> binary STL. The walk-through is docs/api.md.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "io/mesh_io.h"                     // whet::write_mesh
#include "io/volume_io.h"                   // whet::read_volume
#include "kernel/marching_cubes.h"          // whet::marching_cubes
#include "kernel/patch_complex.h"           // whet::PatchComplex
#include "recover/recover_sharp_edges.h"    // whet::recover_sharp_edges

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: cae_postprocess DENSITY OUT.stl [ISO]\n";
    return 2;
  }
  try {
    const double iso = argc > 3 ? std::stod(argv[3]) : 0.5;

    // 1. The density field on its grid (throws whet::IoError naming file and line/byte).
    whet::ScalarGrid field = whet::read_volume(argv[1]);

    // 2. Marching cubes keeps f < iso inside; material is where the density is HIGH,
    //    so extract {-density = -iso}.
    for (double& v : field.values) v = -v;
    whet::MarchingCubesReport mc;
    const whet::MeshSoup surface = whet::marching_cubes(field, -iso, {}, &mc);

    // 3. Recover the sharp edges and corners that sampling chamfered (the paper's method,
    //    default parameters relative to the mean edge length).
    whet::PatchComplex part = whet::PatchComplex::from_soup(surface);
    const whet::RecoverReport report = whet::recover_sharp_edges(part);

    // 4. Binary STL, written atomically.
    whet::MeshWriteOptions write;
    write.encoding = whet::Encoding::BinaryLittleEndian;
    whet::write_mesh(argv[2], part.to_soup(), write);

    std::cout << "iso-surface: " << mc.triangles << " triangles; recovered: " << report.output_faces
              << " triangles, sharp edges " << report.input_sharp_edges << " -> " << report.output_sharp_edges
              << ", topology " << (report.topology_unchanged ? "kept" : "CHANGED") << "; wrote " << argv[2] << '\n';
    return report.valid && report.topology_unchanged ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch (const std::exception& e) {
    std::cerr << "cae_postprocess: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
