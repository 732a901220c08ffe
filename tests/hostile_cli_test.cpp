// Hostile meshes through the command line (issue 11): whet recover prints the warnings of
// RecoverReport (and writes them to --report), whet compare measures the result, and a
// mesh that is not one (no faces) is a clear error with no output.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "io/mesh_io.h"
#include "tests/cli_test_support.h"
#include "tests/hostile_mesh_generators.h"

namespace fs = std::filesystem;
using whet::test::run_whet;
using whet::test::slurp;

TEST_CASE("hostile: whet recover warns about a single triangle and far-off tiny coordinates; compare measures them") {
  whet::test::Scratch scratch("whet_hostile_cli");
  const auto log = scratch.dir / "log.txt";
  struct Case {
    const char* name;
    whet::MeshSoup soup;
    const char* warning;
  };
  const Case cases[] = {
      {"one.ply", whet::hostile::single_triangle(), "whet: warning: only 1 triangles"},
      // STL stores every corner on its own: the loader welds exact coordinates, so the
      // soup is whole again and nothing is warned about
      {"soup.stl", whet::hostile::sampled_box(8), ""},
      {"far.ply", whet::hostile::sampled_box(10, 1e-6, whet::Vec3(1e6, 1e6, 1e6)), "coordinates are large"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.name);
    const auto in = scratch.dir / c.name, out = scratch.dir / (std::string("out_") + c.name + ".ply"),
               report = scratch.dir / (std::string(c.name) + ".json");
    whet::MeshWriteOptions w;
    w.encoding = whet::Encoding::BinaryLittleEndian;
    whet::write_mesh(in, c.soup, w);
    REQUIRE(run_whet("recover " + in.string() + " -o " + out.string() + " --report " + report.string(), log) == 0);
    const std::string text = slurp(log);
    if (*c.warning)
      CHECK(text.find(c.warning) != std::string::npos);
    else
      CHECK(text.find("warning") == std::string::npos);
    const auto j = nlohmann::json::parse(slurp(report));
    CHECK(j.at("warnings").is_array());
    // Counts of every step after the last VertexSharpen are in the report too.
    for (const char* step : {"edge_ring", "keel_collapse", "needle_collapse", "cleanup", "slivers", "recognition"}) {
      CAPTURE(step);
      CHECK(j.contains(step));
    }
    CHECK(j.at("needle_collapse").at("collapsed").is_number_unsigned());
    CHECK(j.at("cleanup").at("collapse").at("refused_intersection").is_number_unsigned());
    CHECK(j.at("cleanup").at("slicing").at("sliced").is_number_unsigned());
    CHECK(fs::exists(out));
    CHECK(run_whet("compare --samples 2000 " + out.string() + " " + in.string(), log) == 0);
  }
}

TEST_CASE("hostile: an empty mesh is a clear error through whet recover and whet compare, with no output") {
  whet::test::Scratch scratch("whet_hostile_empty");
  const auto in = scratch.dir / "empty.off", out = scratch.dir / "out.ply", log = scratch.dir / "log.txt";
  std::ofstream(in) << "OFF\n0 0 0\n";
  CHECK(run_whet("recover " + in.string() + " -o " + out.string(), log) == 1);
  CHECK(slurp(log).find("empty.off:2: the file declares no faces") != std::string::npos);
  CHECK(run_whet("compare " + in.string() + " " + in.string(), log) == 1);
  CHECK(slurp(log).find("declares no faces") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}
