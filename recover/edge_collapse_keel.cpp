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
  while (!heap.empty()) {
    const auto [l, p, q] = heap.top();
    heap.pop();
    // No position changes here, so a queued length stays valid while both points live;
    // a collapse can change which points are on an edge, so that is checked again.
    if (complex.kind(p) == PointKind::Unused || complex.kind(q) == PointKind::Unused) continue;
    if (complex.edge_copies(p, q).empty() || !removable(p) || !on_edge(q)) continue;
    if (!complex.is_collapse_ok(p, q)) {
      ++rep.refused_topology;
      continue;
    }
    if (!keeps_orientation(p, q, l > options.max_length)) {
      ++(folded ? rep.refused_fold : turned ? rep.refused_turn : rep.refused_flip);
      continue;
    }
    if (side_guard && l > options.max_length && (options.side_at(p) || options.side_at(q)) &&
        sinks_to_other_side(p, q, side_flat_cos)) {
      ++rep.refused_side;
      continue;
    }
    if (near_guard && l > options.max_length && options.near_side_at(p) &&
        sinks_to_other_side(p, q, near_flat_cos)) {
      ++rep.refused_side;
      continue;
    }
    if (guard.creates_intersection(complex, p, q)) {
      ++rep.refused_intersection;
      continue;
    }
    for (const PointId r : complex.point_neighbours(p)) {
      if (!state.is_sharp_edge(p, r)) continue;
      state.remove_sharp_edge(p, r);
      if (r != q) state.add_sharp_edge(q, r);
    }
    complex.collapse(p, q, complex.position(q));
    guard.after_collapse(complex, q);
    ++rep.collapsed;
    if (l > options.max_length) ++rep.bent;
    for (const PointId r : complex.point_neighbours(q))
      if (short_enough(r, q, length(r, q)) && removable(r)) heap.emplace(length(r, q), r, q);
  }
  return rep;
}

}  // namespace whet
