// Session 30: on noisy input the first sliver clean-up collapses edges of up to 0.6 ||e||,
// and a triangle the noise had already tilted could turn past the surface there (within 90
// degrees of its old normal, the only test it had to pass), a fold the post-filter then laid
// flat upside down; and the post-filter itself, which runs after the untangling, could make
// two triangles cross with nothing left to repair them (docs/recover.md,
// noisy_sliver_local_cone_deg and post_filter_undo_crossings).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "kernel/errors.h"
#include "kernel/noise.h"
#include "recover/sliver_cleanup.h"
#include "recovery_case.h"

using namespace whet;

namespace {

/// The quality harness's noise64 input of a bundled model.
MeshSoup noise64_input(const std::string& name) {
  MeshSoup soup = test::harness_input(name);
  NoiseOptions n;
  n.sigma_rel = 0.2;
  n.seed = 1;
  add_gaussian_noise(soup, n);
  return soup;
}

/// The input after the first clean-up of noisy input alone, and its new flips by place.
std::size_t flips_away_after_cleanup(const MeshSoup& input, const MeshSoup& truth, bool hold_to_local) {
  PatchComplex c = PatchComplex::from_soup(input);
  SliverCleanupOptions o;
  o.max_edge_rel = RecoverOptions{}.noisy_sliver_edge_rel;
  o.hold_to_local_normal = hold_to_local;
  o.local_normal_min_cos = std::cos(RecoverOptions{}.noisy_sliver_local_cone_deg * std::numbers::pi / 180.0);
  const SliverCleanupReport r = collapse_slivers(c, mean_edge_length(c), o);
  CHECK(r.collapsed > 1000);
  c.garbage_collection();
  CHECK_NOTHROW(c.validate());
  QualityOptions q;
  q.samples = 2000;
  q.count_self_intersections = false;
  const QualityReport rep = compare_quality(c.to_soup(), truth, q, &input);
  REQUIRE(rep.input.has_value());
  return rep.input->flipped_away_from_input;
}

}  // namespace

TEST_CASE("collapse_slivers: held to the local surface normal, the noisy clean-up makes no fold away from the input's flips (bundled rotated_cube noise64)") {
  const MeshSoup input = noise64_input("rotated_cube");
  const MeshSoup truth = test::bundled_truth("rotated_cube");
  const std::size_t before = flips_away_after_cleanup(input, truth, false);
  const std::size_t after = flips_away_after_cleanup(input, truth, true);
  MESSAGE("flipped away from the input's after the clean-up, old rule / held: " << before << " / " << after);
  CHECK(before >= 1);  // the triangle at (0.364, 0.399, -0.096), 141 degrees from its face
  CHECK(after < before);
}

TEST_CASE("recover: the post-filter's crossing guard leaves no pair it made (bundled two_grooves noise64)") {
  const MeshSoup input = noise64_input("two_grooves");
  const MeshSoup truth = test::bundled_truth("two_grooves");
  RecoverOptions off;
  off.post_filter_undo_crossings = false;
  const test::Recovered a = test::recover_and_compare(input, truth, off);
  const test::Recovered b = test::recover_and_compare(input, truth);
  MESSAGE("self-intersecting pairs without / with the guard: " << a.quality.self_intersections << " / "
                                                               << b.quality.self_intersections << ", points moved back "
                                                               << b.report.post_filter_crossings_undone);
  REQUIRE(a.report.post_filtered);
  CHECK(a.report.post_filter_crossings_undone == 0);
  CHECK(b.report.post_filter_crossings_undone > 0);
  CHECK(b.quality.self_intersections < a.quality.self_intersections);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.f1 >= a.quality.f1 - 0.01);
}

TEST_CASE("collapse_slivers and recover_sharp_edges: the local-normal cone is checked") {
  PatchComplex c = test::one_triangle_complex();
  SliverCleanupOptions o;
  o.local_normal_min_cos = 1.0;
  CHECK_THROWS_AS(collapse_slivers(c, 1.0, o), whet::InvalidInput);
  o.local_normal_min_cos = -0.1;
  CHECK_THROWS_AS(collapse_slivers(c, 1.0, o), whet::InvalidInput);
  RecoverOptions r;
  r.noisy_sliver_local_cone_deg = 0.0;
  CHECK_THROWS_AS(recover_sharp_edges(c, r), whet::InvalidInput);
  r.noisy_sliver_local_cone_deg = 90.5;
  CHECK_THROWS_AS(recover_sharp_edges(c, r), whet::InvalidInput);
}
