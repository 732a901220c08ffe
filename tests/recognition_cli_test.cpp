// `whet detect`: the PLY with per-vertex `sharp` / per-face `sharp_region` properties
// and colours, the .xyz of sharp vertices, and clear failures without partial output.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "io/mesh_io.h"
#include "tests/cli_test_support.h"
#include "kernel/measures.h"
#include "recover/baselines.h"
#include "tests/recognition_sampled.h"

using namespace whet;
namespace fs = std::filesystem;

namespace {

using test::run_whet;
using test::slurp;
struct Scratch : test::Scratch {
  Scratch() : test::Scratch("whet_detect_cli") {}
};
int run(const std::string& args, const fs::path& log) { return run_whet(args, log); }

const std::vector<int>* find_prop(const std::vector<std::pair<std::string, std::vector<int>>>& props,
                                  const std::string& name) {
  for (const auto& [n, v] : props)
    if (n == name) return &v;
  return nullptr;
}

}  // namespace

TEST_CASE("recognition: whet detect writes sharp flags, colours and the sharp vertices") {
  Scratch s;
  const Vec3 lo(-1, -1, -1), hi(1, 1, 1);
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  const MeshSoup input =
      testmesh::sample_solid(transformed(make_box(lo, hi), t), Vec3::Constant(-1.8), Vec3::Constant(1.8), 24);
  const fs::path in = s.dir / "cube.ply", out = s.dir / "detected.ply", xyz = s.dir / "sharp.xyz";
  write_mesh(in, input);
  REQUIRE(run("detect " + in.string() + " -o " + out.string() + " --sharp-vertices " + xyz.string(),
              s.dir / "log") == 0);
  const std::string log = slurp(s.dir / "log");
  CHECK(log.find("sharp vertices") != std::string::npos);

  ReadInfo info;
  const MeshSoup m = read_mesh(out, &info);
  const PatchComplex c = PatchComplex::from_soup(m);
  const std::size_t nv = m.positions.size(), nf = m.triangles.size();
  CHECK(nf == input.triangles.size());
  const auto* sharp = find_prop(info.ply_extras.vertex_int, "sharp");
  const auto* region = find_prop(info.ply_extras.face_int, "sharp_region");
  REQUIRE(sharp != nullptr);
  REQUIRE(region != nullptr);
  REQUIRE(sharp->size() == nv);
  REQUIRE(region->size() == nf);
  REQUIRE(info.ply_extras.vertex_rgb.size() == nv);
  REQUIRE(info.ply_extras.face_rgb.size() == nf);
  std::size_t nsharp = 0, nregion = 0;
  std::vector<char> mask(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    CHECK(((*sharp)[v] == 0 || (*sharp)[v] == 1));
    mask[v] = static_cast<char>((*sharp)[v]);
    nsharp += static_cast<std::size_t>((*sharp)[v]);
    // Sharp and plain vertices have different colours.
    if (v > 0 && (*sharp)[v] != (*sharp)[v - 1]) CHECK(info.ply_extras.vertex_rgb[v] != info.ply_extras.vertex_rgb[v - 1]);
  }
  for (std::size_t f = 0; f < nf; ++f) {
    nregion += static_cast<std::size_t>((*region)[f]);
    if ((*region)[f]) {  // a sharp-region face has three sharp corners
      for (int k = 0; k < 3; ++k) CHECK((*sharp)[static_cast<std::size_t>(m.triangles[f][static_cast<std::size_t>(k)])] == 1);
    }
  }
  CHECK(nsharp > 0);
  CHECK(nregion > 0);
  CHECK(nsharp < nv / 2);
  // The flags are where the cube's edges are.
  const double e = mean_edge_length(c);
  const auto cp = coverage_purity(c, mask, testmesh::box_edges(lo, hi, t), 0.1 * e, 1.0 * e, 2.0 * e);
  CHECK(cp.coverage >= 0.97);
  CHECK(cp.purity >= 0.95);

  // One `x y z` line per sharp vertex, each one a sharp vertex of the PLY.
  std::istringstream lines(slurp(xyz));
  std::string line;
  std::size_t count = 0;
  while (std::getline(lines, line)) {
    std::istringstream ls(line);
    Vec3 p;
    REQUIRE(static_cast<bool>(ls >> p.x() >> p.y() >> p.z()));
    std::string rest;
    CHECK(!(ls >> rest));
    double best = 1e300;
    std::size_t arg = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      const double d = (m.positions[v] - p).squaredNorm();
      if (d < best) best = d, arg = v;
    }
    CHECK(best < 1e-20);
    CHECK((*sharp)[arg] == 1);
    ++count;
  }
  CHECK(count == nsharp);

  // Options are passed through: cos theta near -1 finds nothing.
  REQUIRE(run("detect " + in.string() + " --cos-theta -0.99 --passes 1 --sigma-c 1.2 --sigma-s 0.4 -o " +
                  (s.dir / "none.ply").string(),
              s.dir / "log2") == 0);
  ReadInfo info2;
  read_mesh(s.dir / "none.ply", &info2);
  const auto* sharp2 = find_prop(info2.ply_extras.vertex_int, "sharp");
  REQUIRE(sharp2 != nullptr);
  for (int v : *sharp2) CHECK(v == 0);

  // The feature-side test can be turned off (the paper's regions) or set.
  REQUIRE(run("detect " + in.string() + " --no-feature-sides --feature-side-cos 0.5 -o " + (s.dir / "paper.ply").string(),
              s.dir / "log3") == 0);
  CHECK(slurp(s.dir / "log3").find("sharp-region edges") != std::string::npos);
}

TEST_CASE("recognition: whet detect fails clearly on bad input and writes nothing") {
  Scratch s;
  const fs::path out = s.dir / "out.ply", xyz = s.dir / "out.xyz";
  // A missing input: exit 1, the message names the file.
  CHECK(run("detect " + (s.dir / "missing.obj").string() + " -o " + out.string() + " --sharp-vertices " +
                xyz.string(),
            s.dir / "log") == 1);
  CHECK(slurp(s.dir / "log").find("missing.obj") != std::string::npos);
  // A malformed mesh: exit 1, the message names the file and the line.
  {
    std::ofstream bad(s.dir / "bad.obj");
    bad << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n";
  }
  CHECK(run("detect " + (s.dir / "bad.obj").string() + " -o " + out.string(), s.dir / "log") == 1);
  const std::string log = slurp(s.dir / "log");
  CHECK(log.find("bad.obj") != std::string::npos);
  CHECK(log.find('4') != std::string::npos);
  // Not a PLY output: exit 1; an out-of-range option: CLI11 parse error, exit 2.
  CHECK(run("detect " + (s.dir / "bad.obj").string() + " -o " + (s.dir / "out.obj").string(), s.dir / "log") == 1);
  CHECK(slurp(s.dir / "log").find(".ply") != std::string::npos);
  CHECK(run("detect " + (s.dir / "bad.obj").string() + " --cos-theta 1.5 -o " + out.string(), s.dir / "log") == 2);
  CHECK(run("detect " + (s.dir / "bad.obj").string() + " --feature-side-cos 1 -o " + out.string(), s.dir / "log") == 2);
  CHECK(!fs::exists(out));
  CHECK(!fs::exists(xyz));
  CHECK(!fs::exists(s.dir / "out.obj"));
  // Nothing but the logs and the bad input is left in the folder (no temporaries).
  for (const auto& entry : fs::directory_iterator(s.dir)) {
    const std::string name = entry.path().filename().string();
    CHECK((name == "log" || name == "bad.obj"));
  }
}
