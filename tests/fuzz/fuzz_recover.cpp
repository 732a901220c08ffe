// libFuzzer target: recover_sharp_edges on small complexes built from the input bytes.
// Byte 0 picks the construction:
//   even: a lattice box (1..4 cells per side) whose points are jittered by the next
//         bytes (up to +-0.45 cell, so needles, caps and near-coincident points occur),
//         with some triangles dropped, flipped or duplicated and two labels;
//   odd:  a free soup: up to 20 points on a 4^3 lattice and up to 40 triangles.
// The pipeline runs with validate_each_step on. It may throw InvalidInput (e.g. no
// edges); any other exception, a failed validate(), a changed topology or a flipped
// triangle is a finding.
#include <cstdint>
#include <cstdio>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/recover_sharp_edges.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/test_shapes.h"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t next() { return i_ < n_ ? d_[i_++] : 0; }
  bool more() const { return i_ < n_; }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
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
  if (!report.valid) finding("recover_sharp_edges reported valid == false");
  if (!report.topology_unchanged) finding("recover_sharp_edges changed a patch's topology");
  return 0;
}
