// Single-edge spurs in the far-keel rim chains (RimFarPlaneOptions::prune_spurs,
// RecoverOptions::rim_far_planes_prune_spurs; session 26). A sliver beside a rim, nearly on
// edge between a rim point and a side point, makes that edge sharp: a spur of one edge off
// the rim chain. As a chain end it held every rim point within 3 ||e|| where it was. On
// the sweep's rd64r cylinder one such rim point stayed 0.19 ||e|| up the wall, the rim edge
// to it tilted 16 degrees off the rim, and after the keel collapse took the sliver the cap
// triangle over that edge ended 96 degrees from the truth: the one flipped triangle sessions
// 22-25 left (the harness read 0 new only because the input's one flipped triangle,
// elsewhere, is gone). With the spur pruned the rim point moves onto the far planes' line.
#include <doctest/doctest.h>

#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: pruning single-edge spurs from the rim chains leaves cylinder at rounded 64^3 rotated 17 degrees with no flipped triangle") {
  // The input of bench/other_samplers.sh's rd64r variant (bench/sampler_variants --res 64
  // --rotate 1,2,3,17 --rounded).
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("cylinder", 64, rounded, Vec3(1, 2, 3), 17.0);
  RecoverOptions kept;
  kept.rim_far_planes_prune_spurs = false;
  const test::Recovered a = test::recover_and_compare(sweep.input, sweep.truth, kept);
  const test::Recovered b = test::recover_and_compare(sweep.input, sweep.truth, RecoverOptions{});
  REQUIRE(a.quality.input.has_value());
  REQUIRE(b.quality.input.has_value());
  MESSAGE("flipped with spurs kept / pruned: " << a.quality.flipped << " / " << b.quality.flipped << " (input "
          << b.quality.input->flipped_input << "), spurs pruned " << b.report.rim_far_planes.spurs_pruned
          << ", rim points fitted " << a.report.rim_far_planes.fitted << " / " << b.report.rim_far_planes.fitted
          << ", f1 " << a.quality.f1 << " / " << b.quality.f1);
  CHECK(RecoverOptions{}.rim_far_planes_prune_spurs);
  CHECK(a.report.rim_far_planes.spurs_pruned == 0);
  CHECK(b.report.rim_far_planes.spurs_pruned > 0);
  // The triangle counted, not the difference: the input's own flipped triangle is gone in both.
  CHECK(b.quality.input->flipped_input == 1);
  CHECK(a.quality.flipped == 1);
  CHECK(b.quality.flipped == 0);
  // The rim points the spurs held are fitted now.
  CHECK(b.report.rim_far_planes.fitted > a.report.rim_far_planes.fitted);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.quality.input->new_edge_folds == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.f1 >= a.quality.f1);
  CHECK(b.quality.normal_err_deg <= a.quality.normal_err_deg);
}
