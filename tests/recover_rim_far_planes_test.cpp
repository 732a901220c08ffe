// The far-keel rim planes (recover/rim_far_planes.h, task rnd10): the points of a recovered
// edge go where the planes of the keel 3-6 ||e|| beside it meet. Rounded sampling rebuilds
// the pyramid's acute base edges (the 122-degree edges of docs/recover.md)
// 0.5-0.8 ||e|| inside the true ones, out of the 0.5 ||e|| window of recall_strict.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "kernel/errors.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"
#include "recover/rim_far_planes.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

// The unseen model `name` sampled at 64^3 as the quality harness does (rounded or not).
MeshSoup sampled_unseen(const std::string& name, bool rounded) {
  ResamplingOptions sampling;
  sampling.rounded = rounded;
  return test::harness_input(name, sampling, 64, /*unseen=*/true);
}

QualityReport recovered(const MeshSoup& input, double move_rel, RecoverReport& rep) {
  static const MeshSoup truth = test::unseen_truth("pyramid");
  RecoverOptions o;
  o.rim_far_planes_move_rel = move_rel;
  test::Recovered r = test::recover_and_compare(input, truth, o);
  r.complex.validate();
  rep = r.report;
  return r.quality;
}

}  // namespace

TEST_CASE("recover: far-keel planes put the rounded pyramid's acute rims back on the true edges") {
  const MeshSoup input = sampled_unseen("pyramid", true);
  RecoverReport on_rep, off_rep;
  const QualityReport on = recovered(input, 1.0, on_rep);
  const QualityReport off = recovered(input, 0.0, off_rep);
  CAPTURE(on.f1);
  CAPTURE(off.f1);
  CAPTURE(on.normal_err_deg);
  CAPTURE(off.normal_err_deg);
  REQUIRE(on.input.has_value());
  CHECK(off_rep.rim_far_planes.edge_points == 0);  // off: not run
  CHECK(on_rep.rim_far_planes.fitted > 0);
  CHECK(on_rep.rim_far_planes.moves > 0);
  // Measured: f1 0.619 -> 0.890, normal error 1.55 -> 1.21 degrees.
  CHECK(on.f1 > off.f1 + 0.15);
  CHECK(on.normal_err_deg < off.normal_err_deg);
  CHECK(on.e_mean < off.e_mean);
  CHECK(on.input->new_flipped == 0);
  CHECK(on.input->new_self_intersections == 0);
  CHECK(on_rep.topology_unchanged);
}

TEST_CASE("recover: far-keel planes leave marching cubes' pyramid as good or better") {
  // The faces reach the edge there: the far planes are the faces' own.
  const MeshSoup input = sampled_unseen("pyramid", false);
  RecoverReport on_rep, off_rep;
  const QualityReport on = recovered(input, 1.0, on_rep);
  const QualityReport off = recovered(input, 0.0, off_rep);
  REQUIRE(on.input.has_value());
  CHECK(on_rep.rim_far_planes.fitted > 0);
  CHECK(on.f1 >= off.f1 - 0.002);
  CHECK(on.normal_err_deg <= off.normal_err_deg);  // measured 0.47 -> 0.20 degrees
  CHECK(on.input->new_flipped == 0);
  CHECK(on.input->new_self_intersections == 0);
  CHECK(on_rep.topology_unchanged);
}

TEST_CASE("recover: far-keel planes check their options") {
  RecoverOptions o;
  o.rim_far_planes_move_rel = -1.0;
  const MeshSoup input = sampled_unseen("pyramid", false);
  PatchComplex c = PatchComplex::from_soup(input);
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
  MeshRecoveringState state;
  RimFarPlaneOptions r;  // mean_edge 0
  CHECK_THROWS_AS(move_rims_to_far_planes(c, state, r), InvalidInput);
  r.mean_edge = 1.0;
  r.far_rel = r.near_rel;
  CHECK_THROWS_AS(move_rims_to_far_planes(c, state, r), InvalidInput);
  r.far_rel = 6.0;
  r.max_turn_deg = 0.0;
  CHECK_THROWS_AS(move_rims_to_far_planes(c, state, r), InvalidInput);
}
