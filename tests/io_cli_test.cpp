// `whet info` and `whet convert` run as subprocesses: the malformed corpus of
// tests/data/bad/ (EXPECTED.txt) gives the expected error and leaves no output file; the
// hand-written non-manifold soup is described; conversions keep patches; inputs are
// never overwritten implicitly; usage errors exit 2.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/model_io.h"
#include "kernel/errors.h"

namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(WHET_SOURCE_DIR) / "tests" / "data";

struct Run {
  int code = -1;
  std::string out, err;
};

std::string quote(const fs::path& p) {
  std::string s = "'";
  for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Run run_whet(const std::string& args, const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = quote(WHET_BINARY_PATH) + " " + args + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

fs::path temp_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() / ("whet_io_cli_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Expected {
  std::string file, location, substring;
};

std::vector<Expected> expected_table() {
  std::vector<Expected> rows;
  std::ifstream in(kData / "bad" / "EXPECTED.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find(" | "), b = line.find(" | ", a + 3);
    REQUIRE(a != std::string::npos);
    REQUIRE(b != std::string::npos);
    rows.push_back({line.substr(0, a), line.substr(a + 3, b - a - 3), line.substr(b + 3)});
  }
  return rows;
}

}  // namespace

TEST_CASE("io: every malformed file gives its expected error (library)") {
  const auto rows = expected_table();
  CHECK(rows.size() >= 25);
  for (const auto& row : rows) {
    CAPTURE(row.file);
    const fs::path path = kData / "bad" / row.file;
    REQUIRE(fs::exists(path));
    bool threw = false;
    try {
      whet::load_model(path);
    } catch (const whet::IoError& e) {
      threw = true;
      CAPTURE(std::string(e.what()));
      CHECK(std::string(e.what()).find(row.substring) != std::string::npos);
      CHECK(std::string(e.what()).find(row.file) != std::string::npos);  // names the file
      if (row.location.rfind("line ", 0) == 0) CHECK(e.line() == std::stoll(row.location.substr(5)));
      if (row.location.rfind("byte ", 0) == 0) CHECK(e.byte_offset() == std::stoll(row.location.substr(5)));
    }
    CHECK(threw);
  }
}

TEST_CASE("io: every malformed file fails `whet convert` with one line and no output") {
  const auto scratch = temp_dir("bad");
  const fs::path outdir = scratch / "out";
  fs::create_directories(outdir);
  for (const auto& row : expected_table()) {
    CAPTURE(row.file);
    for (const char* ext : {"ply", "obj"}) {
      const fs::path out = outdir / (std::string("result.") + ext);
      const Run r = run_whet("convert " + quote(kData / "bad" / row.file) + " -o " + quote(out), scratch);
      CAPTURE(r.err);
      CHECK(r.code == 1);
      CHECK(r.err.find(row.substring) != std::string::npos);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK(fs::is_empty(outdir));  // no output, no temporary left behind
    }
  }
  fs::remove_all(scratch);
}

TEST_CASE("io: whet info describes the hand-written non-manifold OBJ soup") {
  const auto scratch = temp_dir("nm");
  const Run r = run_whet("info " + quote(kData / "nonmanifold_soup.obj") + " --json", scratch);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["input"]["triangles"] == 5);
  CHECK(j["input"]["nonmanifold_edges"] == 1);     // the book's spine
  CHECK(j["input"]["nonmanifold_vertices"] >= 1);  // the bow-tie's apex
  CHECK(j["triangles"] == 5);
  CHECK(j["patches"].size() >= 3);  // a spine with three pages needs at least two patches, plus the bow-tie
  int faces = 0;
  for (const auto& p : j["patches"]) {
    faces += p["triangles"].get<int>();
    CHECK(p["closed"] == false);
    CHECK(p["genus"].is_null());
  }
  CHECK(faces == 5);
  CHECK(j["shells"].size() == 2);
  CHECK(j["common_vertices"].get<int>() >= 2);  // the spine's two ends
  const Run text = run_whet("info " + quote(kData / "nonmanifold_soup.obj"), scratch);
  CHECK(text.code == 0);
  CHECK(text.out.find("1 non-manifold edges") != std::string::npos);
  fs::remove_all(scratch);
}

TEST_CASE("io: whet convert keeps patches and materials, refuses implicit overwrites") {
  const auto scratch = temp_dir("conv");
  // OBJ -> PLY (binary) -> OBJ keeps both groups and the material.
  Run r = run_whet("convert " + quote(kData / "cube_groups.obj") + " -o " + quote(scratch / "c.ply"), scratch);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  r = run_whet("convert " + quote(scratch / "c.ply") + " -o " + quote(scratch / "c.obj"), scratch);
  REQUIRE(r.code == 0);
  r = run_whet("info " + quote(scratch / "c.obj") + " --json", scratch);
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["patches"].size() == 2);
  CHECK(j["patches"][0]["name"] == "sides");
  CHECK(j["patches"][1]["name"] == "lid");
  CHECK(j["patches"][1]["back"] == "steel");
  CHECK(j["material_volumes"]["steel"].get<double>() == doctest::Approx(1.0));
  // To OFF: says that patches are lost.
  r = run_whet("convert " + quote(scratch / "c.obj") + " -o " + quote(scratch / "c.off"), scratch);
  CHECK(r.code == 0);
  CHECK(r.err.find("warning: OFF cannot carry patches") != std::string::npos);
  // A scene to a mesh, welded.
  r = run_whet("convert " + quote(kData / "scene_two_materials" / "scene.json") + " -o " + quote(scratch / "s.ply") +
                   " --encoding ascii --weld 1e-9",
               scratch);
  CHECK(r.code == 0);
  CHECK(whet::load_model(scratch / "s.ply").complex.num_patches() == 3);
  // Converting c.obj onto itself would rewrite c.mtl, an input that was not named: refused.
  const std::string before = slurp(scratch / "c.mtl");
  r = run_whet("convert " + quote(scratch / "c.obj") + " -o " + quote(scratch / "c.obj"), scratch);
  CHECK(r.code == 1);
  CHECK(r.err.find("refusing to overwrite input") != std::string::npos);
  CHECK(slurp(scratch / "c.mtl") == before);
  // The named output may be the input itself (PLY has no sidecar).
  r = run_whet("convert " + quote(scratch / "c.ply") + " -o " + quote(scratch / "c.ply"), scratch);
  CHECK(r.code == 0);
  // An unknown output format fails before any work, with no file.
  r = run_whet("convert " + quote(scratch / "c.ply") + " -o " + quote(scratch / "c.vtk"), scratch);
  CHECK(r.code == 1);
  CHECK(!fs::exists(scratch / "c.vtk"));
  fs::remove_all(scratch);
}

TEST_CASE("io: whet usage errors exit 2, --help and --version exit 0") {
  const auto scratch = temp_dir("usage");
  CHECK(run_whet("convert " + quote(kData / "cube_groups.obj"), scratch).code == 2);  // no -o
  CHECK(run_whet("info", scratch).code == 2);
  CHECK(run_whet("info --no-such-flag x.obj", scratch).code == 2);
  CHECK(run_whet("convert a.obj -o b.ply --weld -1", scratch).code == 2);
  CHECK(run_whet("convert a.obj -o b.ply --encoding ebcdic", scratch).code == 2);
  CHECK(run_whet("info --help", scratch).code == 0);
  const Run v = run_whet("--version", scratch);
  CHECK(v.code == 0);
  CHECK(v.out.find("whet ") != std::string::npos);
  const Run missing = run_whet("info " + quote(scratch / "missing.obj"), scratch);
  CHECK(missing.code == 1);
  CHECK(missing.err.find("missing.obj") != std::string::npos);
  fs::remove_all(scratch);
}
