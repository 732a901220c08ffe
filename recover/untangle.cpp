// Self-intersection repair. See recover/untangle.h.
#include "recover/untangle.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernel/mesh_soup.h"
#include "kernel/quality_metrics.h"

namespace whet {
namespace {

// The complex as a soup whose point indices are the PointIds (no compaction), so that
// the intersecting pairs name points of the complex directly.
MeshSoup soup_by_point_id(const PatchComplex& complex) {
  MeshSoup soup;
  soup.positions = complex.positions();
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f)) soup.triangles.push_back(m.face_points(f));
  }
  return soup;
}

std::vector<std::pair<FaceId, FaceId>> intersecting_pairs(const MeshSoup& soup, int threads) {
  std::vector<std::pair<FaceId, FaceId>> pairs;
  count_self_intersections(soup, static_cast<unsigned>(std::max(1, threads)), &pairs);
  return pairs;
}

}  // namespace

UntangleReport untangle_self_intersections(PatchComplex& complex, const MeshRecoveringState& state,
                                           std::span<const Vec3> reference,
                                           const UntangleOptions& options) {
  UntangleReport rep;
  auto has_reference = [&](PointId p) {
    const auto k = static_cast<std::size_t>(p);
    return k < reference.size() && reference[k].allFinite() && reference[k] != complex.position(p);
  };
  MeshSoup soup = soup_by_point_id(complex);
  auto pairs = intersecting_pairs(soup, options.threads);
  rep.pairs_before = pairs.size();
  for (int round = 0; round < options.rounds && !pairs.empty(); ++round) {
    std::vector<PointId> points;
    for (const auto& [a, b] : pairs)
      for (const FaceId f : {a, b})
        for (const PointId p : soup.triangles[static_cast<std::size_t>(f)])
          if (has_reference(p)) points.push_back(p);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.empty()) break;
    // In point order, each half way back when that flips nothing (Gauss-Seidel).
    bool moved = false;
    for (const PointId p : points) {
      const Vec3 x = 0.5 * (complex.position(p) + reference[static_cast<std::size_t>(p)]);
      if (!move_keeps_orientation(complex, state, p, x, options.min_area)) continue;
      complex.set_position(p, x);
      soup.positions[static_cast<std::size_t>(p)] = x;
      ++rep.moves;
      moved = true;
    }
    if (!moved) break;
    pairs = intersecting_pairs(soup, options.threads);
  }
  rep.pairs_after = pairs.size();
  return rep;
}

}  // namespace whet
