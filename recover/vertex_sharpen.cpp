#include "recover/vertex_sharpen.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "kernel/parallel.h"

namespace whet {

bool MeshRecoveringState::is_sharp_face(const PatchComplex& complex, FaceRef f) const {
  const Tri t = complex.face_points(f);
  return is_sharp_edge(t[0], t[1]) && is_sharp_edge(t[1], t[2]) && is_sharp_edge(t[2], t[0]);
}

bool MeshRecoveringState::is_pseudo_sharp_face(const PatchComplex& complex, FaceRef f) const {
  const Tri t = complex.face_points(f);
  return is_sharp_point(t[0]) && is_sharp_point(t[1]) && is_sharp_point(t[2]);
}

namespace {

Vec3 face_value(const std::vector<std::vector<Vec3>>& per_patch, FaceRef f) {
  if (f.patch < 0 || static_cast<std::size_t>(f.patch) >= per_patch.size()) return Vec3::Zero();
  const auto& n = per_patch[static_cast<std::size_t>(f.patch)];
  if (f.face < 0 || static_cast<std::size_t>(f.face) >= n.size()) return Vec3::Zero();
  return n[static_cast<std::size_t>(f.face)];
}

void record_face_normals(const PatchComplex& complex, std::vector<std::vector<Vec3>>& per_patch) {
  per_patch.assign(static_cast<std::size_t>(complex.num_patches()), {});
  const auto& x = complex.positions();
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    auto& out = per_patch[static_cast<std::size_t>(i)];
    out.assign(static_cast<std::size_t>(m.faces_size()), Vec3::Zero());
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      out[static_cast<std::size_t>(f)] =
          triangle_normal(x[static_cast<std::size_t>(t[0])], x[static_cast<std::size_t>(t[1])],
                          x[static_cast<std::size_t>(t[2])]);
    }
  }
}

// A mover's convex-corner faces. Its support's flat units (those within the radius of the
// point) stay the same while the point moves less than `margin` from `at`, the smallest
// gap between the radius and a flat unit's distance (units outside the candidate list are
// at least slack - |at - anchor| beyond the radius); so the list is refiltered, and the
// faces compared, only when the point has moved that far.
struct MoverCornerFaces {
  std::vector<std::int32_t> flat_candidates;  // flat units of the candidate list, area order
  bool candidates_stale = true;               // the candidate list was gathered again
  ConvexCornerFaces faces;
  Vec3 at = Vec3::Zero();
  double margin = -1.0;  // < 0: nothing known
};

// One mover's support, kept from pass to pass: its candidate units (within radius + slack
// of `anchor`, ascending; valid while the point stays within slack / 2 of the anchor) and
// its corner faces.
struct MoverSupport {
  Vec3 anchor = Vec3::Zero();
  bool anchored = false;  // false: gather at the next pass
  std::vector<std::int32_t> candidates;
  MoverCornerFaces corner;
};

// The mover's faces at v: `candidates` are its units within radius + slack of `anchor`
// (|v - anchor| <= slack / 2); `near` is scratch.
const ConvexCornerFaces& corner_faces_at(MoverCornerFaces& mc, const Vec3& v, std::span<const std::int32_t> candidates,
                                         const Vec3& anchor, double radius, double slack,
                                         std::span<const HermiteUnit> units, const FlatUnits& flat,
                                         const SharpenFlatCapOptions& options, std::vector<std::int32_t>& near) {
  if (mc.margin > 0.0 && (v - mc.at).norm() < mc.margin) return mc.faces;
  if (mc.candidates_stale) {
    mc.flat_candidates.clear();
    for (const std::int32_t i : candidates)
      if (flat.is_flat(i)) mc.flat_candidates.push_back(i);
    sort_by_area(flat, mc.flat_candidates);  // the order the grouping seeds faces
    mc.candidates_stale = false;
  }
  const double r2 = radius * radius;
  near.clear();
  double margin = slack - (v - anchor).norm();
  for (const std::int32_t i : mc.flat_candidates) {  // the support's flat units
    const double d2 = (units[static_cast<std::size_t>(i)].center - v).squaredNorm();
    if (d2 < r2) near.push_back(i);
    margin = std::min(margin, std::abs(std::sqrt(d2) - radius));
  }
  update_convex_corner_faces(near, units, options, mc.faces);
  mc.at = v;
  mc.margin = margin - 1e-9 * radius;  // far above the rounding of the r2 test
  return mc.faces;
}

}  // namespace

Vec3 MeshRecoveringState::normal(FaceRef f) const { return face_value(recorded_normal, f); }

Vec3 MeshRecoveringState::input_normal_of(FaceRef f) const { return face_value(input_normal, f); }

bool MeshRecoveringState::keeps_orientation(FaceRef f, const Vec3& cross, const Vec3& current) const {
  const double len = cross.norm();
  const Vec3 n = normal(f);
  const Vec3 n0 = input_normal_of(f);
  // A face with neither normal recorded (made by a split that found no triangle to
  // inherit from) may at least not turn over from where it is.
  if (n.isZero(0.0) && n0.isZero(0.0)) return current.isZero(0.0) || cross.dot(current) > 0.0;
  if (!n.isZero(0.0) && !(cross.dot(n) > min_normal_cos * len)) return false;
  return n0.isZero(0.0) || cross.dot(n0) > 0.0;
}

void MeshRecoveringState::record_normals(const PatchComplex& complex) {
  record_face_normals(complex, recorded_normal);
}

void MeshRecoveringState::record_input_normals(const PatchComplex& complex) {
  record_face_normals(complex, input_normal);
}

void MeshRecoveringState::compact(const CompactionMaps& maps) {
  sharp_point = compact_by_map(sharp_point, maps.point_map);
  std::unordered_set<std::uint64_t> edges;
  edges.reserve(sharp_edges.size());
  for (const std::uint64_t k : sharp_edges) {
    const auto a = static_cast<std::size_t>(k >> 32);
    const auto b = static_cast<std::size_t>(k & 0xffffffffu);
    if (a >= maps.point_map.size() || b >= maps.point_map.size()) continue;
    const PointId na = maps.point_map[a], nb = maps.point_map[b];
    if (na != kInvalid && nb != kInvalid) edges.insert(edge_key(na, nb));
  }
  sharp_edges = std::move(edges);
  for (std::size_t i = 0; i < recorded_normal.size() && i < maps.face_map.size(); ++i)
    recorded_normal[i] = compact_by_map(recorded_normal[i], maps.face_map[i], Vec3::Zero().eval());
  for (std::size_t i = 0; i < input_normal.size() && i < maps.face_map.size(); ++i)
    input_normal[i] = compact_by_map(input_normal[i], maps.face_map[i], Vec3::Zero().eval());
}


bool move_keeps_orientation(const PatchComplex& complex, const MeshRecoveringState& state,
                            PointId p, const Vec3& x, double min_area) {
  bool ok = true;
  const auto& pos = complex.positions();
  for_each_face_around(complex, p, [&](FaceRef f, const Tri& t) {
    if (!ok) return;
    const Vec3& a = t[0] == p ? x : pos[static_cast<std::size_t>(t[0])];
    const Vec3& b = t[1] == p ? x : pos[static_cast<std::size_t>(t[1])];
    const Vec3& c = t[2] == p ? x : pos[static_cast<std::size_t>(t[2])];
    const Vec3 cr = triangle_cross(a, b, c);
    if (!(0.5 * cr.norm() > min_area)) ok = false;
    else if (!state.keeps_orientation(f, cr, triangle_cross(pos[static_cast<std::size_t>(t[0])],
                                                            pos[static_cast<std::size_t>(t[1])],
                                                            pos[static_cast<std::size_t>(t[2])])))
      ok = false;
  });
  return ok;
}

Vec3 flip_safe_position(const PatchComplex& complex, const MeshRecoveringState& state,
                        PointId p, const Vec3& target, double min_area, int steps) {
  if (move_keeps_orientation(complex, state, p, target, min_area)) return target;
  const Vec3 v = complex.position(p);
  double lo = 0.0, hi = 1.0;  // lo: known safe (the current position is assumed safe)
  for (int s = 0; s < steps; ++s) {
    const double mid = 0.5 * (lo + hi);
    if (move_keeps_orientation(complex, state, p, v + mid * (target - v), min_area))
      lo = mid;
    else
      hi = mid;
  }
  return v + lo * (target - v);
}

VertexSharpenReport vertex_sharpen(PatchComplex& complex, const HermiteCollection& field,
                                   const MeshRecoveringState& state,
                                   const VertexSharpenOptions& options) {
  VertexSharpenReport rep;
  std::vector<PointId> movers;
  std::vector<std::vector<PatchId>> support;
  std::vector<Vec3> own_normal;  // ff14: zero = every unit
  const bool own_side = options.own_side_cone_deg > 0.0 && !options.own_side_points.empty();
  const double own_cos = std::cos(options.own_side_cone_deg * std::numbers::pi / 180.0);
  const double flat_cos = std::cos(options.own_side_flat_deg * std::numbers::pi / 180.0);
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!state.is_sharp_point(p)) continue;
    const PointKind k = complex.kind(p);
    if (k == PointKind::Unused || k == PointKind::Boundary) continue;
    movers.push_back(p);
    support.push_back(support_patches(complex, p));
    Vec3 n = Vec3::Zero();
    if (own_side && static_cast<std::size_t>(p) < options.own_side_points.size() &&
        options.own_side_points[static_cast<std::size_t>(p)]) {
      std::vector<Vec3> fn;
      for_each_face_around(complex, p, [&](FaceRef f, const Tri& t) {
        const Vec3 m = state.input_normal_of(f);
        fn.push_back(m);
        n += m * triangle_area(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      });
      if (n.norm() > 0.0) {
        n.normalize();
        if (options.own_side_flat_deg > 0.0)
          for (const Vec3& m : fn)
            if (!(m.dot(n) >= flat_cos)) n = Vec3::Zero();
      } else n = Vec3::Zero();
    }
    own_normal.push_back(n);
    rep.own_side += !n.isZero(0.0);
  }
  const double radius = 2.0 * options.params.sigma_c;
  // The prediction of a mover depends on its own position only (the units are fixed),
  // and each mover moves once per pass, so all predictions of a pass can be computed in
  // parallel before the Gauss-Seidel moves; the flip-safe moves stay sequential in the
  // original order, so the result is the same as the one-thread loop bit for bit.
  //
  // Support sets: each mover keeps the units (of its patches) within radius + slack of
  // an anchor position, ascending. While the mover stays within slack / 2 of its anchor,
  // every unit within `radius` of it is in that list by the triangle inequality (with a
  // margin of slack / 2, far above rounding), so filtering the list with the grid's own
  // test |c - v|^2 < radius^2 gives exactly the units gather() would, in the same order.
  // The units never move, so a list only goes stale when its own mover drifts.
  // Slack 0.12 radius: vertex_sharpen at 10k triangles, callgrind: 0.06 -> 676 M
  // instructions, 0.12 -> 650 M, 0.25 -> 664 M, 0.4 -> 706 M.
  const double slack = 0.12 * radius;
  const double r2 = radius * radius;
  // Each mover's support: its candidate units and corner faces, kept from pass to pass.
  std::vector<MoverSupport> sup(movers.size());
  const std::span<const HermiteUnit> units = field.units();
  std::vector<Vec3> target(movers.size());
  std::vector<char> has_target(movers.size(), 0);
  // ca19: the convex-corner flat cap; flat units from the caller (once per field) or found
  // here, heights limited from the call's start (from each pass's start the point could
  // creep tol per pass).
  const bool cap = options.flat_cap.mean_edge > 0.0;
  FlatUnits flat_here;
  const FlatUnits* flat = options.flat_units;
  std::vector<Vec3> start;
  std::vector<char> capped(movers.size(), 0);
  if (cap) {
    if (!flat) {
      flat_here = FlatUnits(field, radius, options.flat_cap);
      flat = &flat_here;
    } else if (flat->field() != &field) {
      throw InvalidInput("vertex_sharpen: flat_units are of another Hermite field (" +
                         std::to_string(flat->size()) + " units, this one " + std::to_string(units.size()) + ")");
    }
    start.reserve(movers.size());
    for (const PointId p : movers) start.push_back(complex.position(p));
  }
  for (int pass = 0; pass < options.passes; ++pass) {
    parallel_for(movers.size(), options.threads, [&](std::size_t b, std::size_t e) {
      std::vector<HermiteUnit> scratch;
      std::vector<std::int32_t> near;
      std::vector<FlatCapPlane> planes;
      for (std::size_t k = b; k < e; ++k) {
        const Vec3 v = complex.position(movers[k]);
        MoverSupport& ms = sup[k];
        if (!ms.anchored || !((v - ms.anchor).norm() <= 0.5 * slack)) {
          ms.candidates.clear();
          field.gather_indices(v, radius + slack, support[k], ms.candidates);
          ms.corner.candidates_stale = true;
          ms.anchor = v;
          ms.anchored = true;
        }
        scratch.clear();
        const bool own = !own_normal[k].isZero(0.0);
        for (const std::int32_t i : ms.candidates) {
          const HermiteUnit& u = units[static_cast<std::size_t>(i)];
          if ((u.center - v).squaredNorm() < r2 && (!own || u.normal.dot(own_normal[k]) >= own_cos))
            scratch.push_back(u);
        }
        if (own && scratch.empty())  // no unit on its own side: every unit, as before
          for (const std::int32_t i : ms.candidates) {
            const HermiteUnit& u = units[static_cast<std::size_t>(i)];
            if ((u.center - v).squaredNorm() < r2) scratch.push_back(u);
          }
        has_target[k] = 0;
        if (scratch.empty()) continue;
        target[k] = bilateral_predict(v, scratch, options.params);
        has_target[k] = target[k].allFinite() && target[k] != v;
        capped[k] = 0;
        if (cap && has_target[k]) {
          const ConvexCornerFaces& faces = corner_faces_at(ms.corner, v, ms.candidates, ms.anchor, radius,
                                                           slack, units, *flat, options.flat_cap, near);
          planes.clear();
          convex_corner_planes(v, faces, units, options.flat_cap, planes);
          const double t = flat_cap_fraction(v, start[k], target[k], planes, options.flat_cap);
          if (t < 1.0) {
            target[k] = v + t * (target[k] - v);
            capped[k] = 1;
            has_target[k] = target[k] != v;
          }
        }
      }
    }, 32);
    double max_step = 0.0;
    for (std::size_t k = 0; k < movers.size(); ++k) {
      rep.flat_capped += capped[k];
      if (!has_target[k]) continue;
      const PointId p = movers[k];
      const Vec3 v = complex.position(p);
      const Vec3 x = flip_safe_position(complex, state, p, target[k], options.min_area,
                                        options.bisection_steps);
      if (x == target[k])
        ++rep.moves;
      else if (x == v)
        ++rep.blocked;
      else
        ++rep.clamped;
      max_step = std::max(max_step, (x - v).norm());
      complex.set_position(p, x);
    }
    rep.last_max_step = max_step;
    ++rep.passes_run;
    // Converged: another pass would move no point by more than the tolerance.
    if (max_step <= options.converged_step) break;
  }
  return rep;
}

}  // namespace whet
