// The collapses after the mesh-recovering loop tested for crossings beyond a shared point
// (task sp16, session 16): RecoverOptions::final_slivers_shared_point (the final sliver
// clean-ups' intersection guard, SliverCleanupOptions::shared_point_crossings) and
// RecoverOptions::final_collapse_shared_point (the final EdgeCollapse's,
// EdgeCollapseOptions::shared_point_crossings). Unseen knife_wedge at rounded64 (one
// patch): the final sliver clean-up collapses the tiny triangles of a tangle and leaves two
// of them crossing beyond the point they then share (2 shared-point crossings without the
// test; RecoverOptions::final_slivers_shared_point 2, not the default). mm_sandwich at the sweep's mc64s (grid shifted by (0.37, 0.21, 0.5) cells): the
// final EdgeCollapse merges a junction edge and leaves a triangle of outside|bottom crossing
// two of bottom|core beyond the point they share, which the sliver clean-up after it would
// make again (2 without the tests). docs/recover-notes.md "Shared-point crossings made by
// the final collapses (session 16, sp16)".
#include <doctest/doctest.h>

#include <string>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/resampling.h"
#include "recover/edge_collapse.h"
#include "recover/recover_sharp_edges.h"
#include "recover/sliver_cleanup.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

/// The sweep's mc64s input of a bundled model (bench/sampler_variants --res 64 --shift
/// 0.37,0.21,0.5), read back with exact welding as `whet recover` reads it.
test::SweepInput shifted_mc64(const std::string& name) {
  return test::sweep_input(name, 64, ResamplingOptions{}, Vec3::UnitZ(), 0.0, Vec3(0.37, 0.21, 0.5));
}

RecoverOptions with_modes(int slivers, int collapse) {
  RecoverOptions o;
  o.final_slivers_shared_point = slivers;
  o.final_collapse_shared_point = collapse;
  o.final_slivers_retry = false;  // the modes alone (kw17's retry runs mode 2 where they leave a crossing)
  return o;
}

}  // namespace

TEST_CASE("recover: the final EdgeCollapse and sliver clean-ups leave no crossing beyond a point two patches share (mm_sandwich mc64s)") {
  CHECK(RecoverOptions{}.final_slivers_shared_point == 1);  // pairs of two patches, by default
  CHECK(RecoverOptions{}.final_collapse_shared_point == 1);
  CHECK(SliverCleanupOptions{}.shared_point_crossings == 0);
  CHECK(EdgeCollapseOptions{}.shared_point_crossings == 0);
  const test::SweepInput in = shifted_mc64("mm_sandwich");
  const test::Recovered off = test::recover_and_compare(in.input, in.truth, with_modes(0, 0));
  const test::Recovered on = test::recover_and_compare(in.input, in.truth, RecoverOptions{});
  CHECK(off.quality.shared_point_crossings >= 1);  // 2 measured (the sweep's row)
  CHECK(on.quality.shared_point_crossings == 0);
  CHECK(on.report.cleanup.collapse.refused_intersection > off.report.cleanup.collapse.refused_intersection);
  CHECK(on.quality.self_intersections == 0);
  CHECK(on.quality.input->new_flipped <= off.quality.input->new_flipped);
  CHECK(on.report.topology_unchanged);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.002);
  // Only the final EdgeCollapse's test: the sliver clean-up after it makes the pair again.
  const test::Recovered collapse_only = test::recover_and_compare(in.input, in.truth, with_modes(0, 1));
  CHECK(collapse_only.quality.shared_point_crossings >= 1);
}

TEST_CASE("recover: final_slivers_shared_point 2 removes the crossing beyond a shared point on one patch (unseen knife_wedge rounded64)") {
  CHECK(RecoverOptions{}.final_slivers_edge_rel > 0.0);
  // Not the default: on the sweep's sn48 forming_plate (one patch) it made 5 new flipped
  // triangles (docs/recover-notes.md, sp16).
  ResamplingOptions rounded;
  rounded.rounded = true;
  const MeshSoup input = test::harness_input("knife_wedge", rounded, 64, true);
  const MeshSoup truth = test::unseen_truth("knife_wedge");
  // Session 24's second sweep of the final clean-ups (RecoverOptions::final_slivers_edge_rel)
  // takes this tangle apart before the pair can cross (0 crossings with the default modes);
  // without it the mesh is session 16's, where the mode is measured.
  RecoverOptions default_modes = with_modes(1, 1), every_pair = with_modes(2, 1);
  default_modes.final_slivers_edge_rel = every_pair.final_slivers_edge_rel = 0.0;
  const test::Recovered off = test::recover_and_compare(input, truth, default_modes);
  const test::Recovered on = test::recover_and_compare(input, truth, every_pair);
  CHECK(off.quality.shared_point_crossings >= 1);  // 2 measured (the harness's row)
  CHECK(on.quality.shared_point_crossings == 0);
  CHECK(on.quality.self_intersections == 0);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.report.topology_unchanged);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.01);
}

TEST_CASE("collapse_slivers: shared_point_crossings outside 0..2 is refused") {
  PatchComplex c = test::one_triangle_complex();
  SliverCleanupOptions o;
  o.shared_point_crossings = 3;
  CHECK_THROWS_AS(collapse_slivers(c, 1.0, o), InvalidInput);
  o.shared_point_crossings = -1;
  CHECK_THROWS_AS(collapse_slivers(c, 1.0, o), InvalidInput);
}
