#pragma once
// Feature-insensitive sampled test inputs (marching cubes of implicit solids) and
// coverage / purity of detected sharp vertices against analytic feature segments, for
// the recognition tests and bench/bench_recognition.cpp.
#include <algorithm>
#include <limits>
#include <vector>

#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/marching_cubes.h"
#include "kernel/mesh_soup.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "recover/baselines.h"

namespace whet::testmesh {

/// Marching cubes of solid at `cells` cells along the longest side of [lo, hi].
inline MeshSoup sample_solid(const Solid& solid, const Vec3& lo, const Vec3& hi, int cells) {
  ScalarGrid g;
  g.spec = grid_for_bounds(lo, hi, cells, 2);
  g.values.resize(g.spec.num_nodes());
  for (int k = 0; k < g.spec.dims[2]; ++k)
    for (int j = 0; j < g.spec.dims[1]; ++j)
      for (int i = 0; i < g.spec.dims[0]; ++i)
        g.values[g.spec.index(i, j, k)] = evaluate(solid, g.spec.node(i, j, k));
  return marching_cubes(g, 0.0);
}

/// The bundled cylinder model (models/cylinder.json: r = 0.4, z in [-0.8, 0.8]).
inline constexpr double kCylinderRadius = 0.4, kCylinderHalfHeight = 0.8;

/// The bundled cylinder sampled as `whet sample` and the quality harness do (labels on
/// grid_for_bounds(bounds, cells, margin 2), multi-material marching cubes with the exact
/// label function), with the grid moved by `shift_cells` cells along every axis.
inline MeshSoup sample_bundled_cylinder(int cells, double shift_cells = 0.0) {
  ImplicitScene scene;
  scene.materials.push_back(
      {"steel", make_revolution({Vec2(0.0, -kCylinderHalfHeight), Vec2(kCylinderRadius, -kCylinderHalfHeight),
                                 Vec2(kCylinderRadius, kCylinderHalfHeight), Vec2(0.0, kCylinderHalfHeight)})});
  const Bounds b = scene_bounds(scene);
  GridSpec spec = grid_for_bounds(b.min, b.max, cells, 2);
  spec.origin += Vec3::Constant(shift_cells * spec.spacing);
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return scene.label_at(p); };
  return extract_multi_material(sample_scene_labels(scene, spec), opt);
}

/// The 12 edges of the box [lo, hi] placed by t; feature = edge index.
inline std::vector<FeatureSegment> box_edges(const Vec3& lo, const Vec3& hi, const Transform& t) {
  std::vector<FeatureSegment> s;
  auto corner = [&](int m) {
    return Vec3(m & 1 ? hi.x() : lo.x(), m & 2 ? hi.y() : lo.y(), m & 4 ? hi.z() : lo.z());
  };
  for (int m = 0; m < 8; ++m)
    for (int axis = 0; axis < 3; ++axis)
      if (!(m & (1 << axis))) {
        const int n = m | (1 << axis);
        s.push_back(FeatureSegment{t.apply(corner(m)), t.apply(corner(n)), static_cast<int>(s.size())});
      }
  return s;
}

}  // namespace whet::testmesh
