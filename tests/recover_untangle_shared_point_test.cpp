// The untangling's crossings beyond a shared point (task sp15, session 15;
// UntangleOptions::shared_point_pairs, RecoverOptions::untangle_shared_point): a pair of
// triangles sharing exactly one point that cross beyond it is repaired like a counted
// self-intersection. docs/recover-notes.md "Shared-point crossings in the untangling
// (session 15, sp15)".
#include <doctest/doctest.h>

#include "kernel/patch_complex.h"
#include "kernel/shared_point_crossings.h"
#include "recover/recover_sharp_edges.h"
#include "recover/untangle.h"
#include "recover/vertex_sharpen.h"
#include "tests/point_lookup.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

// Patch 0: the square [-2,2]^2 at z = 0 in unit quads with the triangle (0,0)-(1,0)-(1,1)
// cut out. Patch 1: one upright triangle on (0,0,0) whose trace on z = 0 runs from there
// to (0.7, 0.56) inside the hole: it shares only that point with patch 0.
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
  PatchComplex c = PatchComplex::from_soup(grid_and_upright_triangle());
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
