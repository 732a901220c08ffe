// Tests of `whet render` (apps/whet/cmd_render.cpp) and io/png_write.h: PNG bytes decode
// back to the pixels, files repeat byte for byte, bad options exit 2 (usage) or 1 (the
// job failed) with no output file left behind.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/png_write.h"
#include "kernel/errors.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace fs = std::filesystem;
using namespace whet;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("whet_render_cli_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A unit cube as OBJ (outward faces), scaled about its centre.
std::string cube_obj(double scale) {
  std::ostringstream o;
  for (int i = 0; i < 8; ++i) {
    auto c = [&](int bit) { return 0.5 + scale * (((i & bit) ? 1.0 : 0.0) - 0.5); };
    o << "v " << c(1) << ' ' << c(2) << ' ' << c(4) << '\n';
  }
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) o << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return o.str();
}

/// Runs whet with `args` (stderr captured into `err` when given); returns the exit code.
int run_whet(const std::string& args, std::string* err = nullptr, const fs::path& err_file = {}) {
  std::string cmd = std::string(WHET_BINARY_PATH) + " " + args;
  cmd += err_file.empty() ? " >/dev/null 2>&1" : " >/dev/null 2>'" + err_file.string() + "'";
  const int status = std::system(cmd.c_str());
  if (err && !err_file.empty()) *err = read_bytes(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Decoded {
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
};
Decoded decode(const std::string& png) {
  Decoded d;
  int n = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                              static_cast<int>(png.size()), &d.w, &d.h, &n, 3);
  if (data) {
    d.rgb.assign(data, data + 3 * static_cast<std::size_t>(d.w) * static_cast<std::size_t>(d.h));
    stbi_image_free(data);
  }
  return d;
}

}  // namespace

TEST_CASE("render: PNG encoding round-trips the pixels and repeats byte for byte") {
  RgbImage img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      img.set(x, y, {static_cast<std::uint8_t>(x * 30), static_cast<std::uint8_t>(y * 50), static_cast<std::uint8_t>(x * y)});
  const std::string a = encode_png(img), b = encode_png(img);
  CHECK(a == b);
  REQUIRE(a.size() > 8);
  CHECK(a.substr(1, 3) == "PNG");
  const Decoded d = decode(a);
  CHECK(d.w == 7);
  CHECK(d.h == 5);
  CHECK(d.rgb == img.pixels);
  RgbImage bad;
  CHECK_THROWS_AS(encode_png(bad), InvalidInput);
  TempDir dir;
  CHECK_THROWS_AS(write_png(dir.path / "no_such_folder" / "x.png", img), IoError);
  CHECK(dir.entries() == 0);
  write_png(dir.path / "x.png", img);
  CHECK(read_bytes(dir.path / "x.png") == a);
  CHECK(dir.entries() == 1);  // no temporary left
}

TEST_CASE("render: whet render writes the same PNG on repeated runs") {
  TempDir dir;
  write_text(dir.path / "cube.obj", cube_obj(1.0));
  write_text(dir.path / "big.obj", cube_obj(1.1));
  const std::string in = "'" + (dir.path / "cube.obj").string() + "'";
  const std::string out1 = (dir.path / "a.png").string(), out2 = (dir.path / "b.png").string();
  REQUIRE(run_whet("render " + in + " -o '" + out1 + "' --size 160x100") == 0);
  REQUIRE(run_whet("render " + in + " -o '" + out2 + "' --size 160x100 --threads 1") == 0);
  const std::string a = read_bytes(out1), b = read_bytes(out2);
  CHECK(a == b);
  const Decoded d = decode(a);
  CHECK(d.w == 160);
  CHECK(d.h == 100);
  // Error map, side by side, other options.
  const std::string big = "'" + (dir.path / "big.obj").string() + "'";
  const std::string out3 = (dir.path / "c.png").string();
  CHECK(run_whet("render " + in + " -o '" + out3 + "' --size 300x120 --color error --against " + big +
                 " --side-by-side " + big + " --view 30,20 --edges all --shading smooth --supersample 3") == 0);
  CHECK(decode(read_bytes(out3)).w == 300);
  CHECK(dir.entries() == 5);  // two inputs, three pictures, no temporaries
}

TEST_CASE("render: --color regions shows the sharp regions of a whet detect PLY") {
  TempDir dir;
  write_text(dir.path / "cube.obj", cube_obj(1.0));
  const std::string in = "'" + (dir.path / "cube.obj").string() + "'";
  const std::string ply = "'" + (dir.path / "regions.ply").string() + "'";
  REQUIRE(run_whet("detect " + in + " -o " + ply) == 0);
  const fs::path out = dir.path / "regions.png";
  REQUIRE(run_whet("render " + ply + " -o '" + out.string() + "' --size 120x90 --color regions --side-by-side " +
                   ply) == 0);
  const Decoded d = decode(read_bytes(out));
  CHECK(d.w == 120);
  CHECK(d.h == 90);
  // Anything but a PLY with a per-face `sharp_region` property is refused, naming the file.
  std::string err;
  CHECK(run_whet("render " + in + " -o '" + (dir.path / "x.png").string() + "' --color regions", &err,
                 dir.path / "err.txt") == 1);
  CHECK(err.find("cube.obj") != std::string::npos);
  CHECK(err.find("sharp_region") != std::string::npos);
  CHECK(!fs::exists(dir.path / "x.png"));
}

TEST_CASE("render: bad options exit 2, failed jobs exit 1, and no output is left") {
  TempDir dir;
  write_text(dir.path / "cube.obj", cube_obj(1.0));
  write_text(dir.path / "broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  const std::string in = "'" + (dir.path / "cube.obj").string() + "'";
  const std::string out = "'" + (dir.path / "out.png").string() + "'";
  const fs::path err_file = dir.path / "err.txt";
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"render " + in + " -o " + out + " --size 0x10", 2, "0x10"},
      {"render " + in + " -o " + out + " --size 100", 2, "WxH"},
      {"render " + in + " -o " + out + " --size 9000x10", 2, "8192"},
      {"render " + in + " -o " + out + " --view nonsense", 2, "nonsense"},
      {"render " + in + " -o " + out + " --view 10,95", 2, "[-90, 90]"},
      {"render " + in + " -o " + out + " --color error", 2, "--against"},
      {"render " + in + " -o " + out + " --color rainbow", 2, "rainbow"},
      {"render " + in + " -o " + out + " --against " + in, 2, "--color error"},
      {"render " + in + " -o " + out + " --supersample 9", 2, "9"},
      {"render " + in + " -o '" + (dir.path / "out.jpg").string() + "'", 2, ".png"},
      {"render " + in, 2, "-o"},
      {"render '" + (dir.path / "missing.obj").string() + "' -o " + out, 1, "missing.obj"},
      {"render '" + (dir.path / "broken.obj").string() + "' -o " + out, 1, "broken.obj"},
      {"render " + in + " -o " + out + " --color error --against '" + (dir.path / "nope.stl").string() + "'", 1,
       "nope.stl"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    std::string err;
    CHECK(run_whet(c.args, &err, err_file) == c.code);
    CHECK(err.find(c.message) != std::string::npos);
    CHECK(!fs::exists(dir.path / "out.png"));
    CHECK(!fs::exists(dir.path / "out.jpg"));
    fs::remove(err_file);
    CHECK(dir.entries() == 2);  // only the inputs: no temporaries either
  }
}
