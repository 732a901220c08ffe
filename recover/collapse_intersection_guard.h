#pragma once
// A guard for collapses that keep the surviving point where it is (the sliver clean-up):
// does the collapse make a surviving triangle pass through another triangle it did not
// pass through before? The orientation test cannot see that: next to a crack or a hole
// whose cut-out triangle floats in it (a near-coincident copy, not connected), a collapse
// of the hole's rim changes the rim's shape by up to the collapsed edge's length and the
// floating triangle ends up through the surface.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// Faces binned by their bounding boxes in a uniform hash grid; updated after each
/// collapse. Positions must not change while the guard is in use (collapses keep the
/// surviving point's position).
class CollapseIntersectionGuard {
 public:
  /// Bins every live face of `complex`. `cell` (model units, > 0; the mean edge is a good
  /// choice): the grid's cell width. A face whose box spans more than kMaxCellsPerFace cells
  /// is kept on a list that every query checks.
  CollapseIntersectionGuard(const PatchComplex& complex, double cell);

  /// True when collapsing `from` into `to` (to keeps its position) would leave a
  /// triangle around `from` intersecting (kernel/triangle_intersection.h, exact; pairs
  /// sharing a point do not count, as in count_self_intersections) a triangle that the
  /// same triangle before the collapse did not intersect.
  bool creates_intersection(const PatchComplex& complex, PointId from, PointId to) const;

  /// Re-bins the faces around `to` after a collapse into it (their boxes changed).
  void after_collapse(const PatchComplex& complex, PointId to);

  static constexpr std::int64_t kMaxCellsPerFace = 4096;

 private:
  struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& c) const noexcept;
  };
  void insert(const PatchComplex& complex, FaceRef f);
  template <class Fn>
  void for_each_candidate(const Vec3& lo, const Vec3& hi, Fn&& fn) const;

  double inv_cell_;
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<FaceRef>, CellHash> cells_;
  std::vector<FaceRef> big_faces_;
};

}  // namespace whet
