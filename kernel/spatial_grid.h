#pragma once
// Uniform spatial grids for the range queries of the paper's Sec. 3 and 4.1: the space
// bounding the model is cut into cubic voxels of half a requested width (the query
// radius: sigma_c for the sharp-vertex detector, 2 sigma_c for the bilateral filter).
// A triangle is stored once, in the voxel of its bounding-box centre; the grid keeps the
// largest half-extent of the stored boxes per axis (rho), and a query around p visits
// the voxels overlapping [p - r - rho, p + r + rho] (rows of voxels along x are one
// contiguous run of entries). Triangles whose box is wider than twice the requested width
// on some axis (rare on sampled meshes) are kept in a short side list that every query tests, so one
// large face does not widen every query. See docs/performance.md.
//
// Storage is flat (CSR: one offset per cell, one entry per face, the faces' boxes stored
// in entry order so a query reads them as a stream); queries are const and allocate
// nothing once the output vector and a per-thread scratch have capacity, so several
// threads may query one grid at once. Results come in a deterministic order (sorted).
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/measures.h"
#include "kernel/types.h"

namespace whet {

class PatchComplex;

/// Squared distance from p to the box b (min x y z, max x y z); 0 inside.
inline double box_distance2(const std::array<double, 6>& b, const Vec3& p) {
  const double dx = std::max(std::max(b[0] - p.x(), p.x() - b[3]), 0.0);
  const double dy = std::max(std::max(b[1] - p.y(), p.y() - b[4]), 0.0);
  const double dz = std::max(std::max(b[2] - p.z(), p.z() - b[5]), 0.0);
  return dx * dx + dy * dy + dz * dz;
}

/// The first test of triangle_within(): the box (which contains the triangle) is
/// farther than r from p, so the triangle is (margin: a relative 1e-9 on r^2).
inline bool box_rejects(const std::array<double, 6>& box, const Vec3& p, double r) {
  return box_distance2(box, p) > r * r * (1.0 + 1e-9);
}

/// The bounding box (min x y z, max x y z) of triangle abc, as the grid stores it.
inline std::array<double, 6> triangle_box(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {std::min(std::min(a.x(), b.x()), c.x()), std::min(std::min(a.y(), b.y()), c.y()),
          std::min(std::min(a.z(), b.z()), c.z()), std::max(std::max(a.x(), b.x()), c.x()),
          std::max(std::max(a.y(), b.y()), c.y()), std::max(std::max(a.z(), b.z()), c.z())};
}

/// The second part of triangle_within(), for a triangle whose box box_rejects() kept: a
/// corner within r (margin: a relative 1e-9 on r^2) means yes, else the exact distance.
inline bool triangle_within_unboxed(const Vec3& p, double r, const Vec3& a, const Vec3& b,
                                    const Vec3& c) {
  const double accept2 = r * r * (1.0 - 1e-9);
  if ((a - p).squaredNorm() < accept2 || (b - p).squaredNorm() < accept2 ||
      (c - p).squaredNorm() < accept2)
    return true;
  return point_triangle_distance(p, a, b, c) < r;
}

/// The decision SpatialGrid::faces_within() takes for one candidate triangle abc with
/// bounding box `box` (triangle_box()): is its exact distance to p < r? The box and the
/// corners decide first (margins of a relative 1e-9 on r^2 keep those decisions equal to
/// the exact test's under rounding), point_triangle_distance() only when they cannot.
/// Exposed so that a caller filtering a kept candidate list decides as the grid would.
inline bool triangle_within(const Vec3& p, double r, const std::array<double, 6>& box,
                            const Vec3& a, const Vec3& b, const Vec3& c) {
  return !box_rejects(box, p, r) && triangle_within_unboxed(p, r, a, b, c);
}

/// Grid over the live triangles of a PatchComplex.
class SpatialGrid {
 public:
  SpatialGrid() = default;
  /// Inserts every live face of `complex` by its bounding box. `cell_width` is in model
  /// units and must be finite and > 0 (throws InvalidInput otherwise). When the model's
  /// bounding box would need more than ~max(2^22, 8 * faces) cells the width is enlarged
  /// (queries stay exact; see cell_width()).
  SpatialGrid(const PatchComplex& complex, double cell_width);

  /// Re-inserts every live face after positions or connectivity changed, keeping the
  /// requested cell width.
  void rebuild(const PatchComplex& complex);

  /// The cell width actually used: half the requested one, or more when the grid had to
  /// be coarsened.
  double cell_width() const { return cell_width_; }
  /// Number of faces inserted.
  std::size_t num_faces() const { return face_refs_.size(); }

  /// Appends to `out` every inserted face whose exact Euclidean distance to p is < r,
  /// optionally only faces of the patches listed in `only_patches` (sorted ascending;
  /// empty = all patches). Results appended are sorted by (patch, face) and unique.
  /// Exact for any r >= 0; visits the cells within r + rho of p (6^3 to 7^3 of them when
  /// r = the requested width on a sampled mesh), each face at most once. Faces are
  /// first tested against their bounding box and corners, the exact distance only when
  /// those cannot decide (same result as the exact test alone).
  /// Pre-condition: the complex is the one the grid was (re)built from, positions unchanged.
  void faces_within(const PatchComplex& complex, const Vec3& p, double r,
                    std::vector<FaceRef>& out,
                    std::span<const PatchId> only_patches = {}) const;

  /// Same as faces_within() but by the distance from p to each face's centroid
  /// (|c(f) - p| < r), the support of Jones et al.
  void faces_with_centroid_within(const PatchComplex& complex, const Vec3& p, double r,
                                  std::vector<FaceRef>& out,
                                  std::span<const PatchId> only_patches = {}) const;

 private:
  /// The scan behind both queries: `prefilter(box)` (cheap, evaluated branch-free on every
  /// candidate of the selected patches), then `accept(face index)` on the survivors (1 in,
  /// 0 out, 2 undecided; also used branch-free), then `decide(face index)` on the undecided.
  template <class Prefilter, class Accept, class Decide>
  void query(const Vec3& p, double r, std::vector<FaceRef>& out, std::span<const PatchId> only_patches,
             Prefilter&& prefilter, Accept&& accept, Decide&& decide) const;
  void build(const PatchComplex& complex);
  std::array<int, 3> cell_of(const Vec3& p) const;

  double requested_width_ = 0.0;
  double cell_width_ = 0.0;
  Vec3 origin_ = Vec3::Zero();
  std::array<int, 3> dims_{0, 0, 0};
  std::array<double, 3> rho_{0.0, 0.0, 0.0};  ///< largest half-extent per axis of a binned box
  std::vector<std::int64_t> cell_start_;      ///< CSR offsets, size cells + 1
  std::vector<std::uint32_t> entry_face_;     ///< per entry (cell order): index into face_refs_
  /// Per entry: the face's bounding box (min x y z, max x y z) at build time, for the
  /// cheap distance bounds of faces_within() (no half-edge walk per candidate).
  std::vector<std::array<double, 6>> entry_box_;
  std::vector<std::uint32_t> side_face_;      ///< faces with a box wider than 2 requested widths, ascending
  std::vector<std::array<double, 6>> side_box_;
  std::vector<FaceRef> face_refs_;            ///< inserted faces, sorted by (patch, face)
  /// Per patch id: the first index into face_refs_ of its faces (size patches + 1), so a
  /// patch filter is a range test on the face index (no load per candidate).
  std::vector<std::uint32_t> patch_first_;
  std::vector<Tri> face_tris_;                ///< per face: its corner points
  std::vector<std::array<double, 6>> face_boxes_;  ///< build scratch, kept for reuse
  std::vector<std::uint32_t> face_cell_;           ///< build scratch: cell of each face (or side)
};

/// Grid over a fixed set of points (e.g. the centers of Hermite data units, Sec. 4.2).
class PointGrid {
 public:
  PointGrid() = default;
  /// Inserts points[i] for every i; `cell_width` finite and > 0 (throws InvalidInput).
  /// Non-finite points throw InvalidInput naming the index.
  PointGrid(std::span<const Vec3> points, double cell_width);

  /// The cell width used: half the requested one (or more when coarsened).
  double cell_width() const { return cell_width_; }
  std::size_t size() const { return points_.size(); }

  /// Appends to `out` the indices i with |points[i] - p| < r, sorted ascending unless
  /// `sorted` is false (then in the grid's visiting order: for callers whose use does not
  /// depend on the order, or that sort a smaller subset themselves).
  void points_within(const Vec3& p, double r, std::vector<std::int32_t>& out, bool sorted = true) const;

 private:
  double cell_width_ = 0.0;
  Vec3 origin_ = Vec3::Zero();
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<std::int64_t> cell_start_;
  std::vector<std::int32_t> cell_items_;
  std::vector<Vec3> points_;
};

}  // namespace whet
