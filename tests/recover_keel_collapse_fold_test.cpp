// The keel-sliver collapse's fold guard (recover/edge_collapse_keel.h,
// KeelCollapseOptions::fold_turn_deg; session 12, rim12): a collapse under the bent rule's
// longer limit may not turn a surviving triangle across the rim into a plane that is
// neither side's. Random seed 3 rand_poly_1 at rounded 64^3 (the quality harness's
// rounded64 of `whet make-models --set random --count 12 --seed 3`): two triangles at a
// 90-degree rim turned by about 40 degrees in one collapse each, 2 new flipped triangles
// at the end without the guard, 0 with it (docs/recover-notes.md, "Folds made by the
// keel-sliver collapse's bent rule").
#include <doctest/doctest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"
#include "kernel/shape_generators_random.h"
#include "recover/edge_collapse_keel.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

/// Random seed 3's rand_poly_1 sampled as the harness's rounded64, recovered with the fold
/// guard at `fold_turn_deg` (0 = off) and compared with its exact ground truth.
test::Recovered seed3_rand_poly_1(double fold_turn_deg) {
  const BundledModel model = test::random_model(3, "rand_poly_1");
  ResamplingOptions rounded;
  rounded.rounded = true;
  RecoverOptions o;
  o.keel_collapse_fold_turn_deg = fold_turn_deg;
  o.corner_refit_deg = 0.0;  // the corner unit refit (session 20-21) removes the fold by itself
  return test::recover_and_compare(resample_scene(model.scene, 64, rounded), model.ground_truth, o);
}

}  // namespace

TEST_CASE("recover: the keel-sliver collapse folds no triangle across a rim (random seed 3 rand_poly_1, rounded 64^3)") {
  const test::Recovered off = seed3_rand_poly_1(0.0);
  const test::Recovered on = seed3_rand_poly_1(RecoverOptions{}.keel_collapse_fold_turn_deg);
  CHECK(RecoverOptions{}.keel_collapse_fold_turn_deg > 0.0);  // on by default
  CHECK(off.report.keel_collapse.refused_fold == 0);
  CHECK(off.quality.input->new_flipped >= 1);  // 2 measured (the harness's row)
  CHECK(on.report.keel_collapse.refused_fold >= 1);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.report.topology_unchanged);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.005);
  CHECK(on.quality.normal_err_deg <= off.quality.normal_err_deg + 0.05);
}

TEST_CASE("keel-sliver collapse: the fold guard's angles must be finite and >= 0") {
  PatchComplex c;
  MeshRecoveringState state;
  KeelCollapseOptions o;
  o.cell = 1.0;
  o.fold_turn_deg = -1.0;
  CHECK_THROWS_AS(collapse_keel_slivers(c, state, o), InvalidInput);
  o.fold_turn_deg = 30.0;
  o.fold_recorded_deg = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(collapse_keel_slivers(c, state, o), InvalidInput);
  o.fold_recorded_deg = 60.0;
  CHECK(collapse_keel_slivers(c, state, o).candidates == 0);
}
