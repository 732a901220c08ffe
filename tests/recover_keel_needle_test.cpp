// Keel needles in the rounds (RecoverOptions::round_keel_needle_ratio,
// NeedleEdgeOptions::keel_needles_only; session 27). VertexSharpen can bring the two sharp
// ends of an edge that recognition did not mark together while the third corner of the
// triangle on it is a keel point: a keel needle. MeshSlicing splits sharp-region caps only
// and EdgeCollapse takes sharp-region edges only, so nothing in the rounds took it. On
// random seed 1 rand_mm_3 at rounded 64^3 one such needle (edges 1.33 / 0.13 / 1.22 ||e||
// after round 1) turned 101 degrees from the truth in round 2 and stayed to the end: a
// flipped triangle with no input flip near it, not the edge effect.
#include <doctest/doctest.h>

#include <cstddef>

#include "kernel/measures.h"
#include "kernel/noise.h"
#include "kernel/patch_complex.h"
#include "recover/needle_edges.h"
#include "recover/recover_sharp_edges.h"
#include "tests/point_lookup.h"
#include "tests/recovery_case.h"

using namespace whet;
using whet::test::point_at;

namespace {

// One edge {a, b} of length 0.1 with a needle on one side (apex c, other edges about
// 2.0) and a flat triangle (apex d, other edges about 0.5, 5 times as long) on the other,
// closed by four triangles to L and R so that a and b are inner points; every point sharp.
// With `two_patches` the triangles above the line L-a-b-R are one patch and those below
// another, so that {a, b} lies on their junction curve and its ends are common points.
struct Needle {
  PatchComplex complex;
  PointId a = kInvalid, b = kInvalid;  // the short edge
  PointId apex = kInvalid;             // the needle's third corner
  PointId flat_apex = kInvalid;        // the other triangle's third corner
  MeshRecoveringState state;
};

Needle needle(bool two_patches = false) {
  MeshSoup s;
  // a, b, c (apex), d (flat apex), L, R
  s.positions = {{0, 0, 0}, {0.1, 0, 0}, {0.05, 2, 0}, {0.05, -0.5, 0}, {-1, 0, 0}, {1.1, 0, 0}};
  s.triangles = {{0, 1, 2}, {0, 2, 4}, {1, 5, 2},   // above the line
                 {1, 0, 3}, {0, 4, 3}, {1, 3, 5}};  // below
  if (two_patches) {
    s.patches = {PatchInfo{"above", "outside", "one"}, PatchInfo{"below", "outside", "two"}};
    s.triangle_patch = {0, 0, 0, 1, 1, 1};
  }
  Needle n{PatchComplex::from_soup(s), kInvalid, kInvalid, kInvalid, kInvalid, {}};
  n.a = point_at(n.complex, {0, 0, 0});
  n.b = point_at(n.complex, {0.1, 0, 0});
  n.apex = point_at(n.complex, {0.05, 2, 0});
  n.flat_apex = point_at(n.complex, {0.05, -0.5, 0});
  REQUIRE(n.a != kInvalid);
  REQUIRE(n.flat_apex != kInvalid);
  n.state.sharp_point.assign(static_cast<std::size_t>(n.complex.points_size()), 1);
  return n;
}

// The centroids of `mesh`'s triangles flipped against `truth` (the harness's count).
std::vector<Vec3> flipped_centroids(const MeshSoup& mesh, const MeshSoup& truth) {
  const MeshSoup welded = weld_exact(mesh);
  const std::vector<char> flipped = flipped_triangles(welded, truth);
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < flipped.size(); ++i) {
    if (!flipped[i]) continue;
    const Tri& t = welded.triangles[i];
    out.push_back(triangle_centroid(welded.positions[static_cast<std::size_t>(t[0])],
                                    welded.positions[static_cast<std::size_t>(t[1])],
                                    welded.positions[static_cast<std::size_t>(t[2])]));
  }
  return out;
}

std::size_t count_within(const std::vector<Vec3>& points, const Vec3& at, double radius) {
  std::size_t n = 0;
  for (const Vec3& p : points) n += (p - at).norm() <= radius ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("mark_needle_edges with keel_needles_only: a needle whose apex is a keel point, not one whose apex is sharp or whose edge is a junction curve's") {
  NeedleEdgeOptions o;
  o.max_length = 0.2;
  o.min_ratio = 5.0;
  o.keel_needles_only = true;
  SUBCASE("every corner sharp: no keel needle") {
    Needle n = needle();
    CHECK(mark_needle_edges(n.complex, n.state, o) == 0);
    CHECK(n.state.sharp_edges.empty());
  }
  SUBCASE("the needle's apex not sharp: its short edge is marked") {
    Needle n = needle();
    REQUIRE(n.complex.kind(n.a) == PointKind::Inner);
    REQUIRE(n.complex.kind(n.b) == PointKind::Inner);
    n.state.sharp_point[static_cast<std::size_t>(n.apex)] = 0;
    CHECK(mark_needle_edges(n.complex, n.state, o) == 1);
    CHECK(n.state.is_sharp_edge(n.a, n.b));
    n.complex.validate();
  }
  SUBCASE("the flat side's apex not sharp: marked at ratio 5 from that side, not at 10") {
    Needle n = needle();
    n.state.sharp_point[static_cast<std::size_t>(n.flat_apex)] = 0;
    CHECK(mark_needle_edges(n.complex, n.state, o) == 1);
    Needle m = needle();
    m.state.sharp_point[static_cast<std::size_t>(m.flat_apex)] = 0;
    o.min_ratio = 10.0;
    CHECK(mark_needle_edges(m.complex, m.state, o) == 0);  // the needle side's apex is sharp
  }
  SUBCASE("the short edge on a junction curve: not a keel needle, though its apex is not sharp") {
    Needle n = needle(true);
    REQUIRE(n.complex.num_patches() == 2);
    REQUIRE(n.complex.kind(n.a) == PointKind::Common);
    n.state.sharp_point[static_cast<std::size_t>(n.apex)] = 0;
    CHECK(mark_needle_edges(n.complex, n.state, o) == 0);
    o.keel_needles_only = false;  // the final clean-up's rule takes it
    CHECK(mark_needle_edges(n.complex, n.state, o) == 1);
  }
  SUBCASE("without the restriction a sharp apex counts too") {
    Needle n = needle();
    o.keel_needles_only = false;
    CHECK(mark_needle_edges(n.complex, n.state, o) == 1);
  }
}

TEST_CASE("recover: the rounds take keel needles, leaving random rand_mm_3 at rounded 64^3 without the needle that turned") {
  const BundledModel model = test::random_model(1, "rand_mm_3");
  const MeshSoup input = test::rounded_input(model);
  RecoverOptions off;
  off.round_keel_needle_ratio = 0.0;
  const test::Recovered a = test::recover_and_compare(input, model.ground_truth, off);
  const test::Recovered b = test::recover_and_compare(input, model.ground_truth, RecoverOptions{});
  // Where the keel needle ended (traced with bench/flip_trace --at): within one input edge.
  const Vec3 place(-0.0475, 0.3998, -0.0821);
  const double e = mean_edge_length(input);
  const std::size_t there_off = count_within(flipped_centroids(a.complex.to_soup(), model.ground_truth), place, e);
  const std::size_t there_on = count_within(flipped_centroids(b.complex.to_soup(), model.ground_truth), place, e);
  std::size_t marked = 0;
  for (const RecoverRoundReport& r : b.report.rounds) marked += r.keel_needles;
  MESSAGE("flipped away from the input's, off / on: " << a.quality.input->flipped_away_from_input << " / "
          << b.quality.input->flipped_away_from_input << "; at the needle's place " << there_off << " / "
          << there_on << "; keel needles marked " << marked << "; normal error " << a.quality.normal_err_deg
          << " / " << b.quality.normal_err_deg << " deg");
  CHECK(RecoverOptions{}.round_keel_needle_ratio == 5.0);
  for (const RecoverRoundReport& r : a.report.rounds) CHECK(r.keel_needles == 0);
  CHECK(marked > 0);
  CHECK(there_off == 1);
  CHECK(there_on == 0);
  CHECK(b.quality.input->flipped_away_from_input < a.quality.input->flipped_away_from_input);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.quality.input->new_edge_folds == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.normal_err_deg <= a.quality.normal_err_deg);
}

TEST_CASE("recover: no keel needles on noisy input, where the needles are the noise's") {
  const BundledModel model = test::random_model(1, "rand_mm_3");
  MeshSoup input = test::rounded_input(model);
  NoiseOptions noise;
  noise.sigma_rel = 0.2;  // the harness's noise64
  noise.seed = 1;
  add_gaussian_noise(input, noise);
  auto marked = [&](const RecoverOptions& o, bool expect_noisy) {
    PatchComplex c = PatchComplex::from_soup(input);
    const RecoverReport r = recover_sharp_edges(c, o);
    CHECK(r.noisy == expect_noisy);
    CHECK(r.topology_unchanged);
    std::size_t n = 0;
    for (const RecoverRoundReport& rr : r.rounds) n += rr.keel_needles;
    return n;
  };
  CHECK(marked(RecoverOptions{}, true) == 0);
  // The same input judged clean (the automatic noise rule moved out of the way) has some.
  RecoverOptions as_clean;
  as_clean.noise_threshold_deg = 90.0;
  CHECK(marked(as_clean, false) > 0);
}
