// The random models (kernel/shape_generators_random.h, `whet make-models --set random`):
// exact, closed ground truths that agree with their implicit scenes, repeatable by seed,
// with no feature smaller than the option asks.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/shape_generators_random.h"
#include "tests/model_checks.h"

using namespace whet;

TEST_CASE("models: random ground truths are closed and match their implicit scenes") {
  const std::vector<BundledModel> models = random_models(RandomModelOptions{8, 3});
  REQUIRE(models.size() == 8);
  std::set<std::string> names;
  for (const BundledModel& m : models) {
    CAPTURE(m.name);
    names.insert(m.name);
    CHECK(!m.description.empty());
    test::check_model_agrees(m);
    // No ground-truth edge shorter than min_feature_rel of the diagonal on the polyhedra
    // (the assemblies' breakpoint grids cut faces into cells; their boxes are checked).
    if (m.name.rfind("rand_poly_", 0) == 0) {
      const BoundingBox bb = bounding_box(m.ground_truth);
      const double diag = (bb.max - bb.min).norm();
      for (const Tri& t : m.ground_truth.triangles)
        for (int k = 0; k < 3; ++k)
          CHECK((m.ground_truth.positions[std::size_t(t[k])] - m.ground_truth.positions[std::size_t(t[(k + 1) % 3])])
                    .norm() >= 0.06 * diag * (1 - 1e-9));
    } else {
      CHECK(m.scene.materials.size() >= 2);  // base and block at least
    }
  }
  CHECK(names.size() == 8);
  CHECK(names.count("rand_poly_0") == 1);
  CHECK(names.count("rand_mm_3") == 1);
}

TEST_CASE("models: random models repeat by seed and differ between seeds") {
  const auto a = random_models(RandomModelOptions{4, 11}), b = random_models(RandomModelOptions{4, 11});
  const auto c = random_models(RandomModelOptions{4, 12});
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].description == b[i].description);
    CHECK(a[i].ground_truth.positions == b[i].ground_truth.positions);
  }
  CHECK(a[0].ground_truth.positions != c[0].ground_truth.positions);
  CHECK_THROWS_AS(random_models(RandomModelOptions{0, 1}), InvalidInput);
  CHECK_THROWS_AS(random_models(RandomModelOptions{2, 1, 0.5}), InvalidInput);
}

// The diagonal of a box assembly's bounding box in its own frame (the frame its faces are
// aligned with), which its placement's rotation does not change.
double local_box_diagonal(const MeshSoup& gt) {
  auto normal = [&](const Tri& t) {
    const Vec3 &a = gt.positions[std::size_t(t[0])], &b = gt.positions[std::size_t(t[1])], &c = gt.positions[std::size_t(t[2])];
    return Vec3((b - a).cross(c - a).normalized());
  };
  const Vec3 u = normal(gt.triangles[0]);
  Vec3 v = Vec3::Zero();
  for (const Tri& t : gt.triangles)
    if (std::abs(normal(t).dot(u)) < 1e-6) {
      v = normal(t);
      break;
    }
  REQUIRE(v.norm() > 0.5);
  const Vec3 axes[3] = {u, v, u.cross(v)};
  double diag2 = 0.0;
  for (const Vec3& axis : axes) {
    double lo = 1e300, hi = -1e300;
    for (const Vec3& p : gt.positions) lo = std::min(lo, p.dot(axis)), hi = std::max(hi, p.dot(axis));
    diag2 += (hi - lo) * (hi - lo);
  }
  return std::sqrt(diag2);
}

TEST_CASE("models: no face of a random assembly is narrower than the feature size") {
  // rnd12 (session 12): seed 3's rand_mm_0 had a strip of the base's top 0.7 cells wide at
  // 64^3 between the block's side and the base's edge, below what a sampler can resolve.
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
    for (const BundledModel& m : random_models(RandomModelOptions{12, seed})) {
      if (m.name.rfind("rand_mm_", 0) != 0) continue;
      CAPTURE(seed);
      CAPTURE(m.name);
      CAPTURE(m.description);
      const double width_rel = test::narrowest_face_width(m.ground_truth) / local_box_diagonal(m.ground_truth);
      CAPTURE(width_rel);
      CHECK(width_rel >= 0.06 * (1 - 1e-9));
    }
}
