#pragma once
// The cut sphere of the geometry-recovering tests: a unit sphere cut by the plane
// z = cos(57 deg), whose crease circle turns by 57 degrees between the curved side and the
// flat top, as freeform's creases do. Shared by the other-face slide and region hold tests.
#include <cmath>
#include <numbers>

#include "kernel/grid.h"
#include "kernel/marching_cubes.h"
#include "kernel/patch_complex.h"
#include "sampled_fields.h"

namespace whet::test {

constexpr double kCutSphereTurnDeg = 57.0;  // freeform's creases turn by 57 degrees

/// The cut sphere by marching cubes at 24 cells; `z0` receives the cutting plane's height.
inline PatchComplex cut_sphere(double& z0) {
  z0 = std::cos(kCutSphereTurnDeg * std::numbers::pi / 180.0);
  const GridSpec spec = grid_for_bounds(Vec3::Constant(-1.0), Vec3(1.0, 1.0, z0), 24);
  const ScalarGrid g = sample_field(spec, [&](const Vec3& p) {
    return std::max(sd_sphere(p, Vec3::Zero(), 1.0), p.z() - z0);
  });
  return PatchComplex::from_soup(marching_cubes(g, 0.0));
}

/// Distance from p to the crease circle (radius sqrt(1 - z0^2) at height z0).
inline double crease_distance(const Vec3& p, double z0) {
  const double rho = std::sqrt(1.0 - z0 * z0);
  return std::hypot(std::hypot(p.x(), p.y()) - rho, p.z() - z0);
}

}  // namespace whet::test
