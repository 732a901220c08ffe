// libFuzzer target: the JSON scene parser (io/scene.h parse_scene_text, which also parses
// implicit ground truths) and, for an accepted scene, reading its mesh files: the
// scratch folder holds cube.off and cube.obj (groups "a", "b") for scenes to reference.
#include <cstdint>

#include "io/scene.h"
#include "kernel/errors.h"
#include "tests/fuzz/fuzz_support.h"

namespace {
const std::filesystem::path& scene_path() {
  static const std::filesystem::path p = [] {
    whet::fuzz::write_scratch("cube.off",
                              "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                              "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
                              "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n");
    whet::fuzz::write_scratch("cube.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                              "g a\nf 1 3 2\nf 1 4 3\ng b\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n");
    return whet::fuzz::scratch_dir() / "scene.json";
  }();
  return p;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& path = scene_path();
  whet::Scene scene;
  try {
    scene = whet::parse_scene_text(whet::fuzz::as_text(data, size), path);
  } catch (const whet::IoError&) {
    return 0;
  }
  whet::MeshSoup soup;
  try {
    soup = whet::read_scene_meshes(scene);
  } catch (const whet::IoError&) {
    return 0;
  }
  whet::fuzz::check_soup_contract(soup);
  whet::fuzz::build_and_validate(soup);
  return 0;
}
