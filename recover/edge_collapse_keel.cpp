#include "recover/edge_collapse_keel.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "recover/collapse_intersection_guard.h"

namespace whet {

bool is_recovered_sharp_edge(const PatchComplex& complex, PointId a, PointId b, double cos_theta) {
  const std::vector<HalfedgeRef> copies = complex.edge_copies(a, b);
  if (copies.size() > 1) return true;
  if (copies.empty()) return false;
  const PatchMesh& m = complex.patch(copies[0].patch);
  const HalfedgeId h = copies[0].halfedge;
  if (m.is_boundary(h) || m.is_boundary(PatchMesh::opposite(h))) return false;
  auto normal = [&](FaceId f) {
    const Tri t = m.face_points(f);
    return triangle_normal(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
  };
  return normal(m.face(h)).dot(normal(m.face(PatchMesh::opposite(h)))) < cos_theta;
}

bool on_recovered_sharp_edge(const PatchComplex& complex, const MeshRecoveringState& state, PointId p,
                             double cos_theta) {
  if (!state.is_sharp_point(p)) return false;
  for (const PointId r : complex.point_neighbours(p))
    if (state.is_sharp_point(r) && is_recovered_sharp_edge(complex, p, r, cos_theta)) return true;
  return false;
}

KeelCollapseReport collapse_keel_slivers(PatchComplex& complex, MeshRecoveringState& state,
                                         const KeelCollapseOptions& options) {
  if (!(options.cell > 0.0) || !std::isfinite(options.cell) || !(options.max_length >= 0.0) ||
      !std::isfinite(options.max_length) || !(options.min_area >= 0.0) || !std::isfinite(options.min_area) ||
      !(options.bent_max_length >= 0.0) || !std::isfinite(options.bent_max_length))
    throw InvalidInput("collapse_keel_slivers: cell must be > 0 and max_length, min_area, bent_max_length >= 0 (got " +
                       std::to_string(options.cell) + ", " + std::to_string(options.max_length) + ", " +
                       std::to_string(options.min_area) + ", " + std::to_string(options.bent_max_length) + ")");
  if (!(options.fold_turn_deg >= 0.0) || !std::isfinite(options.fold_turn_deg) || !(options.fold_recorded_deg >= 0.0) ||
      !std::isfinite(options.fold_recorded_deg))
    throw InvalidInput("collapse_keel_slivers: fold_turn_deg and fold_recorded_deg must be finite and >= 0 (got " +
                       std::to_string(options.fold_turn_deg) + ", " + std::to_string(options.fold_recorded_deg) + ")");
  if (!(options.near_side_flat_deg >= 0.0 && options.near_side_flat_deg <= 90.0))
    throw InvalidInput("collapse_keel_slivers: near_side_flat_deg must be in [0, 90] (got " +
                       std::to_string(options.near_side_flat_deg) + ")");
  if (!(options.side_flat_deg >= 0.0 && options.side_flat_deg <= 90.0))
    throw InvalidInput("collapse_keel_slivers: side_flat_deg must be in [0, 90] (got " +
                       std::to_string(options.side_flat_deg) + ")");
  if (!(options.slide_rel >= 0.0 && options.slide_rel <= 1.0) || !(options.slide_deg >= 0.0 && options.slide_deg <= 180.0))
    throw InvalidInput("collapse_keel_slivers: slide_rel must be in [0, 1] and slide_deg in [0, 180] (got " +
                       std::to_string(options.slide_rel) + ", " + std::to_string(options.slide_deg) + ")");
  KeelCollapseReport rep;
  // A recovered edge: sharp now and made by the recovery (both ends sharp points; the
  // held parts of the model, e.g. next to an open boundary, keep their input edges).
  auto on_edge = [&](PointId p) { return on_recovered_sharp_edge(complex, state, p, options.cos_theta); };
  // p may go into q: an inner point (one patch, not on an open boundary) off every
  // recovered edge, next to a point q on one.
  auto removable = [&](PointId p) { return complex.kind(p) == PointKind::Inner && !on_edge(p); };
  auto length = [&](PointId a, PointId b) { return (complex.position(a) - complex.position(b)).norm(); };
  // The limit for p -> q: the longer one where the input surface around p bends (judged
  // once per point: positions do not change here) and q is on one patch only.
  const double longest = std::max(options.max_length, options.bent ? options.bent_max_length : 0.0);
  std::vector<signed char> bent_point(static_cast<std::size_t>(complex.points_size()), -1);
  auto short_enough = [&](PointId p, PointId q, double l) {
    if (l <= options.max_length) return true;
    if (!(l <= longest)) return false;
    if (complex.kind(q) != PointKind::Inner) return false;  // not into a junction (header)
    signed char& b = bent_point[static_cast<std::size_t>(p)];
    if (b < 0) b = options.bent(p) ? 1 : 0;
    return b == 1;
  };
  // Every surviving triangle around p keeps an area above min_area and does not turn over
  // (the recorded normals belong to the sharpening; the last strip beside an edge has
  // long left them, so this step judges a triangle against itself, as the sliver
  // clean-up does).
  const double cap_cos = std::cos(options.cap_min_angle_deg * std::numbers::pi / 180.0);
  // The cosine of the largest angle of abc (-1 when degenerate).
  auto largest_cos = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 x[3] = {a, b, c};
    double worst = 1.0;
    for (int i = 0; i < 3; ++i) {
      const Vec3 u = x[(i + 1) % 3] - x[i];
      const Vec3 v = x[(i + 2) % 3] - x[i];
      const double l = u.norm() * v.norm();
      worst = std::min(worst, l > 0.0 ? u.dot(v) / l : -1.0);
    }
    return worst;
  };
  // The fold guard of the longer collapses (options.fold_turn_deg): face f, whose cross
  // product goes from `before` to `after`, turns by more than fold_turn_deg and ends more
  // than fold_recorded_deg from its recorded normal, and farther from it than before.
  constexpr double deg = std::numbers::pi / 180.0;
  const double fold_turn_cos = std::cos(options.fold_turn_deg * deg);
  const double fold_recorded_cos = std::cos(options.fold_recorded_deg * deg);
  auto folds = [&](FaceRef f, const Vec3& after, const Vec3& before) {
    if (!(options.fold_turn_deg > 0.0)) return false;
    const Vec3 rec = state.normal(f);
    if (rec.squaredNorm() == 0.0) return false;
    const Vec3 a = after.normalized(), b = before.normalized();
    return a.dot(b) < fold_turn_cos && a.dot(rec) < fold_recorded_cos && a.dot(rec) < b.dot(rec);
  };
  // `strict` (a collapse longer than max_length): the surviving triangles must also pass
  // the sharpening's flip guard (state.keeps_orientation: recorded and input normals) and
  // the fold guard; `folded` tells which refused it.
  bool folded = false, turned = false;
  // short_turn_guard: a face turned over against every normal it has on record by the
  // collapse (not before it).
  auto turns_over = [&](FaceRef f, const Vec3& after, const Vec3& before) {
    const Vec3 rec = state.normal(f), in = state.input_normal_of(f);
    if (rec.squaredNorm() == 0.0 && in.squaredNorm() == 0.0) return false;
    auto over = [&](const Vec3& c) {
      return (rec.squaredNorm() == 0.0 || !(c.dot(rec) > 0.0)) && (in.squaredNorm() == 0.0 || !(c.dot(in) > 0.0));
    };
    return over(after) && !over(before);
  };
  auto keeps_orientation = [&](PointId p, PointId q, bool strict) {
    bool ok = true;
    folded = false;
    turned = false;
    const Vec3& to = complex.position(q);
    for_each_face_around(complex, p, [&](FaceRef f, const Tri& t) {
      if (!ok || t[0] == q || t[1] == q || t[2] == q) return;
      const Vec3& a = complex.position(t[0]);
      const Vec3& b = complex.position(t[1]);
      const Vec3& c = complex.position(t[2]);
      const Vec3 before = triangle_cross(a, b, c);
      const Vec3 after = triangle_cross(t[0] == p ? to : a, t[1] == p ? to : b, t[2] == p ? to : c);
      if (!(0.5 * after.norm() > options.min_area) || !(after.dot(before) > 0.0) ||
          (strict && !state.keeps_orientation(f, after, before))) {
        ok = false;
        return;
      }
      // Not into a point on several patches (a junction): there a refused collapse left
      // two folded pairs (random seed 1 rounded64 rand_mm_4).
      if (!strict && options.short_turn_guard && complex.users(q).size() == 1 && turns_over(f, after, before)) {
        ok = false;
        turned = true;
        return;
      }
      if (strict && folds(f, after, before)) {
        ok = false;
        folded = true;
        return;
      }
      // A cap is left only where MeshSlicing will split it: all three corners sharp.
      bool all_sharp = true;
      for (const PointId r : t) all_sharp = all_sharp && state.is_sharp_point(r == p ? q : r);
      if (!all_sharp && largest_cos(t[0] == p ? to : a, t[1] == p ? to : b, t[2] == p ? to : c) < cap_cos)
        ok = false;
    });
    return ok;
  };
  // The side guard of the longer collapses (options.side_flat_deg, header): p's fan is
  // flat and removing p into q moves the surface at p towards the faces across the
  // crease at q.
  const double side_flat_cos = std::cos(options.side_flat_deg * deg);
  auto sinks_to_other_side = [&](PointId p, PointId q, double flat_cos) {
    Vec3 own = Vec3::Zero();
    for_each_face_around(complex, p, [&](FaceRef, const Tri& t) {
      own += triangle_cross(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
    });
    if (!(own.norm() > 0.0)) return false;
    own.normalize();
    bool flat = true;
    for_each_face_around(complex, p, [&](FaceRef, const Tri& t) {
      if (triangle_normal(complex.position(t[0]), complex.position(t[1]), complex.position(t[2])).dot(own) <
          flat_cos)
        flat = false;
    });
    if (!flat) return false;
    const Vec3& x = complex.position(q);
    const Vec3& xp = complex.position(p);
    // The side of p's plane (through q) the faces across the crease lie on.
    double other = 0.0;
    for_each_face_around(complex, q, [&](FaceRef, const Tri& t) {
      if (t[0] == p || t[1] == p || t[2] == p) return;
      const Vec3& a = complex.position(t[0]);
      const Vec3& b = complex.position(t[1]);
      const Vec3& c = complex.position(t[2]);
      const Vec3 cr = triangle_cross(a, b, c);
      const double l = cr.norm();
      if (l > 0.0 && cr.dot(own) / l < options.cos_theta) other += 0.5 * l * ((a + b + c) / 3.0 - x).dot(own);
    });
    if (other == 0.0) return false;
    // p's area-weighted signed distance to the triangles that replace its fan; the
    // surface at p moves by minus that.
    double num = 0.0, den = 0.0;
    for_each_face_around(complex, p, [&](FaceRef, const Tri& t) {
      if (t[0] == q || t[1] == q || t[2] == q) return;
      const Vec3 after = triangle_cross(t[0] == p ? x : complex.position(t[0]), t[1] == p ? x : complex.position(t[1]),
                                        t[2] == p ? x : complex.position(t[2]));
      num += after.dot(xp - x);
      den += after.norm();
    });
    if (!(den > 0.0)) return false;
    const double move = -num / den;
    return (other > 0.0 ? move : -move) > 0.0;
  };
  const bool side_guard = options.side_flat_deg > 0.0 && static_cast<bool>(options.side_at);
  const double near_flat_cos = std::cos(options.near_side_flat_deg * deg);
  const bool near_guard = options.near_side_flat_deg > 0.0 && static_cast<bool>(options.near_side_at);
  using Item = std::tuple<double, PointId, PointId>;  // length, removed point, kept edge point
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (PointId q = 0; q < complex.points_size(); ++q) {
    if (complex.kind(q) == PointKind::Unused || !on_edge(q)) continue;
    for (const PointId p : complex.point_neighbours(q))
      if (short_enough(p, q, length(p, q)) && removable(p)) heap.emplace(length(p, q), p, q);
  }
  rep.candidates = heap.size();
  if (heap.empty()) return rep;
  CollapseIntersectionGuard guard(complex, options.cell);
  guard.set_shared_point_crossings(to_shared_point_mode(options.shared_point_crossings));
  // Which guard refuses p -> q (0: none; 1 topology, 2 orientation / fold / turn, 3 side,
  // 4 intersection).
  auto refusal = [&](PointId p, PointId q, double l) {
    if (!complex.is_collapse_ok(p, q)) return 1;
    if (!keeps_orientation(p, q, l > options.max_length)) return 2;
    if (side_guard && l > options.max_length && (options.side_at(p) || options.side_at(q)) &&
        sinks_to_other_side(p, q, side_flat_cos))
      return 3;
    if (near_guard && l > options.max_length && options.near_side_at(p) && sinks_to_other_side(p, q, near_flat_cos))
      return 3;
    if (guard.creates_intersection(complex, p, q)) return 4;
    return 0;
  };
  // The slide of a longer collapse (options.slide_rel): p -> q with q moved to x; every
  // face around p or q that survives, at its new corners, must pass the longer
  // collapses' triangle rules; `score` is then the smallest cosine between a surviving
  // triangle of three sharp corners and its recorded normal (1 when none).
  auto place_ok = [&](PointId p, PointId q, const Vec3& x, double& score) {
    bool ok = true;
    score = 1.0;
    auto check = [&](PointId c, FaceRef f, const Tri& t) {
      if (!ok) return;
      const bool has_p = t[0] == p || t[1] == p || t[2] == p;
      const bool has_q = t[0] == q || t[1] == q || t[2] == q;
      if (has_p && has_q) return;  // removed by the collapse
      if (c == q && has_p) return;  // seen from p
      Vec3 v[3];
      for (int i = 0; i < 3; ++i) v[i] = (t[i] == p || t[i] == q) ? x : complex.position(t[i]);
      const Vec3 before = triangle_cross(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      const Vec3 after = triangle_cross(v[0], v[1], v[2]);
      if (!(0.5 * after.norm() > options.min_area) || !(after.dot(before) > 0.0) ||
          !state.keeps_orientation(f, after, before) || folds(f, after, before)) {
        ok = false;
        return;
      }
      bool all_sharp = true;
      for (const PointId r : t) all_sharp = all_sharp && state.is_sharp_point(r == p ? q : r);
      if (!all_sharp && largest_cos(v[0], v[1], v[2]) < cap_cos) {
        ok = false;
        return;
      }
      const Vec3 rec = state.normal(f);
      if (all_sharp && rec.squaredNorm() > 0.0) score = std::min(score, after.normalized().dot(rec));
    };
    for_each_face_around(complex, p, [&](FaceRef f, const Tri& t) { check(p, f, t); });
    for_each_face_around(complex, q, [&](FaceRef f, const Tri& t) { check(q, f, t); });
    return ok;
  };
  // Where q goes in a longer collapse p -> q that passed every guard at q (options.slide_rel,
  // header): when a surviving triangle of three sharp corners would end more than
  // slide_deg from its recorded normal, the place on the recovered edge's own curve
  // through q (a quadratic fitted to the edge chain, kSlideChain points each side), within
  // slide_rel of q's distance to its nearer edge neighbour, in 8 steps, that brings those
  // triangles nearest their recorded normals and passes the triangle rules and the
  // intersection guard; else q's own position. The line through q's two edge neighbours
  // (kg22) is a chord on a round rim, and a point moved along it leaves the rim (sweep
  // mc48 cylinder, unseen sn64 shallow_prism: a new flipped triangle each).
  const bool slide = options.slide_rel > 0.0;
  const double slide_cos = std::cos(options.slide_deg * deg);
  constexpr int kSlideChain = 6;      // edge points fitted on each side of q
  constexpr int kSlideMinSide = 3;    // fewer on a side (a corner, an edge's end): no slide
  constexpr double kSlideDrift = 2.0;  // a point's total slide: at most this x its first reach
  std::vector<Vec3> slide_origin;      // a point's place before its first slide
  std::vector<double> slide_reach;     // that slide's reach (0: not slid)
  // The sharp points joined to `at` by a recovered sharp edge, other than `from`.
  auto edge_neighbours = [&](PointId from, PointId at) {
    std::vector<PointId> out;
    for (const PointId r : complex.point_neighbours(at))
      if (r != from && state.is_sharp_point(r) && is_recovered_sharp_edge(complex, at, r, options.cos_theta))
        out.push_back(r);
    return out;
  };
  // The one recovered-edge neighbour of `at` other than `from` (-1: none or several).
  auto chain_next = [&](PointId from, PointId at) {
    const std::vector<PointId> next = edge_neighbours(from, at);
    return next.size() == 1 ? next[0] : PointId(-1);
  };
  auto slid_place = [&](PointId p, PointId q, const Vec3& x0) {
    const std::vector<PointId> ends = edge_neighbours(p, q);
    if (ends.size() != 2) return x0;
    double best = 0.0;
    if (!place_ok(p, q, x0, best)) best = -2.0;  // q's own place passes the guards that ran
    else if (best >= slide_cos) return x0;      // near enough
    // The edge chain through q: arc length s (negative towards ends[0]) and offset from q.
    std::vector<std::pair<double, Vec3>> chain;
    std::vector<PointId> seen = {q};
    for (int side = 0; side < 2; ++side) {
      PointId prev = q, at = ends[static_cast<std::size_t>(side)];
      double s = 0.0;
      int n = 0;
      while (n < kSlideChain && at >= 0 && std::find(seen.begin(), seen.end(), at) == seen.end()) {
        s += (complex.position(at) - complex.position(prev)).norm();
        chain.emplace_back(side == 0 ? -s : s, complex.position(at) - x0);
        seen.push_back(at);
        ++n;
        const PointId next = chain_next(prev, at);
        prev = at;
        at = next;
      }
      if (n < kSlideMinSide) return x0;
    }
    // Least squares y(s) = s c1 + s^2 c2 (through q); in the arc length u = |c1| s of the
    // fit, the curve is x0 + u d + u^2 k.
    double m11 = 0.0, m12 = 0.0, m22 = 0.0;
    Vec3 r1 = Vec3::Zero(), r2 = Vec3::Zero();
    for (const auto& [s, y] : chain) {
      m11 += s * s;
      m12 += s * s * s;
      m22 += s * s * s * s;
      r1 += s * y;
      r2 += s * s * y;
    }
    const double det = m11 * m22 - m12 * m12;
    if (!(det > 1e-12 * m11 * m22)) return x0;
    const Vec3 c1 = (m22 * r1 - m12 * r2) / det;
    const double speed = c1.norm();
    if (!(speed > 0.0)) return x0;
    const Vec3 d = c1 / speed;
    const Vec3 k = (m11 * r2 - m12 * r1) / (det * speed * speed);
    const Vec3 a = complex.position(ends[0]), b = complex.position(ends[1]);
    const double reach = options.slide_rel * std::min((x0 - a).norm(), (x0 - b).norm());
    const std::size_t qi = static_cast<std::size_t>(q);
    const bool slid_before = qi < slide_reach.size() && slide_reach[qi] > 0.0;
    constexpr int kSteps = 4;
    Vec3 place = x0;
    for (int i = -kSteps; i <= kSteps; ++i) {
      if (i == 0) continue;
      const double u = reach * i / kSteps;
      const Vec3 x = x0 + u * d + (u * u) * k;
      if (slid_before && (x - slide_origin[qi]).norm() > kSlideDrift * slide_reach[qi]) continue;
      double score = 0.0;
      if (!place_ok(p, q, x, score) || !(score > best + 1e-9)) continue;
      if (guard.creates_intersection(complex, p, q, x)) continue;
      best = score;
      place = x;
    }
    if (place != x0 && !slid_before) {
      if (slide_reach.size() <= qi) {
        slide_reach.resize(static_cast<std::size_t>(complex.points_size()), 0.0);
        slide_origin.resize(static_cast<std::size_t>(complex.points_size()), Vec3::Zero());
      }
      slide_reach[qi] = reach;
      slide_origin[qi] = x0;
    }
    return place;
  };
  while (!heap.empty()) {
    const auto [l, p, q] = heap.top();
    heap.pop();
    if (slide && complex.kind(p) != PointKind::Unused && complex.kind(q) != PointKind::Unused) {
      const double now = length(p, q);  // q may have slid since p -> q was queued
      if (now != l) {
        if (short_enough(p, q, now)) heap.emplace(now, p, q);
        continue;
      }
    }
    // Only a slide changes a position (its item is queued again above), so a queued length
    // is valid while both points live; a collapse can change which points are on an edge,
    // so that is checked again.
    if (complex.kind(p) == PointKind::Unused || complex.kind(q) == PointKind::Unused) continue;
    if (complex.edge_copies(p, q).empty() || !removable(p) || !on_edge(q)) continue;
    const int why = refusal(p, q, l);
    if (why == 1) ++rep.refused_topology;
    if (why == 2) ++(folded ? rep.refused_fold : turned ? rep.refused_turn : rep.refused_flip);
    if (why == 3) ++rep.refused_side;
    if (why == 4) ++rep.refused_intersection;
    if (why != 0) continue;
    Vec3 place = complex.position(q);
    if (slide && l > options.max_length) place = slid_place(p, q, place);
    if (place != complex.position(q)) ++rep.slid;
    for (const PointId r : complex.point_neighbours(p)) {
      if (!state.is_sharp_edge(p, r)) continue;
      state.remove_sharp_edge(p, r);
      if (r != q) state.add_sharp_edge(q, r);
    }
    complex.collapse(p, q, place);
    guard.after_collapse(complex, q);
    ++rep.collapsed;
    if (l > options.max_length) ++rep.bent;
    for (const PointId r : complex.point_neighbours(q))
      if (short_enough(r, q, length(r, q)) && removable(r)) heap.emplace(length(r, q), r, q);
  }
  return rep;
}

}  // namespace whet
