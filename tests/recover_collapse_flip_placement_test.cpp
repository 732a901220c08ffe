// EdgeCollapse's placement of two equally constrained ends (EdgeCollapseOptions::
// quadric_placement, session 10, issue 7's no-new-flip guarantee outside the bundled
// models): the paper merges them at the midpoint, which moves a rebuilt corner half an
// edge along a crease; with the quadric placement the end whose position lies on the
// planes of the triangles around both ends (Garland-Heckbert's quadric, area-weighted)
// stays where it is, and the midpoint is kept when it fits them best.
#include <doctest/doctest.h>

#include <algorithm>

#include "kernel/errors.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators_unseen.h"
#include "kernel/surface_nets.h"
#include "recover/edge_collapse.h"
#include "recover/recover_sharp_edges.h"
#include "tests/point_lookup.h"
#include "tests/scene_sampling.h"
#include "tests/test_shapes.h"

using namespace whet;
using whet::test::point_at;

namespace {

struct Run {
  EdgeCollapseReport report;
  PatchComplex complex;
};

// EdgeCollapse on the one sharp-region edge {a, b} of the unit cube with 3 x 3 squares a
// face (both ends sharp, one patch: equally constrained).
Run collapse_one_edge(const Vec3& a_at, const Vec3& b_at, bool quadric) {
  Run run;
  run.complex = PatchComplex::from_soup(test::cube_soup(3));
  PatchComplex& c = run.complex;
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
  o.quadric_placement = quadric;
  run.report = collapse_short_edges(c, state, o);
  c.garbage_collection();
  CHECK_NOTHROW(c.validate());
  return run;
}

}  // namespace

TEST_CASE("recover: EdgeCollapse keeps a corner in place when it merges it with a crease point") {
  const Vec3 corner(0, 0, 0), crease(1.0 / 3.0, 0, 0);
  // The paper's rule: the midpoint, so the cube's corner moves onto the crease.
  const Run paper = collapse_one_edge(corner, crease, false);
  REQUIRE(paper.report.collapsed == 1);
  CHECK(point_at(paper.complex, corner) == kInvalid);
  CHECK(point_at(paper.complex, 0.5 * (corner + crease)) != kInvalid);
  // The quadric placement: every plane around both ends passes through the corner.
  const Run quadric = collapse_one_edge(corner, crease, true);
  REQUIRE(quadric.report.collapsed == 1);
  CHECK(point_at(quadric.complex, corner) != kInvalid);
  CHECK(point_at(quadric.complex, crease) == kInvalid);
}

TEST_CASE("recover: EdgeCollapse's quadric placement keeps the midpoint on a crease") {
  // Two points of one crease: every position on the segment lies on all the planes; the
  // ends do not fit better than the midpoint, which stays the paper's choice.
  const Vec3 a(1.0 / 3.0, 0, 0), b(2.0 / 3.0, 0, 0);
  const Run quadric = collapse_one_edge(a, b, true);
  REQUIRE(quadric.report.collapsed == 1);
  CHECK(point_at(quadric.complex, 0.5 * (a + b)) != kInvalid);
}

TEST_CASE("recover: thin_rib at surface nets 64^3: no new flipped triangle at the rib's end corner") {
  // The case the rule was made for (docs/recover-notes.md, session 10): with the paper's midpoint
  // in the rounds, the corner where the rib's side wall, end face and the plate meet was
  // merged 0.44 ||e|| along the end face's rim, and a side triangle then lay nearer the
  // end face (94.8 degrees against the GT).
  const auto models = unseen_models();
  const BundledModel& rib = test::model_named(models, "thin_rib");
  const MeshSoup input = test::sample_scene_sn(rib.scene, 64);
  PatchComplex pc = PatchComplex::from_soup(input);
  auto flipped = [&](const MeshSoup& s) {
    const std::vector<char> f = flipped_triangles(weld_exact(s), weld_exact(rib.ground_truth));
    return std::count(f.begin(), f.end(), 1);
  };
  REQUIRE(flipped(pc.to_soup()) == 0);
  // The corner unit refit (session 20-21) changes which corner merges here: off in both runs,
  // so that this checks the corner rule.
  RecoverOptions defaults;
  defaults.corner_refit_deg = 0.0;
  const RecoverReport rep = recover_sharp_edges(pc, defaults);  // the rule is on by default (session 11)
  CHECK(rep.valid);
  CHECK(rep.topology_unchanged);
  CHECK(flipped(pc.to_soup()) == 0);
  // With the paper's midpoint the corner goes and the side triangle flips.
  PatchComplex paper = PatchComplex::from_soup(input);
  RecoverOptions midpoint;
  midpoint.collapse_keeps_corners = false;
  midpoint.corner_refit_deg = 0.0;
  recover_sharp_edges(paper, midpoint);
  CHECK(flipped(paper.to_soup()) > 0);
}

TEST_CASE("recover: EdgeCollapse takes a short edge between two sharp points only with pseudo_sharp_max_length") {
  // Two sharp points joined by an edge that is not a sharp-region edge (recognition did
  // not mark it): the paper's EdgeCollapse never sees it; the final clean-ups' does.
  for (const bool pseudo : {false, true}) {
    PatchComplex c = PatchComplex::from_soup(test::cube_soup(3));
    const PointId a = point_at(c, Vec3(1.0 / 3.0, 0, 0)), b = point_at(c, Vec3(2.0 / 3.0, 0, 0));
    REQUIRE(a != kInvalid);
    REQUIRE(b != kInvalid);
    MeshRecoveringState state;
    state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
    state.sharp_point[static_cast<std::size_t>(a)] = 1;
    state.sharp_point[static_cast<std::size_t>(b)] = 1;
    state.record_normals(c);
    state.record_input_normals(c);
    EdgeCollapseOptions o;
    o.max_length = 0.5;
    o.pseudo_sharp_max_length = pseudo ? 0.4 : 0.0;
    const EdgeCollapseReport r = collapse_short_edges(c, state, o);
    CHECK(r.collapsed == (pseudo ? 1u : 0u));
    c.garbage_collection();
    CHECK_NOTHROW(c.validate());
  }
}

TEST_CASE("recover: collapse_pseudo_sharp_rel must be finite and >= 0") {
  PatchComplex c = PatchComplex::from_soup(test::cube_soup(2));
  RecoverOptions o;
  o.collapse_pseudo_sharp_rel = -0.1;
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
}
