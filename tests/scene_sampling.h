#pragma once
// A generated model sampled as the quality harness samples it (labels on
// grid_for_bounds(bounds, cells, margin 2), multi-material marching cubes with the exact
// label function; or multi-label surface nets, as the sn variants), for tests that need the
// harness's own input of one model.
#include <algorithm>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/multi_material.h"
#include "kernel/shape_generators.h"
#include "kernel/surface_nets.h"

namespace whet::test {

/// The model called `name` in `models` (REQUIREs that it is there).
inline const BundledModel& model_named(const std::vector<BundledModel>& models, const std::string& name) {
  const auto it = std::find_if(models.begin(), models.end(), [&](const BundledModel& m) { return m.name == name; });
  REQUIRE(it != models.end());
  return *it;
}

/// `scene` by marching cubes at `cells` cells along the longest side, as the harness's mc variants.
inline MeshSoup sample_scene_mc(const ImplicitScene& scene, int cells) {
  const Bounds b = scene_bounds(scene);
  MultiMaterialOptions mm;
  mm.label_function = [&](const Vec3& p) { return scene.label_at(p); };
  return extract_multi_material(sample_scene_labels(scene, grid_for_bounds(b.min, b.max, cells, 2)), mm);
}

/// `scene` by multi-label surface nets at `cells` cells along the longest side, as the harness's sn variants.
inline MeshSoup sample_scene_sn(const ImplicitScene& scene, int cells) {
  const Bounds b = scene_bounds(scene);
  MultiMaterialOptions mm;
  mm.label_function = [&](const Vec3& p) { return scene.label_at(p); };
  return surface_nets_multi_label(sample_scene_labels(scene, grid_for_bounds(b.min, b.max, cells, 2)), mm);
}

}  // namespace whet::test
