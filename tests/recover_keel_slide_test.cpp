// The keel-sliver collapse's slide (RecoverOptions::keel_collapse_slide_rel; sessions 22-23,
// kg22 / kh23): a collapse under the bent rule's longer limit that would leave a triangle
// of three sharp corners more than 20 degrees from its recorded normal moves the kept
// point along its recovered edge's own curve (a quadratic fitted to the edge chain through
// it) to the place that brings those triangles nearest their recorded normals. On the
// sweep's rd64r cylinder, three such collapses (2.1-2.9 x the short limit) turned cap and
// wall strip triangles by 7-32 degrees into triangles of three sharp corners that ended
// 95-120 degrees from the truth: the row's three new flipped triangles; with the slide one
// is left. kg22's slide along the line through the two edge neighbours (a chord on a round
// rim) made one new flipped triangle on the sweep's mc48 cylinder, which the curve does
// not (docs/recover-notes.md, sessions 22 and 23). Since session 25 the bound is 0.7 (with
// the far-keel rim gaps filled) and the count is 0: the wall sliver at the rim goes. The
// count is the harness's, a difference when the mesh changed: one cap triangle turned by a
// longer collapse stays flipped, and the input's one flipped triangle, elsewhere, is gone.
// The rd64r case runs with the rim chains' spurs kept (rim_far_planes_prune_spurs false):
// since session 26 pruning them removes that cap triangle and leaves no flipped triangle at
// any of these bounds (tests/recover_rim_spur_test.cpp), which would hide what the slide does.
// For the same reason it runs without the rounds' keel needles (round_keel_needle_ratio 0,
// session 27), which take 3 / 1 to 2 / 0 at bounds 0 / 0.5.
#include <doctest/doctest.h>

#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

test::Recovered run(const test::SweepInput& sweep, double slide_rel) {
  RecoverOptions o;
  o.keel_collapse_slide_rel = slide_rel;
  o.rim_far_planes_prune_spurs = false;
  o.round_keel_needle_ratio = 0.0;
  return test::recover_and_compare(sweep.input, sweep.truth, o);
}

}  // namespace

TEST_CASE("recover: the keel collapse's slide takes the new flipped count on cylinder at rounded 64^3 rotated 17 degrees from 3 to 0") {
  // The input of bench/other_samplers.sh's rd64r variant (bench/sampler_variants --res 64
  // --rotate 1,2,3,17 --rounded).
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("cylinder", 64, rounded, Vec3(1, 2, 3), 17.0);
  CHECK(RecoverOptions{}.keel_collapse_slide_rel == 0.7);
  CHECK(RecoverOptions{}.keel_collapse_slide_deg == 20.0);
  const test::Recovered before = run(sweep, 0.0);
  const test::Recovered half = run(sweep, 0.5);  // sessions 23-24's bound
  const test::Recovered now = run(sweep, 0.7);
  REQUIRE(before.quality.input.has_value());
  REQUIRE(half.quality.input.has_value());
  REQUIRE(now.quality.input.has_value());
  MESSAGE("new flipped with bound 0 / 0.5 / 0.7: " << before.quality.input->new_flipped << " / "
          << half.quality.input->new_flipped << " / " << now.quality.input->new_flipped << ", slides "
          << half.report.keel_collapse.slid << " / " << now.report.keel_collapse.slid);
  CHECK(before.quality.input->new_flipped == 3);
  CHECK(half.quality.input->new_flipped == 1);
  CHECK(now.quality.input->new_flipped == 0);
  CHECK(before.report.keel_collapse.slid == 0);
  CHECK(now.report.keel_collapse.slid > 0);
  CHECK(now.quality.input->new_self_intersections == 0);
  CHECK(now.quality.input->new_edge_folds == 0);
  CHECK(now.report.topology_unchanged);
}

TEST_CASE("recover: the keel collapse's slide keeps cylinder at marching cubes 48^3 free of new flipped triangles") {
  // bench/other_samplers.sh's mc48 variant: kg22's slide along the chord through the two
  // edge neighbours moved a top-rim point away from the rim point it shared a short edge
  // with, so the final EdgeCollapse no longer merged them and a cap triangle past the rim
  // stayed (1 new flipped); along the edge's own curve none.
  const test::SweepInput sweep = test::sweep_input("cylinder", 48, ResamplingOptions{});
  const test::Recovered now = test::recover_and_compare(sweep.input, sweep.truth, RecoverOptions{});
  REQUIRE(now.quality.input.has_value());
  CHECK(now.report.keel_collapse.slid > 0);
  CHECK(now.quality.input->new_flipped == 0);
  CHECK(now.quality.input->new_self_intersections == 0);
  CHECK(now.report.topology_unchanged);
}
