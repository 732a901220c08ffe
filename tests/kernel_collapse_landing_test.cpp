// PatchComplex::is_collapse_ok refuses a collapse that would land a face of one patch on
// a face of another (a material region of zero volume; found where four materials meet
// along a curve, bench/models_unseen/mm_quad_ring).
#include <doctest/doctest.h>

#include "kernel/errors.h"
#include "kernel/patch_complex.h"

using namespace whet;

namespace {
// Points: 0 = from, 1 = a, 2 = b, 3 = to. Patch P = {(from, a, b), (from, b, to)}; with
// `other_face`, patch Q = {(to, a, b)}: collapsing from into to turns P's (from, a, b)
// into (to, a, b), the very triangle Q holds.
PatchComplex two_patches(bool other_face) {
  MeshSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.1, 0.1, 0.5)};
  s.patches = {PatchInfo{"outside|p", "outside", "p"}, PatchInfo{"p|q", "p", "q"}};
  s.triangles = {Tri{0, 1, 2}, Tri{0, 2, 3}};
  s.triangle_patch = {0, 0};
  if (other_face) {
    s.triangles.push_back(Tri{3, 2, 1});
    s.triangle_patch.push_back(1);
  }
  return PatchComplex::from_soup(s);
}
}  // namespace

TEST_CASE("complex: a collapse that would land a face on another patch's face is refused") {
  const PatchComplex alone = two_patches(false);
  CHECK(alone.is_collapse_ok(0, 3));  // the same collapse without the other patch is fine
  PatchComplex pc = two_patches(true);
  REQUIRE(pc.num_patches() == 2);
  CHECK(pc.patches_around(0).size() == 1);
  CHECK_FALSE(pc.is_collapse_ok(0, 3));
  CHECK_THROWS_AS(pc.collapse(0, 3, Vec3(0.1, 0.1, 0.5)), TopologyError);
  CHECK_NOTHROW(pc.validate());
  // Collapsing the other way round (to into from) lands the same way: refused too.
  CHECK_FALSE(pc.is_collapse_ok(3, 0));
}
