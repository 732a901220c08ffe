// VertexSharpen's junction crossings undone in the rounds (RecoverOptions::
// sharpen_undo_junction_crossings, undo_crossing_moves with between_patches_only;
// session 11, task flpb11, issue 7's no-new-self-intersection guarantee in the
// other-samplers sweep).
#include <doctest/doctest.h>

#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

TEST_CASE("recover: no new self-intersection at mm_l_bracket's junctions, rotated 17 degrees at 64^3 (the sweep's mc64r)") {
  // The input of bench/other_samplers.sh's mc64r variant (bench/sampler_variants --res 64
  // --rotate 1,2,3,17).
  const test::SweepInput sweep = test::sweep_input("mm_l_bracket", 64, {}, Vec3(1, 2, 3), 17.0);
  auto new_pairs = [&](bool undo, RecoverReport* rep_out, bool untangle_shared_point = false,
                       double final_slivers_edge_rel = 0.0) {
    RecoverOptions o;
    o.sharpen_undo_junction_crossings = undo;
    o.untangle_shared_point = untangle_shared_point;
    o.final_slivers_edge_rel = final_slivers_edge_rel;
    const test::Recovered r = test::recover_and_compare(sweep.input, sweep.truth, o);
    CHECK(r.report.topology_unchanged);
    if (rep_out) *rep_out = r.report;
    CHECK(r.quality.input->new_flipped == 0);
    CHECK(r.quality.f1 > 0.99);
    return r.quality.input->new_self_intersections;
  };
  // Without: patch 0's sheet and patch 3's, one plane on either side of a junction, slid
  // over each other by round 1's VertexSharpen (7 pairs); the untangling leaves one.
  // (The untangling as it was before sp15b; with RecoverOptions::untangle_shared_point, the
  // default since, the crossing repair undoes moves that add a pair and leaves 3 of the 7:
  // the junction undo is needed all the more.)
  // These two without session 24's second sweep of the final sliver clean-ups (0 = off),
  // which takes one more pair apart: 0 and 2 with it (the second is the defaults' figure
  // without the undo).
  CHECK(new_pairs(false, nullptr) == 1);
  CHECK(new_pairs(false, nullptr, true) == 3);
  CHECK(new_pairs(false, nullptr, true, RecoverOptions{}.final_slivers_edge_rel) == 2);
  RecoverReport rep;
  CHECK(new_pairs(true, &rep, true, RecoverOptions{}.final_slivers_edge_rel) == 0);
  REQUIRE(!rep.rounds.empty());
  CHECK(rep.rounds.front().sharpen_crossings_undone > 0);
}
