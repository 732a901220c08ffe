#include "recover/edge_collapse.h"

#include <algorithm>
#include <optional>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "kernel/measures.h"

namespace whet {

namespace {

// How constrained a point is: a surviving end must be at least as constrained as the
// removed one. Non-sharp points (the keel) first, then open-boundary points, then by the
// number of patches around (junction curves, corners).
int constraint_rank(const PatchComplex& complex, const MeshRecoveringState& state, PointId p) {
  int r = static_cast<int>(complex.users(p).size());
  if (complex.kind(p) == PointKind::Boundary) r += 500;
  if (!state.is_sharp_point(p)) r += 1000;
  return r;
}

// True when every triangle that survives the collapse keeps its orientation and area.
bool collapse_keeps_orientation(const PatchComplex& complex, const MeshRecoveringState& state,
                                PointId from, PointId to, const Vec3& pos, double min_area) {
  const auto& x = complex.positions();
  for (const PointId moving : {from, to}) {
    for (const VertexRef& r : complex.users(moving)) {
      const PatchMesh& m = complex.patch(r.patch);
      bool ok = true;
      m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
        if (!ok) return;
        const FaceId f = m.face(h);
        if (f == kInvalid) return;
        const Tri t = m.face_points(f);
        bool has_from = false, has_to = false;
        for (const PointId q : t) {
          has_from |= q == from;
          has_to |= q == to;
        }
        if (has_from && has_to) return;  // removed by the collapse
        std::array<Vec3, 3> c;
        for (int k = 0; k < 3; ++k)
          c[static_cast<std::size_t>(k)] =
              (t[static_cast<std::size_t>(k)] == from || t[static_cast<std::size_t>(k)] == to)
                  ? pos
                  : x[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
        const Vec3 cr = triangle_cross(c[0], c[1], c[2]);
        if (!(0.5 * cr.norm() > min_area)) ok = false;
        else if (!state.keeps_orientation(FaceRef{r.patch, f}, cr,
                                          triangle_cross(x[static_cast<std::size_t>(t[0])],
                                                         x[static_cast<std::size_t>(t[1])],
                                                         x[static_cast<std::size_t>(t[2])])))
          ok = false;
      });
      if (!ok) return false;
    }
  }
  return true;
}

// The area-weighted squared distances of x from the planes of the triangles around a and
// b at their current positions (Garland and Heckbert's quadric of the two ends), and the
// total area of those triangles.
struct QuadricError {
  double error = 0.0;
  double area = 0.0;
};

QuadricError quadric_error(const PatchComplex& complex, PointId a, PointId b, const Vec3& x) {
  const auto& pos = complex.positions();
  QuadricError q;
  std::vector<std::pair<PatchId, FaceId>> seen;  // a face around both ends counts once
  for (const PointId p : {a, b})
    for (const VertexRef& r : complex.users(p)) {
      const PatchMesh& m = complex.patch(r.patch);
      m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
        const FaceId f = m.face(h);
        if (f == kInvalid) return;
        const std::pair<PatchId, FaceId> key{r.patch, f};
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) return;
        seen.push_back(key);
        const Tri t = m.face_points(f);
        const Vec3& p0 = pos[static_cast<std::size_t>(t[0])];
        const Vec3 cr = triangle_cross(p0, pos[static_cast<std::size_t>(t[1])], pos[static_cast<std::size_t>(t[2])]);
        const double twice_area = cr.norm();
        if (!(twice_area > 0.0)) return;
        const double d = cr.dot(x - p0) / twice_area;
        q.error += 0.5 * twice_area * d * d;
        q.area += 0.5 * twice_area;
      });
    }
  return q;
}

// An end is kept in place only when its quadric error is below this share of the
// midpoint's: it lies on the planes around both ends (a rebuilt corner beside a point of
// one of its creases: 0 against 1/4 of the crease point's), not merely a little closer
// to them. Measured (session 10, docs/recover-notes.md): with 1 or 0.1 instead, the bundled
// models got new flipped triangles or mc64 mm_stepped_shaft's e_mean went above the
// input's.
constexpr double kQuadricKeepShare = 0.01;

// How much the point p is a corner (flpa11, session 11): the smallest over the largest
// eigenvalue of the area-weighted normal tensor sum a_f n_f n_f^T of the triangles around
// p (the quadric's own matrix): 0 on a face, about 0 on a crease (a line of positions
// fits every plane: on the rounded cylinder's rims below 0.03), clearly above at a
// corner of three faces (thin_rib's rebuilt corners 0.12-0.55, the cube's above 0.3).
double corner_share(const PatchComplex& complex, PointId p) {
  const auto& pos = complex.positions();
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (const VertexRef& r : complex.users(p)) {
    const PatchMesh& pm = complex.patch(r.patch);
    pm.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
      const FaceId f = pm.face(h);
      if (f == kInvalid) return;
      const Tri t = pm.face_points(f);
      const Vec3 cr = triangle_cross(pos[static_cast<std::size_t>(t[0])], pos[static_cast<std::size_t>(t[1])],
                                     pos[static_cast<std::size_t>(t[2])]);
      const double twice_area = cr.norm();
      if (!(twice_area > 0.0)) return;
      const Vec3 n = cr / twice_area;
      m += 0.5 * twice_area * (n * n.transpose());
    });
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  return ev(2) > 0.0 ? std::max(0.0, ev(0)) / ev(2) : 0.0;
}

// With EdgeCollapseOptions::quadric_placement: the end that stays in place when two
// equally constrained ends a and b collapse, or kInvalid for the paper's midpoint (also
// when both ends fit equally, e.g. two points of one straight crease: all errors 0 up to
// rounding, 1e-9 of the area times the squared length).
PointId quadric_survivor(const PatchComplex& complex, PointId a, PointId b, double corner_min_share) {
  const Vec3 pa = complex.position(a), pb = complex.position(b);
  const QuadricError qa = quadric_error(complex, a, b, pa), qb = quadric_error(complex, a, b, pb),
                     qm = quadric_error(complex, a, b, 0.5 * (pa + pb));
  const double eps = 1e-9 * qm.area * (pa - pb).squaredNorm();
  PointId keep = kInvalid;
  if (qa.error + eps < kQuadricKeepShare * qm.error && qa.error + eps < qb.error) keep = a;
  else if (qb.error + eps < kQuadricKeepShare * qm.error && qb.error + eps < qa.error) keep = b;
  // Only a corner stays in place (EdgeCollapseOptions::corner_min_share): a crease point
  // beside a point off its crease fits the planes as well, and keeping it there changed
  // which rim points of the rounded cylinder the far-keel planes later fit.
  if (keep != kInvalid && corner_min_share > 0.0 && !(corner_share(complex, keep) >= corner_min_share))
    return kInvalid;
  return keep;
}

}  // namespace

bool plan_collapse(const PatchComplex& complex, const MeshRecoveringState& state, PointId a,
                   PointId b, double min_area, CollapsePlan& plan, bool* topology_refused,
                   CollapseIntersectionGuard* guard, bool* intersection_refused, bool quadric_placement,
                   double corner_min_share) {
  if (topology_refused) *topology_refused = false;
  if (intersection_refused) *intersection_refused = false;
  if (!state.is_sharp_point(a) && !state.is_sharp_point(b)) return false;
  const int ra = constraint_rank(complex, state, a);
  const int rb = constraint_rank(complex, state, b);
  bool any_topology_ok = false;
  // Two equally constrained ends: the one whose position fits the planes around both
  // (a rebuilt corner beside a crease point) is tried first, in place; then the paper's
  // midpoint, both ways.
  if (quadric_placement && ra == rb) {
    const PointId to = quadric_survivor(complex, a, b, corner_min_share);
    const PointId from = to == a ? b : a;
    if (to != kInvalid && complex.is_collapse_ok(from, to)) {
      any_topology_ok = true;
      const Vec3 pos = complex.position(to);
      if (collapse_keeps_orientation(complex, state, from, to, pos, min_area)) {
        if (!(guard && guard->creates_intersection(complex, from, to, pos))) {
          if (intersection_refused) *intersection_refused = false;
          plan = {from, to, pos};
          return true;
        }
        if (intersection_refused) *intersection_refused = true;
      }
    }
  }
  for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
    const int rf = from == a ? ra : rb;
    const int rt = from == a ? rb : ra;
    if (rf > rt) continue;
    if (!complex.is_collapse_ok(from, to)) continue;
    any_topology_ok = true;
    const Vec3 pos = rf == rt ? Vec3(0.5 * (complex.position(from) + complex.position(to)))
                              : complex.position(to);
    if (!collapse_keeps_orientation(complex, state, from, to, pos, min_area)) continue;
    if (guard && guard->creates_intersection(complex, from, to, pos)) {
      if (intersection_refused) *intersection_refused = true;
      continue;
    }
    if (intersection_refused) *intersection_refused = false;
    plan = {from, to, pos};
    return true;
  }
  if (topology_refused) *topology_refused = !any_topology_ok;
  return false;
}

EdgeCollapseReport collapse_short_edges(PatchComplex& complex, MeshRecoveringState& state,
                                        const EdgeCollapseOptions& options) {
  EdgeCollapseReport rep;
  using Item = std::tuple<double, PointId, PointId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const double limit = options.max_length;
  auto length = [&](PointId a, PointId b) {
    return (complex.position(a) - complex.position(b)).norm();
  };
  for (const std::uint64_t k : state.sharp_edges) {
    const auto a = static_cast<PointId>(k >> 32);
    const auto b = static_cast<PointId>(k & 0xffffffffu);
    if (a >= complex.points_size() || b >= complex.points_size()) continue;
    const double l = length(a, b);
    if (l <= limit) heap.emplace(l, a, b);
  }
  // Short edges between two sharp points that recognition did not mark (an input edge
  // whose ends VertexSharpen brought together): sharp-region edges from now on.
  if (options.pseudo_sharp_max_length > 0.0)
    for (PatchId i = 0; i < complex.num_patches(); ++i) {
      const PatchMesh& m = complex.patch(i);
      for (EdgeId e = 0; e < m.edges_size(); ++e) {
        if (m.is_deleted_edge(e)) continue;
        const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
        const PointId a = m.point(m.from_vertex(h)), b = m.point(m.to_vertex(h));
        if (!state.is_sharp_point(a) || !state.is_sharp_point(b) || state.is_sharp_edge(a, b)) continue;
        const double l = length(a, b);
        if (l <= options.pseudo_sharp_max_length && l <= limit) {
          state.add_sharp_edge(a, b);
          heap.emplace(l, a, b);
        }
      }
    }
  rep.candidates = heap.size();
  std::optional<CollapseIntersectionGuard> guard;
  if (options.guard_cell > 0.0 && !heap.empty()) {
    guard.emplace(complex, options.guard_cell);
    guard->set_shared_point_crossings(to_shared_point_mode(options.shared_point_crossings));  // sp16
  }
  while (!heap.empty()) {
    const auto [l, a, b] = heap.top();
    heap.pop();
    if (complex.kind(a) == PointKind::Unused || complex.kind(b) == PointKind::Unused) continue;
    if (!state.is_sharp_edge(a, b) || complex.edge_copies(a, b).empty()) continue;
    const double now = length(a, b);
    if (now > limit) continue;
    if (now > l * (1.0 + 1e-12) + 1e-300) {  // moved since queued: re-queue at its length
      heap.emplace(now, a, b);
      continue;
    }
    CollapsePlan plan;
    bool topo = false, crossing = false;
    if (!plan_collapse(complex, state, a, b, options.min_area, plan, &topo,
                       guard ? &*guard : nullptr, &crossing, options.quadric_placement,
                       options.corner_min_share)) {
      if (topo)
        ++rep.refused_topology;
      else if (crossing)
        ++rep.refused_intersection;
      else
        ++rep.refused_flip;
      continue;
    }
    for (const PointId q : complex.point_neighbours(plan.from)) {
      if (!state.is_sharp_edge(plan.from, q)) continue;
      state.remove_sharp_edge(plan.from, q);
      if (q != plan.to) state.add_sharp_edge(plan.to, q);
    }
    complex.collapse(plan.from, plan.to, plan.position);
    if (guard) guard->after_collapse(complex, plan.to);
    ++rep.collapsed;
    for (const PointId q : complex.point_neighbours(plan.to)) {
      if (!state.is_sharp_edge(plan.to, q)) continue;
      const double lq = length(plan.to, q);
      if (lq <= limit) heap.emplace(lq, plan.to, q);
    }
  }
  return rep;
}

}  // namespace whet
