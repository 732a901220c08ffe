// Round trips of every mesh format: positions (bit-exact; text is written with the
// shortest representation that reads back exactly), triangles, patches and materials
// where the format carries them.
#include <doctest/doctest.h>

#include <filesystem>
#include <random>
#include <unistd.h>

#include "io/mesh_io.h"
#include "io/model_io.h"
#include "io/weld.h"
#include "kernel/errors.h"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() / ("whet_io_rt_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A two-patch soup (an open box of 10 triangles split in two labels with materials) whose
// coordinates are awkward doubles, or floats when `float_exact`.
whet::MeshSoup test_soup(bool float_exact, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  whet::MeshSoup s;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) {
        whet::Vec3 p(x * 0.1 + jitter(rng), y * (1.0 / 3.0) + jitter(rng), z * 1e-7 + jitter(rng) * 1e5);
        if (float_exact)
          for (int c = 0; c < 3; ++c) p[c] = static_cast<double>(static_cast<float>(p[c]));
        s.positions.push_back(p);
      }
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        const int a = z * 9 + y * 3 + x;
        s.triangles.push_back({a, a + 1, a + 4});
        s.triangles.push_back({a, a + 4, a + 3});
        s.triangle_patch.push_back(z);
        s.triangle_patch.push_back(z);
      }
  s.patches.push_back({"bottom", "outside", "steel"});
  s.patches.push_back({"top", "steel", "copper"});
  return s;
}

void check_same_positions(const whet::MeshSoup& a, const whet::MeshSoup& b) {
  REQUIRE(a.positions.size() == b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    for (int c = 0; c < 3; ++c) CHECK(a.positions[i][c] == b.positions[i][c]);  // bit-exact
}

void check_same_triangles(const whet::MeshSoup& a, const whet::MeshSoup& b) {
  REQUIRE(a.triangles.size() == b.triangles.size());
  for (std::size_t i = 0; i < a.triangles.size(); ++i) CHECK(a.triangles[i] == b.triangles[i]);
}

void check_same_labels(const whet::MeshSoup& a, const whet::MeshSoup& b) {
  REQUIRE(b.labelled());
  CHECK(a.triangle_patch == b.triangle_patch);
  REQUIRE(a.patches.size() == b.patches.size());
  for (std::size_t i = 0; i < a.patches.size(); ++i) CHECK(a.patches[i] == b.patches[i]);
}

// Same triangles corner by corner, comparing coordinates bit-exactly (for formats that
// renumber points, like STL).
void check_same_geometry(const whet::MeshSoup& a, const whet::MeshSoup& b) {
  REQUIRE(a.triangles.size() == b.triangles.size());
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        CHECK(a.positions[static_cast<std::size_t>(a.triangles[i][k])][c] ==
              b.positions[static_cast<std::size_t>(b.triangles[i][k])][c]);
}

// A soup with per-triangle corners (STL) welded exactly back to shared points.
whet::MeshSoup welded(whet::MeshSoup s) {
  whet::weld(s);
  return s;
}

}  // namespace

TEST_CASE("io: OBJ round trip keeps positions, triangles, groups and materials") {
  const auto dir = temp_dir("obj");
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto soup = test_soup(false, seed);
    const auto path = dir / "m.obj";
    const auto warnings = whet::write_mesh(path, soup);
    CHECK(warnings.empty());
    CHECK(fs::exists(dir / "m.mtl"));
    whet::ReadInfo info;
    const auto back = whet::read_mesh(path, &info);
    check_same_positions(soup, back);
    check_same_triangles(soup, back);
    check_same_labels(soup, back);
    CHECK(info.material_colors.count("steel") == 1);
    CHECK(info.material_colors.count("copper") == 1);
  }
  fs::remove_all(dir);
}

TEST_CASE("io: PLY round trip, ASCII and binary little/big endian, with extras") {
  const auto dir = temp_dir("ply");
  const auto soup = test_soup(false, 7);
  whet::PlyExtras extras;
  std::vector<int> sharp(soup.positions.size()), region(soup.triangles.size());
  for (std::size_t i = 0; i < sharp.size(); ++i) sharp[i] = static_cast<int>(i % 2);
  for (std::size_t i = 0; i < region.size(); ++i) region[i] = static_cast<int>(i) - 3;
  extras.vertex_int.push_back({"sharp", sharp});
  extras.face_int.push_back({"sharp_region", region});
  for (std::size_t i = 0; i < soup.positions.size(); ++i)
    extras.vertex_rgb.push_back({static_cast<std::uint8_t>(i), 200, 255});
  for (std::size_t i = 0; i < soup.triangles.size(); ++i) extras.face_rgb.push_back({1, static_cast<std::uint8_t>(i), 3});
  for (auto enc : {whet::Encoding::Ascii, whet::Encoding::BinaryLittleEndian, whet::Encoding::BinaryBigEndian}) {
    CAPTURE(static_cast<int>(enc));
    whet::MeshWriteOptions opt;
    opt.encoding = enc;
    opt.ply_extras = extras;
    const auto path = dir / "m.ply";
    CHECK(whet::write_mesh(path, soup, opt).empty());
    whet::ReadInfo info;
    const auto back = whet::read_mesh(path, &info);
    check_same_positions(soup, back);
    check_same_triangles(soup, back);
    check_same_labels(soup, back);
    CHECK(info.encoding == (enc == whet::Encoding::Ascii               ? "ascii"
                            : enc == whet::Encoding::BinaryBigEndian ? "binary_big_endian"
                                                                     : "binary_little_endian"));
    REQUIRE(info.ply_extras.vertex_int.size() == 1);
    CHECK(info.ply_extras.vertex_int[0].first == "sharp");
    CHECK(info.ply_extras.vertex_int[0].second == sharp);
    REQUIRE(info.ply_extras.face_int.size() == 1);
    CHECK(info.ply_extras.face_int[0].second == region);
    CHECK(info.ply_extras.vertex_rgb == extras.vertex_rgb);
    CHECK(info.ply_extras.face_rgb == extras.face_rgb);
  }
  // Misaligned extras are refused, and nothing is written.
  whet::MeshWriteOptions bad;
  bad.ply_extras.vertex_int.push_back({"sharp", {1, 2}});
  CHECK_THROWS_AS(whet::write_mesh(dir / "bad.ply", soup, bad), whet::InvalidInput);
  CHECK(!fs::exists(dir / "bad.ply"));
  fs::remove_all(dir);
}

TEST_CASE("io: OFF round trip keeps positions and triangles, warns about patches") {
  const auto dir = temp_dir("off");
  const auto soup = test_soup(false, 11);
  const auto warnings = whet::write_mesh(dir / "m.off", soup);
  CHECK(!warnings.empty());
  const auto back = whet::read_mesh(dir / "m.off");
  check_same_positions(soup, back);
  check_same_triangles(soup, back);
  CHECK(!back.labelled());
  fs::remove_all(dir);
}

TEST_CASE("io: STL round trips: ASCII keeps patch names and exact doubles, binary floats") {
  const auto dir = temp_dir("stl");
  {
    const auto soup = test_soup(false, 5);
    whet::MeshWriteOptions opt;
    opt.encoding = whet::Encoding::Ascii;
    const auto warnings = whet::write_mesh(dir / "a.stl", soup, opt);
    CHECK(warnings.size() == 1);  // materials cannot be carried
    const auto back = welded(whet::read_mesh(dir / "a.stl"));
    check_same_geometry(soup, back);
    CHECK(back.positions.size() == soup.positions.size());  // welding restores the sharing
    REQUIRE(back.patches.size() == 2);
    CHECK(back.patches[0].name == "bottom");
    CHECK(back.patches[1].name == "top");
    CHECK(back.triangle_patch == soup.triangle_patch);
  }
  {
    const auto soup = test_soup(true, 6);
    const auto warnings = whet::write_mesh(dir / "b.stl", soup);
    CHECK(!warnings.empty());  // patches and materials lost
    for (const auto& w : warnings) CHECK(w.find("rounded") == std::string::npos);  // float-exact input
    whet::ReadInfo info;
    const auto raw = whet::read_mesh(dir / "b.stl", &info);
    CHECK(info.encoding == "binary_little_endian");
    CHECK(raw.positions.size() == 3 * soup.triangles.size());
    const auto back = welded(raw);
    check_same_geometry(soup, back);
    CHECK(back.positions.size() == soup.positions.size());
    CHECK(!back.labelled());
  }
  {
    // Doubles that floats cannot hold are reported.
    const auto soup = test_soup(false, 6);
    const auto warnings = whet::write_mesh(dir / "c.stl", soup);
    bool rounded = false;
    for (const auto& w : warnings) rounded = rounded || w.find("rounded") != std::string::npos;
    CHECK(rounded);
  }
  fs::remove_all(dir);
}

TEST_CASE("io: model round trip through every format keeps the complex") {
  const auto dir = temp_dir("model");
  const auto soup = test_soup(true, 9);
  const auto complex = whet::PatchComplex::from_soup(soup);
  complex.validate();
  for (const char* name : {"m.obj", "m.ply", "m.off", "m.stl"}) {
    CAPTURE(name);
    whet::SaveOptions opt;
    if (std::string(name) == "m.stl") opt.write.encoding = whet::Encoding::Ascii;
    whet::save_model(dir / name, complex, opt);
    const auto model = whet::load_model(dir / name);
    model.complex.validate();
    CHECK(model.complex.num_faces() == complex.num_faces());
    CHECK(model.complex.num_points() == complex.num_points());
    const bool carries_patches = std::string(name) != "m.off";
    if (carries_patches) {
      REQUIRE(model.complex.num_patches() == 2);
      CHECK(model.complex.patch(0).name == "bottom");
      CHECK(model.complex.patch(1).name == "top");
    }
    const bool carries_materials = std::string(name) == "m.obj" || std::string(name) == "m.ply";
    if (carries_materials) {
      CHECK(model.complex.patch(1).front_material == "steel");
      CHECK(model.complex.patch(1).back_material == "copper");
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("io: unknown extensions are refused by reader and writer") {
  const auto dir = temp_dir("ext");
  CHECK_THROWS_AS(whet::read_mesh(dir / "x.xyz"), whet::IoError);
  CHECK_THROWS_AS(whet::write_mesh(dir / "x.vtk", test_soup(false, 1)), whet::IoError);
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}
