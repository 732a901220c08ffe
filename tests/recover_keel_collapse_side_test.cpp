// The keel-sliver collapse's side guard (recover/edge_collapse_keel.h,
// KeelCollapseOptions::side_flat_deg; session 13, fe13): at the points the region hold
// kept, a bent-rule collapse may not fan a crease point that lies inside a flat side over
// that side. Freeform at marching cubes 64^3 (the quality harness's mc64): e_mean 1.050x
// the input's without the guard, 1.009x with it, f1 and hausdorff unchanged
// (docs/recover-notes.md, "Freeform's e_mean at mc64").
#include <doctest/doctest.h>

#include <limits>

#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "recover/edge_collapse_keel.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: the keel-sliver collapse's side guard keeps freeform's end faces up (mc64 e_mean)") {
  const MeshSoup input = test::harness_input("freeform");
  const MeshSoup truth = test::bundled_truth("freeform");
  QualityOptions q;
  q.samples = 20000;
  q.count_self_intersections = false;
  const double input_e_mean = compare_quality(input, truth, q).e_mean;
  // The guard alone: ff14's options (session 14) off in both runs -- without the bent rule
  // at held points the guard has fewer collapses to judge (all defaults: off 7.90e-5,
  // on 7.87e-5).
  RecoverOptions base;
  base.sharpen_held_own_side_deg = 0.0;
  base.keel_collapse_held_bent = true;
  RecoverOptions o = base;
  o.keel_collapse_side_flat_deg = 0.0;
  const test::Recovered off = test::recover_and_compare(input, truth, o);
  const test::Recovered on = test::recover_and_compare(input, truth, base);
  CHECK(RecoverOptions{}.keel_collapse_side_flat_deg > 0.0);  // on by default
  CHECK(off.report.keel_collapse.refused_side == 0);
  CHECK(on.report.keel_collapse.refused_side >= 1);
  // On fe13's branch: off 1.050x the input's, on 1.009x. Merged with vol13's one-sided rim
  // planes (which move freeform's crease onto its end planes): off 0.931x, on 0.905x.
  CHECK(off.quality.e_mean > 1.015 * on.quality.e_mean);
  CHECK(on.quality.e_mean <= input_e_mean);
  CHECK(on.quality.hausdorff <= off.quality.hausdorff + 1e-5);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.001);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.report.topology_unchanged);
}

TEST_CASE("keel-sliver collapse: the side guard's angle must be in [0, 90]") {
  PatchComplex c;
  MeshRecoveringState state;
  KeelCollapseOptions o;
  o.cell = 1.0;
  o.side_flat_deg = -1.0;
  CHECK_THROWS_AS(collapse_keel_slivers(c, state, o), InvalidInput);
  o.side_flat_deg = 91.0;
  CHECK_THROWS_AS(collapse_keel_slivers(c, state, o), InvalidInput);
  o.side_flat_deg = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(collapse_keel_slivers(c, state, o), InvalidInput);
  o.side_flat_deg = 5.0;
  CHECK(collapse_keel_slivers(c, state, o).candidates == 0);
  RecoverOptions r;
  r.keel_collapse_side_flat_deg = 95.0;
  PatchComplex empty;
  CHECK_THROWS_AS(recover_sharp_edges(empty, r), InvalidInput);
}
