// Replays the fuzz seed corpora (tests/fuzz/corpus/<target>/) and every input a fuzz run
// found (tests/fuzz/regressions/<target>/, see docs/hardening.md) through the bodies of the
// libFuzzer targets, in the ordinary doctest suite: a crash, sanitizer report, unexpected
// exception or finding fails here without clang or libFuzzer.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

// The target bodies are compiled into this test (they are not part of any library).
#include "tests/fuzz/fuzz_support.cpp"
#include "tests/fuzz/fuzz_targets.cpp"

namespace {

namespace fs = std::filesystem;

using Runner = int (*)(const std::uint8_t*, std::size_t);

struct FuzzFinding : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void replay(const char* target, Runner run) {
  whet::fuzz::finding_hook = [](const char* what) { throw FuzzFinding(what); };
  std::size_t files = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(WHET_SOURCE_DIR) / "tests/fuzz" / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      std::ifstream in(e.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      CAPTURE(e.path().string());
      CHECK_NOTHROW(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      ++files;
    }
  }
  whet::fuzz::finding_hook = nullptr;
  CHECK(files > 0);
}

}  // namespace

TEST_CASE("fuzz: OBJ corpus and findings replay cleanly") { replay("fuzz_obj", whet::fuzz::run_obj); }
TEST_CASE("fuzz: OFF corpus and findings replay cleanly") { replay("fuzz_off", whet::fuzz::run_off); }
TEST_CASE("fuzz: PLY corpus and findings replay cleanly") { replay("fuzz_ply", whet::fuzz::run_ply); }
TEST_CASE("fuzz: STL corpus and findings replay cleanly") { replay("fuzz_stl", whet::fuzz::run_stl); }
TEST_CASE("fuzz: scene corpus and findings replay cleanly") { replay("fuzz_scene", whet::fuzz::run_scene); }
TEST_CASE("fuzz: batch corpus and findings replay cleanly") { replay("fuzz_batch", whet::fuzz::run_batch); }
TEST_CASE("fuzz: volume corpus and findings replay cleanly") { replay("fuzz_volume", whet::fuzz::run_volume); }
TEST_CASE("fuzz: recover corpus and findings replay cleanly") { replay("fuzz_recover", whet::fuzz::run_recover); }

// ---- findings turned into explicit tests ----

#include "io/mesh_io.h"
#include "tests/cli_test_support.h"

TEST_CASE("fuzz: an ASCII PLY uchar colour of 256 is an error naming the line (was UB: 256 -> uint8)") {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0 255 0 0\n1 0 0 256 0 0\n0 1 0 0 0 0\n3 0 1 2\n";
  CHECK_THROWS_WITH_AS(whet::parse_ply(ply, "c.ply"), doctest::Contains("c.ply:14: expected"), whet::IoError);
  CHECK_THROWS_WITH_AS(whet::parse_ply(ply, "c.ply"), doctest::Contains("in [0, 255]"), whet::IoError);
}

TEST_CASE("fuzz: ASCII PLY integers outside their declared type are errors, inside they are read") {
  auto ply = [](const std::string& type, const std::string& value) {
    return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "property " + type + " flag\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0 " + value + "\n1 0 0 0\n0 1 0 0\n3 0 1 2\n";
  };
  CHECK_NOTHROW(whet::parse_ply(ply("char", "-128"), "a.ply"));
  CHECK_THROWS_AS(whet::parse_ply(ply("char", "-129"), "a.ply"), whet::IoError);
  CHECK_NOTHROW(whet::parse_ply(ply("ushort", "65535"), "a.ply"));
  CHECK_THROWS_AS(whet::parse_ply(ply("ushort", "65536"), "a.ply"), whet::IoError);
  CHECK_THROWS_AS(whet::parse_ply(ply("uint", "-1"), "a.ply"), whet::IoError);
  CHECK_NOTHROW(whet::parse_ply(ply("int", "-2147483648"), "a.ply"));
}

#include "io/batch_format.h"
#include "io/volume_io.h"
#include "io/weld.h"

TEST_CASE("fuzz: welding points that span more than DBL_MAX (was 0 * inf = NaN -> int64, UB)") {
  whet::MeshSoup s;
  s.positions = {{-1.5e308, 0, 0}, {1.5e308, 0, 0}, {0, 1, 0}, {1.5e308, 0, 0}};
  s.triangles = {{0, 1, 2}, {3, 2, 0}};
  whet::MeshSoup exact = s;
  const whet::WeldReport r = whet::weld(exact);  // default: exact coordinates
  CHECK(r.output_points == 3);
  CHECK(r.tolerance_abs == 0.0);
  whet::MeshSoup rel = s;
  CHECK_THROWS_WITH_AS(whet::weld(rel, whet::WeldOptions{1e-6}), doctest::Contains("diagonal overflows"),
                       whet::InvalidInput);
}

TEST_CASE("fuzz: a JSON number that overflows (2e4444) is an IoError in volume sidecars and batch files") {
  whet::test::Scratch scratch("whet_fuzz_json_overflow");
  std::ofstream(scratch.dir / "v.json") << R"({"dims": [2, 2, 2], "spacing": 2e4444, "type": "uint8"})";
  std::ofstream(scratch.dir / "v.raw") << std::string(8, '\1');
  CHECK_THROWS_WITH_AS(whet::read_volume(scratch.dir / "v.json"), doctest::Contains("invalid JSON"), whet::IoError);
  std::ofstream(scratch.dir / "b.json") << R"({"version": 2e4444, "jobs": []})";
  CHECK_THROWS_WITH_AS(whet::load_batch(scratch.dir / "b.json"), doctest::Contains("invalid JSON"), whet::IoError);
}

TEST_CASE("fuzz: a grid whose nodes coincide in double precision is an error (origin 2.78e37, spacing 0.5)") {
  // Found by fuzz_volume: every node of the grid had the same coordinate, and marching
  // cubes made non-manifold output from it.
  whet::test::Scratch scratch("whet_fuzz_grid_precision");
  std::ofstream(scratch.dir / "g.vtk") << "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n"
                                          "DIMENSIONS 2 2 2\nORIGIN 1 2 2.78e37\nSPACING 0.5 0.5 0.5\n"
                                          "POINT_DATA 8\nSCALARS v double 1\nLOOKUP_TABLE default\n"
                                          "-1 1 1 1 1 1 1 1\n";
  CHECK_THROWS_WITH_AS(whet::read_volume(scratch.dir / "g.vtk"), doctest::Contains("too small for coordinates"),
                       whet::IoError);
  whet::GridSpec ok;
  ok.origin = whet::Vec3(1e6, 0, 0);
  ok.spacing = 1e-4;
  ok.dims = {2, 2, 2};
  CHECK_NOTHROW(whet::check_grid_spec(ok, "grid"));
}
