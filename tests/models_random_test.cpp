// The random models (kernel/shape_generators_random.h, `whet make-models --set random`):
// exact, closed ground truths that agree with their implicit scenes, repeatable by seed,
// with no feature smaller than the option asks.
#include <doctest/doctest.h>

#include <algorithm>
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
