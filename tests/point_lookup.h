// Finding a point of a complex by its position, for tests that build small meshes with
// known corners.
#pragma once

#include <stdexcept>

#include "kernel/patch_complex.h"

namespace whet::test {

/// The used point (one with a face) within 1e-12 of x, or kInvalid when there is none.
inline PointId point_at(const PatchComplex& c, const Vec3& x) {
  for (PointId p = 0; p < c.points_size(); ++p)
    if (!c.users(p).empty() && (c.position(p) - x).norm() < 1e-12) return p;
  return kInvalid;
}

/// point_at(c, x), but a missing point throws (the test fails there, naming it).
inline PointId required_point_at(const PatchComplex& c, const Vec3& x) {
  const PointId p = point_at(c, x);
  if (p == kInvalid) throw std::runtime_error("no used point at the given position");
  return p;
}

}  // namespace whet::test
