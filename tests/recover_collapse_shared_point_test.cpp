// CollapseIntersectionGuard::set_shared_point_crossings (task si14, session 14): a
// collapse that makes a surviving triangle cross, beyond their one shared point, a
// triangle of another patch. docs/recover-notes.md "Shared-point crossings, counted and
// prevented (session 14, si14)".
#include <doctest/doctest.h>

#include "kernel/patch_complex.h"
#include "recover/collapse_intersection_guard.h"
#include "tests/point_lookup.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

// Patch 0: the square [-2,2]^2 at z = 0 in unit quads with the triangle (0,0)-(1,0)-(1,1)
// cut out. Patch 1: one upright triangle on the point (0,0,0) whose trace on z = 0 runs
// from there to (0.7, 0.56) inside the hole: before any collapse it has only that point in
// common with patch 0.
MeshSoup grid_and_upright_triangle() {
  MeshSoup s;
  test::LatticePoints P(s, 1.0);
  test::add_grid_with_cut_triangle(s, P);
  s.triangle_patch.assign(s.triangles.size(), 0);
  const auto n = static_cast<std::int32_t>(s.positions.size());
  s.positions.emplace_back(0.7, 0.56, 1.0);
  s.positions.emplace_back(0.7, 0.56, -1.0);
  s.triangles.push_back({P(0, 0, 0), n, n + 1});
  s.triangle_patch.push_back(1);
  s.patches = {PatchInfo{"grid", "outside", "a"}, PatchInfo{"fin", "a", "b"}};
  return s;
}

PointId point_at(const PatchComplex& c, double x, double y) {
  return test::required_point_at(c, Vec3(x, y, 0.0));
}

}  // namespace

TEST_CASE("recover: the collapse guard's shared-point test refuses a crossing beyond the one shared point") {
  const PatchComplex c = PatchComplex::from_soup(grid_and_upright_triangle());
  REQUIRE(c.num_patches() == 2);
  // Collapsing (1,0) into (1,1) turns (0,-1) (1,0) (0,0) into (0,-1) (1,1) (0,0), which
  // covers (0.5, 0.4) of the hole, where the upright triangle passes: the two share (0,0)
  // only, so without the test the guard does not see it.
  const PointId from = point_at(c, 1.0, 0.0), to = point_at(c, 1.0, 1.0);
  CHECK_FALSE(CollapseIntersectionGuard(c, 1.0).creates_intersection(c, from, to));
  for (const auto which : {CollapseIntersectionGuard::SharedPoint::AcrossPatches,
                           CollapseIntersectionGuard::SharedPoint::All}) {
    CollapseIntersectionGuard guard(c, 1.0);
    guard.set_shared_point_crossings(which);
    CHECK(guard.creates_intersection(c, from, to));
    // Collapsing (1,0) into (2,0) only widens the hole.
    CHECK_FALSE(guard.creates_intersection(c, from, point_at(c, 2.0, 0.0)));
  }
}
