// Fuzz-style robustness: seeded random mutations of valid files fed to every reader
// (and the scene parser). A reader may only return a valid soup or throw IoError; any
// other exception, a crash or a hang fails the test. A few thousand cases, fast.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "io/mesh_io.h"
#include "io/scene.h"
#include "io/weld.h"
#include "kernel/errors.h"

namespace {

namespace fs = std::filesystem;

whet::MeshSoup seed_soup() {
  whet::MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1.25}};
  s.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  s.triangle_patch = {0, 0, 1, 1, 1, 1};
  s.patches = {{"base", "outside", "steel"}, {"roof", "outside", "steel"}};
  return s;
}

std::string mutate(std::string s, std::mt19937& rng) {
  static const char* const tokens[] = {"nan", "-1", "1e999", "999999999", "0", "-0", "inf", "x", "\n",
                                       " ", "/", "#", "4294967295", "-2147483648", "1.5", "solid", "f", "v",
                                       "end_header", "element face 99999999\n", "3", "\0"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    if (s.empty()) s = "x";
    const std::size_t at = rng() % s.size();
    switch (rng() % 7) {
      case 0: s[at] = static_cast<char>(rng() % 256); break;                       // flip a byte
      case 1: s.erase(at, 1 + rng() % 16); break;                                  // delete a run
      case 2: s.resize(at); break;                                                 // truncate
      case 3: s.insert(at, std::string(1 + rng() % 4, static_cast<char>(rng() % 256))); break;
      case 4: s.insert(at, tokens[rng() % std::size(tokens)]); break;              // a nasty token
      case 5: {                                                                    // duplicate a chunk
        const std::size_t len = std::min<std::size_t>(s.size() - at, 1 + rng() % 64);
        s.insert(at, s.substr(at, len));
        break;
      }
      case 6: {                                                                    // replace a digit run
        const std::size_t d = s.find_first_of("0123456789", at);
        if (d != std::string::npos) s.replace(d, 1, tokens[rng() % std::size(tokens)]);
        break;
      }
    }
  }
  return s;
}

// The soup a reader returns must be usable: finite points, indices and labels in range.
void check_valid(const whet::MeshSoup& s) {
  for (const auto& p : s.positions) REQUIRE(p.allFinite());
  for (const auto& t : s.triangles)
    for (auto v : t) REQUIRE((v >= 0 && static_cast<std::size_t>(v) < s.positions.size()));
  if (s.labelled()) {
    REQUIRE(s.triangle_patch.size() == s.triangles.size());
    for (auto l : s.triangle_patch) REQUIRE((l >= 0 && static_cast<std::size_t>(l) < s.patches.size()));
  }
}

struct Counts {
  int accepted = 0, rejected = 0;
};

void fuzz(const std::string& valid, const std::function<whet::MeshSoup(const std::string&)>& parse, int cases,
          unsigned seed, Counts& counts) {
  std::mt19937 rng(seed);
  check_valid(parse(valid));  // the seed itself is valid
  for (int i = 0; i < cases; ++i) {
    const std::string input = mutate(valid, rng);
    try {
      whet::MeshSoup s = parse(input);
      check_valid(s);
      whet::weld(s);
      ++counts.accepted;
    } catch (const whet::IoError&) {
      ++counts.rejected;
    }
  }
}

}  // namespace

TEST_CASE("io: fuzzed mesh files never crash a reader") {
  const fs::path dir = fs::temp_directory_path() / ("whet_io_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<std::string> w;
  const auto soup = seed_soup();
  const std::string obj = whet::format_obj(soup, "", w);
  const std::string off = whet::format_off(soup, w);
  const std::string ply_a = whet::format_ply(soup, whet::Encoding::Ascii, {}, w);
  const std::string ply_le = whet::format_ply(soup, whet::Encoding::BinaryLittleEndian, {}, w);
  const std::string ply_be = whet::format_ply(soup, whet::Encoding::BinaryBigEndian, {}, w);
  const std::string stl_a = whet::format_stl(soup, whet::Encoding::Ascii, w);
  const std::string stl_b = whet::format_stl(soup, whet::Encoding::BinaryLittleEndian, w);
  Counts counts;
  const int n = 500;
  fuzz(obj, [](const std::string& s) { return whet::parse_obj(s, "fuzz.obj", {}); }, n, 1, counts);
  fuzz(off, [](const std::string& s) { return whet::parse_off(s, "fuzz.off"); }, n, 2, counts);
  fuzz(ply_a, [](const std::string& s) { return whet::parse_ply(s, "fuzz.ply"); }, n, 3, counts);
  fuzz(ply_le, [](const std::string& s) { return whet::parse_ply(s, "fuzz.ply"); }, n, 4, counts);
  fuzz(ply_be, [](const std::string& s) { return whet::parse_ply(s, "fuzz.ply"); }, n, 5, counts);
  fuzz(stl_a, [](const std::string& s) { return whet::parse_stl(s, "fuzz.stl"); }, n, 6, counts);
  fuzz(stl_b, [](const std::string& s) { return whet::parse_stl(s, "fuzz.stl"); }, n, 7, counts);
  // OBJ through the file path too, so tinyobjloader also sees the mtllib branch.
  const std::string obj_mtl = "mtllib fuzz.mtl\n" + obj;
  {
    std::ofstream(dir / "fuzz.mtl") << "newmtl steel\nKd 0.1 0.2 0.3\n";
  }
  fuzz(obj_mtl, [&](const std::string& s) { return whet::parse_obj(s, "fuzz.obj", dir); }, n, 8, counts);
  MESSAGE("fuzz cases: " << counts.accepted + counts.rejected << " (" << counts.accepted << " accepted, "
                         << counts.rejected << " rejected with IoError)");
  CHECK(counts.accepted + counts.rejected == 8 * n);
  CHECK(counts.rejected > 0);
  CHECK(counts.accepted > 0);
  fs::remove_all(dir);
}

TEST_CASE("io: fuzzed scene files give IoError or a valid Scene") {
  const fs::path dir = fs::temp_directory_path();
  const std::string valid = R"({"version": 1, "units": "mm",
  "materials": [{"name": "a", "color": [0.5, 0.5, 0.5], "density": 2.5}, {"name": "b"}],
  "patches": [{"file": "x.obj", "front": "outside", "back": "a"},
              {"file": "y.obj", "groups": {"g": {"front": "b", "back": "a"}}}],
  "weld": {"tolerance_rel": 1e-6}, "ground_truth": {"mesh": "gt.obj", "implicit": {"t": 1}},
  "recover": {"k": 2}, "output": {"mesh": "o.ply", "report": "r.json"}, "user": {"u": 1}})";
  std::mt19937 rng(99);
  int ok = 0, rejected = 0;
  for (int i = 0; i < 500; ++i) {
    const std::string text = i == 0 ? valid : mutate(valid, rng);
    try {
      const whet::Scene s = whet::parse_scene_text(text, dir / "s.json");
      ++ok;
      for (const auto& p : s.patches) CHECK(!p.file.empty());
    } catch (const whet::IoError&) {
      ++rejected;
    }
  }
  CHECK(ok >= 1);
  CHECK(ok + rejected == 500);
}
