// Determinism of the parallel loops (kernel/parallel.h, docs/performance.md): the same
// input gives the same output bit for bit for 1 and 2 threads, for the whole recovery
// pipeline, the quality comparison and signed-distance sampling.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <numeric>
#include <vector>

#include "kernel/grid.h"
#include "kernel/measures.h"
#include "kernel/parallel.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
#include "kernel/signed_distance.h"
#include "recover/recover_sharp_edges.h"
#include "tests/cli_test_support.h"

using namespace whet;

namespace {

/// The default bundled model sampled to about `triangles` triangles.
MeshSoup small_default_model(std::size_t triangles) {
  const std::vector<BundledModel> models = bundled_models();
  REQUIRE_FALSE(models.empty());
  return scaling_model(models.front().scene, triangles);
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

TEST_CASE("perf: parallel_reduce_ordered sums in a fixed order for any thread count") {
  std::vector<double> v(10007);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 / static_cast<double>(i + 1) * (i % 2 ? -1e8 : 1.0);
  auto sum = [&](int threads) {
    return parallel_reduce_ordered(
        v.size(), threads, 0.0,
        [&](std::size_t b, std::size_t e) { return std::accumulate(v.begin() + b, v.begin() + e, 0.0); },
        [](double a, double b) { return a + b; }, 100);
  };
  const double one = sum(1), two = sum(2), three = sum(3);
  CHECK(std::memcmp(&one, &two, sizeof(double)) == 0);
  CHECK(std::memcmp(&one, &three, sizeof(double)) == 0);
  // parallel_for covers every index exactly once.
  std::vector<int> hits(5000, 0);
  parallel_for(hits.size(), 2, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) ++hits[i];
  }, 7);
  CHECK(std::count(hits.begin(), hits.end(), 1) == 5000);
}

TEST_CASE("perf: recover_sharp_edges gives the same output for 1 and 2 threads") {
  const MeshSoup soup = small_default_model(3000);
  REQUIRE(soup.triangles.size() > 1000);
  PatchComplex one = PatchComplex::from_soup(soup);
  PatchComplex two = PatchComplex::from_soup(soup);
  RecoverOptions o;
  o.post_filter = PostFilter::Always;  // exercise the post-filter pass too
  o.threads = 1;
  const RecoverReport r1 = recover_sharp_edges(one, o);
  o.threads = 2;
  const RecoverReport r2 = recover_sharp_edges(two, o);
  CHECK(r1.valid);
  INFO("untangle 1 thread: " << r1.untangle.pairs_before << " -> " << r1.untangle.pairs_after << " in "
       << r1.untangle.moves << " moves; 2 threads: " << r2.untangle.pairs_before << " -> "
       << r2.untangle.pairs_after << " in " << r2.untangle.moves);
  CHECK(r1.untangle.moves == r2.untangle.moves);
  CHECK(r1.sharp_points > 0);
  CHECK(r1.sharp_points == r2.sharp_points);
  CHECK(r1.output_faces == r2.output_faces);
  CHECK(r1.sharp_point == r2.sharp_point);
  CHECK(same_bits(one.positions(), two.positions()));
  const MeshSoup s1 = one.to_soup(), s2 = two.to_soup();
  CHECK(s1.triangles == s2.triangles);
  CHECK(same_bits(s1.positions, s2.positions));
}

TEST_CASE("perf: compare_quality and signed-distance sampling do not depend on the thread count") {
  const MeshSoup coarse = small_default_model(1500);
  const MeshSoup fine = small_default_model(4000);
  QualityOptions q;
  q.samples = 4000;
  q.threads = 1;
  const QualityReport a = compare_quality(coarse, fine, q);
  q.threads = 2;
  const QualityReport b = compare_quality(coarse, fine, q);
  CHECK(a.e_mean > 0.0);
  CHECK(quality_report_json(a) == quality_report_json(b));
  CHECK(std::memcmp(&a.e_mean, &b.e_mean, sizeof(double)) == 0);
  CHECK(std::memcmp(&a.hausdorff, &b.hausdorff, sizeof(double)) == 0);
  CHECK(std::memcmp(&a.normal_err_deg, &b.normal_err_deg, sizeof(double)) == 0);
  CHECK(a.self_intersections == b.self_intersections);

  const BoundingBox box = bounding_box(fine);
  const GridSpec spec = grid_for_bounds(box.min, box.max, 40);
  SignedDistanceOptions sd;
  sd.threads = 1;
  const ScalarGrid g1 = signed_distance_grid(fine, spec, sd);
  sd.threads = 2;
  const ScalarGrid g2 = signed_distance_grid(fine, spec, sd);
  CHECK(g1.values.size() == spec.num_nodes());
  CHECK(same_bits(g1.values, g2.values));
}

TEST_CASE("perf: whet recover --threads 1 and --threads 2 write the same file; bad counts are usage errors") {
  namespace fs = std::filesystem;
  const test::Scratch s("whet_perf_threads");
  const std::string model = std::string(WHET_SOURCE_DIR) + "/models/rotated_cube.json";
  const fs::path in = s.dir / "cube.obj";
  REQUIRE(test::run_whet("sample " + model + " --res 20 -q -o " + in.string(), s.dir / "log") == 0);
  const fs::path one = s.dir / "one.obj", two = s.dir / "two.obj";
  REQUIRE(test::run_whet("recover " + in.string() + " -q --threads 1 -o " + one.string(), s.dir / "log") == 0);
  REQUIRE(test::run_whet("recover " + in.string() + " -q --threads 2 -o " + two.string(), s.dir / "log") == 0);
  const std::string a = test::slurp(one), b = test::slurp(two);
  CHECK(a.size() > 1000);
  // Line 2 names the material library after the output file; the rest must match.
  CHECK(a.substr(a.find("\nv ")) == b.substr(b.find("\nv ")));
  CHECK(test::run_whet("recover " + in.string() + " --threads -1 -o " + (s.dir / "bad.obj").string(),
                       s.dir / "log") == 2);
  CHECK_FALSE(fs::exists(s.dir / "bad.obj"));
}
