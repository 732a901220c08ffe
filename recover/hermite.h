#pragma once
// Hermite data units (Sec. 4.2 of the paper): the position and orientation of a triangle
// after geometry recovering, recorded as (center c(f), area a_f, unit normal n(f)) so that
// the mesh recovering can be driven by the recovered shape while the connectivity changes.
#include <Eigen/Geometry>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/spatial_grid.h"
#include "kernel/types.h"

namespace whet {

/// One Hermite data unit. `patch` is the patch of the triangle it was recorded from, so
/// the patch-aware support of Sec. 2.1 also applies to units (kInvalid = any patch).
struct HermiteUnit {
  Vec3 center = Vec3::Zero();  ///< c(f), model units
  double area = 0.0;           ///< a_f, model units squared
  Vec3 normal = Vec3::Zero();  ///< unit normal n(f); zero for a degenerate triangle
  PatchId patch = kInvalid;
};

/// The unit of triangle abc (CCW): centroid, area and unit normal (zero when degenerate).
inline HermiteUnit make_hermite_unit(const Vec3& a, const Vec3& b, const Vec3& c,
                                     PatchId patch = kInvalid) {
  const Vec3 cr = triangle_cross(a, b, c);
  const double n2 = cr.norm();
  HermiteUnit u;
  u.center = triangle_centroid(a, b, c);
  u.area = 0.5 * n2;
  u.normal = n2 > 0.0 ? Vec3(cr / n2) : Vec3::Zero();
  u.patch = patch;
  return u;
}

/// The unit of face f of the complex at its current positions.
inline HermiteUnit make_hermite_unit(const PatchComplex& complex, FaceRef f) {
  const Tri t = complex.face_points(f);
  return make_hermite_unit(complex.position(t[0]), complex.position(t[1]),
                           complex.position(t[2]), f.patch);
}

/// Units of every live face of the complex, in (patch, face) order.
inline std::vector<HermiteUnit> encode_hermite_units(const PatchComplex& complex) {
  std::vector<HermiteUnit> units;
  units.reserve(static_cast<std::size_t>(complex.num_faces()));
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f)) units.push_back(make_hermite_unit(complex, FaceRef{i, f}));
  }
  return units;
}

/// A fixed collection of Hermite units with a grid over their centers, for the
/// VertexSharpen queries of Sec. 4.2 ("all Hermite data units with their distance to v
/// less than 2 sigma_c"). Build with cell width = the query radius.
class HermiteCollection {
 public:
  HermiteCollection() = default;
  /// Takes the units; `cell_width` > 0 (throws InvalidInput otherwise).
  HermiteCollection(std::vector<HermiteUnit> units, double cell_width)
      : units_(std::move(units)) {
    std::vector<Vec3> centers;
    centers.reserve(units_.size());
    for (const auto& u : units_) centers.push_back(u.center);
    grid_ = PointGrid(centers, cell_width);
  }

  std::span<const HermiteUnit> units() const { return units_; }

  /// Appends to `out` the indices (ascending) of the units whose center is within r of p
  /// (the same test, |c - p|^2 < r^2, as gather()) and whose patch is in `only_patches`
  /// (sorted; empty = every patch). A caller can keep such a list for a larger radius
  /// and filter it again as p moves (VertexSharpen does).
  void gather_indices(const Vec3& p, double r, std::span<const PatchId> only_patches,
                      std::vector<std::int32_t>& out) const {
    const std::size_t first = out.size();
    grid_.points_within(p, r, out);
    if (only_patches.empty()) return;
    const auto keep = std::remove_if(
        out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), [&](std::int32_t i) {
          return !std::binary_search(only_patches.begin(), only_patches.end(),
                                     units_[static_cast<std::size_t>(i)].patch);
        });
    out.erase(keep, out.end());
  }

  /// Appends to `out` the indices of every unit (any patch) whose center is within r of p,
  /// in no particular order (the grid's): for a caller that filters them and sorts the few
  /// it keeps (the convex-corner cap's flat-unit search).
  void gather_indices_unordered(const Vec3& p, double r, std::vector<std::int32_t>& out) const {
    grid_.points_within(p, r, out, false);
  }

  /// Appends to `out` the units whose center is within r of p and whose patch is in
  /// `only_patches` (sorted; empty = every patch), in index order. `scratch` is reused.
  void gather(const Vec3& p, double r, std::span<const PatchId> only_patches,
              std::vector<HermiteUnit>& out, std::vector<std::int32_t>& scratch) const {
    scratch.clear();
    grid_.points_within(p, r, scratch);
    for (const std::int32_t i : scratch) {
      const HermiteUnit& u = units_[static_cast<std::size_t>(i)];
      if (!only_patches.empty() &&
          !std::binary_search(only_patches.begin(), only_patches.end(), u.patch))
        continue;
      out.push_back(u);
    }
  }

 private:
  std::vector<HermiteUnit> units_;
  PointGrid grid_;
};

}  // namespace whet
