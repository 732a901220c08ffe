// EdgeCollapse's corner rule only at corners (EdgeCollapseOptions::corner_min_share,
// RecoverOptions::collapse_corner_share; task flpa11, session 11, issue 7's no-new-flip
// guarantee). Session 10's quadric placement keeps an end in place whenever its position
// lies on the planes around both ends; that is also true of a crease point beside a point
// off its crease, and on the rounded cylinder (64^3) keeping such rim points changed which
// rim points the far-keel planes then fitted: 2 new flipped cap-side triangles. Only a
// corner (the third eigenvalue of its triangles' normal tensor) stays now.
#include <doctest/doctest.h>

#include <algorithm>

#include "kernel/errors.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
#include "recover/edge_collapse.h"
#include "recover/recover_sharp_edges.h"
#include "tests/point_lookup.h"
#include "tests/scene_sampling.h"
#include "tests/test_shapes.h"

using namespace whet;
using whet::test::point_at;

namespace {

// EdgeCollapse with the quadric placement on the one sharp-region edge {a, b} of the unit
// cube with 3 x 3 squares a face (both ends sharp, one patch: equally constrained).
PatchComplex collapse_one_edge(const Vec3& a_at, const Vec3& b_at, double corner_min_share) {
  PatchComplex c = PatchComplex::from_soup(test::cube_soup(3));
  const PointId a = point_at(c, a_at), b = point_at(c, b_at);
  REQUIRE(a != kInvalid);
  REQUIRE(b != kInvalid);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
  state.sharp_point[static_cast<std::size_t>(a)] = 1;
  state.sharp_point[static_cast<std::size_t>(b)] = 1;
  state.add_sharp_edge(a, b);
  state.record_normals(c);
  state.record_input_normals(c);
  EdgeCollapseOptions o;
  o.max_length = 0.5;
  o.quadric_placement = true;
  o.corner_min_share = corner_min_share;
  const EdgeCollapseReport r = collapse_short_edges(c, state, o);
  CHECK(r.collapsed == 1);
  c.garbage_collection();
  CHECK_NOTHROW(c.validate());
  return c;
}

}  // namespace

TEST_CASE("recover: the corner rule keeps a crease point in place only without corner_min_share") {
  // A point of the cube's bottom edge and a point of the bottom face next to it: the
  // crease point lies on every plane around both (quadric error 0, the midpoint's is not),
  // so session 10's rule keeps it; it is no corner (its triangles' normals span two
  // directions), so with corner_min_share the paper's midpoint.
  const Vec3 crease(1.0 / 3.0, 0, 0), face(1.0 / 3.0, 1.0 / 3.0, 0);
  const PatchComplex any_end = collapse_one_edge(crease, face, 0.0);
  CHECK(point_at(any_end, crease) != kInvalid);
  CHECK(point_at(any_end, face) == kInvalid);
  const PatchComplex corners_only = collapse_one_edge(crease, face, 0.1);
  CHECK(point_at(corners_only, crease) == kInvalid);
  CHECK(point_at(corners_only, face) == kInvalid);
  CHECK(point_at(corners_only, 0.5 * (crease + face)) != kInvalid);
}

TEST_CASE("recover: the corner rule still keeps a corner with corner_min_share") {
  // The cube's corner (three faces) beside a point of one of its edges stays where it is.
  const Vec3 corner(0, 0, 0), crease(1.0 / 3.0, 0, 0);
  for (const double share : {0.0, 0.1, 0.3}) {
    CAPTURE(share);
    const PatchComplex c = collapse_one_edge(corner, crease, share);
    CHECK(point_at(c, corner) != kInvalid);
    CHECK(point_at(c, crease) == kInvalid);
  }
}

TEST_CASE("recover: rounded cylinder at 64^3: the corner rule with the far-keel planes flips no triangle") {
  // The bundled harness's rounded64 input of the cylinder. With session 10's rule (any end
  // that fits the planes) and the far-keel rim planes, 2 cap-side triangles beside the
  // bottom rim counted as flipped against the GT (91.6-91.8 degrees); the cylinder has no
  // corner, so with the default corner share the rule keeps nothing there.
  const std::vector<BundledModel> models = bundled_models();
  const BundledModel& m = test::model_named(models, "cylinder");
  const Bounds b = scene_bounds(m.scene);
  MultiMaterialOptions mm;
  mm.rounded = true;
  mm.label_function = [&](const Vec3& p) { return m.scene.label_at(p); };
  const MeshSoup input =
      extract_multi_material(sample_scene_labels(m.scene, grid_for_bounds(b.min, b.max, 64, 2)), mm);
  const MeshSoup truth = weld_exact(m.ground_truth);
  auto flipped = [&](const PatchComplex& c) {
    const std::vector<char> f = flipped_triangles(weld_exact(c.to_soup()), truth);
    return std::count(f.begin(), f.end(), 1);
  };
  REQUIRE(flipped(PatchComplex::from_soup(input)) == 0);
  RecoverOptions defaults;
  REQUIRE(defaults.collapse_keeps_corners);
  PatchComplex c = PatchComplex::from_soup(input);
  const RecoverReport rep = recover_sharp_edges(c, defaults);
  CHECK(rep.valid);
  CHECK(rep.topology_unchanged);
  CHECK(flipped(c) == 0);
  RecoverOptions any_end;
  any_end.collapse_corner_share = 0.0;
  PatchComplex s10 = PatchComplex::from_soup(input);
  recover_sharp_edges(s10, any_end);
  CHECK(flipped(s10) > 0);
}

TEST_CASE("recover: collapse_corner_share must be in [0, 1]") {
  for (const double bad : {-0.1, 1.5}) {
    PatchComplex c = PatchComplex::from_soup(test::cube_soup(2));
    RecoverOptions o;
    o.collapse_corner_share = bad;
    CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
  }
}
