#pragma once
// Analytic signed-distance fields and their sampling on a grid, for the sampler tests
// (marching cubes, surface nets): negative inside, exact distance for the sphere and the
// box, a distance bound for the torus (exact near it).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "kernel/grid.h"
#include "kernel/types.h"

namespace whet::test {

using Field = std::function<double(const Vec3&)>;

inline ScalarGrid sample_field(const GridSpec& spec, const Field& f) {
  ScalarGrid g;
  g.spec = spec;
  g.values.resize(spec.num_nodes());
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) g.at(i, j, k) = f(spec.node(i, j, k));
  return g;
}

inline double sd_sphere(const Vec3& p, const Vec3& c, double r) { return (p - c).norm() - r; }
inline double sd_box(const Vec3& p, const Vec3& c, const Eigen::Matrix3d& R, const Vec3& half) {
  const Vec3 q = (R.transpose() * (p - c)).cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}
inline double sd_torus(const Vec3& p, const Vec3& c, const Eigen::Matrix3d& R, double big, double small) {
  const Vec3 q = R.transpose() * (p - c);
  const double xy = std::hypot(q.x(), q.y()) - big;
  return std::hypot(xy, q.z()) - small;
}

}  // namespace whet::test
