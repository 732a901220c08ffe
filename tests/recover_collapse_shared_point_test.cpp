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

PointId point_at(const PatchComplex& c, double x, double y) {
  return test::required_point_at(c, Vec3(x, y, 0.0));
}

}  // namespace

TEST_CASE("recover: the collapse guard's shared-point test refuses a crossing beyond the one shared point") {
  const PatchComplex c = PatchComplex::from_soup(test::grid_and_upright_triangle());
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
