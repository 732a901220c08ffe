#include "recover/geometry_recovering.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "kernel/parallel.h"
#include "kernel/spatial_grid.h"
#include "recover/sharp_region_profile.h"

namespace whet {

std::vector<char> movable_sharp_points(const PatchComplex& complex,
                                       std::span<const char> sharp_point) {
  std::vector<char> move(static_cast<std::size_t>(complex.points_size()), 0);
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (static_cast<std::size_t>(p) >= sharp_point.size() || !sharp_point[static_cast<std::size_t>(p)])
      continue;
    const PointKind k = complex.kind(p);
    move[static_cast<std::size_t>(p)] = k == PointKind::Inner || k == PointKind::Common;
  }
  return move;
}

void check_side_lock(const GeometryRecoveringOptions& o, const std::string& owner) {
  if (!(o.side_lock_free == 0.0 ||
        (std::isfinite(o.side_lock_free) && o.side_lock_full >= 0.0 && o.side_lock_free > o.side_lock_full)))
    throw InvalidInput(owner + ": side_lock_full and side_lock_free must satisfy 0 <= full < free (free = 0: no "
                       "side lock), got " + std::to_string(o.side_lock_full) + " and " +
                       std::to_string(o.side_lock_free));
  if (o.side_lock_free > 0.0 && !(o.side_lock_cone_deg > 0.0 && o.side_lock_cone_deg <= 90.0))
    throw InvalidInput(owner + ": side_lock_cone_deg must be in (0, 90], got " +
                       std::to_string(o.side_lock_cone_deg));
  if (!(o.thin_wall_lock >= 0.0 && o.thin_wall_lock <= 1.0))
    throw InvalidInput(owner + ": thin_wall_lock must be in [0, 1] (0 = off), got " +
                       std::to_string(o.thin_wall_lock));
  if (!(o.slide_cone_deg >= 0.0 && o.slide_cone_deg < 180.0))
    throw InvalidInput(owner + ": slide_cone_deg must be in [0, 180) (0 = off), got " +
                       std::to_string(o.slide_cone_deg));
  if (o.straddle_slide_cone_deg != 0.0 &&
      !(o.straddle_slide_cone_deg > 0.0 && o.straddle_slide_max_deg > o.straddle_slide_cone_deg &&
        o.straddle_slide_max_deg < 180.0 && o.straddle_slide_h_rel > 0.0 && std::isfinite(o.straddle_slide_h_rel) &&
        o.straddle_slide_mates >= 1 && o.straddle_slide_mate_deg > 0.0 && o.straddle_slide_mate_deg < 90.0))
    throw InvalidInput(owner + ": the straddle slide needs 0 < straddle_slide_cone_deg < straddle_slide_max_deg < 180, "
                       "straddle_slide_h_rel > 0, straddle_slide_mates >= 1 and 0 < straddle_slide_mate_deg < 90");
  if (o.straddle_wide_max_deg != 0.0 &&
      !(o.straddle_slide_cone_deg > 0.0 && o.straddle_wide_max_deg > o.straddle_slide_max_deg &&
        o.straddle_wide_max_deg < 180.0 && o.straddle_wide_h_rel > 0.0 && std::isfinite(o.straddle_wide_h_rel) &&
        o.straddle_wide_own_deg >= 0.0 && o.straddle_wide_chamfer_deg > o.straddle_wide_own_deg &&
        o.straddle_wide_chamfer_deg <= 180.0))
    throw InvalidInput(owner + ": the wide straddle needs the straddle slide, straddle_slide_max_deg < "
                       "straddle_wide_max_deg < 180, straddle_wide_h_rel > 0 and 0 <= straddle_wide_own_deg < "
                       "straddle_wide_chamfer_deg <= 180");
  if ((o.slide_cone_deg > 0.0 || o.straddle_slide_cone_deg > 0.0) &&
      !(o.slide_keel_full_deg >= 0.0 && o.slide_keel_free_deg > o.slide_keel_full_deg && o.slide_keel_free_deg <= 180.0))
    throw InvalidInput(owner + ": slide_keel_full_deg and slide_keel_free_deg must satisfy 0 <= full < free <= 180, got " +
                       std::to_string(o.slide_keel_full_deg) + " and " + std::to_string(o.slide_keel_free_deg));
  if (!(o.hold_turn_full_deg >= 0.0) ||
      (o.hold_turn_full_deg > 0.0 && !(o.hold_turn_free_deg > o.hold_turn_full_deg && o.hold_turn_free_deg <= 180.0)))
    throw InvalidInput(owner + ": hold_turn_full_deg and hold_turn_free_deg must satisfy 0 < full < free <= 180 "
                       "(full = 0: no region hold), got " + std::to_string(o.hold_turn_full_deg) + " and " +
                       std::to_string(o.hold_turn_free_deg));
}

namespace {

struct SideLock {
  PointId point = kInvalid;
  Vec3 normal = Vec3::Zero();  ///< input normal (area-weighted over the point's faces)
  double weight = 0.0;         ///< 1: no motion along the normal; 0: free
};

/// The area-weighted unit normal of p's triangles at the current positions; zero for a
/// degenerate ring (the triangles' crosses sum to zero).
Vec3 ring_normal(const PatchComplex& complex, PointId p) {
  Vec3 sum = Vec3::Zero();
  for_each_face_around(complex, p, [&](FaceRef, const Tri& t) {
    sum += triangle_cross(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
  });
  const double len = sum.norm();
  return len > 0.0 ? Vec3(sum / len) : Vec3::Zero();
}

/// True when the support of a point at v with input normal n (faces within `radius`, of
/// `patches`) holds two faces on either side of a thin solid the point lies across:
/// both normals within the cone of being perpendicular to n (|n_f.n| < sin(cone)), turned
/// by more than 180 degrees minus the cone from each other (n_f.n_g < -cone_cos), and each
/// behind the other ((c_g - c_f).n_f < 0 and (c_f - c_g).n_g < 0: the solid between them,
/// not a slot). See GeometryRecoveringOptions::thin_wall_lock.
bool in_thin_wall(const HermiteCollection& faces, const Vec3& v, const Vec3& n, double radius,
                  std::span<const PatchId> patches, double cone_cos) {
  const double sin_cone = std::sqrt(std::max(0.0, 1.0 - cone_cos * cone_cos));
  std::vector<std::int32_t> near;
  faces.gather_indices(v, radius, patches, near);
  const std::span<const HermiteUnit> all = faces.units();
  std::vector<const HermiteUnit*> side;
  for (const std::int32_t i : near) {
    const HermiteUnit& u = all[static_cast<std::size_t>(i)];
    if (u.area > 0.0 && std::abs(u.normal.dot(n)) < sin_cone) side.push_back(&u);
  }
  for (std::size_t a = 0; a < side.size(); ++a)
    for (std::size_t b = a + 1; b < side.size(); ++b) {
      const HermiteUnit& f = *side[a];
      const HermiteUnit& g = *side[b];
      if (f.normal.dot(g.normal) < -cone_cos && (g.center - f.center).dot(f.normal) < 0.0 &&
          (f.center - g.center).dot(g.normal) < 0.0)
        return true;
    }
  return false;
}

/// The filtered points whose input surface is flat at the filter's scale (see
/// GeometryRecoveringOptions::side_lock_full). Points shared by several patches lie on a
/// junction curve and are never locked.
std::vector<SideLock> side_locks(const PatchComplex& complex, std::span<const char> move,
                                 const BilateralParams& params,
                                 const GeometryRecoveringOptions& options) {
  std::vector<SideLock> out;
  if (!(options.side_lock_free > 0.0)) return out;
  const double k_full = options.side_lock_full / (2.0 * params.sigma_c);
  const double k_free = options.side_lock_free / (2.0 * params.sigma_c);
  const double cone = std::cos(options.side_lock_cone_deg * std::numbers::pi / 180.0);
  const HermiteCollection faces(encode_hermite_units(complex), params.sigma_c);
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!move[static_cast<std::size_t>(p)] || complex.kind(p) != PointKind::Inner) continue;
    const Vec3 n = ring_normal(complex, p);
    if (n.isZero(0.0)) continue;
    const Vec3& v = complex.position(p);
    const double kappa = one_sided_curvature(faces, v, n, params.sigma_c, complex.patches_around(p), cone);
    if (kappa < 0.0) continue;
    double w = kappa <= k_full ? 1.0
               : kappa >= k_free ? 0.0
                                 : (k_free - kappa) / (k_free - k_full);
    if (w < options.thin_wall_lock && in_thin_wall(faces, v, n, 2.0 * params.sigma_c, complex.patches_around(p), cone))
      w = options.thin_wall_lock;
    if (w > 0.0) out.push_back(SideLock{p, n, w});
  }
  return out;
}

/// The own-side normal of every filtered inner point at the current positions (the
/// area-weighted normal of its triangles), zero elsewhere (common points, degenerate
/// rings): FilterPassOptions::own_normal.
void own_normals(const PatchComplex& complex, std::span<const char> move, std::vector<Vec3>& out) {
  out.assign(static_cast<std::size_t>(complex.points_size()), Vec3::Zero());
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!move[static_cast<std::size_t>(p)] || complex.kind(p) != PointKind::Inner) continue;
    out[static_cast<std::size_t>(p)] = ring_normal(complex, p);
  }
}

/// GeometryRecoveringOptions::straddle_slide_cone_deg: true when a keel unit among `near`
/// (indices into `all`) turns from the point's input normal n (unit) by the straddle cone
/// to straddle_slide_max_deg, has its plane within straddle_slide_h_rel sigma_s of v and
/// at least straddle_slide_mates units of `near` within straddle_slide_mate_deg of it.
bool straddles_shallow_crease(std::span<const HermiteUnit> all, std::span<const std::int32_t> near,
                              const Vec3& v, const Vec3& n, const BilateralParams& params,
                              const GeometryRecoveringOptions& options) {
  constexpr double deg = std::numbers::pi / 180.0;
  const double lo = std::cos(options.straddle_slide_max_deg * deg);   // most turned
  const double hi = std::cos(options.straddle_slide_cone_deg * deg);  // least turned
  const double mate = std::cos(options.straddle_slide_mate_deg * deg);
  const double h_max = options.straddle_slide_h_rel * params.sigma_s;
  for (const std::int32_t i : near) {
    const HermiteUnit& u = all[static_cast<std::size_t>(i)];
    if (!(u.area > 0.0)) continue;
    const double c = n.dot(u.normal);
    if (c < lo || c > hi || !(std::abs((u.center - v).dot(u.normal)) < h_max)) continue;
    int mates = 0;
    for (const std::int32_t j : near) {
      const HermiteUnit& w = all[static_cast<std::size_t>(j)];
      if (w.area > 0.0 && w.normal.dot(u.normal) > mate) ++mates;
    }
    if (mates >= options.straddle_slide_mates) return true;
  }
  return false;
}

/// GeometryRecoveringOptions::straddle_wide_max_deg: the angle (degrees) from n (unit) to
/// the point's own flat face, the unit among `near` nearest n with at least
/// straddle_slide_mates units of `near` within straddle_slide_mate_deg of it; 180 when no
/// unit has that many.
double own_flat_face_deg(std::span<const HermiteUnit> all, std::span<const std::int32_t> near, const Vec3& n,
                         const GeometryRecoveringOptions& options) {
  const double mate = std::cos(options.straddle_slide_mate_deg * std::numbers::pi / 180.0);
  double best = -2.0;  // cosine
  for (const std::int32_t i : near) {
    const HermiteUnit& u = all[static_cast<std::size_t>(i)];
    if (!(u.area > 0.0)) continue;
    const double c = n.dot(u.normal);
    if (c <= best) continue;
    int mates = 0;
    for (const std::int32_t j : near) {
      const HermiteUnit& w = all[static_cast<std::size_t>(j)];
      if (w.area > 0.0 && w.normal.dot(u.normal) > mate) ++mates;
    }
    if (mates >= options.straddle_slide_mates) best = c;
  }
  return best < -1.5 ? 180.0 : std::acos(std::clamp(best, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

/// The straddle test of slide_weights: the rule of straddle_slide_max_deg, else the wide
/// one of straddle_wide_max_deg (see GeometryRecoveringOptions).
bool straddles(std::span<const HermiteUnit> all, std::span<const std::int32_t> near, const Vec3& v, const Vec3& n,
               const BilateralParams& params, const GeometryRecoveringOptions& options) {
  if (straddles_shallow_crease(all, near, v, n, params, options)) return true;
  if (!(options.straddle_wide_max_deg > 0.0)) return false;
  GeometryRecoveringOptions wide = options;
  wide.straddle_slide_max_deg = options.straddle_wide_max_deg;
  wide.straddle_slide_h_rel = options.straddle_wide_h_rel;
  if (!straddles_shallow_crease(all, near, v, n, params, wide)) return false;
  const double own = own_flat_face_deg(all, near, n, options);
  return own <= options.straddle_wide_own_deg || own >= options.straddle_wide_chamfer_deg;
}

/// The slide's share per point (GeometryRecoveringOptions::slide_keel_full_deg), from
/// the input positions (keel triangles: no corner filtered); 0 for points that do not
/// move, common points, and points with no keel triangle within 2 sigma_c; with
/// `straddle_only`, also 0 for points that do not straddle a shallow crease
/// (straddles_shallow_crease).
std::vector<double> slide_weights(const PatchComplex& complex, std::span<const char> move,
                                  const BilateralParams& params, const GeometryRecoveringOptions& options,
                                  bool straddle_only, std::size_t& sliding) {
  std::vector<double> out(static_cast<std::size_t>(complex.points_size()), 0.0);
  sliding = 0;
  std::vector<HermiteUnit> units;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = complex.face_points(FaceRef{i, f});
      bool fixed = true;
      for (const PointId q : t) fixed = fixed && !move[static_cast<std::size_t>(q)];
      if (!fixed) continue;
      units.push_back(make_hermite_unit(complex, FaceRef{i, f}));
    }
  }
  const double radius = 2.0 * params.sigma_c;
  const HermiteCollection keel_units(std::move(units), radius);
  const std::span<const HermiteUnit> all = keel_units.units();
  std::vector<std::int32_t> near;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!move[static_cast<std::size_t>(p)] || complex.kind(p) != PointKind::Inner) continue;
    const Vec3 n = ring_normal(complex, p);
    if (n.isZero(0.0)) continue;
    near.clear();
    keel_units.gather_indices(complex.position(p), radius, complex.patches_around(p), near);
    double best = -2.0;  // cosine of the smallest angle to a keel triangle's normal
    for (const std::int32_t i : near) {
      const HermiteUnit& u = all[static_cast<std::size_t>(i)];
      if (u.area > 0.0) best = std::max(best, n.dot(u.normal));
    }
    if (best < -1.5) continue;
    if (straddle_only && !straddles(all, near, complex.position(p), n, params, options)) continue;
    const double alpha = std::acos(std::clamp(best, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    const double w = alpha <= options.slide_keel_full_deg ? 1.0
                     : alpha >= options.slide_keel_free_deg
                         ? 0.0
                         : (options.slide_keel_free_deg - alpha) /
                               (options.slide_keel_free_deg - options.slide_keel_full_deg);
    out[static_cast<std::size_t>(p)] = w;
    if (w > 0.0) ++sliding;
  }
  return out;
}

/// The passes each filtered point takes part in under the region hold
/// (GeometryRecoveringOptions::hold_turn_full_deg; none for the points of hold_mask):
/// `passes` everywhere when both are off.
/// Counts the points held out of some passes in `held`.
std::vector<int> region_passes(const PatchComplex& complex, std::span<const char> move,
                               const BilateralParams& params, const GeometryRecoveringOptions& options,
                               std::size_t& held) {
  std::vector<int> out(move.size(), options.passes);
  held = 0;
  if (!options.hold_mask.empty()) {
    for (std::size_t p = 0; p < out.size(); ++p)
      if (move[p] && options.hold_mask[p]) {
        out[p] = 0;
        ++held;
      }
  }
  if (!(options.hold_turn_full_deg > 0.0)) return out;
  const SharpRegionProfile prof = sharp_region_profile(complex, move, params.sigma_c);
  std::vector<int> keep(prof.regions.size(), options.passes);
  for (std::size_t r = 0; r < keep.size(); ++r) {
    const double t = prof.regions[r].turn_deg;
    const double h = t <= options.hold_turn_full_deg   ? 1.0
                     : t >= options.hold_turn_free_deg ? 0.0
                                                       : (options.hold_turn_free_deg - t) /
                                                             (options.hold_turn_free_deg - options.hold_turn_full_deg);
    keep[r] = static_cast<int>(std::lround(options.passes * (1.0 - h)));
  }
  for (std::size_t p = 0; p < out.size(); ++p) {
    if (!move[p] || prof.region_of[p] < 0 || out[p] == 0) continue;
    out[p] = keep[static_cast<std::size_t>(prof.region_of[p])];
    if (out[p] < options.passes) ++held;
  }
  return out;
}

}  // namespace

double one_sided_curvature(const HermiteCollection& units, const Vec3& v, const Vec3& n, double radius,
                           std::span<const PatchId> patches, double cone_cos) {
  std::vector<std::int32_t> near;
  units.gather_indices(v, radius, patches, near);
  const std::span<const HermiteUnit> all = units.units();
  double num = 0.0, den = 0.0;
  for (const std::int32_t i : near) {
    const HermiteUnit& u = all[static_cast<std::size_t>(i)];
    if (!(u.area > 0.0)) continue;
    const double c = n.dot(u.normal);
    if (c < cone_cos) continue;
    const double d = (u.center - v).norm();
    num += u.area * std::atan2(n.cross(u.normal).norm(), c) * d;
    den += u.area * d * d;
  }
  return den > 0.0 ? num / den : -1.0;
}

HermiteCollection recover_geometry(PatchComplex& complex, std::span<const char> sharp_point,
                                   const BilateralParams& params,
                                   const GeometryRecoveringOptions& options,
                                   GeometryRecoveringReport* report) {
  if (sharp_point.size() != static_cast<std::size_t>(complex.points_size()))
    throw InvalidInput("recover_geometry: sharp_point has " + std::to_string(sharp_point.size()) +
                       " entries for " + std::to_string(complex.points_size()) + " points");
  check_bilateral_params(params);
  if (options.passes < 0)
    throw InvalidInput("recover_geometry: passes must be >= 0, got " +
                       std::to_string(options.passes));
  check_side_lock(options, "recover_geometry");
  if (!options.hold_mask.empty() && options.hold_mask.size() != sharp_point.size())
    throw InvalidInput("recover_geometry: hold_mask has " + std::to_string(options.hold_mask.size()) +
                       " entries for " + std::to_string(complex.points_size()) + " points");
  const std::vector<Vec3> saved = complex.positions();
  const std::vector<char> move = movable_sharp_points(complex, sharp_point);
  GeometryRecoveringReport rep;
  for (const char m : move) rep.filtered_points += m ? 1u : 0u;
  if (options.passes > 0 && rep.filtered_points > 0) {
    FilterPassOptions pass;
    pass.move_mask = move;
    pass.threads = options.threads;
    const std::vector<SideLock> locks = side_locks(complex, move, params, options);
    rep.locked_points = locks.size();
    // the slide everywhere (slide_cone_deg), else the straddle slide (spr11) if on
    const bool straddle_only = !(options.slide_cone_deg > 0.0) && options.straddle_slide_cone_deg > 0.0;
    const double slide_cone = straddle_only ? options.straddle_slide_cone_deg : options.slide_cone_deg;
    std::vector<Vec3> own;
    std::vector<double> share;
    bool slide = slide_cone > 0.0;
    if (slide) {
      pass.slide_cone_cos = std::cos(slide_cone * std::numbers::pi / 180.0);
      share = slide_weights(complex, move, params, options, straddle_only, rep.sliding_points);
      // the straddle slide with no straddling point: exactly the paper's passes
      if (straddle_only && rep.sliding_points == 0) slide = false;
      else pass.slide_weight = share;
    }
    // the region hold: before pass i, only the points whose region takes more than i
    // passes move
    const std::vector<int> passes_of = region_passes(complex, move, params, options, rep.held_points);
    std::vector<char> active = move;
    auto hold_before = [&](int i) {
      if (rep.held_points == 0) return;
      for (std::size_t p = 0; p < active.size(); ++p) active[p] = move[p] && passes_of[p] > i;
      pass.move_mask = active;
    };
    if (locks.empty() && !slide && rep.held_points == 0) {
      bilateral_passes(complex, params, options.passes, pass);
    } else if (locks.empty() && !slide) {
      for (int i = 0; i < options.passes; ++i) {
        hold_before(i);
        bilateral_pass(complex, params, pass);
      }
    } else {
      // Each pass: the filter moves every point (Jacobi); then a locked point gives back
      // `weight` times the part of its step that the faces across the cone (another face
      // of the model) pushed along its normal, computed at the positions the pass read,
      // over the support the pass gathered for it (its query: same point, radius 2
      // sigma_c and support patches).
      const BilateralWeight weight(params);
      const double cone = std::cos(options.side_lock_cone_deg * std::numbers::pi / 180.0);
      std::vector<std::int32_t> lock_of(static_cast<std::size_t>(complex.points_size()), -1);
      for (std::size_t k = 0; k < locks.size(); ++k)
        lock_of[static_cast<std::size_t>(locks[k].point)] = static_cast<std::int32_t>(k);
      std::vector<double> give_back(locks.size(), 0.0);
      const PatchComplex& cc = complex;
      if (!locks.empty()) pass.on_support = [&](PointId p, const Vec3& v, std::span<const FaceRef> faces) {
        const std::int32_t slot = lock_of[static_cast<std::size_t>(p)];
        if (slot < 0) return;
        const SideLock& lock = locks[static_cast<std::size_t>(slot)];
        double total = 0.0, across = 0.0;
        for (const FaceRef f : faces) {
          const HermiteUnit u = make_hermite_unit(cc, f);
          if (!(u.area > 0.0)) continue;
          const Vec3& n = u.normal;
          const Vec3 d = u.center - v;
          const double h = d.dot(n);
          const double w = weight(d, h, u.area);
          if (!(w > 0.0)) continue;
          total += w;
          if (n.dot(lock.normal) < cone) {
            // the push this plane gave along the lock's normal: the paper's step, or the
            // slide's when the point slides (FilterPassOptions::own_normal)
            const std::size_t q = static_cast<std::size_t>(p);
            if (slide && share[q] > 0.0)
              across += w * ((1.0 - share[q]) * h * n + share[q] * filter_step(h, n, own[q], pass.slide_cone_cos))
                                .dot(lock.normal);
            else
              across += w * h * n.dot(lock.normal);
          }
        }
        give_back[static_cast<std::size_t>(slot)] = total > 0.0 ? lock.weight * across / total : 0.0;
      };
      for (int i = 0; i < options.passes; ++i) {
        hold_before(i);
        if (slide) {
          own_normals(complex, move, own);
          pass.own_normal = own;
        }
        bilateral_pass(complex, params, pass);
        for (std::size_t k = 0; k < locks.size(); ++k)
          if (active[static_cast<std::size_t>(locks[k].point)])  // a held point did not move
            complex.set_position(locks[k].point,
                                 complex.position(locks[k].point) - give_back[k] * locks[k].normal);
      }
    }
    rep.passes = options.passes;
  }
  double sum = 0.0;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!move[static_cast<std::size_t>(p)]) continue;
    const double d = (complex.position(p) - saved[static_cast<std::size_t>(p)]).norm();
    rep.max_displacement = std::max(rep.max_displacement, d);
    sum += d;
  }
  if (rep.filtered_points > 0) rep.mean_displacement = sum / static_cast<double>(rep.filtered_points);
  HermiteCollection field(encode_hermite_units(complex), 2.0 * params.sigma_c);
  complex.positions() = saved;
  if (report) *report = rep;
  return field;
}

}  // namespace whet
