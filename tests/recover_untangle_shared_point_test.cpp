// The untangling's crossings beyond a shared point (task sp15, session 15;
// UntangleOptions::shared_point_pairs, RecoverOptions::untangle_shared_point): a pair of
// triangles sharing exactly one point that cross beyond it is repaired like a counted
// self-intersection. docs/recover-notes.md "Shared-point crossings in the untangling
// (session 15, sp15)".
#include <doctest/doctest.h>

#include <array>
#include <vector>

#include "kernel/patch_complex.h"
#include "kernel/shared_point_crossings.h"
#include "kernel/triangle_intersection.h"
#include "recover/recover_sharp_edges.h"
#include "recover/untangle.h"
#include "recover/vertex_sharpen.h"
#include "tests/point_lookup.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

std::size_t shared_point_crossings(const PatchComplex& c) {
  MeshSoup s;
  s.positions = c.positions();
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f)
      if (!c.patch(i).is_deleted_face(f)) s.triangles.push_back(c.patch(i).face_points(f));
  return find_shared_contacts(s, 10.0, 1).point_crossings.size();
}

struct Result {
  UntangleReport report;
  std::size_t crossings_before = 0, crossings_after = 0;
};

// The grid's point (1,0) moved (in the plane) to (1, 0.85): the triangle (0,-1) (1,0) (0,0)
// then covers the upright triangle's trace (slope 0.8 < 0.85), a crossing beyond (0,0) that
// no counted pair sees; its reference is where it was.
Result untangled(bool shared_point_pairs) {
  PatchComplex c = PatchComplex::from_soup(test::grid_and_upright_triangle());
  REQUIRE(c.num_patches() == 2);
  const std::vector<Vec3> reference = c.positions();
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
  state.record_normals(c);
  const PointId p = test::required_point_at(c, Vec3(1.0, 0.0, 0.0));
  c.set_position(p, Vec3(1.0, 0.85, 0.0));
  Result r;
  r.crossings_before = shared_point_crossings(c);
  UntangleOptions o;
  o.shared_point_pairs = shared_point_pairs;
  r.report = untangle_self_intersections(c, state, reference, o);
  r.crossings_after = shared_point_crossings(c);
  c.validate();
  return r;
}

}  // namespace

TEST_CASE("recover: the untangling repairs a crossing beyond one shared point (sp15)") {
  const Result off = untangled(false);
  REQUIRE(off.crossings_before == 1);
  CHECK(off.report.pairs_before == 0);  // not seen: the two triangles share (0,0)
  CHECK(off.report.moves == 0);
  CHECK(off.crossings_after == 1);
  const Result on = untangled(true);
  CHECK(on.report.pairs_before == 1);
  CHECK(on.report.pairs_after == 0);
  CHECK(on.report.moves > 0);
  CHECK(on.crossings_after == 0);
}

TEST_CASE("recover: the untangling's shared-point test is on by default") {
  CHECK(RecoverOptions{}.untangle_shared_point);
  CHECK_FALSE(UntangleOptions{}.shared_point_pairs);  // the recoverer sets it
  CHECK_FALSE(UnfoldOptions{}.shared_point_pairs);
}

namespace {

// Three one-triangle patches (sp15b): a fin T = (0,0,0) (2,0,0) p on the x axis, with p
// at P = (1, 0.3, 1) and its reference at (1, 1.7, -0.6); a small horizontal triangle B at
// z = 0.7 that T crosses at P but not half way back (p at (1, 1, 0.2)); a triangle C in
// the plane y = 0.6 that T crosses half way back and from there on to the reference.
struct FinScene {
  PatchComplex complex;
  std::vector<Vec3> reference;
  PointId p = kInvalid;
};

FinScene fin_scene() {
  MeshSoup s;
  s.positions = {Vec3(0, 0, 0),      Vec3(2, 0, 0),       Vec3(1, 0.3, 1),     // T
                 Vec3(0.9, 0, 0.7),  Vec3(1.1, 0, 0.7),   Vec3(1, 0.45, 0.7),  // B
                 Vec3(0.9, 0.6, -0.5), Vec3(1.1, 0.6, -0.5), Vec3(1, 0.6, 0.4)};  // C
  s.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  s.triangle_patch = {0, 1, 2};
  s.patches = {PatchInfo{"fin", "outside", "a"}, PatchInfo{"b", "outside", "b"}, PatchInfo{"c", "outside", "c"}};
  FinScene f{PatchComplex::from_soup(s), {}, kInvalid};
  f.p = test::required_point_at(f.complex, Vec3(1, 0.3, 1));
  f.reference = f.complex.positions();
  f.reference[static_cast<std::size_t>(f.p)] = Vec3(1, 1.7, -0.6);
  return f;
}

bool crosses(const PatchComplex& c, const std::array<Vec3, 3>& other) {
  const Tri t = c.patch(0).face_points(0);
  return triangles_intersect({c.position(t[0]), c.position(t[1]), c.position(t[2])}, other);
}

const std::array<Vec3, 3> kB{Vec3(0.9, 0, 0.7), Vec3(1.1, 0, 0.7), Vec3(1, 0.45, 0.7)};
const std::array<Vec3, 3> kC{Vec3(0.9, 0.6, -0.5), Vec3(1.1, 0.6, -0.5), Vec3(1, 0.6, 0.4)};

UntangleReport untangle_fin(FinScene& f, bool undo_new_pairs, int undo_halvings) {
  MeshRecoveringState state;  // no normals recorded: a face may only not turn over
  UntangleOptions o;
  o.undo_new_pairs = undo_new_pairs;
  o.undo_halvings = undo_halvings;
  const UntangleReport r = untangle_self_intersections(f.complex, state, f.reference, o);
  f.complex.validate();
  return r;
}

}  // namespace

TEST_CASE("recover: the crossing repair's moves may not add a pair (sp15b, undo_new_pairs)") {
  {
    FinScene f = fin_scene();
    REQUIRE(crosses(f.complex, kB));
    REQUIRE_FALSE(crosses(f.complex, kC));
    const UntangleReport r = untangle_fin(f, false, 0);  // unguarded: B left, C crossed
    CHECK(r.pairs_before == 1);
    CHECK(r.pairs_after == 1);
    CHECK_FALSE(crosses(f.complex, kB));
    CHECK(crosses(f.complex, kC));
  }
  {
    FinScene f = fin_scene();
    const UntangleReport r = untangle_fin(f, true, 0);  // the move undone: B stays, no C
    CHECK(r.pairs_after == 1);
    CHECK(r.moves == 0);
    CHECK(f.complex.position(f.p) == Vec3(1, 0.3, 1));
    CHECK(crosses(f.complex, kB));
    CHECK_FALSE(crosses(f.complex, kC));
  }
  {
    FinScene f = fin_scene();
    // Halved once: p at (1, 0.65, 0.6), past B and short of C.
    const UntangleReport r = untangle_fin(f, true, 1);
    CHECK(r.pairs_after == 0);
    CHECK(r.moves == 1);
    CHECK((f.complex.position(f.p) - Vec3(1, 0.65, 0.6)).norm() < 1e-12);
    CHECK_FALSE(crosses(f.complex, kB));
    CHECK_FALSE(crosses(f.complex, kC));
  }
}

TEST_CASE("recover: the crossing repair's guard is off by default in UntangleOptions, set by the recoverer") {
  CHECK_FALSE(UntangleOptions{}.undo_new_pairs);
  CHECK(UntangleOptions{}.undo_halvings == 0);
}
