#include "recover/far_keel_gate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel/errors.h"
#include "recover/hermite.h"

namespace whet {

namespace {

double angle_deg(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi; }

/// Whether the far keel around x shows a right angle (the file comment of the header).
bool shows_right_angle(const std::vector<const HermiteUnit*>& near, const std::vector<const HermiteUnit*>& far,
                       const Vec3& x, double split, double min_area, double cos_cone, double flat_deg,
                       double right_deg) {
  if (near.size() < 2) return false;
  double best = 2.0;
  std::size_t ia = 0, ib = 1;
  for (std::size_t a = 0; a < near.size(); ++a)
    for (std::size_t b = a + 1; b < near.size(); ++b) {
      const double d = near[a]->normal.dot(near[b]->normal);
      if (d < best) {
        best = d;
        ia = a;
        ib = b;
      }
    }
  Vec3 side[2] = {near[ia]->normal, near[ib]->normal};
  for (int it = 0; it < 10; ++it) {
    Vec3 sa = Vec3::Zero(), sb = Vec3::Zero();
    for (const HermiteUnit* h : near) (h->normal.dot(side[0]) >= h->normal.dot(side[1]) ? sa : sb) += h->area * h->normal;
    if (sa.norm() == 0.0 || sb.norm() == 0.0) return false;
    side[0] = sa.normalized();
    side[1] = sb.normalized();
  }
  Vec3 n[2][2] = {{Vec3::Zero(), Vec3::Zero()}, {Vec3::Zero(), Vec3::Zero()}};
  double area[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
  for (const HermiteUnit* h : far) {
    const double d0 = h->normal.dot(side[0]), d1 = h->normal.dot(side[1]);
    if (std::max(d0, d1) < cos_cone) continue;
    const int s = d0 >= d1 ? 0 : 1;
    const int half = (h->center - x).norm() < split ? 0 : 1;
    n[s][half] += h->area * h->normal;
    area[s][half] += h->area;
  }
  for (int s = 0; s < 2; ++s) {
    if (area[s][0] < min_area || area[s][1] < min_area || n[s][0].norm() == 0.0 || n[s][1].norm() == 0.0) return false;
    if (angle_deg(n[s][0], n[s][1]) > flat_deg) return false;
  }
  return angle_deg(n[0][0] + n[0][1], n[1][0] + n[1][1]) >= right_deg;
}

}  // namespace

std::vector<FarKeelRegion> far_keel_right_share(const PatchComplex& complex, std::span<const char> sharp_point,
                                                std::span<const std::int32_t> region_of, std::size_t num_regions,
                                                const FarKeelGateOptions& o) {
  const std::size_t np = static_cast<std::size_t>(complex.points_size());
  if (sharp_point.size() != np || region_of.size() != np)
    throw InvalidInput("far_keel_right_share: sharp_point and region_of must have one entry per point");
  if (!(o.mean_edge > 0.0) || !(o.near_radius > 0.0) || !(o.far_min_rel >= 0.0) || !(o.far_max_rel > o.far_min_rel) ||
      !(o.cone_deg > 0.0 && o.cone_deg <= 180.0) || !(o.flat_deg >= 0.0) || !(o.min_area_rel >= 0.0))
    throw InvalidInput("far_keel_right_share: bad options");
  std::vector<FarKeelRegion> out(num_regions);
  std::vector<HermiteUnit> units;
  std::vector<char> keel;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      units.push_back(make_hermite_unit(complex, FaceRef{i, f}));
      bool k = units.back().area > 0.0;
      for (const PointId q : complex.face_points(FaceRef{i, f})) k = k && !sharp_point[static_cast<std::size_t>(q)];
      keel.push_back(k);
    }
  }
  const double far_min = o.far_min_rel * o.mean_edge, far_max = o.far_max_rel * o.mean_edge;
  const double reach = std::max(o.near_radius, far_max);
  const HermiteCollection all(units, reach);
  const double split = 0.5 * (far_min + far_max);
  const double min_area = o.min_area_rel * o.mean_edge * o.mean_edge;
  const double cos_cone = std::cos(o.cone_deg * std::numbers::pi / 180.0);
  std::vector<std::int32_t> idx;
  std::vector<const HermiteUnit*> near, far;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    const std::int32_t r = region_of[static_cast<std::size_t>(p)];
    if (r < 0 || static_cast<std::size_t>(r) >= num_regions) continue;
    FarKeelRegion& reg = out[static_cast<std::size_t>(r)];
    ++reg.points;
    const Vec3 x = complex.position(p);
    idx.clear();
    all.gather_indices(x, reach, complex.patches_around(p), idx);
    near.clear();
    far.clear();
    for (const std::int32_t k : idx) {
      if (!keel[static_cast<std::size_t>(k)]) continue;
      const HermiteUnit& h = units[static_cast<std::size_t>(k)];
      const double d = (h.center - x).norm();
      if (d < o.near_radius) near.push_back(&h);
      if (d >= far_min && d < far_max) far.push_back(&h);
    }
    if (shows_right_angle(near, far, x, split, min_area, cos_cone, o.flat_deg, o.right_deg)) ++reg.right_points;
  }
  return out;
}

}  // namespace whet
