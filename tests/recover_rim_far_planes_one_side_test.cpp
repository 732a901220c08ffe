// One-sided far-keel rim planes (recover/rim_far_planes.h RimFarPlaneOptions::one_side,
// session 13, task vol13): a rim point whose one side is narrower than the 3-6 ||e||
// strip (the flanges' edge faces of the L bracket) still moves, along that side's face,
// onto the other side's far plane. Rounded sampling rebuilds those rims inside the true
// edges; without the rule the bracket's rims stay there (120 of 577 rim points moved).
#include <doctest/doctest.h>

#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: one-sided far-keel planes give the rounded L bracket's narrow rims back their volume") {
  ResamplingOptions sampling;
  sampling.rounded = true;
  const MeshSoup input = test::harness_input("mm_l_bracket", sampling);  // the harness's rounded64
  const MeshSoup truth = test::bundled_truth("mm_l_bracket");
  RecoverOptions on_options, off_options;
  on_options.rim_far_planes_one_side = true;
  off_options.rim_far_planes_one_side = false;
  const test::Recovered on = test::recover_and_compare(input, truth, on_options);
  const test::Recovered off = test::recover_and_compare(input, truth, off_options);
  on.complex.validate();
  REQUIRE(on.quality.volume_ratio.has_value());
  REQUIRE(off.quality.volume_ratio.has_value());
  CAPTURE(*on.quality.volume_ratio);
  CAPTURE(*off.quality.volume_ratio);
  CAPTURE(on.quality.normal_err_deg);
  CAPTURE(off.quality.normal_err_deg);
  CHECK(off.report.rim_far_planes.one_sided == 0);
  CHECK(on.report.rim_far_planes.one_sided > 0);
  CHECK(on.report.rim_far_planes.moves > 2 * off.report.rim_far_planes.moves);
  // Measured: rim points moved 120 -> 436, volume 0.9752 -> 0.9781 of the truth's,
  // normal error 3.021 -> 2.800 deg, f1 0.978 -> 0.982.
  CHECK(*on.quality.volume_ratio > *off.quality.volume_ratio + 0.002);
  CHECK(on.quality.normal_err_deg < off.quality.normal_err_deg - 0.1);
  CHECK(on.quality.f1 >= off.quality.f1);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.report.topology_unchanged);
}
