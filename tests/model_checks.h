#pragma once
// Checks shared by the tests of generated models (unseen, random): the ground truth is a
// valid, closed patch complex and agrees with the implicit scene it was made with.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/shape_generators.h"

namespace whet::test {

/// The ground truth of `m` builds a valid complex without non-manifold vertices, every
/// material is closed, its per-material volumes match a Monte Carlo estimate from the
/// scene, every seventh vertex lies on the scene's boundary, and the scene sampled at 24^3
/// gives closed material regions.
inline void check_model_agrees(const BundledModel& m) {
  CAPTURE(m.name);
  BuildReport br;
  const PatchComplex pc = PatchComplex::from_soup(m.ground_truth, &br);
  CHECK_NOTHROW(pc.validate());
  CHECK(br.nonmanifold_vertices == 0);
  const MaterialClosure closure = material_closure(m.ground_truth);
  CHECK(closure.closed());
  // Per-material volume against a Monte Carlo estimate from the implicit scene.
  const Bounds b = scene_bounds(m.scene);
  REQUIRE(!b.empty());
  const double box = (b.max - b.min).prod();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> hits(m.scene.materials.size() + 1, 0);
  const int n = 4000;
  for (int i = 0; i < n; ++i)
    ++hits[std::size_t(m.scene.label_at(b.min + (b.max - b.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)))))];
  std::map<std::string, double> vol;
  for (std::size_t i = 0; i < closure.materials.size(); ++i) vol[closure.materials[i]] = closure.signed_volumes[i];
  for (std::size_t k = 0; k < m.scene.materials.size(); ++k) {
    CAPTURE(m.scene.materials[k].name);
    const double p = double(hits[k + 1]) / n;
    CHECK(p > 0.02);  // the bounding box fits the model
    const double sigma = box * std::sqrt(p * (1 - p) / n);
    CHECK(std::abs(vol.at(m.scene.materials[k].name) - p * box) < 3.5 * sigma + 1e-3 * box);
  }
  // Every ground-truth vertex lies on the implicit boundary: labels differ within 1e-6.
  const double h = 1e-6 * (b.max - b.min).norm();
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : m.ground_truth.positions) centre += p;
  centre /= double(m.ground_truth.positions.size());
  for (std::size_t v = 0; v < m.ground_truth.positions.size(); v += 7) {
    const Vec3& p = m.ground_truth.positions[v];
    std::set<std::int32_t> labels;
    for (int d = 0; d < 27; ++d) labels.insert(m.scene.label_at(p + h * Vec3(d % 3 - 1, d / 3 % 3 - 1, d / 9 - 1)));
    labels.insert(m.scene.label_at(p + h * (centre - p).normalized()));  // inside an acute tip of a convex part
    CHECK(labels.size() >= 2);
  }
  // Sampled coarsely: closed material regions.
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return m.scene.label_at(p); };
  const MeshSoup s = extract_multi_material(sample_scene_labels(m.scene, grid_for_bounds(b.min, b.max, 24)), opt);
  CHECK(material_closure(s).closed());
}

}  // namespace whet::test
