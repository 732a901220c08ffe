#pragma once
// Visiting the faces around a point of a patch complex, across every patch that uses it.
#include "kernel/patch_complex.h"

namespace whet {

/// Calls fn(FaceRef, Tri) for every live face around point p, in every patch using p
/// (patch order of complex.users(p), then the patch's outgoing half-edge order).
template <class Fn>
void for_each_face_around(const PatchComplex& complex, PointId p, Fn&& fn) {
  for (const VertexRef& r : complex.users(p)) {
    const PatchMesh& m = complex.patch(r.patch);
    m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
      const FaceId f = m.face(h);
      if (f != kInvalid) fn(FaceRef{r.patch, f}, m.face_points(f));
    });
  }
}

}  // namespace whet
