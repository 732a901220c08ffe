#include "recover/edge_collapse.h"

#include <optional>
#include <queue>
#include <tuple>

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

}  // namespace

bool plan_collapse(const PatchComplex& complex, const MeshRecoveringState& state, PointId a,
                   PointId b, double min_area, CollapsePlan& plan, bool* topology_refused,
                   CollapseIntersectionGuard* guard, bool* intersection_refused) {
  if (topology_refused) *topology_refused = false;
  if (intersection_refused) *intersection_refused = false;
  if (!state.is_sharp_point(a) && !state.is_sharp_point(b)) return false;
  const int ra = constraint_rank(complex, state, a);
  const int rb = constraint_rank(complex, state, b);
  bool any_topology_ok = false;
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
  rep.candidates = heap.size();
  std::optional<CollapseIntersectionGuard> guard;
  if (options.guard_cell > 0.0 && !heap.empty()) guard.emplace(complex, options.guard_cell);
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
                       guard ? &*guard : nullptr, &crossing)) {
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
