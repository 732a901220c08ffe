// The keel-sliver collapse's turn-over guard for its short collapses (RecoverOptions::
// keel_collapse_turn_guard, KeelCollapseOptions::short_turn_guard; session 21, ke21): with
// the corner unit refit (corner_refit_deg), the sweep's rd64r freeform took a new flipped
// triangle from a 0.37 ||e|| keel collapse that turned a strip triangle, already 63 degrees
// off its recorded normal, by 74 degrees more (130 / 124 degrees off its recorded / input
// normal), which the short collapses' own test (the triangle against itself) let through.
#include <doctest/doctest.h>

#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: no new flipped triangle on freeform at rounded 64^3 rotated 17 degrees with the corner refit (the keel turn guard)") {
  // The input of bench/other_samplers.sh's rd64r variant (bench/sampler_variants --res 64
  // --rotate 1,2,3,17 --rounded).
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("freeform", 64, rounded, Vec3(1, 2, 3), 17.0);
  auto run = [&](bool guard) {
    RecoverOptions o;
    o.corner_refit_deg = 5.5;
    o.keel_collapse_turn_guard = guard;
    return test::recover_and_compare(sweep.input, sweep.truth, o);
  };
  const test::Recovered without = run(false);
  const test::Recovered with = run(true);
  REQUIRE(without.quality.input.has_value());
  REQUIRE(with.quality.input.has_value());
  CHECK(without.quality.input->new_flipped == 1);
  CHECK(with.quality.input->new_flipped == 0);
  CHECK(with.report.keel_collapse.refused_turn > 0);
  CHECK(without.report.keel_collapse.refused_turn == 0);
  CHECK(with.report.topology_unchanged);
}
