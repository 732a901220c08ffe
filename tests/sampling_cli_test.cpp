// `whet isosurface`: a density volume to a closed mesh (inside above / below), material
// bands to a multi-material surface, and clear failures without partial output.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

#include "io/mesh_io.h"
#include "tests/cli_test_support.h"
#include "io/volume_io.h"
#include "kernel/grid.h"
#include "kernel/measures.h"

using namespace whet;
namespace fs = std::filesystem;

namespace {

using test::run_whet;
using test::slurp;
struct Scratch : test::Scratch {
  Scratch() : test::Scratch("whet_iso_cli") {}
};
int run(const std::string& args, const fs::path& log) { return run_whet(args, log); }

// A density-like field: 1 inside a ball of radius 0.6 (2 inside radius 0.3), falling
// off linearly over a cell or two.
ScalarGrid density(bool two_phases) {
  ScalarGrid g;
  g.spec = grid_for_bounds(Vec3::Constant(-1), Vec3::Constant(1), 20);
  g.values.resize(g.spec.num_nodes());
  for (int k = 0; k < g.spec.dims[2]; ++k)
    for (int j = 0; j < g.spec.dims[1]; ++j)
      for (int i = 0; i < g.spec.dims[0]; ++i) {
        const double r = g.spec.node(i, j, k).norm();
        double v = std::clamp(0.5 - (r - 0.6) / 0.2, 0.0, 1.0);
        if (two_phases) v += std::clamp(0.5 - (r - 0.3) / 0.2, 0.0, 1.0);
        g.at(i, j, k) = v;
      }
  return g;
}

}  // namespace

TEST_CASE("sampling: whet isosurface turns a density volume into a closed mesh") {
  Scratch s;
  const ScalarGrid g = density(false);
  write_volume(s.dir / "density.vtk", g);
  const fs::path out = s.dir / "part.ply";
  REQUIRE(run("isosurface " + (s.dir / "density.vtk").string() + " --iso 0.5 -o " + out.string(), s.dir / "log") == 0);
  const MeshSoup m = read_mesh(out);
  REQUIRE(!m.triangles.empty());
  const double v = signed_volume(m), exact = 4.0 / 3.0 * 3.14159265358979 * 0.6 * 0.6 * 0.6;
  CHECK(v == doctest::Approx(exact).epsilon(0.05));  // material above 0.5, outward normals
  // The same field read as a distance (inside below 0.5) is the complement: closed
  // at the border, so the enclosed volume is the box minus the ball.
  const fs::path out2 = s.dir / "complement.ply";
  REQUIRE(run("isosurface " + (s.dir / "density.vtk").string() + " --iso 0.5 --inside below -o " + out2.string(),
              s.dir / "log") == 0);
  const Vec3 size = g.spec.max_corner() - g.spec.origin;
  CHECK(signed_volume(read_mesh(out2)) == doctest::Approx(size.prod() - exact).epsilon(0.01));
  // Rounded variant keeps the triangle count.
  const fs::path out3 = s.dir / "rounded.ply";
  REQUIRE(run("isosurface " + (s.dir / "density.vtk").string() + " --iso 0.5 --rounded -o " + out3.string(),
              s.dir / "log") == 0);
  CHECK(read_mesh(out3).triangles.size() == m.triangles.size());
}

TEST_CASE("sampling: whet isosurface extracts material bands as patches") {
  Scratch s;
  write_volume(s.dir / "phases.npy", density(true));
  const fs::path out = s.dir / "phases.obj";
  REQUIRE(run("isosurface " + (s.dir / "phases.npy").string() +
                  " --material 0.5:1.5:steel --material 1.5:inf:copper -o " + out.string(),
              s.dir / "log") == 0);
  const MeshSoup m = read_mesh(out);
  REQUIRE(m.labelled());
  std::set<std::int32_t> used(m.triangle_patch.begin(), m.triangle_patch.end());
  CHECK(used.size() == 2);  // outside|steel and steel|copper
}

TEST_CASE("sampling: whet isosurface fails clearly and writes nothing on bad input") {
  Scratch s;
  const fs::path out = s.dir / "never.stl";
  const fs::path bad = fs::path(WHET_SOURCE_DIR) / "tests/data/volumes/bad/vtk_nan.vtk";
  CHECK(run("isosurface " + bad.string() + " --iso 0.5 -o " + out.string(), s.dir / "log") == 1);
  CHECK(slurp(s.dir / "log").find("vtk_nan.vtk:11") != std::string::npos);
  CHECK(!fs::exists(out));
  write_volume(s.dir / "d.vtk", density(false));
  CHECK(run("isosurface " + (s.dir / "d.vtk").string() + " -o " + out.string(), s.dir / "log") == 1);
  CHECK(run("isosurface " + (s.dir / "d.vtk").string() + " --iso 5 -o " + out.string(), s.dir / "log") == 1);
  CHECK(slurp(s.dir / "log").find("empty") != std::string::npos);
  CHECK(run("isosurface " + (s.dir / "d.vtk").string() + " --material 1:0:x -o " + out.string(), s.dir / "log") == 1);
  CHECK(run("isosurface " + (s.dir / "d.vtk").string() + " --iso 0.5 --inside sideways -o " + out.string(),
            s.dir / "log") == 2);
  CHECK(!fs::exists(out));
}
