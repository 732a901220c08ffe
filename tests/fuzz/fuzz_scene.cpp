// libFuzzer target: the JSON scene parser (io/scene.h parse_scene_text, which also parses
// implicit ground truths) and, for an accepted scene, reading its mesh files: the
// scratch folder holds cube.off and cube.obj (groups "a", "b") for scenes to reference.
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return whet::fuzz::run_scene(data, size);
}
