// Holding the corners of isolated triangles. See recover/isolated_face_hold.h.
#include "recover/isolated_face_hold.h"

#include "kernel/faces_around.h"

namespace whet {

std::size_t hold_isolated_face_corners(const PatchComplex& complex, std::vector<char>& sharp_point) {
  std::size_t held = 0;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f) || !is_isolated_face(m, f)) continue;
      for (const PointId p : m.face_points(f)) {
        const auto k = static_cast<std::size_t>(p);
        if (k < sharp_point.size() && sharp_point[k]) {
          sharp_point[k] = 0;
          ++held;
        }
      }
    }
  }
  return held;
}

}  // namespace whet
