// PatchComplex::is_collapse_ok refuses a collapse after which two patches would share an
// edge that is interior to one of them (shares_new_edge): an inner point collapsing into a
// junction point next to another patch's chord. Found on a random two-material assembly
// at rounded 64^3 (`whet make-models --set random --seed 1`, rand_mm_3): the keel-sliver
// and final collapses made 8 such edges, the slicing then split them into points common
// to patches they were interior to, and 4 new flipped micro-triangles stayed at the
// junction, none of which a later collapse could remove.
#include <doctest/doctest.h>

#include "kernel/errors.h"
#include "kernel/patch_complex.h"

using namespace whet;

namespace {
// Junction J0 - J1 - J2 (points 0, 1, 2) between patches A and B.
// B = {(J0, J1, b), (J1, J2, b), (J2, J0, b), (J0, J2, c)}: its chord J0-J2 is interior.
// A = the fan of its inner point a = 5 with ring J0, q1, q2, J2, J1 (points 0, 6, 7, 2, 1),
// on the other side of the junction. Collapsing a into J0 gives A the edge J0-J2.
PatchComplex chord_complex(bool with_chord) {
  MeshSoup s;
  s.positions = {Vec3(0, 0, 0),   Vec3(1, 0.2, 0),  Vec3(2, 0, 0),  Vec3(1, 0.1, 0.6),
                 Vec3(1, -0.2, 1), Vec3(1, -0.5, -0.1), Vec3(0.5, -1, -0.2), Vec3(1.5, -1, -0.2)};
  s.patches = {PatchInfo{"outside|a", "outside", "a"}, PatchInfo{"a|b", "a", "b"}};
  const std::int32_t j0 = 0, j1 = 1, j2 = 2, b = 3, c = 4, a = 5, q1 = 6, q2 = 7;
  s.triangles = {Tri{a, j1, j0}, Tri{a, j2, j1}, Tri{a, q2, j2}, Tri{a, q1, q2}, Tri{a, j0, q1}};
  s.triangle_patch.assign(5, 0);
  if (with_chord) {
    s.triangles.insert(s.triangles.end(), {Tri{j0, j1, b}, Tri{j1, j2, b}, Tri{j2, j0, b}, Tri{j0, j2, c}});
  } else {  // B without the chord: J0 and J2 are joined only through c
    s.triangles.insert(s.triangles.end(), {Tri{j0, j1, b}, Tri{j1, j2, b}, Tri{j2, c, b}, Tri{c, j0, b}});
  }
  s.triangle_patch.resize(s.triangles.size(), 1);
  return PatchComplex::from_soup(s);
}
}  // namespace

TEST_CASE("complex: a collapse that would make two patches share an edge interior to one is refused") {
  PatchComplex pc = chord_complex(true);
  REQUIRE(pc.num_patches() == 2);
  CHECK_NOTHROW(pc.validate());
  REQUIRE(pc.patches_around(0).size() == 2);  // J0 on the junction
  REQUIRE(pc.patches_around(5).size() == 1);  // a inside A
  CHECK(pc.shares_new_edge(5, 0));
  CHECK_FALSE(pc.is_collapse_ok(5, 0));
  CHECK_THROWS_AS(pc.collapse(5, 0, pc.position(0)), TopologyError);
  CHECK_NOTHROW(pc.validate());
  // Into J1 the same point makes no shared edge (J1-J0 and J1-J2 are junction edges of both).
  CHECK_FALSE(pc.shares_new_edge(5, 1));
  CHECK(pc.is_collapse_ok(5, 1));
  // Without B's chord the collapse into J0 is allowed: J0-J2 becomes an edge of A only.
  const PatchComplex free = chord_complex(false);
  CHECK_FALSE(free.shares_new_edge(5, 0));
  CHECK(free.is_collapse_ok(5, 0));
}

TEST_CASE("complex: sliding a junction point along its junction shares only the junction's edges") {
  PatchComplex pc = chord_complex(false);
  // J1 into J0: the junction edge J1-J2 becomes J0-J2 in both patches, which held J1-J2.
  CHECK_FALSE(pc.shares_new_edge(1, 0));
  if (pc.is_collapse_ok(1, 0)) {
    pc.collapse(1, 0, pc.position(0));
    CHECK_NOTHROW(pc.validate());
  }
}
