#include "recover/sharpen_flat_cap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>

#include "kernel/parallel.h"

namespace whet {

namespace {

double deg_cos(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

// True when the units of `x` lie below the plane of `y`: on average by at least `below`,
// none more than `above_max` above it (model units).
bool lies_below(const CornerFace& x, const CornerFace& y, std::span<const HermiteUnit> units,
                const ConvexCornerFaces& all, double below, double above_max) {
  double sum = 0.0, area = 0.0;
  for (std::size_t j = x.first; j < x.first + x.count; ++j) {
    const HermiteUnit& u = units[static_cast<std::size_t>(all.flat_ids[all.members[j]])];
    const double h = y.normal.dot(u.center - y.centre);
    if (h > above_max) return false;
    sum += u.area * h;
    area += u.area;
  }
  return area > 0.0 && sum / area <= -below;
}

// The smaller variance of `pts`' positions in the plane normal to `n` (the smaller
// eigenvalue of their 2x2 in-plane covariance): a strip of units along a blend (one unit
// wide) is not a face.
double smaller_in_plane_variance(const Vec3& n, const std::vector<Vec3>& pts) {
  const Vec3 a = n.unitOrthogonal();
  const Vec3 b = n.cross(a);
  double ma = 0.0, mb = 0.0;
  for (const Vec3& p : pts) ma += a.dot(p), mb += b.dot(p);
  ma /= static_cast<double>(pts.size());
  mb /= static_cast<double>(pts.size());
  double saa = 0.0, sbb = 0.0, sab = 0.0;
  for (const Vec3& p : pts) {
    const double da = a.dot(p) - ma, db = b.dot(p) - mb;
    saa += da * da, sbb += db * db, sab += da * db;
  }
  const double n_pts = static_cast<double>(pts.size());
  saa /= n_pts, sbb /= n_pts, sab /= n_pts;
  const double tr = 0.5 * (saa + sbb);
  const double disc = std::sqrt(std::max(0.0, 0.25 * (saa - sbb) * (saa - sbb) + sab * sab));
  return std::max(0.0, tr - disc);
}

// The support's flat units grouped into faces: the largest unassigned flat unit seeds one
// (ties by index: deterministic; out.flat_ids is in sort_by_area order).
void group_faces(std::span<const HermiteUnit> units, const SharpenFlatCapOptions& options,
                 ConvexCornerFaces& out) {
  const std::vector<std::int32_t>& ids = out.flat_ids;  // seeds in this order
  const double group_cos = deg_cos(options.group_deg);
  const double e = options.mean_edge;
  std::vector<char>& taken = out.taken;
  taken.assign(ids.size(), 0);
  for (std::size_t s = 0; s < ids.size(); ++s) {
    if (taken[s]) continue;
    const HermiteUnit& seed = units[static_cast<std::size_t>(ids[s])];
    CornerFace g;
    g.first = out.members.size();
    double area = 0.0;
    for (std::size_t m = s; m < ids.size(); ++m) {
      if (taken[m]) continue;
      const HermiteUnit& u = units[static_cast<std::size_t>(ids[m])];
      if (!(u.normal.dot(seed.normal) >= group_cos)) continue;
      if (!(std::abs(seed.normal.dot(u.center - seed.center)) <= options.group_plane_rel * e)) continue;
      taken[m] = 1;
      out.members.push_back(m);
      g.normal += u.area * u.normal;
      g.centre += u.area * u.center;
      area += u.area;
    }
    g.count = out.members.size() - g.first;
    if (!(area > 0.0) || !(g.normal.norm() > 0.0)) {
      out.members.resize(g.first);
      continue;
    }
    g.normal.normalize();
    g.centre /= area;
    out.faces.push_back(g);
  }
}

// The (F, A, B) triples of out.faces passing tests (1), (2) and (4).
void find_corner_triples(std::span<const HermiteUnit> units, const SharpenFlatCapOptions& options,
                         ConvexCornerFaces& out) {
  const std::vector<CornerFace>& faces = out.faces;
  const std::size_t k = faces.size();
  if (k < 3) return;
  const double e = options.mean_edge;
  const double turn_cos = deg_cos(options.min_turn_deg);
  const double turn_sin = std::sin(options.min_turn_deg * std::numbers::pi / 180.0);
  const double cross_max = std::sin(std::clamp(options.max_cross_deg, 0.0, 90.0) * std::numbers::pi / 180.0);
  // convex[x][y]: face x's units lie below face y's plane (and the normals are apart).
  std::vector<char> convex(k * k, 0);
  for (std::size_t x = 0; x < k; ++x)
    for (std::size_t y = 0; y < k; ++y)
      if (x != y && faces[x].normal.dot(faces[y].normal) <= turn_cos)
        convex[x * k + y] = lies_below(faces[x], faces[y], units, out, options.convex_rel * e,
                                       options.plane_rel * e);
  auto pair_convex = [&](std::size_t x, std::size_t y) { return convex[x * k + y] && convex[y * k + x]; };
  for (std::size_t f = 0; f < k; ++f)
    for (std::size_t a = 0; a < k; ++a) {
      if (a == f || !pair_convex(a, f)) continue;
      for (std::size_t b = a + 1; b < k; ++b) {
        if (b == f || !pair_convex(b, f) || !pair_convex(a, b)) continue;
        const Vec3 line = faces[a].normal.cross(faces[b].normal);
        const double len = line.norm();
        const double cross = len > 0.0 ? std::abs(faces[f].normal.dot(line)) / len : 0.0;
        // ca19b: the tip of a short cut face: the A-B line runs into F's plane at a shallow
        // angle (F tapers along the edge); at a box-like corner it runs in steeply
        if (len > 0.0 && cross >= turn_sin && cross <= cross_max)
          out.corners.push_back({static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(a),
                                 static_cast<std::uint32_t>(b)});
      }
    }
}

}  // namespace

FlatUnits::FlatUnits(const HermiteCollection& field, double radius, const SharpenFlatCapOptions& options)
    : field_(&field), radius_(radius), options_(options) {
  const std::span<const HermiteUnit> units = field.units();
  std::vector<std::int32_t> by_area(units.size());
  std::iota(by_area.begin(), by_area.end(), 0);
  std::sort(by_area.begin(), by_area.end(), [&](std::int32_t x, std::int32_t y) {
    const double ax = units[static_cast<std::size_t>(x)].area;
    const double ay = units[static_cast<std::size_t>(y)].area;
    return ax > ay || (ax == ay && x < y);
  });
  rank_.assign(units.size(), 0);
  for (std::size_t r = 0; r < by_area.size(); ++r)
    rank_[static_cast<std::size_t>(by_area[r])] = static_cast<std::int32_t>(r);
  by_rank_ = std::move(by_area);
  state_ = std::make_unique<std::atomic<std::int8_t>[]>(units.size());
  for (std::size_t i = 0; i < units.size(); ++i) state_[i].store(-1, std::memory_order_relaxed);
}

bool FlatUnits::is_flat(std::int32_t i) const {
  const auto k = static_cast<std::size_t>(i);
  const std::int8_t s = state_[k].load(std::memory_order_relaxed);
  if (s >= 0) return s != 0;
  const bool flat = decide(k);
  state_[k].store(flat ? 1 : 0, std::memory_order_relaxed);
  return flat;
}

std::vector<char> FlatUnits::all(int threads) const {
  std::vector<char> out(size(), 0);
  parallel_for(size(), threads, [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) out[i] = is_flat(static_cast<std::int32_t>(i));
  });
  return out;
}

bool FlatUnits::decide(std::size_t i) const {
  const std::span<const HermiteUnit> units = field_->units();
  const HermiteUnit& u = units[i];
  if (u.normal.isZero(0.0)) return false;
  const double mate_cos = deg_cos(options_.mate_deg);
  const double plane = options_.plane_rel * options_.mean_edge;
  thread_local std::vector<std::int32_t> near, mates;
  thread_local std::vector<Vec3> pts;
  near.clear();
  // The grid's own test |c - u.c|^2 < radius^2: every unit returned is within the radius.
  field_->gather_indices_unordered(u.center, radius_, near);
  mates.clear();
  for (const std::int32_t j : near) {
    const HermiteUnit& w = units[static_cast<std::size_t>(j)];
    if (u.patch != kInvalid && w.patch != u.patch) continue;  // its own patch only
    if (!(w.normal.dot(u.normal) >= mate_cos)) continue;
    if (!(std::abs(u.normal.dot(w.center - u.center)) <= plane)) continue;
    mates.push_back(j);
  }
  if (static_cast<int>(mates.size()) < options_.mates || mates.size() < 2) return false;
  // In index order, so the sums below are the same whatever order the grid visits.
  std::sort(mates.begin(), mates.end());
  pts.clear();
  for (const std::int32_t j : mates) pts.push_back(units[static_cast<std::size_t>(j)].center);
  return std::sqrt(smaller_in_plane_variance(u.normal, pts)) >= options_.spread_rel * options_.mean_edge;
}

FlatUnits find_flat_units(const HermiteCollection& field, double radius, const SharpenFlatCapOptions& options,
                          int threads) {
  FlatUnits out(field, radius, options);
  out.all(threads);
  return out;
}

void sort_by_area(const FlatUnits& flat, std::vector<std::int32_t>& ids) {
  // Sorting the places themselves (plain ints, no lookup per comparison) and mapping back.
  for (std::int32_t& i : ids) i = flat.rank()[static_cast<std::size_t>(i)];
  std::sort(ids.begin(), ids.end());
  for (std::int32_t& i : ids) i = flat.by_rank()[static_cast<std::size_t>(i)];
}

bool update_convex_corner_faces(std::span<const std::int32_t> flat_support, std::span<const HermiteUnit> units,
                                const SharpenFlatCapOptions& options, ConvexCornerFaces& out) {
  // Most calls find the same flat units as last time and stop here.
  if (out.built && std::equal(flat_support.begin(), flat_support.end(), out.flat_ids.begin(), out.flat_ids.end()))
    return false;
  out.flat_ids.assign(flat_support.begin(), flat_support.end());
  out.faces.clear();
  out.members.clear();
  out.corners.clear();
  out.built = true;
  if (out.flat_ids.size() < 3) return true;
  group_faces(units, options, out);
  find_corner_triples(units, options, out);
  return true;
}

void convex_corner_planes(const Vec3& v, const ConvexCornerFaces& faces, std::span<const HermiteUnit> units,
                          const SharpenFlatCapOptions& options, std::vector<FlatCapPlane>& out) {
  if (faces.corners.empty()) return;
  const double on = options.on_rel * options.mean_edge;
  auto on_or_below = [&](std::uint32_t x) {
    return !(faces.faces[x].normal.dot(v - faces.faces[x].centre) > on);
  };
  // Triples are in f order: F's planes go out once, at its first triple that holds at v.
  std::uint32_t done = static_cast<std::uint32_t>(faces.faces.size());
  for (const auto& [f, a, b] : faces.corners) {
    if (f == done || !on_or_below(a) || !on_or_below(b)) continue;
    done = f;
    const CornerFace& face = faces.faces[f];
    for (std::size_t j = face.first; j < face.first + face.count; ++j) {
      const HermiteUnit& u = units[static_cast<std::size_t>(faces.flat_ids[faces.members[j]])];
      out.push_back(FlatCapPlane{u.normal, u.normal.dot(u.center)});
    }
  }
}

void convex_corner_planes(const Vec3& v, std::span<const std::int32_t> support,
                          std::span<const HermiteUnit> units, const FlatUnits& flat,
                          const SharpenFlatCapOptions& options, std::vector<FlatCapPlane>& out) {
  std::vector<std::int32_t> ids;
  for (const std::int32_t i : support)
    if (flat.is_flat(i)) ids.push_back(i);
  sort_by_area(flat, ids);
  ConvexCornerFaces faces;
  update_convex_corner_faces(ids, units, options, faces);
  convex_corner_planes(v, faces, units, options, out);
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
