// Volume files: the good corpus reads with the right axis mapping, every file of the bad
// corpus gives an IoError naming it, and written volumes read back identically.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>
#include <string>
#include <vector>

#include "io/volume_io.h"
#include "kernel/errors.h"

using namespace whet;
namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(WHET_SOURCE_DIR) / "tests" / "data" / "volumes";

// The corpus field (see tests/data/volumes/make_corpus.py).
double corpus_value(int i, int j, int k) { return i + 10.0 * j + 100.0 * k; }

fs::path scratch_dir() {
  const fs::path d = fs::temp_directory_path() / ("whet_volume_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("sampling: volume readers read the good corpus with the documented axis order") {
  const std::vector<std::string> files = {"ascii_double.vtk", "binary_float.vtk", "binary_short.vtk",
                                          "cell_data.vtk",    "c_order_f32.npy",  "fortran_u8.npy",
                                          "big_f8.npy",       "raw_u16_big.json", "raw_u16_big.raw"};
  for (const auto& name : files) {
    INFO(name);
    const ScalarGrid g = read_volume(kCorpus / "good" / name);
    CHECK(g.spec.dims == std::array<int, 3>{4, 3, 2});
    REQUIRE(g.values.size() == 24);
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) CHECK(g.at(i, j, k) == corpus_value(i, j, k));
    const bool placed = name.find(".npy") == std::string::npos || name == "big_f8.npy";
    if (placed) {
      CHECK(g.spec.spacing == 0.5);
      // CELL_DATA values sit at the cell centres.
      const Vec3 origin = name == "cell_data.vtk" ? Vec3(1.25, 2.25, 3.25) : Vec3(1, 2, 3);
      CHECK((g.spec.origin - origin).norm() < 1e-12);
    } else {
      CHECK(g.spec.spacing == 1.0);
      CHECK(g.spec.origin == Vec3::Zero());
    }
  }
}

TEST_CASE("sampling: volume readers reject every file of the bad corpus with a clear error") {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus / "bad")) {
    const fs::path p = entry.path();
    INFO(p.filename().string());
    ++count;
    try {
      (void)read_volume(p);
      FAIL("accepted a bad file");
    } catch (const IoError& e) {
      // The error names a file of the corpus (the volume, its sidecar or its data file).
      const std::string stem = p.stem().string();
      CHECK(std::string(e.what()).find(stem.substr(0, stem.find('.'))) != std::string::npos);
      CHECK(!e.message().empty());
      // Text formats give a line, binary ones a byte offset, where the problem is local.
      if (stem == "vtk_too_few_values" || stem == "vtk_nan" || stem == "vtk_not_a_number" ||
          stem == "vtk_anisotropic" || stem == "vtk_unstructured")
        CHECK(e.line() > 0);
      if (stem == "vtk_binary_inf" || stem == "npy_nan" || stem == "npy_short_data" || stem == "vtk_binary_truncated")
        CHECK(e.byte_offset() >= 0);
    }
  }
  CHECK(count >= 25);
}

TEST_CASE("sampling: the bad corpus errors say what is wrong") {
  auto message = [](const std::string& name) {
    try {
      (void)read_volume(kCorpus / "bad" / name);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK(message("vtk_nan.vtk").find("not finite") != std::string::npos);
  CHECK(message("vtk_nan.vtk").find(":11:") != std::string::npos);  // line of the NaN
  CHECK(message("vtk_anisotropic.vtk").find("anisotropic") != std::string::npos);
  CHECK(message("vtk_too_few_values.vtk").find("21 of 24") != std::string::npos);
  CHECK(message("vtk_binary_truncated.vtk").find("20 of 24") != std::string::npos);
  CHECK(message("npy_complex.npy").find("<c16") != std::string::npos);
  CHECK(message("raw_missing_dims.json").find("'dims'") != std::string::npos);
  CHECK(message("raw_size_mismatch.raw").find("bytes") != std::string::npos);
  CHECK(message("unknown_extension.vol").find("extension") != std::string::npos);
}

TEST_CASE("sampling: written volumes read back identically in every format") {
  const fs::path dir = scratch_dir();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  ScalarGrid g;
  g.spec.dims = {5, 4, 3};
  g.spec.spacing = 0.125;
  g.spec.origin = Vec3(-1.5, 0.25, 7.0);
  g.values.resize(g.spec.num_nodes());
  for (double& v : g.values) v = u(rng);
  g.values[3] = 1e-300;
  for (const std::string name : {"a.vtk", "b.npy", "c.raw", "d.json"}) {
    INFO(name);
    write_volume(dir / name, g);
    const ScalarGrid r = read_volume(dir / name);
    CHECK(r.spec.dims == g.spec.dims);
    CHECK(r.spec.spacing == g.spec.spacing);
    CHECK(r.spec.origin == g.spec.origin);
    CHECK(r.values == g.values);  // bit-exact: float64 everywhere, shortest round-trip text
  }
  VolumeWriteOptions ascii;
  ascii.vtk_binary = false;
  write_volume(dir / "e.vtk", g, ascii);
  CHECK(read_volume(dir / "e.vtk").values == g.values);
  // No temporary files are left next to the outputs.
  for (const auto& e : fs::directory_iterator(dir))
    CHECK(e.path().filename().string().find("tmp") == std::string::npos);
  // Bad grids are refused before anything is written.
  ScalarGrid bad = g;
  bad.values[2] = std::nan("");
  CHECK_THROWS_AS(write_volume(dir / "f.vtk", bad), InvalidInput);
  CHECK(!fs::exists(dir / "f.vtk"));
  CHECK_THROWS_AS(write_volume(dir / "f.xyz", g), IoError);
  fs::remove_all(dir);
}
