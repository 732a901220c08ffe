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
