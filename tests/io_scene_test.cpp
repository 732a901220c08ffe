// The JSON scene format: a two-material model from three files links into common
// vertices; strict keys with JSON pointers; user data kept; implicit-only scenes load.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/model_info.h"
#include "io/model_io.h"
#include "io/scene.h"
#include "kernel/errors.h"
#include "kernel/measures.h"

namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(WHET_SOURCE_DIR) / "tests" / "data";

std::string scene_error(const std::string& json_text) {
  try {
    whet::parse_scene(nlohmann::json::parse(json_text), kData / "mem.json");
  } catch (const whet::IoError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("io: two-material scene from three files links into common vertices") {
  const auto model = whet::load_model(kData / "scene_two_materials" / "scene.json");
  model.complex.validate();
  REQUIRE(model.scene);
  CHECK(model.scene->units == "mm");
  CHECK(model.inputs.size() == 4);  // the scene and its three meshes
  REQUIRE(model.complex.num_patches() == 3);
  CHECK(model.complex.patch(0).name == "a_outer");
  CHECK(model.complex.patch(2).front_material == "b");
  CHECK(model.complex.patch(2).back_material == "a");
  // The interface square's four corners are shared by all three patches.
  int common = 0;
  for (whet::PointId p = 0; p < model.complex.points_size(); ++p)
    if (model.complex.kind(p) == whet::PointKind::Common) {
      ++common;
      CHECK(model.complex.patches_around(p).size() == 3);
    }
  CHECK(common == 4);
  CHECK(model.complex.num_points() == 12);
  CHECK(model.build.nonmanifold_edges == 4);  // the interface's edges have 3 triangles
  // Every patch is an open disc: chi = 1, one boundary loop.
  for (whet::PatchId i = 0; i < 3; ++i) {
    const auto t = whet::patch_topology(model.complex, i);
    CHECK(t.euler_characteristic == 1);
    CHECK(t.boundary_loops == 1);
  }
  const auto info = whet::describe_model(model, "scene.json");
  REQUIRE(info.shells.size() == 1);
  CHECK(info.shells[0].closed);
  CHECK(info.shells[0].volume == doctest::Approx(2.0));
  REQUIRE(info.material_volumes.size() == 2);
  CHECK(info.material_volumes[0].volume == doctest::Approx(1.0));
  CHECK(info.material_volumes[1].volume == doctest::Approx(1.0));
  // Kept as-is for later tools.
  CHECK(model.scene->materials[0].user["grade"] == "S235");
  CHECK(*model.scene->materials[0].density == doctest::Approx(7.85));
  CHECK(model.scene->recover["cos_theta"] == doctest::Approx(0.75));
  CHECK(model.scene->ground_truth.implicit["type"] == "box");
  CHECK(model.scene->user["note"] == "kept as-is");
  REQUIRE(model.scene->output.mesh);
  CHECK(model.scene->output.mesh->filename() == "recovered.obj");
}

TEST_CASE("io: scene groups of one file map to material pairs") {
  const auto s = whet::parse_scene(nlohmann::json::parse(R"({"version": 1,
      "materials": [{"name": "steel"}, {"name": "glass"}],
      "patches": [{"file": "cube_groups.obj", "groups": {
          "sides": {"back": "steel"}, "lid": {"front": "glass", "back": "steel"}}}]})"),
                                   kData / "mem.json");
  const auto soup = whet::read_scene_meshes(s);
  REQUIRE(soup.patches.size() == 2);
  CHECK(soup.patches[0] == whet::PatchInfo{"sides", "outside", "steel"});
  CHECK(soup.patches[1] == whet::PatchInfo{"lid", "glass", "steel"});
  CHECK(soup.triangles.size() == 12);
}

TEST_CASE("io: scene errors name the JSON pointer and the expected type") {
  CHECK(scene_error(R"({"version": 1, "patches": [{"file": "a.obj", "back": "m", "colour": 1}],
                        "materials": [{"name": "m"}]})")
            .find("/patches/0/colour: unknown key") != std::string::npos);
  CHECK(scene_error(R"({"version": 1, "patches": [{"file": "a.obj", "back": "m"}],
                        "materials": [{"name": "m", "density": "heavy"}]})")
            .find("/materials/0/density: expected a number, got string") != std::string::npos);
  CHECK(scene_error(R"({"version": 1, "patches": {"file": "a.obj"}})").find("/patches: expected an array, got object") !=
        std::string::npos);
  CHECK(scene_error(R"({"version": "1"})").find("/version: expected an integer, got string") != std::string::npos);
  CHECK(scene_error(R"({"version": 1, "weld": {"tolerance_rel": -1}, "patches": [{"file": "a.obj", "back": "m"}],
                        "materials": [{"name": "m"}]})")
            .find("/weld/tolerance_rel") != std::string::npos);
  CHECK(scene_error(R"({"version": 1, "units": "parsec", "ground_truth": {"implicit": {}}})").find("/units") !=
        std::string::npos);
  CHECK(scene_error(R"({"version": 1, "patches": [{"file": "a.obj", "back": "m"}], "materials": [{"name": "m"}, {"name": "m"}]})")
            .find("/materials/1/name: material 'm' is defined twice") != std::string::npos);
  // Anything goes under "user".
  CHECK(scene_error(R"({"version": 1, "user": {"x": [1, {"y": 2}]}, "ground_truth": {"implicit": {"any": 1}, "user": {}},
                        "output": {"user": {"z": 1}}})") == "");
}

TEST_CASE("io: an implicit-only scene loads as a Scene with an empty mesh") {
  const fs::path dir = fs::temp_directory_path() / ("whet_io_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "implicit.json");
    f << R"({"version": 1, "units": "mm", "materials": [{"name": "steel", "color": [0.5, 0.5, 0.5]}],
             "ground_truth": {"implicit": {"type": "csg", "children": [1, 2]}},
             "output": {"mesh": "out/sampled.ply"}})";
  }
  const auto model = whet::load_model(dir / "implicit.json");
  CHECK(model.empty());
  REQUIRE(model.scene);
  CHECK(model.scene->implicit_only());
  CHECK(model.scene->ground_truth.implicit["type"] == "csg");
  CHECK(*model.scene->output.mesh == (dir / "out" / "sampled.ply").lexically_normal());
  CHECK(model.materials.size() == 1);
  fs::remove_all(dir);
}
