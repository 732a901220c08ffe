// The sliver clean-ups after the mesh-recovering loop with a second sweep at a higher edge
// limit (RecoverOptions::final_slivers_edge_rel, 0.08 x ||e|| since session 24, after the
// sweep at slivers.max_edge_rel, 0.05). MeshSlicing and EdgeCollapse leave
// flat caps whose apex stands a little higher over the opposite edge than the sampler's
// slivers; random seed 3 rand_poly_1 at rounded 64^3 kept one at 0.054 ||e|| on a recovered
// edge, turned over against the truth (docs/recover-notes.md "..., class C, fifth part").
#include <doctest/doctest.h>

#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: the final sliver clean-ups' second sweep at 0.08 mean edges takes a flat cap turned over on random seed 3 rand_poly_1 (rounded64)") {
  const BundledModel m = test::random_model(3, "rand_poly_1");
  const MeshSoup input = test::rounded_input(m);
  // Since session 25 the far-keel rim gaps are filled, and the cap is no longer made: both
  // runs leave them unfilled so that the second sweep has its cap to take.
  RecoverOptions second;
  second.rim_far_planes_fill_gaps = false;
  RecoverOptions first = second;
  first.final_slivers_edge_rel = 0.0;  // no second sweep: the first clean-up's limit, 0.05, alone
  const test::Recovered a = test::recover_and_compare(input, m.ground_truth, first);
  const test::Recovered b = test::recover_and_compare(input, m.ground_truth, second);
  MESSAGE("new flipped with 0.05 / 0.08: " << a.quality.input->new_flipped << " / " << b.quality.input->new_flipped
          << ", final slivers collapsed " << a.report.final_slivers.collapsed << " / "
          << b.report.final_slivers.collapsed << ", caps split " << a.report.final_slivers.caps_split << " / "
          << b.report.final_slivers.caps_split << ", hausdorff " << a.quality.hausdorff << " / " << b.quality.hausdorff);
  CHECK(RecoverOptions{}.final_slivers_edge_rel == 0.08);
  CHECK(a.quality.input->new_flipped == 1);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.report.final_slivers.collapsed > a.report.final_slivers.collapsed);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.hausdorff <= a.quality.hausdorff + 0.1 * b.report.mean_edge);  // collapses of at most 0.08 ||e||
}

TEST_CASE("recover: one sweep at 0.08 alone left two triangles turned over on unseen thin_rib mc64; the second sweep none") {
  // Session 24: the first version swept once at 0.08; its collapses in another order left
  // a tangle of coincident points at the rib's end with two triangles turned over.
  const MeshSoup input = test::harness_input("thin_rib", {}, 64, /*unseen=*/true);
  const test::Recovered b = test::recover_and_compare(input, test::unseen_truth("thin_rib"), RecoverOptions{});
  MESSAGE("new flipped " << b.quality.input->new_flipped << ", final slivers collapsed (both sweeps) "
          << b.report.final_slivers.collapsed << ", hausdorff " << b.quality.hausdorff << " (input "
          << test::input_quality(input, test::unseen_truth("thin_rib")).hausdorff << ")");
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.report.topology_unchanged);
}
