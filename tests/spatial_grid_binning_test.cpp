// Tests of the centre binning of kernel/spatial_grid.h (docs/performance.md): faces are
// stored once, in the cell of their box centre, queries widen by the largest binned
// half-extent, and faces wider than twice the requested width go to a side list. Every
// query is checked against brute force, on meshes that mix binned and side-list faces,
// far from the origin (rounding of the widened query box) and after a rebuild.
#include "kernel/spatial_grid.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "tests/recognition_test_meshes.h"

namespace {
using namespace whet;

std::vector<FaceRef> brute_within(const PatchComplex& c, const Vec3& p, double r, bool centroid) {
  std::vector<FaceRef> out;
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) {
      if (c.patch(i).is_deleted_face(f)) continue;
      const Tri t = c.face_points(FaceRef{i, f});
      const Vec3 &a = c.position(t[0]), &b = c.position(t[1]), &d = c.position(t[2]);
      const bool in = centroid ? (triangle_centroid(a, b, d) - p).norm() < r
                               : point_triangle_distance(p, a, b, d) < r;
      if (in) out.push_back(FaceRef{i, f});
    }
  return out;
}

/// A 6 x 6 x 6 box of unit cells (jittered) plus two huge triangles crossing it: with a
/// requested width of 1 the box faces are binned and the huge ones are in the side list.
MeshSoup mixed_sizes(const Vec3& offset) {
  MeshSoup s = testmesh::box(6, 6, 6, 1.0);
  testmesh::jitter(s, 0.15, 7);
  const auto base = static_cast<PointId>(s.positions.size());
  s.positions.push_back(Vec3(-5.0, -5.0, 3.1));
  s.positions.push_back(Vec3(15.0, -4.0, 3.2));
  s.positions.push_back(Vec3(2.0, 14.0, 2.9));
  s.positions.push_back(Vec3(3.3, -6.0, -6.0));
  s.positions.push_back(Vec3(3.1, 16.0, -5.0));
  s.positions.push_back(Vec3(2.9, 4.0, 17.0));
  s.triangles.push_back(Tri{base, base + 1, base + 2});
  s.triangles.push_back(Tri{base + 3, base + 4, base + 5});
  for (Vec3& x : s.positions) x += offset;
  return s;
}

void check_queries(const PatchComplex& c, const SpatialGrid& grid, double r, unsigned seed) {
  const BoundingBox box = bounding_box(c);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::vector<FaceRef> got;
  int nonempty = 0;
  for (int q = 0; q < 400; ++q) {
    const Vec3 p = q % 2 == 0
                       ? c.position(static_cast<PointId>(rng() % static_cast<unsigned>(c.points_size())))
                       : Vec3(box.min + (box.max - box.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng))));
    got.clear();
    grid.faces_within(c, p, r, got);
    const auto want = brute_within(c, p, r, false);
    REQUIRE(got.size() == want.size());
    CHECK(got == want);
    if (!got.empty()) ++nonempty;
    got.clear();
    grid.faces_with_centroid_within(c, p, r, got);
    CHECK(got == brute_within(c, p, r, true));
  }
  CHECK(nonempty > 100);
}

}  // namespace

TEST_CASE("spatial_grid: binned and side-list faces together agree with brute force") {
  const PatchComplex c = PatchComplex::from_soup(mixed_sizes(Vec3::Zero()));
  const SpatialGrid grid(c, 1.0);
  CHECK(grid.num_faces() == static_cast<std::size_t>(c.num_faces()));
  check_queries(c, grid, 1.0, 41);  // r == requested width
  check_queries(c, grid, 0.3, 42);  // r < requested width
  check_queries(c, grid, 2.7, 43);  // r > requested width: still exact
  // A width smaller than every face's box: everything is in the side list.
  const SpatialGrid fine(c, 0.05);
  check_queries(c, fine, 0.4, 44);
}

TEST_CASE("spatial_grid: queries far from the origin stay exact (rounding of the widened box)") {
  const PatchComplex c = PatchComplex::from_soup(mixed_sizes(Vec3(1e6, -3e5, 7.5e5)));
  const SpatialGrid grid(c, 1.0);
  check_queries(c, grid, 1.0, 51);
  check_queries(c, grid, 0.25, 52);
}

TEST_CASE("spatial_grid: rebuild after the faces grew moves them between cells and side list") {
  PatchComplex c = PatchComplex::from_soup(mixed_sizes(Vec3::Zero()));
  SpatialGrid grid(c, 1.0);
  // Scaling by 3 makes the box faces about 3 wide (now in the side list at width 1
  // when their half-extent passes 1) and leaves the query results to follow.
  for (PointId p = 0; p < c.points_size(); ++p) c.set_position(p, 3.0 * c.position(p));
  grid.rebuild(c);
  check_queries(c, grid, 1.0, 61);
  check_queries(c, grid, 3.0, 62);
}
