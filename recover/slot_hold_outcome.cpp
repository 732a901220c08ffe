// Narrow slots held by their outcome. See recover/slot_hold_outcome.h.
#include "recover/slot_hold_outcome.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "kernel/errors.h"
#include "kernel/union_find.h"
#include "recover/laplacian_relaxation.h"

namespace whet {

void check_slot_outcome_options(const SlotOutcomeOptions& o) {
  auto finite_non_negative = [](double x, const char* name) {
    if (!(x >= 0.0) || !std::isfinite(x))
      throw InvalidInput(std::string("SlotOutcomeOptions.") + name + " must be finite and >= 0, got " + std::to_string(x));
  };
  finite_non_negative(o.min_collapse_share, "min_collapse_share");
  finite_non_negative(o.max_gap_rel, "max_gap_rel");
  finite_non_negative(o.min_gap_rel, "min_gap_rel");
  finite_non_negative(o.radius_rel, "radius_rel");
  finite_non_negative(o.lateral_rel, "lateral_rel");
  finite_non_negative(o.between_tol_rel, "between_tol_rel");
  finite_non_negative(o.mouth_radius_rel, "mouth_radius_rel");
  finite_non_negative(o.mouth_outside_frac, "mouth_outside_frac");
  finite_non_negative(o.thin_solid_rel, "thin_solid_rel");
  if (o.min_collapse_share > 1.0) throw InvalidInput("SlotOutcomeOptions.min_collapse_share must be <= 1");
  if (o.min_points < 0 || o.grow_rings < 0 || o.sharpen_passes < 0 || o.relaxation_passes < 0)
    throw InvalidInput("SlotOutcomeOptions: counts must be >= 0");
  if (!(o.cone_deg > 0.0 && o.cone_deg < 90.0))
    throw InvalidInput("SlotOutcomeOptions.cone_deg must be in (0, 90), got " + std::to_string(o.cone_deg));
}

namespace {

struct SlotPair {
  double gap = std::numeric_limits<double>::infinity();
  Vec3 mid{0.0, 0.0, 0.0};   // the middle between the two walls' face centers
  Vec3 axis{0.0, 0.0, 0.0};  // the first wall's normal (into the gap)
  bool mouth = false;
};

// The narrowest slot v lies in: two faces of `near` across each other, normals within the
// cone of opposite, facing each other across a gap between min_gap and max_gap, v between
// their planes (up to tol); and whether v is at the slot's mouth.
SlotPair slot_pair(std::span<const HermiteUnit> all, const std::vector<std::int32_t>& near, const Vec3& v,
                   double cone_cos, double min_gap, double max_gap, double tol, double lateral,
                   double mouth_radius, double mouth_out) {
  SlotPair best;
  const double sin_cone = std::sqrt(std::max(0.0, 1.0 - cone_cos * cone_cos));
  for (std::size_t a = 0; a < near.size(); ++a) {
    const HermiteUnit& f = all[static_cast<std::size_t>(near[a])];
    if (!(f.area > 0.0)) continue;
    if ((v - f.center).dot(f.normal) < -tol) continue;
    for (std::size_t b = a + 1; b < near.size(); ++b) {
      const HermiteUnit& g = all[static_cast<std::size_t>(near[b])];
      if (!(g.area > 0.0) || f.normal.dot(g.normal) >= -cone_cos) continue;
      const double d1 = (g.center - f.center).dot(f.normal);
      const double d2 = (f.center - g.center).dot(g.normal);
      if (!(d1 > 0.0 && d2 > 0.0)) continue;
      const double gap = 0.5 * (d1 + d2);
      if (gap < min_gap || gap > max_gap || gap >= best.gap) continue;
      if (((g.center - f.center) - d1 * f.normal).norm() > lateral) continue;  // across
      if ((v - g.center).dot(g.normal) < -tol) continue;
      best.gap = gap;
      best.mid = 0.5 * (f.center + g.center);
      best.axis = f.normal;
      best.mouth = false;
      if (mouth_radius > 0.0) {
        for (const std::int32_t c : near) {
          const HermiteUnit& h = all[static_cast<std::size_t>(c)];
          if (!(h.area > 0.0) || std::abs(h.normal.dot(f.normal)) > sin_cone) continue;
          if ((h.center - v).squaredNorm() > mouth_radius * mouth_radius) continue;
          const double out = mouth_out * gap + tol;
          if ((h.center - f.center).dot(f.normal) < -out || (h.center - g.center).dot(g.normal) < -out) {
            best.mouth = true;
            break;
          }
        }
      }
    }
  }
  return best;
}

// True when v lies across a solid thinner than max_thick (two faces of `near` across each
// other, normals within the cone of opposite, each behind the other, v between them).
bool in_thin_solid(std::span<const HermiteUnit> all, const std::vector<std::int32_t>& near, const Vec3& v,
                   double cone_cos, double min_thick, double max_thick, double tol, double lateral) {
  for (std::size_t a = 0; a < near.size(); ++a) {
    const HermiteUnit& f = all[static_cast<std::size_t>(near[a])];
    if (!(f.area > 0.0) || (v - f.center).dot(f.normal) > tol) continue;
    for (std::size_t b = a + 1; b < near.size(); ++b) {
      const HermiteUnit& g = all[static_cast<std::size_t>(near[b])];
      if (!(g.area > 0.0) || f.normal.dot(g.normal) >= -cone_cos) continue;
      const double d1 = (g.center - f.center).dot(f.normal);
      const double d2 = (f.center - g.center).dot(g.normal);
      if (!(d1 < 0.0 && d2 < 0.0)) continue;
      const double thick = -0.5 * (d1 + d2);
      if (thick < min_thick || thick > max_thick) continue;
      if (((g.center - f.center) - d1 * f.normal).norm() > lateral) continue;
      if ((v - g.center).dot(g.normal) > tol) continue;
      return true;
    }
  }
  return false;
}

}  // namespace

std::vector<char> slot_hold_outcome_mask(const PatchComplex& complex, const MeshRecoveringState& state,
                                         const HermiteCollection& field, double mean_edge,
                                         const SlotOutcomeOptions& options, SlotOutcomeReport* report) {
  check_slot_outcome_options(options);
  SlotOutcomeReport rep;
  if (report) *report = rep;
  if (!(options.min_collapse_share > 0.0) || !(mean_edge > 0.0)) return {};
  const double radius = options.radius_rel * mean_edge;
  const HermiteCollection faces(encode_hermite_units(complex), radius > 0.0 ? radius : mean_edge);
  const double cone_cos = std::cos(options.cone_deg * std::numbers::pi / 180.0);
  const std::size_t n = std::min(state.sharp_point.size(), static_cast<std::size_t>(complex.points_size()));
  const double tol = options.between_tol_rel * mean_edge;
  std::vector<SlotPair> pair(n);
  std::vector<std::int32_t> near;
  for (std::size_t k = 0; k < n; ++k) {
    if (!state.sharp_point[k]) continue;
    const auto p = static_cast<PointId>(k);
    if (complex.kind(p) != PointKind::Inner) continue;  // one patch: junction sheets are no slot
    near.clear();
    const Vec3& v = complex.position(p);
    faces.gather_indices(v, radius, complex.patches_around(p), near);
    pair[k] = slot_pair(faces.units(), near, v, cone_cos, options.min_gap_rel * mean_edge,
                        options.max_gap_rel * mean_edge, tol, options.lateral_rel * mean_edge,
                        options.mouth_radius_rel * mean_edge, options.mouth_outside_frac);
    if (pair[k].mouth && options.thin_solid_rel > 0.0 &&
        in_thin_solid(faces.units(), near, v, cone_cos, options.min_gap_rel * mean_edge,
                      options.thin_solid_rel * mean_edge, tol, options.lateral_rel * mean_edge))
      pair[k].mouth = false;
  }
  auto has = [&](std::size_t k) { return std::isfinite(pair[k].gap); };
  UnionFind sets(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!has(k)) continue;
    for (const PointId q : complex.point_neighbours(static_cast<PointId>(k)))
      if (static_cast<std::size_t>(q) < n && has(static_cast<std::size_t>(q))) sets.unite(static_cast<std::int32_t>(k), q);
  }
  std::vector<std::int32_t> slot_of(n, -1);
  std::vector<std::int32_t> root_slot(n, -1);
  std::vector<std::size_t> size;
  for (std::size_t k = 0; k < n; ++k) {
    if (!has(k)) continue;
    const auto r = static_cast<std::size_t>(sets.find(static_cast<std::int32_t>(k)));
    if (root_slot[r] < 0) {
      root_slot[r] = static_cast<std::int32_t>(size.size());
      size.push_back(0);
    }
    slot_of[k] = root_slot[r];
    ++size[static_cast<std::size_t>(slot_of[k])];
  }
  std::vector<char> cand(size.size(), 0);
  for (std::size_t s = 0; s < size.size(); ++s) {
    cand[s] = size[s] >= static_cast<std::size_t>(options.min_points);
    if (cand[s]) {
      ++rep.candidate_slots;
      rep.candidate_points += size[s];
    }
  }
  if (rep.candidate_slots == 0) {
    if (report) *report = rep;
    return {};
  }
  // The trial: the relaxation and one VertexSharpen run of the pipeline on a copy.
  PatchComplex trial = complex;
  MeshRecoveringState ts = state;
  ts.record_input_normals(trial);
  LaplacianRelaxationOptions l;
  l.passes = options.relaxation_passes;
  l.lambda = options.relaxation_lambda;
  l.bisection_steps = options.bisection_steps;
  l.min_area = options.min_area;
  relax_sharp_points(trial, ts.sharp_point, l);
  ts.record_normals(trial);
  ts.min_normal_cos = options.min_normal_cos;
  VertexSharpenOptions v;
  v.params = options.params;
  v.passes = options.sharpen_passes;
  v.bisection_steps = options.bisection_steps;
  v.min_area = options.min_area;
  vertex_sharpen(trial, field, ts, v);
  // Per candidate: the share of its wall points that went half way to the middle plane.
  std::vector<std::size_t> walls(size.size(), 0), collapsed(size.size(), 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (slot_of[k] < 0 || !cand[static_cast<std::size_t>(slot_of[k])]) continue;
    const SlotPair& sp = pair[k];
    const double half = 0.5 * sp.gap;
    const double s0 = (complex.position(static_cast<PointId>(k)) - sp.mid).dot(sp.axis) / half;
    const double s1 = (trial.position(static_cast<PointId>(k)) - sp.mid).dot(sp.axis) / half;
    if (std::abs(s0) < 0.5) continue;
    ++walls[static_cast<std::size_t>(slot_of[k])];
    if (std::abs(s1) <= 0.5 * std::abs(s0)) ++collapsed[static_cast<std::size_t>(slot_of[k])];
  }
  std::vector<char> held(size.size(), 0);
  for (std::size_t s = 0; s < size.size(); ++s) {
    if (!cand[s]) continue;
    const double share = walls[s] > 0 ? static_cast<double>(collapsed[s]) / static_cast<double>(walls[s]) : 0.0;
    rep.max_share = std::max(rep.max_share, share);
    held[s] = walls[s] > 0 && share >= options.min_collapse_share;
    if (held[s]) ++rep.held_slots;
    std::vector<double> gaps;
    for (std::size_t k = 0; k < n; ++k)
      if (slot_of[k] == static_cast<std::int32_t>(s)) gaps.push_back(pair[k].gap / mean_edge);
    const auto mid = gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2);
    std::nth_element(gaps.begin(), mid, gaps.end());
    rep.candidates.push_back({size[s], walls[s], collapsed[s], share, *mid, held[s] != 0});
  }
  std::vector<char> mask(n, 0);
  std::vector<PointId> front;
  for (std::size_t k = 0; k < n; ++k)
    if (slot_of[k] >= 0 && held[static_cast<std::size_t>(slot_of[k])] && !pair[k].mouth) {
      mask[k] = 1;
      front.push_back(static_cast<PointId>(k));
    }
  for (int ring = 0; ring < options.grow_rings && !front.empty(); ++ring) {
    std::vector<PointId> next;
    for (const PointId p : front)
      for (const PointId q : complex.point_neighbours(p)) {
        const auto kq = static_cast<std::size_t>(q);
        if (kq < n && state.sharp_point[kq] && !mask[kq] && !pair[kq].mouth) {
          mask[kq] = 1;
          next.push_back(q);
        }
      }
    front.swap(next);
  }
  for (std::size_t k = 0; k < n; ++k) rep.held_points += mask[k] ? 1u : 0u;
  if (report) *report = rep;
  return mask;
}

}  // namespace whet
