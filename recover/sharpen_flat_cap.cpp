#include "recover/sharpen_flat_cap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>

namespace whet {

namespace {

double deg_cos(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

// One face of the support: its flat units (indices into the support's flat list) and the
// area-weighted plane.
struct FaceGroup {
  std::vector<std::size_t> members;
  Vec3 normal = Vec3::Zero();
  Vec3 centre = Vec3::Zero();
};

// True when the units of `x` lie below the plane of `y`: on average by at least `below`,
// none more than `above_max` above it (model units).
bool lies_below(const FaceGroup& x, const FaceGroup& y, std::span<const HermiteUnit> units,
                std::span<const std::int32_t> flat_ids, double below, double above_max) {
  double sum = 0.0, area = 0.0;
  for (const std::size_t m : x.members) {
    const HermiteUnit& u = units[static_cast<std::size_t>(flat_ids[m])];
    const double h = y.normal.dot(u.center - y.centre);
    if (h > above_max) return false;
    sum += u.area * h;
    area += u.area;
  }
  return area > 0.0 && sum / area <= -below;
}

}  // namespace

std::vector<char> find_flat_units(const HermiteCollection& field, double radius,
                                  const SharpenFlatCapOptions& options) {
  const std::span<const HermiteUnit> units = field.units();
  std::vector<char> flat(units.size(), 0);
  const double mate_cos = deg_cos(options.mate_deg);
  const double plane = options.plane_rel * options.mean_edge;
  const double spread = options.spread_rel * options.mean_edge;
  const double r2 = radius * radius;
  std::vector<std::int32_t> near;
  std::vector<Vec3> pts;
  for (std::size_t i = 0; i < units.size(); ++i) {
    const HermiteUnit& u = units[i];
    if (u.normal.isZero(0.0)) continue;
    near.clear();
    const std::array<PatchId, 1> own{u.patch};
    field.gather_indices(u.center, radius, u.patch == kInvalid ? std::span<const PatchId>{} : own, near);
    pts.clear();
    for (const std::int32_t j : near) {
      const HermiteUnit& w = units[static_cast<std::size_t>(j)];
      if (!((w.center - u.center).squaredNorm() < r2)) continue;
      if (!(w.normal.dot(u.normal) >= mate_cos)) continue;
      if (!(std::abs(u.normal.dot(w.center - u.center)) <= plane)) continue;
      pts.push_back(w.center);
    }
    if (static_cast<int>(pts.size()) < options.mates || pts.size() < 2) continue;
    // The smaller standard deviation of the mates' in-plane positions: a strip of units
    // along a blend (one unit wide) is not a face.
    const Vec3 a = u.normal.unitOrthogonal();
    const Vec3 b = u.normal.cross(a);
    double ma = 0.0, mb = 0.0;
    for (const Vec3& p : pts) ma += a.dot(p), mb += b.dot(p);
    ma /= static_cast<double>(pts.size());
    mb /= static_cast<double>(pts.size());
    double saa = 0.0, sbb = 0.0, sab = 0.0;
    for (const Vec3& p : pts) {
      const double da = a.dot(p) - ma, db = b.dot(p) - mb;
      saa += da * da, sbb += db * db, sab += da * db;
    }
    const double n = static_cast<double>(pts.size());
    saa /= n, sbb /= n, sab /= n;
    const double tr = 0.5 * (saa + sbb);
    const double disc = std::sqrt(std::max(0.0, 0.25 * (saa - sbb) * (saa - sbb) + sab * sab));
    const double smaller = std::max(0.0, tr - disc);
    if (std::sqrt(smaller) >= spread) flat[i] = 1;
  }
  return flat;
}

void convex_corner_planes(const Vec3& v, std::span<const std::int32_t> support,
                          std::span<const HermiteUnit> units, const std::vector<char>& flat,
                          const SharpenFlatCapOptions& options, std::vector<FlatCapPlane>& out) {
  const double e = options.mean_edge;
  std::vector<std::int32_t> ids;
  for (const std::int32_t i : support)
    if (flat[static_cast<std::size_t>(i)]) ids.push_back(i);
  if (ids.size() < 3) return;
  // Faces: the largest unassigned flat unit seeds one (ties by index: deterministic).
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return units[static_cast<std::size_t>(ids[x])].area > units[static_cast<std::size_t>(ids[y])].area;
  });
  const double group_cos = deg_cos(options.group_deg);
  std::vector<char> taken(ids.size(), 0);
  std::vector<FaceGroup> faces;
  for (const std::size_t s : order) {
    if (taken[s]) continue;
    const HermiteUnit& seed = units[static_cast<std::size_t>(ids[s])];
    FaceGroup g;
    double area = 0.0;
    for (const std::size_t m : order) {
      if (taken[m]) continue;
      const HermiteUnit& u = units[static_cast<std::size_t>(ids[m])];
      if (!(u.normal.dot(seed.normal) >= group_cos)) continue;
      if (!(std::abs(seed.normal.dot(u.center - seed.center)) <= options.group_plane_rel * e)) continue;
      taken[m] = 1;
      g.members.push_back(m);
      g.normal += u.area * u.normal;
      g.centre += u.area * u.center;
      area += u.area;
    }
    if (!(area > 0.0) || !(g.normal.norm() > 0.0)) continue;
    g.normal.normalize();
    g.centre /= area;
    faces.push_back(std::move(g));
  }
  const std::size_t k = faces.size();
  if (k < 3) return;
  const double turn_cos = deg_cos(options.min_turn_deg);
  const double turn_sin = std::sin(options.min_turn_deg * std::numbers::pi / 180.0);
  const double cross_max = std::sin(std::clamp(options.max_cross_deg, 0.0, 90.0) * std::numbers::pi / 180.0);
  // convex[x][y]: face x's units lie below face y's plane (and the normals are apart).
  std::vector<char> convex(k * k, 0);
  for (std::size_t x = 0; x < k; ++x)
    for (std::size_t y = 0; y < k; ++y)
      if (x != y && faces[x].normal.dot(faces[y].normal) <= turn_cos)
        convex[x * k + y] = lies_below(faces[x], faces[y], units, ids, options.convex_rel * e,
                                       options.plane_rel * e);
  auto pair_convex = [&](std::size_t x, std::size_t y) { return convex[x * k + y] && convex[y * k + x]; };
  for (std::size_t f = 0; f < k; ++f) {
    bool corner = false;
    for (std::size_t a = 0; a < k && !corner; ++a) {
      if (a == f || !pair_convex(a, f)) continue;
      if (faces[a].normal.dot(v - faces[a].centre) > options.on_rel * e) continue;
      for (std::size_t b = a + 1; b < k && !corner; ++b) {
        if (b == f || !pair_convex(b, f) || !pair_convex(a, b)) continue;
        if (faces[b].normal.dot(v - faces[b].centre) > options.on_rel * e) continue;
        const Vec3 line = faces[a].normal.cross(faces[b].normal);
        const double len = line.norm();
        const double cross = len > 0.0 ? std::abs(faces[f].normal.dot(line)) / len : 0.0;
        // ca19b: the tip of a short cut face: the A-B line runs into F's plane at a shallow
        // angle (F tapers along the edge); at a box-like corner it runs in steeply
        corner = len > 0.0 && cross >= turn_sin && cross <= cross_max;
      }
    }
    if (!corner) continue;
    for (const std::size_t m : faces[f].members) {
      const HermiteUnit& u = units[static_cast<std::size_t>(ids[m])];
      out.push_back(FlatCapPlane{u.normal, u.normal.dot(u.center)});
    }
  }
}

double flat_cap_fraction(const Vec3& v, const Vec3& v0, const Vec3& target,
                         std::span<const FlatCapPlane> planes, const SharpenFlatCapOptions& options) {
  const double tol = options.tol_rel * options.mean_edge;
  double t = 1.0;
  for (const FlatCapPlane& p : planes) {
    const double hv = p.height(v);
    const double ht = p.height(target);
    const double limit = std::max(std::max(p.height(v0), 0.0) + tol, hv);
    if (!(ht > limit) || !(ht > hv)) continue;
    t = std::min(t, std::clamp((limit - hv) / (ht - hv), 0.0, 1.0));
  }
  return t;
}

}  // namespace whet
