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

/// The faces as they were when the guard was made, binned by their box centres in a flat
/// uniform grid (built at the first query, so a clean-up with nothing to collapse pays
/// nothing; 8 bytes per face, no stored boxes, so that a million faces cost a few
/// milliseconds rather than a hundred megabytes of fresh pages), and the faces a collapse
/// has changed since, binned by their current boxes in a small hash grid. Positions must
/// not change while the guard is in use other than by the collapses it was told of
/// (after_collapse), and no face may be added.
class CollapseIntersectionGuard {
 public:
  /// `cell` (model units, finite and > 0; the mean edge is a good choice): the grids'
  /// cell width. A changed face whose box spans more than kMaxCellsPerFace cells is kept
  /// on a list that every query checks.
  CollapseIntersectionGuard(const PatchComplex& complex, double cell);

  /// True when collapsing `from` into `to` (to keeps its position) would leave a
  /// triangle around `from` intersecting (kernel/triangle_intersection.h, exact; pairs
  /// sharing a point do not count, as in count_self_intersections) a triangle that the
  /// same triangle before the collapse did not intersect.
  bool creates_intersection(const PatchComplex& complex, PointId from, PointId to);

  /// The same for a collapse that also moves `to` to `to_position` (EdgeCollapse's
  /// midpoint merge): the triangles around `from` and around `to` that survive are tested
  /// at their new corners against every other triangle, each against the same triangle's
  /// current corners. After the collapse, call after_collapse (every face around `to` has
  /// moved; the others have not, so the guard's bins stay valid).
  bool creates_intersection(const PatchComplex& complex, PointId from, PointId to,
                            const Vec3& to_position);

  /// Re-bins the faces around `to` after a collapse into it (their boxes changed).
  void after_collapse(const PatchComplex& complex, PointId to);

  static constexpr std::int64_t kMaxCellsPerFace = 4096;

  // ---- task si14 (session 14): crossings beyond a shared point ----
  /// Which pairs that share exactly one point are tested too (triangles_intersect: a
  /// shared point alone is touching, so such a pair intersects only beyond it). Pairs
  /// sharing an edge are never tested. Default None (as count_self_intersections).
  enum class SharedPoint { None, AcrossPatches, All };
  void set_shared_point_crossings(SharedPoint which) { shared_point_ = which; }

 private:
  struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& c) const noexcept;
  };
  void insert_changed(const PatchComplex& complex, FaceRef f);
  bool is_changed(FaceRef f) const;
  template <class Fn>
  void for_each_candidate(const PatchComplex& complex, const Vec3& lo, const Vec3& hi, Fn&& fn);

  double cell_, inv_cell_;
  SharedPoint shared_point_ = SharedPoint::None;
  void build_initial(const PatchComplex& complex);

  // The faces before any collapse, binned by box centre (CSR over cells).
  bool built_ = false;
  double initial_cell_ = 0.0;
  Vec3 origin_ = Vec3::Zero();
  std::array<std::int64_t, 3> dims_{0, 0, 0};
  Vec3 rho_ = Vec3::Zero();                     ///< largest half-extent of a binned box
  std::vector<std::uint32_t> cell_start_;
  std::vector<FaceRef> entries_;
  std::vector<FaceRef> initial_big_;            ///< boxes wider than a cell: every query
  std::vector<std::vector<char>> changed_;      ///< per patch, per face
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<FaceRef>, CellHash> changed_cells_;
  std::vector<FaceRef> changed_big_;
  std::vector<FaceRef> changed_list_;           ///< every face changed so far, once
  std::vector<FaceRef> scratch_;
};

/// The options' integer form (the keel-sliver collapse's, EdgeCollapse's and the sliver
/// clean-up's `shared_point_crossings`) of CollapseIntersectionGuard::SharedPoint: 0 = None,
/// 1 = AcrossPatches, 2 (or more) = All; below 0 = None.
inline CollapseIntersectionGuard::SharedPoint to_shared_point_mode(int which) {
  return which >= 2   ? CollapseIntersectionGuard::SharedPoint::All
         : which == 1 ? CollapseIntersectionGuard::SharedPoint::AcrossPatches
                      : CollapseIntersectionGuard::SharedPoint::None;
}

}  // namespace whet
