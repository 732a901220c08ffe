// The keel-sliver collapse's intersection guard on pairs of two patches that share one
// point (RecoverOptions::keel_collapse_shared_point, KeelCollapseOptions::
// shared_point_crossings; session 14, si14). Random seed 3 rand_mm_4 and seed 4 rand_mm_1
// at mc64 (the quality harness's mc64 of `whet make-models --set random --count 12 --seed
// S`): a collapse makes a triangle cross a neighbouring patch's triangle beyond the one
// point they share, which count_self_intersections does not count; the final MeshSlicing
// then splits the shared-point triangle, and one half crosses without sharing a point: 1
// new self-intersecting pair each without the test, 0 with it, and no shared-point
// crossing left (docs/recover-notes.md, "Shared-point crossings, counted and prevented").
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"
#include "kernel/shape_generators_random.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

/// Random model `name` of seed `seed` sampled as the harness's mc64, recovered with the
/// shared-point test `mode` and compared with its exact ground truth.
test::Recovered random_mc64(unsigned seed, const std::string& name, int mode) {
  const BundledModel model = test::random_model(seed, name);
  RecoverOptions o;
  o.keel_collapse_shared_point = mode;
  // The keel turn guard (session 21) refuses these crossing collapses by itself (the
  // crossing triangle also turns over against its recorded and input normals), and the
  // corner unit refit changes the field: both off, so that this checks the shared-point test.
  o.keel_collapse_turn_guard = false;
  o.corner_refit_deg = 0.0;
  // Session 24's second sweep of the final sliver clean-ups takes the crossing pair apart
  // later on by itself (0 without the test): off too.
  o.final_slivers_edge_rel = 0.0;
  return test::recover_and_compare(resample_scene(model.scene, 64, ResamplingOptions{}), model.ground_truth, o);
}

}  // namespace

TEST_CASE("recover: the keel-sliver collapse makes no crossing beyond a point two patches share (random mc64 seed 3 rand_mm_4, seed 4 rand_mm_1)") {
  CHECK(RecoverOptions{}.keel_collapse_shared_point == 1);  // across patches, by default
  for (const auto& [seed, name] : {std::pair<unsigned, std::string>{3, "rand_mm_4"}, {4, "rand_mm_1"}}) {
    CAPTURE(name);
    const test::Recovered off = random_mc64(seed, name, 0);
    const test::Recovered on = random_mc64(seed, name, 1);
    CHECK(off.quality.input->new_self_intersections >= 1);  // 1 measured (the harness's row)
    CHECK(off.quality.shared_point_crossings >= 1);         // 2 measured
    CHECK(on.quality.input->new_self_intersections == 0);
    CHECK(on.quality.shared_point_crossings == 0);
    CHECK(on.report.keel_collapse.refused_intersection > off.report.keel_collapse.refused_intersection);
    CHECK(on.quality.input->new_flipped == 0);
    CHECK(on.report.topology_unchanged);
    CHECK(on.quality.f1 >= off.quality.f1 - 0.002);
  }
}
