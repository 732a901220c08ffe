#include "recover/collapse_intersection_guard.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/triangle_intersection.h"

namespace whet {

namespace {

using Corners = std::array<Vec3, 3>;

Corners corners_of(const PatchComplex& complex, const Tri& t) {
  return {complex.position(t[0]), complex.position(t[1]), complex.position(t[2])};
}

bool shares_point(const Tri& a, const Tri& b) {
  for (const PointId p : a)
    for (const PointId q : b)
      if (p == q) return true;
  return false;
}

bool same_face(FaceRef a, FaceRef b) { return a.patch == b.patch && a.face == b.face; }

}  // namespace

std::size_t CollapseIntersectionGuard::CellHash::operator()(const std::array<std::int64_t, 3>& c) const noexcept {
  return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
}

CollapseIntersectionGuard::CollapseIntersectionGuard(const PatchComplex& complex, double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw InvalidInput("CollapseIntersectionGuard: cell width must be finite and > 0");
  inv_cell_ = 1.0 / cell;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f)) insert(complex, FaceRef{i, f});
  }
}

void CollapseIntersectionGuard::insert(const PatchComplex& complex, FaceRef f) {
  const Corners c = corners_of(complex, complex.face_points(f));
  const Vec3 lo = c[0].cwiseMin(c[1]).cwiseMin(c[2]) * inv_cell_;
  const Vec3 hi = c[0].cwiseMax(c[1]).cwiseMax(c[2]) * inv_cell_;
  std::array<std::int64_t, 3> a{}, b{};
  std::int64_t span = 1;
  for (int k = 0; k < 3; ++k) {
    a[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::floor(lo[k]));
    b[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::floor(hi[k]));
    span *= b[static_cast<std::size_t>(k)] - a[static_cast<std::size_t>(k)] + 1;
  }
  if (span > kMaxCellsPerFace) {
    big_faces_.push_back(f);
    return;
  }
  for (std::int64_t x = a[0]; x <= b[0]; ++x)
    for (std::int64_t y = a[1]; y <= b[1]; ++y)
      for (std::int64_t z = a[2]; z <= b[2]; ++z) cells_[{x, y, z}].push_back(f);
}

template <class Fn>
void CollapseIntersectionGuard::for_each_candidate(const Vec3& lo, const Vec3& hi, Fn&& fn) const {
  std::vector<FaceRef> seen = big_faces_;
  std::array<std::int64_t, 3> a{}, b{};
  for (int k = 0; k < 3; ++k) {
    a[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::floor(lo[k] * inv_cell_));
    b[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(std::floor(hi[k] * inv_cell_));
  }
  // (a query box is that of a triangle around a short edge: a few cells)
  for (std::int64_t x = a[0]; x <= b[0]; ++x)
    for (std::int64_t y = a[1]; y <= b[1]; ++y)
      for (std::int64_t z = a[2]; z <= b[2]; ++z) {
        const auto it = cells_.find({x, y, z});
        if (it != cells_.end()) seen.insert(seen.end(), it->second.begin(), it->second.end());
      }
  std::sort(seen.begin(), seen.end(), [](FaceRef u, FaceRef v) {
    return u.patch != v.patch ? u.patch < v.patch : u.face < v.face;
  });
  seen.erase(std::unique(seen.begin(), seen.end(), same_face), seen.end());
  for (const FaceRef f : seen)
    if (fn(f)) return;
}

bool CollapseIntersectionGuard::creates_intersection(const PatchComplex& complex, PointId from,
                                                     PointId to) const {
  std::vector<FaceRef> changing;
  for_each_face_around(complex, from, [&](FaceRef f, const Tri&) { changing.push_back(f); });
  bool found = false;
  for (const FaceRef f : changing) {
    const Tri before = complex.face_points(f);
    if (std::find(before.begin(), before.end(), to) != before.end()) continue;  // removed
    Tri after = before;
    for (PointId& p : after)
      if (p == from) p = to;
    const Corners old_c = corners_of(complex, before), new_c = corners_of(complex, after);
    if (is_degenerate_triangle(new_c[0], new_c[1], new_c[2])) continue;  // the area test's job
    const bool old_ok = !is_degenerate_triangle(old_c[0], old_c[1], old_c[2]);
    const Vec3 lo = new_c[0].cwiseMin(new_c[1]).cwiseMin(new_c[2]);
    const Vec3 hi = new_c[0].cwiseMax(new_c[1]).cwiseMax(new_c[2]);
    for_each_candidate(lo, hi, [&](FaceRef g) {
      if (complex.patch(g.patch).is_deleted_face(g.face)) return false;
      if (std::any_of(changing.begin(), changing.end(), [&](FaceRef c) { return same_face(c, g); }))
        return false;  // moves with this collapse; they all share `to` afterwards
      const Tri other = complex.face_points(g);
      if (shares_point(after, other)) return false;
      const Corners oc = corners_of(complex, other);
      const Vec3 olo = oc[0].cwiseMin(oc[1]).cwiseMin(oc[2]);
      const Vec3 ohi = oc[0].cwiseMax(oc[1]).cwiseMax(oc[2]);
      if ((olo.array() > hi.array()).any() || (ohi.array() < lo.array()).any()) return false;
      if (is_degenerate_triangle(oc[0], oc[1], oc[2])) return false;
      if (!triangles_intersect(new_c, oc)) return false;
      // Already through each other before the collapse: not this collapse's doing.
      if (old_ok && !shares_point(before, other) && triangles_intersect(old_c, oc)) return false;
      found = true;
      return true;
    });
    if (found) return true;
  }
  return false;
}

void CollapseIntersectionGuard::after_collapse(const PatchComplex& complex, PointId to) {
  std::vector<FaceRef> around;
  for_each_face_around(complex, to, [&](FaceRef f, const Tri&) { around.push_back(f); });
  for (const FaceRef f : around) insert(complex, f);
}

}  // namespace whet
