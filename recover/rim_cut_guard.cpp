#include "recover/rim_cut_guard.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_set>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"

namespace whet {

namespace {

struct Plane {
  Vec3 c, n;
};

std::uint64_t face_key(FaceRef f) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(f.patch)) << 32) |
         static_cast<std::uint32_t>(f.face);
}

}  // namespace

RimCutGuardReport guard_rim_cut_corners(PatchComplex& complex, const std::vector<Vec3>& before,
                                        const RimCutGuardOptions& o) {
  if (before.size() != static_cast<std::size_t>(complex.points_size()))
    throw InvalidInput("guard_rim_cut_corners: before has " + std::to_string(before.size()) +
                       " entries for " + std::to_string(complex.points_size()) + " points");
  const bool finite = std::isfinite(o.radius_rel) && std::isfinite(o.tol_rel) && std::isfinite(o.stand_out_rel);
  if (!finite || !(o.mean_edge > 0.0) || !(o.radius_rel > 0.0) || o.mates < 1 ||
      !(o.mate_deg > 0.0 && o.mate_deg < 90.0) || !(o.tol_rel >= 0.0) || !(o.stand_out_rel >= o.tol_rel))
    throw InvalidInput("guard_rim_cut_corners: needs mean_edge > 0, radius_rel > 0, mates >= 1, "
                       "0 < mate_deg < 90 and 0 <= tol_rel <= stand_out_rel");
  RimCutGuardReport rep;
  const double radius = o.radius_rel * o.mean_edge, r2 = radius * radius;
  const double tol = o.tol_rel * o.mean_edge;
  const double stand_out = o.stand_out_rel * o.mean_edge;
  const double mate = std::cos(o.mate_deg * std::numbers::pi / 180.0);
  std::vector<char> moved(before.size(), 0);
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (complex.position(p) != before[static_cast<std::size_t>(p)]) {
      moved[static_cast<std::size_t>(p)] = 1;
      ++rep.moved;
    }
  std::vector<PointId> stack;
  std::unordered_set<PointId> seen_pt;
  std::unordered_set<std::uint64_t> seen_face;
  std::vector<Plane> near;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!moved[static_cast<std::size_t>(p)]) continue;
    const Vec3 x0 = before[static_cast<std::size_t>(p)], x1 = complex.position(p);
    // the faces within the radius of x0 whose corners did not move, through the topology
    near.clear();
    seen_pt.clear();
    seen_face.clear();
    stack.assign(1, p);
    seen_pt.insert(p);
    while (!stack.empty()) {
      const PointId q = stack.back();
      stack.pop_back();
      for_each_face_around(complex, q, [&](FaceRef f, const Tri& t) {
        if (!seen_face.insert(face_key(f)).second) return;
        bool still = true;
        for (const PointId s : t) still = still && !moved[static_cast<std::size_t>(s)];
        if (still) {
          const Vec3& a = complex.position(t[0]);
          const Vec3& b = complex.position(t[1]);
          const Vec3& c = complex.position(t[2]);
          const Vec3 n = triangle_normal(a, b, c);
          if (!n.isZero(0.0)) near.push_back({triangle_centroid(a, b, c), n});
        }
        for (const PointId s : t)
          if (!seen_pt.count(s) && (before[static_cast<std::size_t>(s)] - x0).squaredNorm() <= r2) {
            seen_pt.insert(s);
            stack.push_back(s);
          }
      });
    }
    // the largest step s in [0, 1] along x1 - x0 that stays within every flat face's plane
    const Vec3 d = x1 - x0;
    double s = 1.0;
    for (const Plane& u : near) {
      int mates = 0;
      for (const Plane& w : near) mates += w.n.dot(u.n) > mate ? 1 : 0;
      if (mates < o.mates) continue;
      // only a plane the point already stands out of (a convex region lies below its faces'
      // planes, so rounded rims moving out onto the far planes' line are never taken back)
      const double h0 = (x0 - u.c).dot(u.n), h1 = (x1 - u.c).dot(u.n);
      if (!(h0 > stand_out)) continue;
      const double limit = h0 + tol;
      if (!(h1 > limit)) continue;
      const double dh = h1 - h0;  // > 0 here
      s = std::min(s, std::max(0.0, (limit - h0) / dh));
    }
    if (!(s < 1.0)) continue;
    // refuse a step back that would turn a triangle around over
    const Vec3 x = x0 + s * d;
    bool ok = true;
    for_each_face_around(complex, p, [&](FaceRef, const Tri& t) {
      if (!ok) return;
      Vec3 v[3], w[3];
      for (int k = 0; k < 3; ++k) {
        v[k] = complex.position(t[static_cast<std::size_t>(k)]);
        w[k] = t[static_cast<std::size_t>(k)] == p ? x : v[k];
      }
      const Vec3 n_now = triangle_cross(v[0], v[1], v[2]);
      const Vec3 n_new = triangle_cross(w[0], w[1], w[2]);
      if (!(n_now.dot(n_new) > 0.0) || !(0.5 * n_new.norm() > o.min_area)) ok = false;
    });
    if (!ok) {
      ++rep.kept;
      continue;
    }
    complex.set_position(p, x);
    ++rep.clamped;
  }
  return rep;
}

}  // namespace whet
