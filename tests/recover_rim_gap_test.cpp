// Single gaps in the far-keel rim moves (RimFarPlaneOptions::fill_gaps,
// RecoverOptions::rim_far_planes_fill_gaps; session 25). A point of a recovered edge fits its
// two far planes through the strip of its own edge's two faces; where one of those faces is
// a twisted strip triangle, the cone and the halves' flatness reject a side whose keel both
// chain neighbours fit. The neighbours then move onto the far planes (0.5-0.6 ||e|| out on
// rounded input) and the point stays inside: on random seed 2 rand_poly_5 at rounded 64^3
// the strip triangle between them turned 49 degrees, 96 from the truth (the row's one new
// flipped triangle since session 22). With the gap filled the point takes its neighbours'
// mean move, and only as far as no triangle around it turns by more than 20 degrees
// (RecoverOptions::rim_far_planes_fill_turn_deg; docs/recover-notes.md "Gaps in the
// far-keel rim moves (session 25)").
#include <doctest/doctest.h>

#include "kernel/resampling.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: filling single gaps in the far-keel rim moves removes the strip triangle turned over on random seed 2 rand_poly_5 (rounded64)") {
  const BundledModel m = test::random_model(2, "rand_poly_5");
  const MeshSoup input = test::rounded_input(m);
  RecoverOptions unfilled;
  unfilled.rim_far_planes_fill_gaps = false;
  const test::Recovered a = test::recover_and_compare(input, m.ground_truth, unfilled);
  const test::Recovered b = test::recover_and_compare(input, m.ground_truth, RecoverOptions{});
  REQUIRE(a.quality.input.has_value());
  REQUIRE(b.quality.input.has_value());
  MESSAGE("new flipped unfilled / filled: " << a.quality.input->new_flipped << " / " << b.quality.input->new_flipped
          << ", gaps filled " << a.report.rim_far_planes.gap_filled << " / " << b.report.rim_far_planes.gap_filled
          << " of " << b.report.rim_far_planes.edge_points << " edge points, normal error "
          << a.quality.normal_err_deg << " / " << b.quality.normal_err_deg);
  CHECK(RecoverOptions{}.rim_far_planes_fill_gaps);
  CHECK(a.report.rim_far_planes.gap_filled == 0);
  CHECK(b.report.rim_far_planes.gap_filled > 0);
  // A handful of points, not a second rule for the whole rim.
  CHECK(b.report.rim_far_planes.gap_filled * 50 < b.report.rim_far_planes.fitted);
  CHECK(a.quality.input->new_flipped == 1);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.quality.input->new_edge_folds == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.normal_err_deg <= a.quality.normal_err_deg * 1.01);
  // The report's mean move reads the fits alone: the same planned targets with or without
  // the fill (everything before the step is the same). Until session 26 it divided their
  // summed length by the moves kept after the smoothing, filled gaps included.
  CHECK(a.report.rim_far_planes.planned > 0);
  CHECK(a.report.rim_far_planes.planned == b.report.rim_far_planes.planned);
  CHECK(a.report.rim_far_planes.planned <= a.report.rim_far_planes.fitted);
  CHECK(a.report.rim_far_planes.mean_move > 0.0);
  CHECK(a.report.rim_far_planes.mean_move == doctest::Approx(b.report.rim_far_planes.mean_move).epsilon(1e-12));
}

TEST_CASE("recover: a rim gap's point keeps its triangles within 20 degrees of their turn: cylinder at rounded 48^3") {
  // bench/other_samplers.sh's rd48 variant. The first version moved a gap's point under the
  // other rim points' 45-degree bound; at the bottom rim one of its strip slivers, whose side
  // point stands 0.29 ||e|| from it, turned 43 degrees and ended 125 degrees from the truth.
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("cylinder", 48, rounded);
  RecoverOptions loose;
  loose.rim_far_planes_fill_turn_deg = 45.0;
  const test::Recovered a = test::recover_and_compare(sweep.input, sweep.truth, loose);
  const test::Recovered b = test::recover_and_compare(sweep.input, sweep.truth, RecoverOptions{});
  REQUIRE(a.quality.input.has_value());
  REQUIRE(b.quality.input.has_value());
  MESSAGE("new flipped with the gap's bound at 45 / 20 degrees: " << a.quality.input->new_flipped << " / "
          << b.quality.input->new_flipped << ", gaps filled " << b.report.rim_far_planes.gap_filled
          << ", rim moves clamped " << a.report.rim_far_planes.clamped << " / " << b.report.rim_far_planes.clamped);
  CHECK(RecoverOptions{}.rim_far_planes_fill_turn_deg == 20.0);
  CHECK(b.report.rim_far_planes.gap_filled > 0);
  CHECK(a.quality.input->new_flipped == 1);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.report.topology_unchanged);
}
