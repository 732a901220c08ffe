// Corners from the chains' far planes (RimFarPlaneOptions::corners_only,
// RecoverOptions::rim_far_planes_corners; session 28). The far-keel rim planes move the
// points of a recovered edge onto the line where the keel's planes beside it meet, but not
// the chain ends nor the points within 3 ||e|| of them: on rounded input the corners and
// the edge beside them stayed 0.3-0.55 ||e|| inside the truth while the rest of the rim came
// out. After the final clean-ups a corner now goes to the point nearest its chains' far
// planes, and the chain points beside it onto their chain's line.
#include <doctest/doctest.h>

#include <algorithm>
#include <limits>
#include <string>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/recover_sharp_edges.h"
#include "recover/rim_far_planes.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

struct CornerDistances {
  double mean = 0.0, max = 0.0;  // x the result's mean edge
};

// For each vertex of `truth` (rotated_cube's truth has its 8 corners only), the distance to
// the nearest point of the result, in the result's mean edges.
CornerDistances corner_distances(const PatchComplex& result, const MeshSoup& truth) {
  const double e = mean_edge_length(result);
  CornerDistances d;
  for (const Vec3& corner : truth.positions) {
    double best = std::numeric_limits<double>::infinity();
    for (PointId p = 0; p < result.points_size(); ++p)
      if (result.kind(p) != PointKind::Unused) best = std::min(best, (result.position(p) - corner).norm());
    d.mean += best / e;
    d.max = std::max(d.max, best / e);
  }
  d.mean /= static_cast<double>(truth.positions.size());
  return d;
}

}  // namespace

TEST_CASE("recover: corners from the chains' far planes put rotated_cube's rounded corners on the truth") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const MeshSoup input = test::harness_input("rotated_cube", rounded);
  const MeshSoup truth = test::bundled_truth("rotated_cube");
  REQUIRE(truth.positions.size() == 8);
  RecoverOptions off;
  off.rim_far_planes_corners = false;
  const test::Recovered a = test::recover_and_compare(input, truth, off);
  const test::Recovered b = test::recover_and_compare(input, truth, RecoverOptions{});
  b.complex.validate();
  const CornerDistances da = corner_distances(a.complex, truth), db = corner_distances(b.complex, truth);
  const RimFarPlaneReport& r = b.report.corner_far_planes;
  MESSAGE("corner distance mean / max (x mean edge), off: " << da.mean << " / " << da.max << ", on: " << db.mean
          << " / " << db.max << "; corners " << r.corners << ", planned " << r.corners_planned << ", chain points "
          << r.corner_chain_points << "; f1 " << a.quality.f1 << " / " << b.quality.f1 << ", hausdorff "
          << a.quality.hausdorff << " / " << b.quality.hausdorff);
  CHECK(RecoverOptions{}.rim_far_planes_corners);
  CHECK(a.report.corner_far_planes.corners == 0);  // off: not run
  // Measured: 8 corners planned; mean 0.55 -> 0.15, max 0.74 -> 0.17 mean edges.
  CHECK(r.corners_planned >= 8);
  CHECK(r.corner_chain_points > 0);
  CHECK(da.mean > 0.4);
  CHECK(db.mean < 0.25);
  CHECK(db.max < 0.3);
  // Measured: f1 0.991 -> 1.000, hausdorff 0.0055 -> 0.0034 (the farthest points were the corners).
  CHECK(b.quality.f1 >= a.quality.f1);
  CHECK(b.quality.hausdorff < a.quality.hausdorff);
  CHECK(b.quality.normal_err_deg <= a.quality.normal_err_deg);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->flipped_away_from_input == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.quality.input->new_edge_folds == 0);
  CHECK(b.report.topology_unchanged);
}

TEST_CASE("recover: corners from the chains' far planes put marching cubes' corners on the truth too") {
  // The faces reach the corner there, so their far planes are the faces' own; the corner
  // points the units place were already within 0.15 ||e||.
  const MeshSoup input = test::harness_input("rotated_cube");
  const MeshSoup truth = test::bundled_truth("rotated_cube");
  RecoverOptions off;
  off.rim_far_planes_corners = false;
  const test::Recovered a = test::recover_and_compare(input, truth, off);
  const test::Recovered b = test::recover_and_compare(input, truth, RecoverOptions{});
  const CornerDistances da = corner_distances(a.complex, truth), db = corner_distances(b.complex, truth);
  MESSAGE("mc64 corner distance mean / max, off: " << da.mean << " / " << da.max << ", on: " << db.mean << " / "
          << db.max << "; f1 " << a.quality.f1 << " / " << b.quality.f1);
  // Measured: mean 0.095 -> 0.0004, max 0.145 -> 0.002 mean edges.
  CHECK(da.mean > 0.05);
  CHECK(db.max < 0.02);
  CHECK(b.quality.f1 >= a.quality.f1 - 0.001);
  CHECK(b.quality.normal_err_deg <= a.quality.normal_err_deg);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.report.topology_unchanged);
}

TEST_CASE("recover: corners from the chains' far planes on a multi-material model keep every patch and its junctions") {
  // Random seed 4 rand_mm_0 (a base, a block on it, a neighbour against its side; rotated
  // 14 degrees) at rounded 64^3, as the harness's random set samples it.
  const BundledModel m = test::random_model(4, "rand_mm_0");
  const MeshSoup input = test::rounded_input(m);
  const MeshSoup& truth = m.ground_truth;
  RecoverOptions off;
  off.rim_far_planes_corners = false;
  const test::Recovered a = test::recover_and_compare(input, truth, off);
  const test::Recovered b = test::recover_and_compare(input, truth, RecoverOptions{});
  b.complex.validate();
  MESSAGE("rand_mm_0 rounded64 f1 " << a.quality.f1 << " -> " << b.quality.f1 << ", normal error "
          << a.quality.normal_err_deg << " -> " << b.quality.normal_err_deg << ", flipped away "
          << a.quality.input->flipped_away_from_input << " -> " << b.quality.input->flipped_away_from_input
          << ", corners planned " << b.report.corner_far_planes.corners_planned);
  CHECK(b.report.corner_far_planes.corners_planned > 0);
  // Measured: f1 0.971 -> 0.987, normal error 2.085 -> 1.988 degrees.
  CHECK(b.quality.f1 > a.quality.f1 + 0.01);
  CHECK(b.quality.normal_err_deg < a.quality.normal_err_deg);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->flipped_away_from_input <= a.quality.input->flipped_away_from_input);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.quality.input->new_edge_folds == 0);
  CHECK(b.report.topology_unchanged);
}

TEST_CASE("recover: with the corner far planes the corner refit's rows keep no flipped triangle the input had not there (random rand_poly_0, rounded64)") {
  // The rows tests/recover_corner_unit_refit_test.cpp measures the refit on (with this step
  // off): the defaults' figures. Measured (full run): seed 1 flipped away 1 -> 0, f1 0.928 ->
  // 0.934; seed 2 0 -> 0, f1 0.949 -> 0.957.
  for (const unsigned seed : {1u, 2u}) {
    CAPTURE(seed);
    const BundledModel m = test::random_model(seed, "rand_poly_0");
    const MeshSoup input = test::rounded_input(m);
    RecoverOptions off;
    off.rim_far_planes_corners = false;
    const test::Recovered a = test::recover_and_compare(input, m.ground_truth, off);
    const test::Recovered b = test::recover_and_compare(input, m.ground_truth, RecoverOptions{});
    MESSAGE("seed " << seed << ": flipped away " << a.quality.input->flipped_away_from_input << " -> "
            << b.quality.input->flipped_away_from_input << ", f1 " << a.quality.f1 << " -> " << b.quality.f1);
    CHECK(b.quality.input->new_flipped == 0);
    CHECK(b.quality.input->flipped_away_from_input == 0);
    CHECK(b.quality.input->flipped_away_from_input <= a.quality.input->flipped_away_from_input);
    CHECK(b.quality.f1 > a.quality.f1);
    CHECK(b.quality.input->new_self_intersections == 0);
    CHECK(b.report.topology_unchanged);
  }
}

TEST_CASE("recover: corners from the chains' far planes check their options") {
  const MeshSoup input = test::harness_input("rotated_cube");
  PatchComplex c = PatchComplex::from_soup(input);
  MeshRecoveringState state;
  RimFarPlaneOptions r;
  r.mean_edge = 1.0;
  r.corners_only = true;
  r.corner_near_rel = 9.0;  // beyond corner_walk_rel
  CHECK_THROWS_AS(move_rims_to_far_planes(c, state, r), InvalidInput);
  r.corner_near_rel = 5.0;
  r.corner_merge_deg = 0.0;
  CHECK_THROWS_AS(move_rims_to_far_planes(c, state, r), InvalidInput);
  r.corner_merge_deg = 20.0;
  r.corner_share = 1.5;
  CHECK_THROWS_AS(move_rims_to_far_planes(c, state, r), InvalidInput);
}
