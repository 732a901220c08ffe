#include "recover/sharp_region_profile.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "kernel/errors.h"
#include "recover/hermite.h"

namespace whet {

namespace {

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

}  // namespace

SharpRegionProfile sharp_region_profile(const PatchComplex& complex, std::span<const char> mark, double radius) {
  const std::size_t np = static_cast<std::size_t>(complex.points_size());
  if (mark.size() != np)
    throw InvalidInput("sharp_region_profile: mark has " + std::to_string(mark.size()) + " entries for " +
                       std::to_string(np) + " points");
  if (!(radius > 0.0)) throw InvalidInput("sharp_region_profile: radius must be > 0");
  SharpRegionProfile out;
  out.region_of.assign(np, -1);
  out.point_turn_deg.assign(np, 0.0);
  std::vector<std::vector<PointId>> members;
  for (PointId s = 0; s < complex.points_size(); ++s) {
    if (!mark[static_cast<std::size_t>(s)] || out.region_of[static_cast<std::size_t>(s)] >= 0) continue;
    const std::int32_t r = static_cast<std::int32_t>(members.size());
    members.emplace_back();
    std::vector<PointId> stack{s};
    out.region_of[static_cast<std::size_t>(s)] = r;
    while (!stack.empty()) {
      const PointId p = stack.back();
      stack.pop_back();
      members.back().push_back(p);
      for (const PointId q : complex.point_neighbours(p))
        if (mark[static_cast<std::size_t>(q)] && out.region_of[static_cast<std::size_t>(q)] < 0) {
          out.region_of[static_cast<std::size_t>(q)] = r;
          stack.push_back(q);
        }
    }
  }
  out.regions.resize(members.size());
  // step: dihedral angles of the interior edges between faces with a marked corner
  std::vector<double> num(members.size(), 0.0), den(members.size(), 0.0);
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    std::unordered_map<std::uint64_t, std::pair<Vec3, std::int32_t>> open;  // edge key -> first face normal, region
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = complex.face_points(FaceRef{i, f});
      std::int32_t r = -1;
      for (const PointId q : t) r = std::max(r, out.region_of[static_cast<std::size_t>(q)]);
      if (r < 0) continue;
      const HermiteUnit u = make_hermite_unit(complex, FaceRef{i, f});
      if (!(u.area > 0.0)) continue;
      for (int k = 0; k < 3; ++k) {
        const PointId a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
        const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
        const auto it = open.find(key);
        if (it == open.end()) {
          open.emplace(key, std::make_pair(u.normal, r));
          continue;
        }
        const double d = angle_deg(u.normal, it->second.first);
        const double l = (complex.position(a) - complex.position(b)).norm();
        num[static_cast<std::size_t>(r)] += l * d * d;
        den[static_cast<std::size_t>(r)] += l * d;
        open.erase(it);
      }
    }
  }
  // turn: the largest angle between two face normals within the radius, per point
  const HermiteCollection faces(encode_hermite_units(complex), radius);
  const std::span<const HermiteUnit> all = faces.units();
  std::vector<std::int32_t> near;
  std::vector<double> turns;
  for (std::size_t r = 0; r < members.size(); ++r) {
    turns.clear();
    for (const PointId p : members[r]) {
      near.clear();
      faces.gather_indices(complex.position(p), radius, complex.patches_around(p), near);
      double best = 1.0;
      for (std::size_t a = 0; a < near.size(); ++a) {
        const HermiteUnit& ua = all[static_cast<std::size_t>(near[a])];
        if (!(ua.area > 0.0)) continue;
        for (std::size_t b = a + 1; b < near.size(); ++b) {
          const HermiteUnit& ub = all[static_cast<std::size_t>(near[b])];
          if (ub.area > 0.0) best = std::min(best, ua.normal.dot(ub.normal));
        }
      }
      turns.push_back(std::acos(std::clamp(best, -1.0, 1.0)) * 180.0 / std::numbers::pi);
      out.point_turn_deg[static_cast<std::size_t>(p)] = turns.back();
    }
    SharpRegionStats& s = out.regions[r];
    s.points = members[r].size();
    std::nth_element(turns.begin(), turns.begin() + static_cast<std::ptrdiff_t>(turns.size() / 2), turns.end());
    s.turn_deg = turns[turns.size() / 2];
    s.step_deg = den[r] > 0.0 ? num[r] / den[r] : 0.0;
    s.concentration = s.turn_deg > 0.0 ? s.step_deg / s.turn_deg : 0.0;
  }
  return out;
}

}  // namespace whet
