// Sliver clean-up before recognition. See recover/sliver_cleanup.h.
#include "recover/sliver_cleanup.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <queue>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "kernel/errors.h"
#include "kernel/components.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "recover/collapse_intersection_guard.h"
#include "recover/split_origins.h"

namespace whet {
namespace {

// Sweeps of the collapse heap at most (each after the first only when the one before
// collapsed something and refused something).
constexpr int kMaxSliverSweeps = 4;
// Rounds of cap splits + sweeps at most (each after the first only when the one before
// collapsed something and the new round split a cap).
constexpr int kMaxCapRounds = 3;

int constraint_rank(const PatchComplex& complex, std::span<const char> protected_points, PointId p) {
  const PointKind k = complex.kind(p);
  int r = static_cast<int>(complex.users(p).size());
  if (static_cast<std::size_t>(p) < protected_points.size() && protected_points[static_cast<std::size_t>(p)])
    r += 1000;
  if (k == PointKind::Boundary) r += 100;
  if (k == PointKind::Common) r += 200;
  return r;
}

/// How a collapse's surviving triangles are held to the local surface normal
/// (SliverCleanupOptions::hold_to_local_normal, local_normal_min_cos).
struct LocalNormalRule {
  bool every_triangle = false;
  double min_cos = 0.0;
};

// True when collapsing `from` into `to` (which keeps its position) leaves every surviving
// non-sliver triangle around `from` with area > min_area, and every one with an
// orientation that agrees with its old normal when the old triangle was not itself a
// sliver, or else with the mean normal of the non-sliver triangles of its patch around
// the two ends (a sliver's own normal is noise). Per patch, because across a junction or
// a sharp edge the sides disagree. With rule.every_triangle, every triangle is held to
// that mean normal too, within acos(rule.min_cos): on noisy input a triangle that is not
// a sliver can already lean far from the surface, and "within 90 degrees of its old
// normal" then lets it turn past the surface's.
bool keeps_orientation(const PatchComplex& complex, PointId from, PointId to, double min_area,
                       double sliver_area, const LocalNormalRule& rule) {
  // (min_area and sliver_area are those of the component of `from`)
  std::vector<std::pair<PatchId, Vec3>> local;  // per patch: summed non-sliver normals
  auto local_of = [&](PatchId i) -> Vec3& {
    for (auto& [p, n] : local)
      if (p == i) return n;
    local.emplace_back(i, Vec3::Zero());
    return local.back().second;
  };
  for (const PointId q : {from, to})
    for_each_face_around(complex, q, [&](FaceRef f, const Tri& t) {
      const PatchId i = f.patch;
      const Vec3 cr =
          triangle_cross(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      if (0.5 * cr.norm() > sliver_area) local_of(i) += cr;
    });
  bool ok = true;
  for_each_face_around(complex, from, [&](FaceRef f, const Tri& t) {
    const PatchId i = f.patch;
    if (!ok) return;
    bool has_to = false;
    for (const PointId q : t) has_to |= q == to;
    if (has_to) return;  // removed by the collapse
    std::array<Vec3, 3> c;
    for (std::size_t k = 0; k < 3; ++k) c[k] = complex.position(t[k] == from ? to : t[k]);
    const Vec3 after = triangle_cross(c[0], c[1], c[2]);
    const Vec3 before =
        triangle_cross(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
    const bool was_sliver = !(0.5 * before.norm() > sliver_area);
    const Vec3& local = local_of(i);
    // A surviving sliver may stay thin, as long as it does not get much thinner (its
    // own short edge comes later in the heap); holding it to min_area would keep a
    // cluster of slivers alive forever.
    const double area_after = 0.5 * after.norm();
    const bool thin_ok = was_sliver && area_after >= 0.5 * (0.5 * before.norm());
    if (!(area_after > min_area) && !thin_ok) ok = false;
    else if (!rule.every_triangle) {
      const Vec3& reference = was_sliver ? local : before;
      if (reference.squaredNorm() > 0.0 && !(after.dot(reference) > 0.0)) ok = false;
    } else if (!was_sliver && !(after.dot(before) > 0.0)) {
      ok = false;
    } else if (local.squaredNorm() > 0.0 && !(after.dot(local) > rule.min_cos * after.norm() * local.norm())) {
      ok = false;
    }
  });
  return ok;
}

// Splits every cap whose largest angle exceeds cap_min_angle_deg and whose apex is closer
// than `limit` to its longest edge, at the apex's foot on that edge.
void split_flat_caps(PatchComplex& complex, double limit, double cap_min_angle_deg,
                     std::span<const double> scale, MeshRecoveringState* state, SliverCleanupReport& rep) {
  if (cap_min_angle_deg >= 180.0) return;
  const double min_angle = cap_min_angle_deg * std::numbers::pi / 180.0;
  std::vector<FaceRef> caps;
  // The height test first: it fails on nearly every face and costs no acos (the angles
  // were 0.18 G instructions of a 7 G run when computed for every face; session 24).
  auto is_flat_cap = [&](FaceRef f) {
    const Tri t = complex.face_points(f);
    const Vec3 &a = complex.position(t[0]), &b = complex.position(t[1]), &c = complex.position(t[2]);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double height = longest > 0.0 ? 2.0 * triangle_area(a, b, c) / longest : 0.0;
    // (a point made by an earlier split is past the end of `scale`: its cap's other
    // corners are not)
    double k = 1.0;
    for (const PointId q : t)
      if (static_cast<std::size_t>(q) < scale.size()) {
        k = scale[static_cast<std::size_t>(q)];
        break;
      }
    if (!(height < limit * k)) return false;
    const auto ang = triangle_angles(a, b, c);
    return std::max({ang[0], ang[1], ang[2]}) > min_angle;
  };
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    // An isolated sliver (glued onto a non-manifold edge) cannot lose its split half
    // without vanishing, so splitting it would only double the slivers.
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f) && is_flat_cap(FaceRef{i, f}) && !split_cuts_isolated_face(complex, FaceRef{i, f}))
        caps.push_back(FaceRef{i, f});
  }
  // A split changes the neighbour across the long edge, so each cap is checked again.
  for (const FaceRef f : caps) {
    if (complex.patch(f.patch).is_deleted_face(f.face) || !is_flat_cap(f)) continue;
    if (!complex.is_triangle_split_ok(f) || split_cuts_isolated_face(complex, f)) continue;
    const Tri t = complex.face_points(f);
    std::vector<SplitFaceOrigin> origins;
    if (state) remember_split_origins(complex, *state, t, origins);
    const PointId m = complex.split_triangle(f);
    ++rep.caps_split;
    // The split edge is the one of the cap that no longer exists.
    if (const std::optional<MeshSlicingSplit> split = find_split_edge(complex, t, m)) {
      rep.splits.push_back(*split);
      if (state) inherit_split_normals(complex, *state, m, split->a, split->b, origins);
    }
  }
}

// The apex c of a needle cone on edge (a, b): a point inside one patch with exactly three
// triangles, (c, a, b), (c, b, x), (c, x, a), whose base edges ab, bx, xa are all shorter
// than `base_limit` (the link of c is the sliver base; the base's points all share c, so
// the link condition refuses every base edge besides the edge's own two triangles; where
// the base is itself a triangle, a tetrahedron, is_collapse_ok refuses the apex too).
// Collapses c into the nearest base point within `apex_limit` that is_collapse_ok,
// keeps_orientation and the guard allow (the base point keeps its position); returns it.
std::optional<PointId> collapse_needle_apex(PatchComplex& complex, PointId a, PointId b, double base_limit,
                                            double apex_limit, double min_area, double sliver_area,
                                            const LocalNormalRule& rule, CollapseIntersectionGuard& guard) {
  auto length = [&](PointId p, PointId q) { return (complex.position(p) - complex.position(q)).norm(); };
  const std::vector<PointId> na = complex.point_neighbours(a);
  for (const PointId c : complex.point_neighbours(b)) {
    if (c == a || std::find(na.begin(), na.end(), c) == na.end()) continue;
    if (complex.kind(c) != PointKind::Inner) continue;
    std::vector<PointId> link;
    int faces = 0;
    for_each_face_around(complex, c, [&](FaceRef, const Tri& t) {
      ++faces;
      for (const PointId q : t)
        if (q != c && std::find(link.begin(), link.end(), q) == link.end()) link.push_back(q);
    });
    if (faces != 3 || link.size() != 3) continue;
    if (std::find(link.begin(), link.end(), a) == link.end() ||
        std::find(link.begin(), link.end(), b) == link.end())
      continue;
    bool sliver_base = true;
    for (std::size_t i = 0; i < 3; ++i) sliver_base &= length(link[i], link[(i + 1) % 3]) < base_limit;
    if (!sliver_base) continue;
    std::sort(link.begin(), link.end(), [&](PointId p, PointId q) { return length(c, p) < length(c, q); });
    for (const PointId to : link) {
      if (!(length(c, to) <= apex_limit)) break;
      if (!complex.is_collapse_ok(c, to)) continue;
      if (!keeps_orientation(complex, c, to, min_area, sliver_area, rule)) continue;
      if (guard.creates_intersection(complex, c, to)) continue;
      complex.collapse(c, to, complex.position(to));
      guard.after_collapse(complex, to);
      return to;
    }
  }
  return std::nullopt;
}

// Collapses every edge shorter than `limit` x scale of its component, shortest (relative
// to that limit) first: one pass over a heap. `scale` per point: the component's mean
// edge over the model's (at most 1), so that a small shell is measured by its own edges.
void collapse_sweep(PatchComplex& complex, double limit, double min_area, double sliver_area, const LocalNormalRule& rule,
                    std::span<const double> scale, std::span<const char> protected_points,
                    CollapseIntersectionGuard& guard, double apex_limit, SliverCleanupReport& rep) {
  auto s = [&](PointId p) { return scale[static_cast<std::size_t>(p)]; };
  using Item = std::tuple<double, PointId, PointId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  auto length = [&](PointId a, PointId b) {
    return (complex.position(a) - complex.position(b)).norm();
  };
  for_each_patch_edge(complex, [&](PatchId, const PatchMesh&, EdgeId, PointId a, PointId b) {
    const double l = length(a, b) / s(a);
    if (l < limit) heap.emplace(l, std::min(a, b), std::max(a, b));
  });
  rep.candidates = heap.size();
  while (!heap.empty()) {
    const auto [l, a, b] = heap.top();
    heap.pop();
    if (complex.kind(a) == PointKind::Unused || complex.kind(b) == PointKind::Unused) continue;
    if (complex.edge_copies(a, b).empty()) continue;
    const double sa = s(a);
    if (!(length(a, b) < limit * sa)) continue;
    const int ra = constraint_rank(complex, protected_points, a),
              rb = constraint_rank(complex, protected_points, b);
    bool topology_ok = false, done = false, through = false;
    for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      const int rf = from == a ? ra : rb, rt = from == a ? rb : ra;
      if (rf > rt) continue;
      if (!complex.is_collapse_ok(from, to)) continue;
      topology_ok = true;
      if (!keeps_orientation(complex, from, to, min_area * sa * sa, sliver_area * sa * sa, rule)) continue;
      if (guard.creates_intersection(complex, from, to)) {
        through = true;
        continue;
      }
      complex.collapse(from, to, complex.position(to));
      guard.after_collapse(complex, to);
      ++rep.collapsed;
      for (const PointId q : complex.point_neighbours(to)) {
        const double lq = length(to, q) / sa;
        if (lq < limit) heap.emplace(lq, std::min(to, q), std::max(to, q));
      }
      done = true;
      break;
    }
    if (!done && !topology_ok && apex_limit > 0.0) {
      // tg18: the needle cone's apex over the sliver base (a, b, x).
      if (const std::optional<PointId> to =
              collapse_needle_apex(complex, a, b, limit * sa, apex_limit * sa, min_area * sa * sa,
                                   sliver_area * sa * sa, rule, guard)) {
        ++rep.apexes_collapsed;
        for (const PointId q : complex.point_neighbours(*to)) {
          const double lq = length(*to, q) / sa;
          if (lq < limit) heap.emplace(lq, std::min(*to, q), std::max(*to, q));
        }
        heap.emplace(l, a, b);  // the base edge again, now that its link allows it
        continue;
      }
    }
    if (!done) ++(through ? rep.refused_intersection : topology_ok ? rep.refused_flip : rep.refused_topology);
  }
}

}  // namespace

void add_sliver_counts(SliverCleanupReport& into, const SliverCleanupReport& more) {
  into.caps_split += more.caps_split;
  into.candidates += more.candidates;
  into.collapsed += more.collapsed;
  into.refused_topology += more.refused_topology;
  into.refused_flip += more.refused_flip;
  into.refused_intersection += more.refused_intersection;
  into.apexes_collapsed += more.apexes_collapsed;
  into.splits.insert(into.splits.end(), more.splits.begin(), more.splits.end());
}

SliverCleanupReport collapse_slivers(PatchComplex& complex, double mean_edge,
                                     const SliverCleanupOptions& options,
                                     std::span<const char> protected_points,
                                     MeshRecoveringState* state) {
  if (!(mean_edge > 0.0) || !std::isfinite(mean_edge))
    throw InvalidInput("collapse_slivers: mean edge length must be finite and > 0, got " +
                       std::to_string(mean_edge));
  if (!(options.max_edge_rel >= 0.0) || !std::isfinite(options.max_edge_rel))
    throw InvalidInput("SliverCleanupOptions.max_edge_rel must be finite and >= 0");
  if (!(options.min_area_rel >= 0.0) || !std::isfinite(options.min_area_rel))
    throw InvalidInput("SliverCleanupOptions.min_area_rel must be finite and >= 0");
  if (!(options.cap_min_angle_deg > 90.0 && options.cap_min_angle_deg <= 180.0))
    throw InvalidInput("SliverCleanupOptions.cap_min_angle_deg must be in (90, 180]");
  if (options.shared_point_crossings < 0 || options.shared_point_crossings > 2)
    throw InvalidInput("SliverCleanupOptions.shared_point_crossings must be 0, 1 or 2");
  if (!(options.apex_max_rel >= 0.0) || !std::isfinite(options.apex_max_rel))
    throw InvalidInput("SliverCleanupOptions.apex_max_rel must be finite and >= 0");
  if (!(options.local_normal_min_cos >= 0.0 && options.local_normal_min_cos < 1.0))
    throw InvalidInput("SliverCleanupOptions.local_normal_min_cos must be in [0, 1)");
  SliverCleanupReport rep;
  const LocalNormalRule rule{options.hold_to_local_normal, options.local_normal_min_cos};
  const double limit = options.max_edge_rel * mean_edge;
  if (limit <= 0.0) return rep;
  const double min_area = options.min_area_rel * mean_edge * mean_edge;
  // A triangle whose area is below that of a right triangle with two sides at the
  // limit is itself a sliver: its normal carries no information.
  const double sliver_area = 0.5 * limit * mean_edge;

  // Each component measured by its own mean edge where that is shorter than the model's
  // (a small shell next to a big one would otherwise be collapsed whole).
  std::vector<double> scale = component_mean_edge(complex);
  for (double& f : scale) f = f > 0.0 ? std::min(1.0, f / mean_edge) : 1.0;
  // A collapse can make a new flat cap (its apex pulled next to the opposite edge), which
  // no collapse of its own edges removes: the caps are split and swept again, up to
  // kMaxCapRounds times, while a round splits a cap and the sweep collapses something.
  for (int round = 0; round < kMaxCapRounds; ++round) {
    const std::size_t caps_before = rep.caps_split;
    split_flat_caps(complex, limit, options.cap_min_angle_deg, scale, state, rep);
    if (round > 0 && rep.caps_split == caps_before) break;
    const auto before_splits = static_cast<PointId>(scale.size());
    scale.resize(static_cast<std::size_t>(complex.points_size()), 1.0);
    for (PointId p = before_splits; p < complex.points_size(); ++p)  // a split point: its cap's
      for (const PointId q : complex.point_neighbours(p)) {
        scale[static_cast<std::size_t>(p)] = scale[static_cast<std::size_t>(q)];
        break;
      }

    // A refused collapse can become possible once a neighbouring sliver has gone (the
    // heap sees each edge in one configuration only), so the sweep repeats while it
    // collapses something; the refusals reported are those of the last sweep.
    CollapseIntersectionGuard guard(complex, mean_edge);
    guard.set_shared_point_crossings(to_shared_point_mode(options.shared_point_crossings));  // sp16
    std::size_t collapsed = 0;
    for (int sweep = 0; sweep < kMaxSliverSweeps; ++sweep) {
      SliverCleanupReport r;
      collapse_sweep(complex, limit, min_area, sliver_area, rule, scale, protected_points, guard,
                     options.apex_max_rel * mean_edge, r);
      if (round == 0 && sweep == 0) rep.candidates = r.candidates;
      rep.collapsed += r.collapsed;
      rep.apexes_collapsed += r.apexes_collapsed;
      collapsed += r.collapsed;
      rep.refused_flip = r.refused_flip;
      rep.refused_topology = r.refused_topology;
      rep.refused_intersection = r.refused_intersection;
      if (r.collapsed == 0 || r.refused_flip + r.refused_topology + r.refused_intersection == 0) break;
    }
    if (collapsed == 0) break;
  }
  return rep;
}

}  // namespace whet
