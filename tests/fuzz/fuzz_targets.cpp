// The bodies of the libFuzzer targets (one function per target, see fuzz_targets.h);
// tests/fuzz/fuzz_NAME.cpp calls one of them and tests/fuzz_regressions_test.cpp replays
// the seed corpora and every saved finding through them in the doctest suite.
#include "tests/fuzz/fuzz_targets.h"

#include <cstdint>
#include <cstdio>

#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "io/scene.h"
#include "io/volume_io.h"
#include "kernel/errors.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/recover_sharp_edges.h"
#include "tests/test_shapes.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

// The common body of the mesh-reader targets: parse, then (when the reader accepted the
// bytes) check the soup's contract, weld, build the complex and validate() it. A rejection
// by IoError is the documented outcome for bad bytes, not a finding.
template <class Parse>
int run_mesh_reader(const std::uint8_t* data, std::size_t size, Parse&& parse) {
  const std::string_view text = whet::fuzz::as_text(data, size);
  whet::MeshSoup soup;
  try {
    soup = parse(text);
  } catch (const whet::IoError&) {
    return 0;
  }
  whet::fuzz::check_soup_contract(soup);
  whet::fuzz::build_and_validate(soup);
  return 0;
}

}  // namespace

// ---- mesh readers ----
// libFuzzer targets: the OBJ, OFF, PLY and STL readers (io/mesh_io.h parse_*) on arbitrary
// bytes, then welding, PatchComplex::from_soup and validate() on whatever they accepted.
int whet::fuzz::run_obj(const std::uint8_t* data, std::size_t size) {
  return run_mesh_reader(data, size, [](std::string_view text) {
    whet::ReadInfo info;
    return whet::parse_obj(text, "fuzz.obj", {}, &info);
  });
}

int whet::fuzz::run_off(const std::uint8_t* data, std::size_t size) {
  return run_mesh_reader(data, size, [](std::string_view text) { return whet::parse_off(text, "fuzz.off"); });
}

int whet::fuzz::run_ply(const std::uint8_t* data, std::size_t size) {
  return run_mesh_reader(data, size, [](std::string_view text) {
    whet::ReadInfo info;
    return whet::parse_ply(text, "fuzz.ply", &info);
  });
}

int whet::fuzz::run_stl(const std::uint8_t* data, std::size_t size) {
  return run_mesh_reader(data, size, [](std::string_view text) {
    whet::ReadInfo info;
    return whet::parse_stl(text, "fuzz.stl", &info);
  });
}

// ---- scene ----
// libFuzzer target: the JSON scene parser (io/scene.h parse_scene_text, which also parses
// implicit ground truths) and, for an accepted scene, reading its mesh files: the
// scratch folder holds cube.off and cube.obj (groups "a", "b") for scenes to reference.
namespace whet::fuzz::scene_detail {
const std::filesystem::path& scene_path() {
  static const std::filesystem::path p = [] {
    whet::fuzz::write_scratch("cube.off",
                              "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                              "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
                              "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n");
    whet::fuzz::write_scratch("cube.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                              "g a\nf 1 3 2\nf 1 4 3\ng b\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n");
    return whet::fuzz::scratch_dir() / "scene.json";
  }();
  return p;
}
}  // namespace whet::fuzz::scene_detail

int whet::fuzz::run_scene(const std::uint8_t* data, std::size_t size) {
  using namespace whet::fuzz::scene_detail;
  const auto& path = scene_path();
  whet::Scene scene;
  try {
    scene = whet::parse_scene_text(whet::fuzz::as_text(data, size), path);
  } catch (const whet::IoError&) {
    return 0;
  }
  whet::MeshSoup soup;
  try {
    soup = whet::read_scene_meshes(scene);
  } catch (const whet::IoError&) {
    return 0;
  }
  whet::fuzz::check_soup_contract(soup);
  whet::fuzz::build_and_validate(soup);
  return 0;
}

// ---- batch ----
// libFuzzer target: the batch file loader (io/batch_format.h load_batch: JSON syntax,
// whole-file validation, per-job option checks). It only validates; no job runs.
int whet::fuzz::run_batch(const std::uint8_t* data, std::size_t size) {
  const auto path = whet::fuzz::write_scratch("batch.json", whet::fuzz::as_text(data, size));
  try {
    const whet::BatchFile batch = whet::load_batch(path);
    (void)batch;
  } catch (const whet::IoError&) {
  }
  return 0;
}

// ---- volume ----
// libFuzzer target: the volume readers (io/volume_io.h read_volume) for VTK legacy,
// NumPy .npy (with an optional NAME.npy.json sidecar) and raw + JSON sidecar. The first
// byte picks the format; for two-file formats the rest is split at the first "#--#"
// into the JSON sidecar and the binary file. An accepted small grid also goes through
// marching cubes.
int whet::fuzz::run_volume(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  namespace fz = whet::fuzz;
  const std::string_view rest = fz::as_text(data + 1, size - 1);
  const std::size_t sep = rest.find("#--#");
  const std::string_view first = rest.substr(0, sep);
  const std::string_view second = sep == std::string_view::npos ? std::string_view{} : rest.substr(sep + 4);
  std::filesystem::path path;
  std::error_code ec;
  switch (data[0] % 3) {
    case 0:
      path = fz::write_scratch("v.vtk", rest);
      break;
    case 1:
      path = fz::write_scratch("v.npy", second.empty() ? rest : second);
      if (sep != std::string_view::npos) fz::write_scratch("v.npy.json", first);
      else std::filesystem::remove(fz::scratch_dir() / "v.npy.json", ec);
      break;
    default:
      fz::write_scratch("v.raw", second);
      path = fz::write_scratch("v.json", first);
      break;
  }
  whet::ScalarGrid grid;
  try {
    grid = whet::read_volume(path);
  } catch (const whet::IoError&) {
    return 0;
  }
  if (grid.spec.num_nodes() <= 4096) {
    const whet::MeshSoup soup = whet::marching_cubes(grid, 0.0);
    fz::check_soup_contract(soup);
    const whet::BuildReport built = fz::build_and_validate(soup);
    // marching_cubes promises a two-manifold, consistently oriented surface.
    if (built.nonmanifold_edges != 0 || built.nonmanifold_vertices != 0 || built.orientation_cuts != 0)
      fz::finding("marching cubes output is not two-manifold");
  }
  return 0;
}

// ---- recover ----
// libFuzzer target: recover_sharp_edges on small complexes built from the input bytes.
// Byte 0 picks the construction:
//   even: a lattice box (1..4 cells per side) whose points are jittered by the next
//         bytes (up to +-0.45 cell, so needles, caps and near-coincident points occur),
//         with some triangles dropped, flipped or duplicated and two labels;
//   odd:  a free soup: up to 20 points on a 4^3 lattice and up to 40 triangles.
// The pipeline runs with validate_each_step on. It may throw InvalidInput (e.g. no
// edges); any other exception, a failed validate() or a changed topology is a finding.
namespace whet::fuzz::recover_detail {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t next() { return i_ < n_ ? d_[i_++] : 0; }
  bool more() const { return i_ < n_; }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

whet::MeshSoup lattice_box(Bytes& b) {
  using namespace whet;
  const int nx = 1 + b.next() % 4, ny = 1 + b.next() % 4, nz = 1 + b.next() % 4;
  MeshSoup s;
  test::LatticePoints P(s, 1.0);
  test::add_box_faces(s, P, nx, ny, nz, [&](double x) { return x < nx / 2.0 ? 0 : 1; });
  s.patches = {{"left", "outside", "steel"}, {"right", "outside", "steel"}};
  for (auto& p : s.positions)
    for (int c = 0; c < 3; ++c) p[c] += (static_cast<int>(b.next()) - 128) / 128.0 * 0.45;
  MeshSoup out = s;
  out.triangles.clear();
  out.triangle_patch.clear();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const std::uint8_t op = b.more() ? b.next() : 0;
    auto tri = s.triangles[t];
    const auto label = s.triangle_patch[t];
    if (op == 1) continue;                                  // hole
    if (op == 2) std::swap(tri[1], tri[2]);                 // flipped face
    out.triangles.push_back(tri);
    out.triangle_patch.push_back(label);
    if (op == 3) {                                          // duplicated face
      out.triangles.push_back(tri);
      out.triangle_patch.push_back(label);
    }
  }
  if (b.next() & 1) {  // unlabelled: let from_soup decompose
    out.triangle_patch.clear();
    out.patches.clear();
  }
  return out;
}

whet::MeshSoup free_soup(Bytes& b) {
  whet::MeshSoup s;
  const int np = 3 + b.next() % 18;
  for (int i = 0; i < np; ++i) {
    const std::uint8_t v = b.next(), w = b.next();
    s.positions.emplace_back(v % 4, (v / 4) % 4, w % 4 + (w / 64) * 0.25);
  }
  const int nt = 1 + b.next() % 40;
  for (int t = 0; t < nt && b.more(); ++t)
    s.triangles.push_back({b.next() % np, b.next() % np, b.next() % np});
  return s;
}

}  // namespace whet::fuzz::recover_detail

int whet::fuzz::run_recover(const std::uint8_t* data, std::size_t size) {
  using namespace whet::fuzz::recover_detail;
  using namespace whet;
  Bytes b(data, size);
  const std::uint8_t mode = b.next();
  MeshSoup soup = (mode & 1) ? free_soup(b) : lattice_box(b);
  PatchComplex complex;
  try {
    complex = PatchComplex::from_soup(soup);
  } catch (const InvalidInput&) {
    return 0;
  }
  complex.validate();
  RecoverOptions options;
  options.validate_each_step = true;
  options.rounds = 1 + (mode >> 1) % 3;
  RecoverReport report;
  try {
    report = recover_sharp_edges(complex, options);
  } catch (const InvalidInput&) {
    return 0;
  }
  complex.validate();
  if (!report.valid) whet::fuzz::finding("recover_sharp_edges reported valid == false");
  if (!report.topology_unchanged) whet::fuzz::finding("recover_sharp_edges changed a patch's topology");
  return 0;
}

