#include "recover/collapse_intersection_guard.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/triangle_intersection.h"

namespace whet {

namespace {

using Corners = std::array<Vec3, 3>;

Corners corners_of(const PatchComplex& complex, const Tri& t) {
  return {complex.position(t[0]), complex.position(t[1]), complex.position(t[2])};
}

struct Box {
  Vec3 lo, hi;
};

Box box_of(const Corners& c) {
  return {c[0].cwiseMin(c[1]).cwiseMin(c[2]), c[0].cwiseMax(c[1]).cwiseMax(c[2])};
}

bool shares_point(const Tri& a, const Tri& b) {
  for (const PointId p : a)
    for (const PointId q : b)
      if (p == q) return true;
  return false;
}

int shared_points(const Tri& a, const Tri& b) {
  int n = 0;
  for (const PointId p : a)
    for (const PointId q : b) n += p == q;
  return n;
}

bool same_face(FaceRef a, FaceRef b) { return a.patch == b.patch && a.face == b.face; }

// floor(x) as an integer, clamped far inside the int64 range (a cell index of a point
// 1e18 cells from the origin, or of a NaN, is meaningless but must not be UB).
std::int64_t cell_floor(double x) {
  constexpr double kLimit = 4.0e18;
  if (!(x > -kLimit)) return static_cast<std::int64_t>(-kLimit);
  if (!(x < kLimit)) return static_cast<std::int64_t>(kLimit);
  return static_cast<std::int64_t>(std::floor(x));
}

}  // namespace

std::size_t CollapseIntersectionGuard::CellHash::operator()(const std::array<std::int64_t, 3>& c) const noexcept {
  // (unsigned arithmetic: wraps instead of overflowing)
  return static_cast<std::size_t>(static_cast<std::uint64_t>(c[0]) * 73856093u ^
                                  static_cast<std::uint64_t>(c[1]) * 19349663u ^
                                  static_cast<std::uint64_t>(c[2]) * 83492791u);
}

CollapseIntersectionGuard::CollapseIntersectionGuard(const PatchComplex& complex, double cell)
    : cell_(cell), inv_cell_(1.0 / cell) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw InvalidInput("CollapseIntersectionGuard: cell width must be finite and > 0");
  changed_.resize(static_cast<std::size_t>(complex.num_patches()));
  for (PatchId i = 0; i < complex.num_patches(); ++i)
    changed_[static_cast<std::size_t>(i)].assign(static_cast<std::size_t>(complex.patch(i).faces_size()), 0);
}

bool CollapseIntersectionGuard::is_changed(FaceRef f) const {
  return changed_[static_cast<std::size_t>(f.patch)][static_cast<std::size_t>(f.face)] != 0;
}

void CollapseIntersectionGuard::insert_changed(const PatchComplex& complex, FaceRef f) {
  char& flag = changed_[static_cast<std::size_t>(f.patch)][static_cast<std::size_t>(f.face)];
  if (!flag) changed_list_.push_back(f);
  flag = 1;
  const Box box = box_of(corners_of(complex, complex.face_points(f)));
  const Vec3 lo = box.lo * inv_cell_, hi = box.hi * inv_cell_;
  std::array<std::int64_t, 3> a{}, b{};
  double span = 1.0;  // (in double: a product of three spans can overflow int64)
  for (int k = 0; k < 3; ++k) {
    a[static_cast<std::size_t>(k)] = cell_floor(lo[k]);
    b[static_cast<std::size_t>(k)] = cell_floor(hi[k]);
    span *= static_cast<double>(b[static_cast<std::size_t>(k)] - a[static_cast<std::size_t>(k)]) + 1.0;
  }
  if (span > static_cast<double>(kMaxCellsPerFace)) {
    changed_big_.push_back(f);
    return;
  }
  for (std::int64_t x = a[0]; x <= b[0]; ++x)
    for (std::int64_t y = a[1]; y <= b[1]; ++y)
      for (std::int64_t z = a[2]; z <= b[2]; ++z) changed_cells_[{x, y, z}].push_back(f);
}

void CollapseIntersectionGuard::build_initial(const PatchComplex& complex) {
  built_ = true;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::size_t faces = 0;
  for (PatchId i = 0; i < complex.num_patches(); ++i) faces += static_cast<std::size_t>(complex.patch(i).num_faces());
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (!complex.users(p).empty()) {
      lo = lo.cwiseMin(complex.position(p));
      hi = hi.cwiseMax(complex.position(p));
    }
  if (faces == 0 || !(lo.array() <= hi.array()).all()) return;
  if (!(hi - lo).allFinite() || !(cell_ > 0.0)) {
    // Coordinates spanning more than DBL_MAX: no grid; every query tests every face.
    for (PatchId i = 0; i < complex.num_patches(); ++i)
      for (FaceId f = 0; f < complex.patch(i).faces_size(); ++f)
        if (!complex.patch(i).is_deleted_face(f)) initial_big_.push_back(FaceRef{i, f});
    return;
  }
  // Cells of two mean edges, coarsened so that there are at most about 2 cells per face.
  double w = 2.0 * cell_;
  const Vec3 extent = hi - lo;
  const double budget = std::max(64.0, 2.0 * static_cast<double>(faces));
  while ((std::floor(extent.x() / w) + 1) * (std::floor(extent.y() / w) + 1) * (std::floor(extent.z() / w) + 1) > budget)
    w *= 2.0;
  initial_cell_ = w;
  origin_ = lo;
  for (int k = 0; k < 3; ++k) dims_[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::floor(extent[k] / w)) + 1;
  auto cell_index = [&](const Vec3& c) {
    std::int64_t idx = 0;
    for (int k = 2; k >= 0; --k) {
      const auto n = dims_[static_cast<std::size_t>(k)];
      const auto v = std::clamp(cell_floor((c[k] - origin_[k]) / w), std::int64_t{0}, n - 1);
      idx = idx * n + v;
    }
    return static_cast<std::size_t>(idx);
  };
  const auto cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  cell_start_.assign(cells + 1, 0);
  std::vector<std::uint32_t> face_cell;
  std::vector<FaceRef> binned;
  face_cell.reserve(faces);
  binned.reserve(faces);
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Box box = box_of(corners_of(complex, m.face_points(f)));
      const Vec3& blo = box.lo;
      const Vec3& bhi = box.hi;
      const Vec3 half = 0.5 * (bhi - blo);
      if (half.maxCoeff() > w) {
        initial_big_.push_back(FaceRef{i, f});
        continue;
      }
      rho_ = rho_.cwiseMax(half);
      const std::size_t cell = cell_index(0.5 * (blo + bhi));
      face_cell.push_back(static_cast<std::uint32_t>(cell));
      binned.push_back(FaceRef{i, f});
      ++cell_start_[cell + 1];
    }
  }
  for (std::size_t k = 0; k < cells; ++k) cell_start_[k + 1] += cell_start_[k];
  entries_.resize(binned.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t j = 0; j < binned.size(); ++j) entries_[fill[face_cell[j]]++] = binned[j];
}

template <class Fn>
void CollapseIntersectionGuard::for_each_candidate(const PatchComplex& complex, const Vec3& lo,
                                                   const Vec3& hi, Fn&& fn) {
  if (!built_) build_initial(complex);
  // Unchanged faces whose box centre can make their box meet the query box.
  scratch_.clear();
  if (!entries_.empty()) {
    std::array<std::int64_t, 3> qa{}, qb{};
    for (int k = 0; k < 3; ++k) {
      const auto n = dims_[static_cast<std::size_t>(k)];
      const double reach = rho_[k] * (1.0 + 1e-9) + 1e-12 * (std::abs(lo[k]) + std::abs(hi[k]) + rho_[k]);
      qa[static_cast<std::size_t>(k)] = std::clamp(
          cell_floor((lo[k] - reach - origin_[k]) / initial_cell_), std::int64_t{0}, n - 1);
      qb[static_cast<std::size_t>(k)] = std::clamp(
          cell_floor((hi[k] + reach - origin_[k]) / initial_cell_), std::int64_t{0}, n - 1);
    }
    for (std::int64_t z = qa[2]; z <= qb[2]; ++z)
      for (std::int64_t y = qa[1]; y <= qb[1]; ++y) {
        const auto row = static_cast<std::size_t>((z * dims_[1] + y) * dims_[0]);
        const std::uint32_t e0 = cell_start_[row + static_cast<std::size_t>(qa[0])];
        const std::uint32_t e1 = cell_start_[row + static_cast<std::size_t>(qb[0]) + 1];
        for (std::uint32_t e = e0; e < e1; ++e)
          if (!is_changed(entries_[e])) scratch_.push_back(entries_[e]);
      }
  }
  for (const FaceRef f : initial_big_)
    if (!is_changed(f)) scratch_.push_back(f);
  // Changed faces, by their current boxes.
  scratch_.insert(scratch_.end(), changed_big_.begin(), changed_big_.end());
  std::array<std::int64_t, 3> a{}, b{};
  double span = 1.0;
  for (int k = 0; k < 3; ++k) {
    a[static_cast<std::size_t>(k)] = cell_floor(lo[k] * inv_cell_);
    b[static_cast<std::size_t>(k)] = cell_floor(hi[k] * inv_cell_);
    span *= static_cast<double>(b[static_cast<std::size_t>(k)] - a[static_cast<std::size_t>(k)]) + 1.0;
  }
  if (span > static_cast<double>(changed_list_.size())) {
    // A query wider than there are changed faces: the list is shorter than the cells.
    scratch_.insert(scratch_.end(), changed_list_.begin(), changed_list_.end());
  } else if (!changed_cells_.empty())
    for (std::int64_t x = a[0]; x <= b[0]; ++x)
      for (std::int64_t y = a[1]; y <= b[1]; ++y)
        for (std::int64_t z = a[2]; z <= b[2]; ++z) {
          const auto it = changed_cells_.find({x, y, z});
          if (it != changed_cells_.end()) scratch_.insert(scratch_.end(), it->second.begin(), it->second.end());
        }
  std::sort(scratch_.begin(), scratch_.end(), [](FaceRef u, FaceRef v) {
    return u.patch != v.patch ? u.patch < v.patch : u.face < v.face;
  });
  scratch_.erase(std::unique(scratch_.begin(), scratch_.end(), same_face), scratch_.end());
  for (const FaceRef f : scratch_)
    if (fn(f)) return;
}

bool CollapseIntersectionGuard::creates_intersection(const PatchComplex& complex, PointId from,
                                                     PointId to) {
  return creates_intersection(complex, from, to, complex.position(to));
}

bool CollapseIntersectionGuard::creates_intersection(const PatchComplex& complex, PointId from,
                                                     PointId to, const Vec3& to_position) {
  struct Moved {
    Tri before, after;
    Corners old_c, new_c;
    Vec3 lo, hi;
    bool old_ok;
    PatchId patch;
  };
  std::vector<FaceRef> changing;
  for_each_face_around(complex, from, [&](FaceRef f, const Tri&) { changing.push_back(f); });
  const std::size_t around_from = changing.size();
  // A survivor that moves: the faces around it (except those around `from`, which the
  // collapse removes or already lists) move with it.
  const bool to_moves = to_position != complex.position(to);
  if (to_moves)
    for_each_face_around(complex, to, [&](FaceRef f, const Tri& t) {
      if (std::find(t.begin(), t.end(), from) == t.end()) changing.push_back(f);
    });
  auto corners_after = [&](const Tri& t) {
    Corners c = corners_of(complex, t);
    for (int k = 0; k < 3; ++k)
      if (t[static_cast<std::size_t>(k)] == to) c[static_cast<std::size_t>(k)] = to_position;
    return c;
  };
  std::vector<Moved> moved;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < changing.size(); ++i) {
    const FaceRef f = changing[i];
    Moved m;
    m.patch = f.patch;
    m.before = complex.face_points(f);
    if (i < around_from && std::find(m.before.begin(), m.before.end(), to) != m.before.end())
      continue;  // removed
    m.after = m.before;
    for (PointId& p : m.after)
      if (p == from) p = to;
    m.old_c = corners_of(complex, m.before);
    m.new_c = corners_after(m.after);
    if (is_degenerate_triangle(m.new_c[0], m.new_c[1], m.new_c[2])) continue;  // the area test's job
    m.old_ok = !is_degenerate_triangle(m.old_c[0], m.old_c[1], m.old_c[2]);
    const Box box = box_of(m.new_c);
    m.lo = box.lo;
    m.hi = box.hi;
    lo = lo.cwiseMin(m.lo);
    hi = hi.cwiseMax(m.hi);
    moved.push_back(m);
  }
  if (moved.empty()) return false;
  // One query for the whole collapse; each candidate is then tested against the new
  // triangles whose boxes it meets.
  bool found = false;
  for_each_candidate(complex, lo, hi, [&](FaceRef g) {
    if (complex.patch(g.patch).is_deleted_face(g.face)) return false;
    if (std::any_of(changing.begin(), changing.end(), [&](FaceRef c) { return same_face(c, g); }))
      return false;  // moves with this collapse; they all share `to` afterwards
    const Tri other = complex.face_points(g);
    const Corners oc = corners_of(complex, other);
    const Box obox = box_of(oc);
    const Vec3& olo = obox.lo;
    const Vec3& ohi = obox.hi;
    bool checked_degenerate = false;
    // si14: may a pair sharing exactly one point with this candidate be tested?
    const auto skip_shared = [&](const Moved& m, const Tri& t) {
      const bool test_one = shared_point_ == SharedPoint::All ||
                            (shared_point_ == SharedPoint::AcrossPatches && m.patch != g.patch);
      return test_one ? shared_points(t, other) > 1 : shares_point(t, other);
    };
    for (const Moved& m : moved) {
      if (skip_shared(m, m.after)) continue;
      if ((olo.array() > m.hi.array()).any() || (ohi.array() < m.lo.array()).any()) continue;
      if (!checked_degenerate) {
        if (is_degenerate_triangle(oc[0], oc[1], oc[2])) return false;
        checked_degenerate = true;
      }
      if (!triangles_intersect(m.new_c, oc)) continue;
      // Already through each other before the collapse: not this collapse's doing.
      if (m.old_ok && !skip_shared(m, m.before) && triangles_intersect(m.old_c, oc)) continue;
      found = true;
      return true;
    }
    return false;
  });
  return found;
}

void CollapseIntersectionGuard::after_collapse(const PatchComplex& complex, PointId to) {
  std::vector<FaceRef> around;
  for_each_face_around(complex, to, [&](FaceRef f, const Tri&) { around.push_back(f); });
  for (const FaceRef f : around) insert_changed(complex, f);
}

}  // namespace whet
