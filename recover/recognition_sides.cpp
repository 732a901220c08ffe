// Feature-side test of the sharp regions. See recover/recognition_sides.h.
#include "recover/recognition_sides.h"

#include <algorithm>
#include <cmath>

#include "kernel/parallel.h"
#include "kernel/spatial_grid.h"
#include "recover/bilateral_filter.h"

namespace whet::recognition_detail {

std::vector<char> edges_joining_features(const PatchComplex& mollified,
                                         const RecognitionTauNormals& normals,
                                         const std::vector<std::array<Vec3, 2>>& pairs,
                                         double radius, double same_side_cos,
                                         const std::vector<std::array<PointId, 2>>& edges,
                                         int threads) {
  std::vector<char> out(edges.size(), 0);
  if (edges.empty()) return out;
  // The support normals of every end point (ends sorted and unique).
  std::vector<PointId> ends;
  ends.reserve(2 * edges.size());
  for (const auto& e : edges) {
    ends.push_back(e[0]);
    ends.push_back(e[1]);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  const SpatialGrid grid(mollified, radius);
  std::vector<std::vector<Vec3>> support(ends.size());
  parallel_for(ends.size(), threads, [&](std::size_t b, std::size_t e) {
    std::vector<FaceRef> faces;
    for (std::size_t i = b; i < e; ++i) {
      faces.clear();
      support_faces(mollified, grid, ends[i], radius, faces);
      for (const FaceRef f : faces) {
        const std::size_t k = normals.index(f);
        if (normals.usable[k]) support[i].push_back(normals.normal[k]);
      }
    }
  });
  const auto slot = [&](PointId p) {
    return static_cast<std::size_t>(std::lower_bound(ends.begin(), ends.end(), p) - ends.begin());
  };
  // True when a side of p's feature is seen nowhere in q's support.
  const auto misses_a_side = [&](PointId p, std::size_t q_slot) {
    for (const Vec3& side : pairs[static_cast<std::size_t>(p)]) {
      if (side.squaredNorm() == 0.0) return false;
      bool seen = false;
      for (const Vec3& n : support[q_slot])
        if (n.dot(side) >= same_side_cos) {
          seen = true;
          break;
        }
      if (!seen) return true;
    }
    return false;
  };
  parallel_for(edges.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const PointId p = edges[i][0], q = edges[i][1];
      out[i] = misses_a_side(p, slot(q)) && misses_a_side(q, slot(p)) ? 1 : 0;
    }
  });
  return out;
}

}  // namespace whet::recognition_detail
