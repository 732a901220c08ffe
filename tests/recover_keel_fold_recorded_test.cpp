// The keel-sliver collapse's fold guard at its recorded limit of 55 degrees
// (RecoverOptions::keel_collapse_fold_recorded_deg, 60 until session 22, kf22): on the
// sweep's rd64r cylinder a collapse under the bent rule's longer limit (2.9 ||e|| of the
// short one) turned a wall triangle at the bottom rim by 32 degrees, from 27 to 59
// degrees off its recorded normal, into a triangle of three sharp corners that ended 124
// degrees from the bottom face: one of the row's three new flipped triangles. At 60 the
// guard let it through by one degree (docs/recover-notes.md, session 22, kf22).
#include <doctest/doctest.h>

#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: the keel fold guard's recorded limit of 55 degrees removes a new flipped triangle on cylinder at rounded 64^3 rotated 17 degrees") {
  // The input of bench/other_samplers.sh's rd64r variant (bench/sampler_variants --res 64
  // --rotate 1,2,3,17 --rounded).
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("cylinder", 64, rounded, Vec3(1, 2, 3), 17.0);
  auto run = [&](double recorded_deg) {
    RecoverOptions o;
    o.keel_collapse_fold_recorded_deg = recorded_deg;
    return test::recover_and_compare(sweep.input, sweep.truth, o);
  };
  CHECK(RecoverOptions{}.keel_collapse_fold_recorded_deg == 55.0);
  const test::Recovered before = run(60.0);
  const test::Recovered now = run(55.0);
  REQUIRE(before.quality.input.has_value());
  REQUIRE(now.quality.input.has_value());
  CHECK(before.quality.input->new_flipped == 3);
  CHECK(now.quality.input->new_flipped == 2);
  CHECK(now.report.keel_collapse.refused_fold > before.report.keel_collapse.refused_fold);
  CHECK(now.quality.input->new_self_intersections == 0);
  CHECK(now.quality.input->new_edge_folds == 0);
  CHECK(now.report.topology_unchanged);
}
