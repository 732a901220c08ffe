// Zero-area triangles of three distinct collinear points (marching cubes through grid
// nodes: scikit-image's Lewiner implementation on a distance field whose zero set holds
// nodes). kernel/collinear_split.h, PatchComplex::from_soup().
#include <doctest/doctest.h>

#include "kernel/collinear_split.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

// The cube of side 1 (n x n squares per face) with a T-junction on `count` of its edges:
// the edge (a, b) of a triangle (a, b, x) gets its midpoint m, (a, b, x) becomes (a, m, x)
// and (m, b, x), and the collinear triangle (a, b, m) closes the surface (as a marching
// cubes whose corner landed on a node). Dropping it leaves the slit a-m-b open.
MeshSoup cube_with_collinear(int n, int count, bool labelled) {
  MeshSoup s = test::cube_soup(n);
  if (labelled) {
    s.patches = {PatchInfo{"outside|solid", "outside", "solid"}};
    s.triangle_patch.assign(s.triangles.size(), 0);
  }
  for (int i = 0; i < count; ++i) {
    const std::size_t t = std::size_t(5 * i + 1);
    const Tri f = s.triangles[t];
    const std::int32_t a = f[0], b = f[1], x = f[2];
    s.positions.push_back(0.5 * (s.positions[a] + s.positions[b]));
    const auto m = static_cast<std::int32_t>(s.positions.size() - 1);
    s.triangles[t] = Tri{a, m, x};
    s.triangles.push_back(Tri{m, b, x});
    s.triangles.push_back(Tri{a, b, m});
    if (labelled) s.triangle_patch.insert(s.triangle_patch.end(), 2, 0);
  }
  return s;
}

}  // namespace

TEST_CASE("kernel: a collinear triangle that closes a T-junction is split, not dropped (no slit)") {
  for (const bool labelled : {false, true}) {
    CAPTURE(labelled);
    const MeshSoup s = cube_with_collinear(4, 4, labelled);  // h = 1/4: midpoints exact
    BuildReport report;
    const PatchComplex c = PatchComplex::from_soup(s, &report);
    c.validate();
    CHECK(report.split_collinear == 4);
    CHECK(report.dropped_degenerate == 0);
    CHECK(report.nonmanifold_vertices == 0);
    REQUIRE(c.num_patches() == 1);
    const PatchTopology t = patch_topology(c, 0);
    CHECK(t.closed());
    CHECK(t.euler_characteristic == 2);
    // every triangle has positive area, and the solid is the unit cube
    const MeshSoup out = c.to_soup();
    for (const Tri& f : out.triangles)
      CHECK((out.positions[f[1]] - out.positions[f[0]]).cross(out.positions[f[2]] - out.positions[f[0]]).norm() > 0.0);
    CHECK(signed_volume(out) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(out.triangles.size() == s.triangles.size());  // -1 collinear, -1 neighbour, +2 halves per repair
  }
}

TEST_CASE("kernel: split_collinear_triangles repeats through a collinear neighbour and leaves free ones to drop") {
  // A chain a-m1-m2-b on one cube edge closed by two collinear triangles, one on the
  // other's long edge: (a, b, m2) goes first (its neighbour across a-b is split), then
  // (a, m2, m1) against the new half on a-m2.
  MeshSoup s = test::cube_soup(2);
  const Tri f = s.triangles[0];
  const std::int32_t a = f[0], b = f[1], x = f[2];
  const Vec3 pa = s.positions[a], pb = s.positions[b];
  s.positions.push_back(pa + (pb - pa) / 3.0);
  s.positions.push_back(pa + 2.0 * (pb - pa) / 3.0);
  const auto m1 = static_cast<std::int32_t>(s.positions.size() - 2), m2 = m1 + 1;
  s.triangles[0] = Tri{a, m1, x};
  s.triangles.push_back(Tri{m1, m2, x});
  s.triangles.push_back(Tri{m2, b, x});
  s.triangles.push_back(Tri{a, m2, m1});  // collinear: long edge a-m2, middle m1
  s.triangles.push_back(Tri{a, b, m2});   // collinear: long edge a-b, middle m2
  // a free collinear triangle (its short edges have no other triangle): dropped later
  s.positions.push_back(Vec3(5, 0, 0));
  s.positions.push_back(Vec3(5, 1, 0));
  s.positions.push_back(Vec3(5, 2, 0));
  const auto q = static_cast<std::int32_t>(s.positions.size() - 3);
  s.triangles.push_back(Tri{q, q + 1, q + 2});
  std::vector<Tri> tris = s.triangles;
  std::vector<std::int32_t> labels;
  CHECK(split_collinear_triangles(s.positions, tris, labels) == 2);
  s.triangles = tris;
  BuildReport report;
  const PatchComplex c = PatchComplex::from_soup(s, &report);
  c.validate();
  CHECK(report.dropped_degenerate == 1);  // the free one
  REQUIRE(c.num_patches() == 1);
  CHECK(patch_topology(c, 0).closed());
  CHECK(patch_topology(c, 0).euler_characteristic == 2);
  CHECK(signed_volume(c.to_soup()) == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("kernel: has_collinear_triangles finds three distinct collinear corners only") {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0)};
  CHECK_FALSE(has_collinear_triangles(p, {Tri{0, 1, 3}}));
  CHECK_FALSE(has_collinear_triangles(p, {Tri{0, 0, 2}}));  // a repeated index is not collinear-distinct
  CHECK(has_collinear_triangles(p, {Tri{0, 1, 3}, Tri{0, 1, 2}}));
  const MeshSoup with = cube_with_collinear(3, 2, false);
  CHECK(has_collinear_triangles(with.positions, with.triangles));
  const MeshSoup without = test::cube_soup(3);
  CHECK_FALSE(has_collinear_triangles(without.positions, without.triangles));
}
