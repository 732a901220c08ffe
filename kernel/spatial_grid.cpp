// Uniform grids (Sec. 3 and 4.1 of the paper). See kernel/spatial_grid.h.
#include "kernel/spatial_grid.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"

namespace whet {
namespace {

void check_width(double w, const char* what) {
  if (!std::isfinite(w) || w <= 0.0)
    throw InvalidInput(std::string(what) + ": cell width must be finite and > 0, got " +
                       std::to_string(w));
}

/// Cell dimensions for a box of the given extent; enlarges `width` when the count of
/// cells would exceed `max_cells`.
std::array<int, 3> grid_dims(const Vec3& extent, double& width, double max_cells) {
  for (int attempt = 0; attempt < 64; ++attempt) {
    double cells = 1.0;
    std::array<int, 3> d{};
    for (int k = 0; k < 3; ++k) {
      const double n = std::floor(extent[k] / width) + 1.0;
      cells *= n;
      d[static_cast<std::size_t>(k)] = n > 1e9 ? 1000000000 : static_cast<int>(n);
    }
    if (cells <= max_cells) return d;
    width *= std::max(1.01, std::cbrt(cells / max_cells) * 1.01);
  }
  throw InvalidInput("spatial grid: cannot size the grid (non-finite extent?)");
}

/// floor((x - o) / w) clamped to [0, n - 1], computed in double before the cast.
int clamp_cell(double x, double o, double w, int n) {
  const double c = std::floor((x - o) / w);
  if (!(c > 0.0)) return 0;  // also catches NaN
  if (c >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<int>(c);
}

/// SpatialGrid cell entries: face index bits, the rest flags (see spatial_grid.h).
constexpr unsigned kItemBits = 28;
constexpr std::uint32_t kItemMask = (1u << kItemBits) - 1u;

bool patch_selected(std::span<const PatchId> only, PatchId p) {
  return only.empty() || std::binary_search(only.begin(), only.end(), p);
}

}  // namespace

// ---------------------------------------------------------------- SpatialGrid

SpatialGrid::SpatialGrid(const PatchComplex& complex, double cell_width) {
  check_width(cell_width, "SpatialGrid");
  requested_width_ = cell_width;
  build(complex);
}

void SpatialGrid::rebuild(const PatchComplex& complex) {
  check_width(requested_width_, "SpatialGrid::rebuild (grid never built)");
  build(complex);
}

std::array<int, 3> SpatialGrid::cell_of(const Vec3& p) const {
  return {clamp_cell(p.x(), origin_.x(), cell_width_, dims_[0]),
          clamp_cell(p.y(), origin_.y(), cell_width_, dims_[1]),
          clamp_cell(p.z(), origin_.z(), cell_width_, dims_[2])};
}

void SpatialGrid::build(const PatchComplex& complex) {
  face_refs_.clear();
  face_cells_.clear();
  face_boxes_.clear();
  face_tris_.clear();
  cell_start_.clear();
  cell_items_.clear();
  face_refs_.reserve(static_cast<std::size_t>(complex.num_faces()));
  BoundingBox box;
  std::vector<BoundingBox> face_boxes;
  face_boxes.reserve(face_refs_.capacity());
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      BoundingBox fb;
      for (const PointId q : t) fb.extend(complex.position(q));
      if (!fb.min.allFinite() || !fb.max.allFinite())
        throw InvalidInput("SpatialGrid: non-finite position in patch " + std::to_string(i) +
                           " face " + std::to_string(f));
      box.extend(fb.min);
      box.extend(fb.max);
      face_refs_.push_back(FaceRef{i, f});
      face_boxes.push_back(fb);
      face_tris_.push_back(t);
    }
  }
  // Cells of half the requested (query) width: a query of radius r = requested width
  // then scans a cube of about 2.5 r instead of 3 r on a side (4^3..5^3 small cells
  // instead of 2^3..3^3 large ones), which halves the candidates on a surface mesh.
  cell_width_ = 0.5 * requested_width_;
  if (face_refs_.size() > kItemMask)
    throw InvalidInput("SpatialGrid: more than " + std::to_string(kItemMask) + " faces");
  if (face_refs_.empty()) {
    origin_ = Vec3::Zero();
    dims_ = {0, 0, 0};
    cell_start_.assign(1, 0);
    return;
  }
  origin_ = box.min;
  const double max_cells =
      std::max(static_cast<double>(1 << 22), 8.0 * static_cast<double>(face_refs_.size()));
  dims_ = grid_dims(box.max - box.min, cell_width_, max_cells);
  const std::size_t ncells =
      static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) *
      static_cast<std::size_t>(dims_[2]);

  face_cells_.resize(face_refs_.size());
  face_boxes_.resize(face_refs_.size());
  for (std::size_t k = 0; k < face_refs_.size(); ++k)
    face_boxes_[k] = {face_boxes[k].min.x(), face_boxes[k].min.y(), face_boxes[k].min.z(),
                      face_boxes[k].max.x(), face_boxes[k].max.y(), face_boxes[k].max.z()};
  // CSR in one offsets array (no count / cursor copies, so a rebuild reuses the memory
  // of the last build): counts at c + 2, prefix sums, then the scatter moves each cell's
  // cursor cell_start_[c + 1] from its begin to its end, which is the next cell's begin.
  cell_start_.assign(ncells + 2, 0);
  auto cell_index = [&](int x, int y, int z) {
    return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
  };
  for (std::size_t k = 0; k < face_refs_.size(); ++k) {
    const auto lo = cell_of(face_boxes[k].min);
    const auto hi = cell_of(face_boxes[k].max);
    face_cells_[k] = {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) ++cell_start_[cell_index(x, y, z) + 2];
  }
  for (std::size_t c = 2; c < ncells + 2; ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(static_cast<std::size_t>(cell_start_[ncells + 1]));
  for (std::size_t k = 0; k < face_refs_.size(); ++k) {
    const auto& fc = face_cells_[k];
    for (int z = fc[2]; z <= fc[5]; ++z)
      for (int y = fc[1]; y <= fc[4]; ++y)
        for (int x = fc[0]; x <= fc[3]; ++x) {
          const std::uint32_t first = (x == fc[0] ? 1u : 0u) | (y == fc[1] ? 2u : 0u) |
                                      (z == fc[2] ? 4u : 0u);
          cell_items_[static_cast<std::size_t>(cell_start_[cell_index(x, y, z) + 1]++)] =
              static_cast<std::uint32_t>(k) | (first << kItemBits);
        }
  }
  cell_start_.pop_back();  // now begin(c) = cell_start_[c], end(c) = cell_start_[c + 1]
}

template <class Accept>
void SpatialGrid::query(const Vec3& p, double r, std::vector<FaceRef>& out,
                        std::span<const PatchId> only_patches, Accept&& accept) const {
  if (face_refs_.empty() || !(r > 0.0) || !p.allFinite()) return;
  // Query box in cells; a box entirely outside the grid returns nothing.
  for (int k = 0; k < 3; ++k) {
    const double lo = (p[k] - r - origin_[k]) / cell_width_;
    const double hi = (p[k] + r - origin_[k]) / cell_width_;
    if (hi < 0.0 || lo >= static_cast<double>(dims_[static_cast<std::size_t>(k)])) return;
  }
  const Vec3 rv = Vec3::Constant(r);
  const auto qlo = cell_of(p - rv);
  const auto qhi = cell_of(p + rv);
  const std::size_t first = out.size();
  for (int z = qlo[2]; z <= qhi[2]; ++z)
    for (int y = qlo[1]; y <= qhi[1]; ++y)
      for (int x = qlo[0]; x <= qhi[0]; ++x) {
        const std::size_t c = (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
        for (std::int64_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
          const std::uint32_t entry = cell_items_[static_cast<std::size_t>(e)];
          const std::size_t k = entry & kItemMask;
          // Report each face once: in the first visited cell of its box, the cell
          // (max(lo, qlo)) per axis, i.e. where the cell is the box's first or the query's.
          const std::uint32_t first = entry >> kItemBits;
          if (!((first & 1u) || x == qlo[0]) || !((first & 2u) || y == qlo[1]) ||
              !((first & 4u) || z == qlo[2]))
            continue;
          const FaceRef f = face_refs_[k];
          if (!patch_selected(only_patches, f.patch)) continue;
          if (accept(k)) out.push_back(f);
        }
      }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
            [](const FaceRef& a, const FaceRef& b) {
              return a.patch != b.patch ? a.patch < b.patch : a.face < b.face;
            });
}

void SpatialGrid::faces_within(const PatchComplex& complex, const Vec3& p, double r,
                               std::vector<FaceRef>& out,
                               std::span<const PatchId> only_patches) const {
  // Cheap bounds first, the exact distance only when they cannot decide. The margins
  // (relative 1e-9 on r^2) keep every decision the bounds take equal to the exact test's
  // even with rounding, so the result is the same set as testing every candidate exactly.
  const double r2 = r * r;
  const double reject2 = r2 * (1.0 + 1e-9);
  const double accept2 = r2 * (1.0 - 1e-9);
  const auto& x = complex.positions();
  query(p, r, out, only_patches, [&](std::size_t k) {
    // The box contains the triangle: box distance >= r means face distance >= r.
    const auto& b = face_boxes_[k];
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double lo = b[static_cast<std::size_t>(i)] - p[i];
      const double hi = p[i] - b[static_cast<std::size_t>(i) + 3];
      const double d = std::max({lo, hi, 0.0});
      d2 += d * d;
    }
    if (d2 > reject2) return false;
    // A corner within r means the face is within r.
    const Tri& t = face_tris_[k];
    const Vec3& a = x[static_cast<std::size_t>(t[0])];
    const Vec3& bb = x[static_cast<std::size_t>(t[1])];
    const Vec3& c = x[static_cast<std::size_t>(t[2])];
    if ((a - p).squaredNorm() < accept2 || (bb - p).squaredNorm() < accept2 ||
        (c - p).squaredNorm() < accept2)
      return true;
    return point_triangle_distance(p, a, bb, c) < r;
  });
}

void SpatialGrid::faces_with_centroid_within(const PatchComplex& complex, const Vec3& p,
                                             double r, std::vector<FaceRef>& out,
                                             std::span<const PatchId> only_patches) const {
  const double r2 = r * r;
  const auto& x = complex.positions();
  query(p, r, out, only_patches, [&](std::size_t k) {
    const Tri& t = face_tris_[k];
    const Vec3 c = triangle_centroid(x[static_cast<std::size_t>(t[0])],
                                     x[static_cast<std::size_t>(t[1])],
                                     x[static_cast<std::size_t>(t[2])]);
    return (c - p).squaredNorm() < r2;
  });
}

// ---------------------------------------------------------------- PointGrid

PointGrid::PointGrid(std::span<const Vec3> points, double cell_width)
    : cell_width_(0.5 * cell_width), points_(points.begin(), points.end()) {
  check_width(cell_width, "PointGrid");  // half-width cells: see SpatialGrid::build()
  BoundingBox box;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite())
      throw InvalidInput("PointGrid: point " + std::to_string(i) + " is not finite");
    box.extend(points_[i]);
  }
  if (points_.empty()) {
    cell_start_.assign(1, 0);
    return;
  }
  origin_ = box.min;
  const double max_cells =
      std::max(static_cast<double>(1 << 22), 8.0 * static_cast<double>(points_.size()));
  dims_ = grid_dims(box.max - box.min, cell_width_, max_cells);
  const std::size_t ncells =
      static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]) *
      static_cast<std::size_t>(dims_[2]);
  auto cell_index = [&](const Vec3& q) {
    const int x = clamp_cell(q.x(), origin_.x(), cell_width_, dims_[0]);
    const int y = clamp_cell(q.y(), origin_.y(), cell_width_, dims_[1]);
    const int z = clamp_cell(q.z(), origin_.z(), cell_width_, dims_[2]);
    return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
  };
  cell_start_.assign(ncells + 2, 0);  // the one-array CSR of SpatialGrid::build()
  for (const Vec3& q : points_) ++cell_start_[cell_index(q) + 2];
  for (std::size_t c = 2; c < ncells + 2; ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i)
    cell_items_[static_cast<std::size_t>(cell_start_[cell_index(points_[i]) + 1]++)] =
        static_cast<std::int32_t>(i);
  cell_start_.pop_back();
}

void PointGrid::points_within(const Vec3& p, double r, std::vector<std::int32_t>& out) const {
  if (points_.empty() || !(r > 0.0) || !p.allFinite()) return;
  for (int k = 0; k < 3; ++k) {
    const double lo = (p[k] - r - origin_[k]) / cell_width_;
    const double hi = (p[k] + r - origin_[k]) / cell_width_;
    if (hi < 0.0 || lo >= static_cast<double>(dims_[static_cast<std::size_t>(k)])) return;
  }
  const double r2 = r * r;
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = clamp_cell(p[k] - r, origin_[k], cell_width_, dims_[static_cast<std::size_t>(k)]);
    hi[k] = clamp_cell(p[k] + r, origin_[k], cell_width_, dims_[static_cast<std::size_t>(k)]);
  }
  const std::size_t first = out.size();
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const std::size_t c = (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
        for (std::int64_t e = cell_start_[c]; e < cell_start_[c + 1]; ++e) {
          const std::int32_t i = cell_items_[static_cast<std::size_t>(e)];
          if ((points_[static_cast<std::size_t>(i)] - p).squaredNorm() < r2) out.push_back(i);
        }
      }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace whet
