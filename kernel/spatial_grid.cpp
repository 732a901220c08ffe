// Uniform grids (Sec. 3 and 4.1 of the paper). See kernel/spatial_grid.h.
#include "kernel/spatial_grid.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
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

/// floor((x - o) / w) clamped to [0, n - 1], computed in double before the cast. Without
/// a call to floor (a libm call on baseline x86-64): with q = (x - o) / w, floor(q) > 0 iff
/// q >= 1 (false for NaN), floor(q) >= n - 1 iff q >= n - 1 (an integer), and for q >= 1
/// the truncating cast is floor; the same cell as the floor form for every input.
int clamp_cell(double x, double o, double w, int n) {
  const double q = (x - o) / w;
  if (!(q >= 1.0)) return 0;  // also catches NaN
  if (q >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<int>(q);
}

/// Face-index ranges [first, first + count) of the selected patches (face_refs_ is sorted
/// by patch, so a patch's faces are one range; adjacent selected patches are merged).
struct SelectedRanges {
  static constexpr std::size_t kMax = 8;
  std::array<std::uint32_t, kMax> first{}, count{};
  std::size_t n = 0;
  bool all = false;       ///< every face selected: no test
  bool overflow = false;  ///< more than kMax ranges: test by binary search on the patch
};

SelectedRanges select_ranges(std::span<const PatchId> only, const std::vector<std::uint32_t>& patch_first) {
  SelectedRanges s;
  const auto npatches = static_cast<PatchId>(patch_first.size()) - 1;
  if (only.empty()) {
    s.all = true;
    return s;
  }
  for (const PatchId p : only) {
    if (p < 0 || p >= npatches) continue;  // no face of that patch is stored
    const std::uint32_t b = patch_first[static_cast<std::size_t>(p)];
    const std::uint32_t e = patch_first[static_cast<std::size_t>(p) + 1];
    if (b == e) continue;
    if (s.n > 0 && s.first[s.n - 1] + s.count[s.n - 1] == b) {
      s.count[s.n - 1] += e - b;
    } else if (s.n < SelectedRanges::kMax) {
      s.first[s.n] = b;
      s.count[s.n] = e - b;
      ++s.n;
    } else {
      s.overflow = true;
      return s;
    }
  }
  if (s.n == 1 && s.first[0] == 0 && s.count[0] == patch_first.back()) s.all = true;
  return s;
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
  face_boxes_.clear();
  face_tris_.clear();
  cell_start_.clear();
  entry_face_.clear();
  entry_box_.clear();
  side_face_.clear();
  side_box_.clear();
  rho_ = {0.0, 0.0, 0.0};
  patch_first_.assign(static_cast<std::size_t>(std::max<PatchId>(complex.num_patches(), 0)) + 1, 0);
  face_refs_.reserve(static_cast<std::size_t>(complex.num_faces()));
  face_boxes_.reserve(face_refs_.capacity());
  face_tris_.reserve(face_refs_.capacity());
  BoundingBox box;
  const auto& x = complex.positions();
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      BoundingBox fb;
      for (const PointId q : t) fb.extend(x[static_cast<std::size_t>(q)]);
      if (!fb.min.allFinite() || !fb.max.allFinite())
        throw InvalidInput("SpatialGrid: non-finite position in patch " + std::to_string(i) +
                           " face " + std::to_string(f));
      box.extend(fb.min);
      box.extend(fb.max);
      face_refs_.push_back(FaceRef{i, f});
      face_boxes_.push_back({fb.min.x(), fb.min.y(), fb.min.z(), fb.max.x(), fb.max.y(), fb.max.z()});
      face_tris_.push_back(t);
    }
    patch_first_[static_cast<std::size_t>(i) + 1] = static_cast<std::uint32_t>(face_refs_.size());
  }
  // Cells of half the requested (query) width: a query of radius r = requested width
  // then scans a cube of about 2 (r + rho) + r / 2 on a side.
  cell_width_ = 0.5 * requested_width_;
  if (face_refs_.size() >= std::numeric_limits<std::uint32_t>::max())
    throw InvalidInput("SpatialGrid: more than 2^32 - 1 faces");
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
  if (ncells >= std::numeric_limits<std::uint32_t>::max())
    throw InvalidInput("SpatialGrid: too many cells");
  const std::uint32_t kSide = std::numeric_limits<std::uint32_t>::max();

  // Each face goes to the cell of its box centre, unless its box is wider than twice the
  // requested width on some axis (then to the side list); rho is the largest binned
  // half-extent (at most the requested width, so a query spans at most 2 r + 4 cells).
  face_cell_.resize(face_refs_.size());
  // CSR in one offsets array (no count / cursor copies, so a rebuild reuses the memory
  // of the last build): counts at c + 2, prefix sums, then the scatter moves each cell's
  // cursor cell_start_[c + 1] from its begin to its end, which is the next cell's begin.
  cell_start_.assign(ncells + 2, 0);
  std::size_t binned = 0;
  const double side_limit = requested_width_;
  for (std::size_t k = 0; k < face_refs_.size(); ++k) {
    const auto& b = face_boxes_[k];
    const double h0 = 0.5 * (b[3] - b[0]), h1 = 0.5 * (b[4] - b[1]), h2 = 0.5 * (b[5] - b[2]);
    if (h0 > side_limit || h1 > side_limit || h2 > side_limit) {
      face_cell_[k] = kSide;
      side_face_.push_back(static_cast<std::uint32_t>(k));
      side_box_.push_back(b);
      continue;
    }
    rho_[0] = std::max(rho_[0], h0);
    rho_[1] = std::max(rho_[1], h1);
    rho_[2] = std::max(rho_[2], h2);
    const Vec3 centre(0.5 * (b[0] + b[3]), 0.5 * (b[1] + b[4]), 0.5 * (b[2] + b[5]));
    const auto c = cell_of(centre);
    const std::size_t ci = (static_cast<std::size_t>(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0];
    face_cell_[k] = static_cast<std::uint32_t>(ci);
    ++cell_start_[ci + 2];
    ++binned;
  }
  for (std::size_t c = 2; c < ncells + 2; ++c) cell_start_[c] += cell_start_[c - 1];
  entry_face_.resize(binned);
  entry_box_.resize(binned);
  for (std::size_t k = 0; k < face_refs_.size(); ++k) {
    if (face_cell_[k] == kSide) continue;
    const auto e = static_cast<std::size_t>(cell_start_[face_cell_[k] + 1]++);
    entry_face_[e] = static_cast<std::uint32_t>(k);
    entry_box_[e] = face_boxes_[k];
  }
  cell_start_.pop_back();  // now begin(c) = cell_start_[c], end(c) = cell_start_[c + 1]
}

template <class Prefilter, class Accept, class Decide>
void SpatialGrid::query(const Vec3& p, double r, std::vector<FaceRef>& out,
                        std::span<const PatchId> only_patches, Prefilter&& prefilter,
                        Accept&& accept, Decide&& decide) const {
  if (face_refs_.empty() || !(r > 0.0) || !p.allFinite()) return;
  const SelectedRanges sel = select_ranges(only_patches, patch_first_);
  if (!sel.all && !sel.overflow && sel.n == 0) return;  // no stored face of those patches
  thread_local std::vector<std::uint32_t> hits;  // face indices; sorted at the end
  // A face within r of p has its box within r of p, so its box centre within r + rho
  // per axis: the cells of [p - r - rho, p + r + rho] hold every binned face that can
  // be reported. The reach is widened far beyond any rounding of the centres, of rho and
  // of p -+ reach (relative 1e-9 of itself plus 1e-12 of the coordinates' magnitude);
  // the cell index floor((x - o) / w) is monotone in x in floating point.
  bool inside = true;
  std::array<int, 3> qlo{}, qhi{};
  for (int k = 0; k < 3; ++k) {
    const auto ak = static_cast<std::size_t>(k);
    const double reach = (r + rho_[ak]) * (1.0 + 1e-9) +
                         1e-12 * (std::abs(p[k]) + std::abs(origin_[k]) + r + rho_[ak]);
    const double lo = (p[k] - reach - origin_[k]) / cell_width_;
    const double hi = (p[k] + reach - origin_[k]) / cell_width_;
    if (hi < 0.0 || lo >= static_cast<double>(dims_[ak])) {
      inside = false;
      break;
    }
    qlo[ak] = clamp_cell(p[k] - reach, origin_[k], cell_width_, dims_[ak]);
    qhi[ak] = clamp_cell(p[k] + reach, origin_[k], cell_width_, dims_[ak]);
  }
  // The scan, with the patch test as a cheap predicate on the face index. The grid's
  // arrays and sizes are read into locals and the hits written by index into a buffer
  // sized per run of entries, so no store of a hit makes the compiler reload them.
  if (hits.size() < 64) hits.resize(64);
  std::uint32_t* h = hits.data();
  std::size_t nh = 0, cap = hits.size();
  const auto room_for = [&](std::size_t more) {
    if (nh + more > cap) {
      hits.resize(std::max(2 * cap, nh + more));
      h = hits.data();
      cap = hits.size();
    }
  };
  const std::int64_t* const cs = cell_start_.data();
  const std::uint32_t* const ef = entry_face_.data();
  const std::array<double, 6>* const eb = entry_box_.data();
  const std::size_t d0 = static_cast<std::size_t>(dims_[0]), d1 = static_cast<std::size_t>(dims_[1]);
  auto scan = [&](auto&& selected) {
    if (inside) {
      for (int z = qlo[2]; z <= qhi[2]; ++z)
        for (int y = qlo[1]; y <= qhi[1]; ++y) {
          // A row of cells along x is one contiguous run of entries.
          const std::size_t row = (static_cast<std::size_t>(z) * d1 + static_cast<std::size_t>(y)) * d0;
          const auto e0 = static_cast<std::size_t>(cs[row + static_cast<std::size_t>(qlo[0])]);
          const auto e1 = static_cast<std::size_t>(cs[row + static_cast<std::size_t>(qhi[0]) + 1]);
          room_for(e1 - e0);
          // Stage 1, branch-free: the patch test and the cheap bound (the box) keep a
          // candidate by advancing the count over the slot it was written to.
          for (std::size_t e = e0; e < e1; ++e) {
            const std::uint32_t k = ef[e];
            h[nh] = k;
            nh += static_cast<std::size_t>(selected(k) & prefilter(eb[e]));
          }
        }
    }
    room_for(side_face_.size());
    for (std::size_t s = 0; s < side_face_.size(); ++s) {
      h[nh] = side_face_[s];
      nh += static_cast<std::size_t>(selected(side_face_[s]) & prefilter(side_box_[s]));
    }
  };
  if (sel.all) {
    scan([](std::uint32_t) { return true; });
  } else if (sel.overflow) {
    scan([&](std::uint32_t k) {
      return std::binary_search(only_patches.begin(), only_patches.end(), face_refs_[k].patch);
    });
  } else if (sel.n == 1) {
    const std::uint32_t first = sel.first[0], count = sel.count[0];
    scan([first, count](std::uint32_t k) { return k - first < count; });  // unsigned wrap
  } else {
    scan([&sel](std::uint32_t k) {
      for (std::size_t i = 0; i < sel.n; ++i)
        if (k - sel.first[i] < sel.count[i]) return true;
      return false;
    });
  }
  // Stage 2: the full test on the survivors, compacted in place (the order of the hits
  // does not matter before the sort): accept(k) is 1 (in), 0 (out) or 2 (undecided by the
  // cheap tests: `decide(k)` settles it, after the branch-free pass).
  thread_local std::vector<std::uint32_t> undecided;
  if (undecided.size() < nh) undecided.resize(std::max(nh, 2 * undecided.size()));
  std::uint32_t* const u = undecided.data();
  std::size_t kept = 0, nu = 0;
  for (std::size_t i = 0; i < nh; ++i) {
    const std::uint32_t k = h[i];
    const int a = accept(k);
    h[kept] = k;
    kept += static_cast<std::size_t>(a == 1);
    u[nu] = k;
    nu += static_cast<std::size_t>(a == 2);
  }
  for (std::size_t i = 0; i < nu; ++i)
    if (decide(u[i])) h[kept++] = u[i];
  nh = kept;
  // Face indices follow (patch, face) order, so sorting them sorts the references.
  std::sort(h, h + nh);
  const std::size_t first = out.size();
  out.resize(first + nh);
  FaceRef* const o = out.data() + first;
  const FaceRef* const refs = face_refs_.data();
  for (std::size_t i = 0; i < nh; ++i) o[i] = refs[h[i]];
}

void SpatialGrid::faces_within(const PatchComplex& complex, const Vec3& p, double r,
                               std::vector<FaceRef>& out,
                               std::span<const PatchId> only_patches) const {
  // Cheap bounds first, the exact distance only when they cannot decide
  // (triangle_within(), the same set as testing every candidate exactly): the box test
  // of box_rejects() and the corner test of triangle_within_unboxed(), written out with
  // their thresholds computed once (the same expressions, so the same decisions).
  const Vec3* const x = complex.positions().data();
  const Tri* const tris = face_tris_.data();
  const double px = p.x(), py = p.y(), pz = p.z();
  const double reject2 = r * r * (1.0 + 1e-9);  // box_rejects()
  const double accept2 = r * r * (1.0 - 1e-9);  // triangle_within_unboxed()
  const auto box_keeps = [&](const std::array<double, 6>& b) {
    const double dx = std::max(std::max(b[0] - px, px - b[3]), 0.0);
    const double dy = std::max(std::max(b[1] - py, py - b[4]), 0.0);
    const double dz = std::max(std::max(b[2] - pz, pz - b[5]), 0.0);
    return !(dx * dx + dy * dy + dz * dz > reject2);  // box_rejects(), negated
  };
  const auto corners_accept = [&](std::uint32_t k) {  // 1: a corner within r, else 2
    const Tri& t = tris[k];
    const bool in = ((x[static_cast<std::size_t>(t[0])] - p).squaredNorm() < accept2) |
                    ((x[static_cast<std::size_t>(t[1])] - p).squaredNorm() < accept2) |
                    ((x[static_cast<std::size_t>(t[2])] - p).squaredNorm() < accept2);
    return in ? 1 : 2;
  };
  const auto exact = [&](std::uint32_t k) {
    const Tri& t = tris[k];
    return point_triangle_distance(p, x[static_cast<std::size_t>(t[0])], x[static_cast<std::size_t>(t[1])],
                                   x[static_cast<std::size_t>(t[2])]) < r;
  };
  query(p, r, out, only_patches, box_keeps, corners_accept, exact);
}

void SpatialGrid::faces_with_centroid_within(const PatchComplex& complex, const Vec3& p,
                                             double r, std::vector<FaceRef>& out,
                                             std::span<const PatchId> only_patches) const {
  const double r2 = r * r;
  const auto& x = complex.positions();
  query(
      p, r, out, only_patches, [](const std::array<double, 6>&) { return true; },
      [&](std::uint32_t k) {
        const Tri& t = face_tris_[k];
        const Vec3 c = triangle_centroid(x[static_cast<std::size_t>(t[0])],
                                         x[static_cast<std::size_t>(t[1])],
                                         x[static_cast<std::size_t>(t[2])]);
        return (c - p).squaredNorm() < r2 ? 1 : 0;
      },
      [](std::uint32_t) { return false; });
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

void PointGrid::points_within(const Vec3& p, double r, std::vector<std::int32_t>& out, bool sorted) const {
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
  // Rows of cells along x are contiguous runs of items (the same visiting order as cell
  // by cell). A per-thread buffer is sized for every item of the runs first, then written
  // by index (branch-free) with the grid's arrays in locals; the hits are sorted there.
  const std::int64_t* const cs = cell_start_.data();
  const std::int32_t* const items = cell_items_.data();
  const Vec3* const pts = points_.data();
  const std::size_t d0 = static_cast<std::size_t>(dims_[0]), d1 = static_cast<std::size_t>(dims_[1]);
  const auto row_of = [&](int z, int y) {
    return (static_cast<std::size_t>(z) * d1 + static_cast<std::size_t>(y)) * d0;
  };
  std::size_t runs = 0;
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y) {
      const std::size_t row = row_of(z, y);
      runs += static_cast<std::size_t>(cs[row + static_cast<std::size_t>(hi[0]) + 1] -
                                       cs[row + static_cast<std::size_t>(lo[0])]);
    }
  thread_local std::vector<std::int32_t> buf;  // candidates written here, hits appended to out
  if (buf.size() < runs) buf.resize(std::max(runs, 2 * buf.size()));
  std::int32_t* const o = buf.data();
  std::size_t n = 0;
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y) {
      const std::size_t row = row_of(z, y);
      const auto e1 = static_cast<std::size_t>(cs[row + static_cast<std::size_t>(hi[0]) + 1]);
      for (auto e = static_cast<std::size_t>(cs[row + static_cast<std::size_t>(lo[0])]); e < e1; ++e) {
        const std::int32_t i = items[e];
        o[n] = i;
        n += (pts[static_cast<std::size_t>(i)] - p).squaredNorm() < r2 ? 1 : 0;
      }
    }
  // Appending only the hits keeps the caller's capacity at what it was (VertexSharpen
  // keeps one such list per mover).
  if (sorted) std::sort(o, o + n);
  out.insert(out.end(), o, o + n);
}

}  // namespace whet
