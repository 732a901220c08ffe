// CollapseIntersectionGuard (recover/collapse_intersection_guard.h): a collapse that keeps
// its surviving point must not push the surface through a triangle floating in a hole.
#include <doctest/doctest.h>

#include "kernel/patch_complex.h"
#include "recover/collapse_intersection_guard.h"
#include "tests/point_lookup.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

// The square [-2,2]^2 at z = 0 in unit quads, with the triangle (0,0)-(1,0)-(1,1) cut out
// and, when `floating`, a copy of it lifted by `lift` that is connected to nothing (its own
// points: a crack, not a face of the grid).
MeshSoup grid_with_floating_triangle(bool floating, double lift) {
  MeshSoup s;
  test::LatticePoints P(s, 1.0);
  test::add_grid_with_cut_triangle(s, P);
  if (floating) {
    const auto n = static_cast<std::int32_t>(s.positions.size());
    s.positions.emplace_back(0.0, 0.0, lift);
    s.positions.emplace_back(1.0, 0.0, lift);
    s.positions.emplace_back(1.0, 1.0, lift);
    s.triangles.push_back({n, n + 1, n + 2});
  }
  return s;
}

PointId point_at(const PatchComplex& c, double x, double y) {
  return test::required_point_at(c, Vec3(x, y, 0.0));
}

}  // namespace

TEST_CASE("recover: the collapse guard refuses a collapse that covers a floating triangle") {
  const PatchComplex c = PatchComplex::from_soup(grid_with_floating_triangle(true, 0.0));
  CollapseIntersectionGuard guard(c, 1.0);
  // Collapsing the hole's corner (1,0) into (1,1) turns the triangle below the hole's
  // edge (0,0)-(1,0) into one that reaches (1,1): across the hole, through the copy.
  CHECK(guard.creates_intersection(c, point_at(c, 1.0, 0.0), point_at(c, 1.0, 1.0)));
  // Collapsing (1,0) into (2,0) only widens the hole: nothing passes through the copy.
  CHECK_FALSE(guard.creates_intersection(c, point_at(c, 1.0, 0.0), point_at(c, 2.0, 0.0)));
}

TEST_CASE("recover: the collapse guard ignores an empty hole and contacts that were there before") {
  const PatchComplex empty = PatchComplex::from_soup(grid_with_floating_triangle(false, 0.0));
  CHECK_FALSE(CollapseIntersectionGuard(empty, 1.0)
                  .creates_intersection(empty, point_at(empty, 1.0, 0.0), point_at(empty, 1.0, 1.0)));
  // The copy shifted by half a unit along x overlaps the faces right of the hole before
  // any collapse: that overlap is the input's, and a collapse elsewhere is not refused.
  MeshSoup s = grid_with_floating_triangle(true, 0.0);
  for (std::size_t k = s.positions.size() - 3; k < s.positions.size(); ++k) s.positions[k].x() += 0.5;
  const PatchComplex c = PatchComplex::from_soup(s);
  // Collapsing (-1,-1) into (-2,-2), far away, changes nothing near the copy.
  CHECK_FALSE(CollapseIntersectionGuard(c, 1.0)
                  .creates_intersection(c, point_at(c, -1.0, -1.0), point_at(c, -2.0, -2.0)));
}
