// Tests of SpatialGrid queries (kernel/spatial_grid.h) against brute force: the patch
// filter (the grid turns the requested patches into ranges of its face indices, merged
// when adjacent, a binary search past eight ranges) and a wide range of radii.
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

/// Faces of the listed patches (any order, duplicates allowed; empty = all) within r of p.
std::vector<FaceRef> brute_within(const PatchComplex& c, const Vec3& p, double r,
                                  const std::vector<PatchId>& only) {
  std::vector<FaceRef> out;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    if (!only.empty() && std::find(only.begin(), only.end(), i) == only.end()) continue;
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) {
      if (c.patch(i).is_deleted_face(f)) continue;
      const Tri t = c.face_points(FaceRef{i, f});
      if (point_triangle_distance(p, c.position(t[0]), c.position(t[1]), c.position(t[2])) < r)
        out.push_back(FaceRef{i, f});
    }
  }
  return out;
}

/// Every selection against brute force at 200 query points (mesh points and around).
void check_selections(const PatchComplex& c, double radius,
                      const std::vector<std::vector<PatchId>>& selections, unsigned seed) {
  const SpatialGrid grid(c, radius);
  const BoundingBox box = bounding_box(c);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::vector<FaceRef> got;
  for (const auto& only : selections) {
    CAPTURE(only.size());
    int nonempty = 0;
    for (int q = 0; q < 200; ++q) {
      const Vec3 p = q % 2 == 0
                         ? c.position(static_cast<PointId>(rng() % static_cast<unsigned>(c.points_size())))
                         : Vec3(box.min + (box.max - box.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng))));
      got.clear();
      grid.faces_within(c, p, radius, got, only);
      const auto want = brute_within(c, p, radius, only);
      REQUIRE(got.size() == want.size());
      CHECK(got == want);
      if (!got.empty()) ++nonempty;
    }
    // A selection of existing patches must see real neighbourhoods.
    const bool any_real = only.empty() || std::any_of(only.begin(), only.end(), [&](PatchId i) {
                            return i >= 0 && i < c.num_patches();
                          });
    if (any_real) CHECK(nonempty > 10);
    else CHECK(nonempty == 0);
  }
}

}  // namespace

TEST_CASE("spatial_grid: every patch selection of a three-patch book agrees with brute force") {
  const PatchComplex c = PatchComplex::from_soup(testmesh::book(6, 1.0));
  REQUIRE(c.num_patches() == 3);
  // Single patches, adjacent ranges (merged), all three (no test), a gap, duplicates,
  // an id with no faces stored.
  check_selections(c, 2.0,
                   {{0}, {1}, {2}, {0, 1}, {1, 2}, {0, 2}, {0, 1, 2}, {1, 1}, {0, 2, 2}, {7}, {-1, 1}},
                   31);
}

TEST_CASE("spatial_grid: a selection of more than eight patch ranges agrees with brute force") {
  // A plane cut into one labelled strip per row of cells: twenty patches.
  const int n = 20;
  MeshSoup s = testmesh::plane(n, 1.0);
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    s.triangle_patch.push_back(static_cast<std::int32_t>(t / (2 * n)));
  for (int k = 0; k < n; ++k) s.patches.push_back(PatchInfo{"strip" + std::to_string(k), "outside", "solid"});
  const PatchComplex c = PatchComplex::from_soup(s);
  REQUIRE(c.num_patches() == n);
  std::vector<PatchId> ten_apart, eight_apart, all;  // separate (non-adjacent) ranges
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    all.push_back(i);
    if (i % 2 == 0) ten_apart.push_back(i);
    if (i % 2 == 0 && i < 16) eight_apart.push_back(i);
  }
  REQUIRE(ten_apart.size() == 10);  // past the inline limit of eight ranges
  REQUIRE(eight_apart.size() == 8);  // exactly at it
  check_selections(c, 2.5, {ten_apart, eight_apart, all, {3}, {0, 19}, {4, 5, 6, 7}}, 41);
}

TEST_CASE("spatial_grid: queries of radii 0.1-6 cell widths and points outside the box agree with brute force") {
  // The first and last cells of each axis hold clamped centres; large radii span many
  // cells. Brute force decides.
  auto soup = testmesh::box(7, 5, 6, 1.0);
  testmesh::jitter(soup, 0.3, 5);
  testmesh::transform(soup, testmesh::test_rotation(), Vec3(1.0e3, -2.5e3, 4.0e2));
  const PatchComplex c = PatchComplex::from_soup(soup);
  const BoundingBox box = bounding_box(c);
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> u(-0.4, 1.4);  // a third of the points outside the box
  for (const double width : {1.0, 2.2}) {
    const SpatialGrid grid(c, width);
    for (const double rel : {0.1, 0.5, 1.0, 1.7, 3.0, 6.0}) {
      const double r = rel * grid.cell_width();
      int nonempty = 0;
      std::vector<FaceRef> got;
      for (int q = 0; q < 120; ++q) {
        const Vec3 p = box.min + (box.max - box.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
        got.clear();
        grid.faces_within(c, p, r, got);
        CHECK(got == brute_within(c, p, r, {}));
        if (!got.empty()) ++nonempty;
      }
      CHECK(nonempty > 0);
    }
  }
}
