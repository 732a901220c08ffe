// `--method surface-nets` of `whet sample` and `whet isosurface`, and the batch steps'
// `method` key: the dual extractor reaches every entry point, with the same patches as
// marching cubes.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "io/mesh_io.h"
#include "io/volume_io.h"
#include "kernel/grid.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "tests/cli_test_support.h"

using namespace whet;
namespace fs = std::filesystem;

namespace {

struct SnScratch : test::Scratch {
  SnScratch() : test::Scratch("whet_sn_cli") {}
};

std::set<std::string> patch_names(const MeshSoup& m) {
  std::set<std::string> out;
  for (const auto& p : m.patches) out.insert(p.name);
  return out;
}

ScalarGrid ball_density() {
  ScalarGrid g;
  g.spec = grid_for_bounds(Vec3::Constant(-1), Vec3::Constant(1), 20);
  g.values.resize(g.spec.num_nodes());
  for (int k = 0; k < g.spec.dims[2]; ++k)
    for (int j = 0; j < g.spec.dims[1]; ++j)
      for (int i = 0; i < g.spec.dims[0]; ++i)
        g.at(i, j, k) = std::clamp(0.5 - (g.spec.node(i, j, k).norm() - 0.6) / 0.2, 0.0, 1.0);
  return g;
}

}  // namespace

TEST_CASE("sampling: surface nets from whet sample keeps the marching-cubes patches") {
  SnScratch s;
  const std::string model = std::string(WHET_SOURCE_DIR) + "/models/mm_sandwich.json";
  const fs::path mc = s.dir / "mc.obj", sn = s.dir / "sn.obj";
  REQUIRE(test::run_whet("sample " + model + " --res 20 -q -o " + mc.string(), s.dir / "log") == 0);
  REQUIRE(test::run_whet("sample " + model + " --res 20 -q --method surface-nets -o " + sn.string(), s.dir / "log") ==
          0);
  const MeshSoup a = read_mesh(mc), b = read_mesh(sn);
  CHECK(patch_names(a) == patch_names(b));
  CHECK(material_closure(b).closed());
  CHECK(b.triangles.size() != a.triangles.size());  // a different extractor ran
  // A mesh input of one material: signed distance + surface nets, closed and outward.
  const std::string gt = std::string(WHET_SOURCE_DIR) + "/models/gt/rotated_cube.obj";
  const fs::path cube = s.dir / "cube.ply";
  REQUIRE(test::run_whet("sample " + gt + " --res 16 -q --method surface-nets -o " + cube.string(), s.dir / "log") == 0);
  const MeshSoup c = read_mesh(cube), g = read_mesh(gt);
  CHECK(signed_volume(c) == doctest::Approx(signed_volume(g)).epsilon(0.05));
  CHECK(test::run_whet("sample " + model + " --method dual -o " + (s.dir / "x.obj").string(), s.dir / "log") == 2);
  CHECK(test::slurp(s.dir / "log").find("--method") != std::string::npos);
}

TEST_CASE("sampling: surface nets from whet isosurface, iso-value and material bands") {
  SnScratch s;
  write_volume(s.dir / "d.vtk", ball_density());
  const fs::path out = s.dir / "ball.ply";
  REQUIRE(test::run_whet("isosurface " + (s.dir / "d.vtk").string() + " --iso 0.5 --method surface-nets -o " +
                             out.string(),
                         s.dir / "log") == 0);
  CHECK(test::slurp(s.dir / "log").find("surface nets") != std::string::npos);
  const double exact = 4.0 / 3.0 * 3.14159265358979 * 0.6 * 0.6 * 0.6;
  CHECK(signed_volume(read_mesh(out)) == doctest::Approx(exact).epsilon(0.06));
  const fs::path bands = s.dir / "bands.obj";
  REQUIRE(test::run_whet("isosurface " + (s.dir / "d.vtk").string() +
                             " --material 0.5:inf:steel --method surface-nets -o " + bands.string(),
                         s.dir / "log") == 0);
  const MeshSoup m = read_mesh(bands);
  CHECK(patch_names(m) == std::set<std::string>{"outside|steel"});
}

TEST_CASE("sampling: surface nets in a batch job's sample step") {
  SnScratch s;
  const std::string gt = std::string(WHET_SOURCE_DIR) + "/models/gt/rotated_cube.obj";
  nlohmann::json batch = {
      {"version", 1},
      {"jobs",
       {{{"name", "sn"},
         {"input", gt},
         {"steps", {"sample"}},
         {"options", {{"sample", {{"cells", 14}, {"method", "surface-nets"}}}}},
         {"outputs", {{"mesh", (s.dir / "sn.obj").string()}, {"report", (s.dir / "sn.json").string()}}}}}}};
  std::ofstream(s.dir / "jobs.json") << batch.dump(2);
  REQUIRE(test::run_whet("batch " + (s.dir / "jobs.json").string(), s.dir / "log") == 0);
  const std::string report = test::slurp(s.dir / "sn.json");
  CHECK(report.find("surface-nets") != std::string::npos);
  CHECK(report.find("doubled_links") != std::string::npos);
  CHECK(!read_mesh(s.dir / "sn.obj").triangles.empty());
  // An unknown method is rejected by validation, naming the field.
  batch["jobs"][0]["options"]["sample"]["method"] = "dual";
  std::ofstream(s.dir / "bad.json") << batch.dump(2);
  CHECK(test::run_whet("batch " + (s.dir / "bad.json").string(), s.dir / "log") != 0);
  CHECK(test::slurp(s.dir / "log").find("/jobs/0/options/sample/method") != std::string::npos);
}

TEST_CASE("sampling: whet sample of a labelled multi-material mesh keeps its interfaces' names and orientation") {
  // default.obj lists outside|steel first, so the order of first use would be steel, aluminium,
  // bar and the bar's interfaces would come out as steel|bar (every triangle facing the other
  // way); material_priority puts bar first, as the file's bar|steel says.
  SnScratch s;
  const std::string gt = std::string(WHET_SOURCE_DIR) + "/models/gt/default.obj";
  const fs::path out = s.dir / "default_mc.obj";
  REQUIRE(test::run_whet("sample " + gt + " --res 24 -q -o " + out.string(), s.dir / "log") == 0);
  const MeshSoup in = read_mesh(gt), res = read_mesh(out);
  for (const std::string& name : patch_names(res)) {
    CAPTURE(name);
    CHECK(patch_names(in).count(name) == 1);
  }
  CHECK(patch_names(res).count("bar|steel") == 1);
  CHECK(material_closure(res).closed());
}
