// PatchComplex: queries, all-or-nothing operators across patches, garbage collection and
// validation. Construction from a soup lives in complex_builder.cpp.
#include "kernel/patch_complex.h"

#include <algorithm>
#include <bit>
#include <string>
#include <unordered_set>

#include "kernel/errors.h"

namespace whet {

std::int32_t PatchComplex::num_points() const {
  std::int32_t n = 0;
  for (const auto& u : users_)
    if (!u.empty()) ++n;
  return n;
}

std::int32_t PatchComplex::num_faces() const {
  std::int32_t n = 0;
  for (const auto& p : patches_) n += p.num_faces();
  return n;
}

PointKind PatchComplex::kind(PointId p) const {
  const auto& u = users_[p];
  if (u.empty()) return PointKind::Unused;
  if (u.size() > 1) return PointKind::Common;
  return patches_[u[0].patch].is_boundary_vertex(u[0].vertex) ? PointKind::Boundary
                                                              : PointKind::Inner;
}

std::vector<PatchId> PatchComplex::patches_around(PointId p) const {
  std::vector<PatchId> out;
  out.reserve(users_[p].size());
  for (const auto& r : users_[p]) out.push_back(r.patch);
  std::sort(out.begin(), out.end());
  return out;
}

VertexId PatchComplex::vertex_in(PatchId i, PointId p) const {
  for (const auto& r : users_[p])
    if (r.patch == i) return r.vertex;
  return kInvalid;
}

std::vector<HalfedgeRef> PatchComplex::edge_copies(PointId a, PointId b) const {
  std::vector<HalfedgeRef> out;
  if (a < 0 || b < 0 || a >= points_size() || b >= points_size() || a == b) return out;
  for (const auto& r : users_[a]) {
    const VertexId vb = vertex_in(r.patch, b);
    if (vb == kInvalid) continue;
    const HalfedgeId h = patches_[r.patch].find_halfedge(r.vertex, vb);
    if (h != kInvalid) out.push_back(HalfedgeRef{r.patch, h});
  }
  return out;
}

std::vector<PointId> PatchComplex::point_neighbours(PointId p) const {
  std::vector<PointId> out;
  for (const auto& r : users_[p]) {
    const PatchMesh& m = patches_[r.patch];
    m.for_each_outgoing(r.vertex, [&](HalfedgeId h) { out.push_back(m.point(m.to_vertex(h))); });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

MeshSoup PatchComplex::to_soup() const {
  MeshSoup soup;
  std::vector<PointId> map(positions_.size(), kInvalid);
  for (PointId p = 0; p < points_size(); ++p)
    if (!users_[p].empty()) {
      map[p] = static_cast<PointId>(soup.positions.size());
      soup.positions.push_back(positions_[p]);
    }
  for (PatchId i = 0; i < num_patches(); ++i) {
    const PatchMesh& m = patches_[i];
    soup.patches.push_back(PatchInfo{m.name, m.front_material, m.back_material});
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      soup.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
      soup.triangle_patch.push_back(i);
    }
  }
  return soup;
}

void PatchComplex::add_user(PointId p, VertexRef r) { users_[p].push_back(r); }

void PatchComplex::remove_user(PointId p, VertexRef r) {
  auto& u = users_[p];
  u.erase(std::remove(u.begin(), u.end(), r), u.end());
}

// ---------------------------------------------------------------- operators

bool PatchComplex::is_collapse_ok(PointId from, PointId to) const {
  if (from == to || from < 0 || to < 0 || from >= points_size() || to >= points_size())
    return false;
  if (users_[from].empty() || users_[to].empty()) return false;
  // A common vertex may only slide along its junction: every patch around `from` must
  // also hold `to`, otherwise a patch would newly touch another one at `to`.
  const auto pf = patches_around(from);
  const auto pt = patches_around(to);
  if (!std::includes(pt.begin(), pt.end(), pf.begin(), pf.end())) return false;
  for (const auto& r : users_[from]) {
    const VertexId v1 = vertex_in(r.patch, to);
    const PatchMesh& m = patches_[r.patch];
    const HalfedgeId h = m.find_halfedge(r.vertex, v1);
    if (h == kInvalid || !m.is_collapse_ok(h)) return false;
  }
  // No face may land on a face of another patch (pmp's link condition sees one patch
  // only): two patches holding one triangle enclose a material region of zero volume,
  // and the soup of the result loses one of them (where four materials meet along a
  // curve, a sampler's small diagonal patches get there; issue 7, unseen models).
  std::vector<std::pair<PointId, PointId>> at_to;  // the other two points of faces around `to`
  auto other_two = [&](const PatchMesh& m, FaceId f, PointId centre, PointId skip, auto&& fn) {
    const Tri t = m.face_points(f);
    if (t[0] == skip || t[1] == skip || t[2] == skip) return;  // removed by the collapse
    const int k = t[0] == centre ? 0 : t[1] == centre ? 1 : 2;
    const PointId a = t[std::size_t((k + 1) % 3)], b = t[std::size_t((k + 2) % 3)];
    fn(std::min(a, b), std::max(a, b));
  };
  for (const auto& r : users_[to]) {
    const PatchMesh& m = patches_[r.patch];
    m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
      if (m.face(h) != kInvalid)
        other_two(m, m.face(h), to, from, [&](PointId a, PointId b) { at_to.emplace_back(a, b); });
    });
  }
  bool lands = false;
  for (const auto& r : users_[from]) {
    const PatchMesh& m = patches_[r.patch];
    m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
      if (m.face(h) != kInvalid)
        other_two(m, m.face(h), from, to, [&](PointId a, PointId b) {
          if (std::find(at_to.begin(), at_to.end(), std::pair{a, b}) != at_to.end()) lands = true;
        });
    });
  }
  if (lands) return false;
  return pt.size() == 1 || !shares_new_edge(from, to);
}

bool PatchComplex::shares_new_edge(PointId from, PointId to) const {
  // Patches meet only along their boundaries (Eq. 7): an edge held by several patches is
  // a junction edge. The collapse turns every edge {from, x} into {to, x}; the patches
  // holding {to, x} afterwards must be the ones that held {from, x} or {to, x} before,
  // else two patches would newly share an edge that is interior to one of them (an inner
  // point collapsing into a junction point next to another patch's chord), and a later
  // split of that edge would make a point common to patches it is interior to.
  struct Holders {
    PointId x;
    std::uint64_t from_mask, to_mask;  // bit per patch index among patches_around(to)
  };
  const auto pt = patches_around(to);
  if (pt.size() > 64) return false;  // never on a sampled model; skip the rule
  const auto bit = [&](PatchId i) {
    return std::uint64_t{1} << std::size_t(std::lower_bound(pt.begin(), pt.end(), i) - pt.begin());
  };
  std::vector<Holders> holders;
  const auto add = [&](PointId x, std::uint64_t Holders::*mask, std::uint64_t b) {
    for (Holders& h : holders)
      if (h.x == x) {
        h.*mask |= b;
        return;
      }
    Holders h{x, 0, 0};
    h.*mask = b;
    holders.push_back(h);
  };
  for (const VertexRef& r : users_[to]) {
    const PatchMesh& m = patches_[r.patch];
    const std::uint64_t b = bit(r.patch);
    m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
      const PointId x = m.point(m.to_vertex(h));
      if (x != from) add(x, &Holders::to_mask, b);
    });
  }
  for (const VertexRef& r : users_[from]) {
    const PatchMesh& m = patches_[r.patch];
    const std::uint64_t b = bit(r.patch);
    m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
      const PointId x = m.point(m.to_vertex(h));
      if (x != to) add(x, &Holders::from_mask, b);
    });
  }
  for (const Holders& h : holders) {
    const std::uint64_t after = h.from_mask | h.to_mask;
    if (std::popcount(after) > 1 && after != h.from_mask && after != h.to_mask) return true;
  }
  return false;
}

void PatchComplex::collapse(PointId from, PointId to, const Vec3& position) {
  if (!is_collapse_ok(from, to))
    throw TopologyError("collapse of point " + std::to_string(from) + " into " +
                        std::to_string(to) + " would change the topology");
  const std::vector<VertexRef> uses = users_[from];
  for (const auto& r : uses) {
    PatchMesh& m = patches_[r.patch];
    m.collapse(m.find_halfedge(r.vertex, vertex_in(r.patch, to)));
  }
  users_[from].clear();
  positions_[to] = position;
}

bool PatchComplex::is_split_ok(PointId a, PointId b) const { return !edge_copies(a, b).empty(); }

PointId PatchComplex::split_edge(PointId a, PointId b, const Vec3& position) {
  const auto copies = edge_copies(a, b);
  if (copies.empty())
    throw TopologyError("split: {" + std::to_string(a) + ", " + std::to_string(b) +
                        "} is not an edge");
  if (!position.allFinite()) throw InvalidInput("split: non-finite position");
  const auto p = static_cast<PointId>(positions_.size());
  positions_.push_back(position);
  users_.emplace_back();
  for (const auto& c : copies) {
    PatchMesh& m = patches_[c.patch];
    const VertexId v = m.add_vertex(p);
    m.split_edge(PatchMesh::edge(c.halfedge), v);
    users_[p].push_back(VertexRef{c.patch, v});
  }
  return p;
}

namespace {
// The longest edge of a triangle (index k: edge from t[k] to t[k+1]) and the parameter of
// the foot of the opposite apex along it.
struct CapSplit {
  int edge;
  double t;
};
CapSplit cap_split(const Vec3 x[3]) {
  int best = 0;
  double best_len = -1.0;
  for (int k = 0; k < 3; ++k) {
    const double l = (x[(k + 1) % 3] - x[k]).squaredNorm();
    if (l > best_len) {
      best_len = l;
      best = k;
    }
  }
  const Vec3& a = x[best];
  const Vec3& b = x[(best + 1) % 3];
  const Vec3& apex = x[(best + 2) % 3];
  const double t = best_len > 0.0 ? (apex - a).dot(b - a) / best_len : -1.0;
  return {best, t};
}
}  // namespace

bool PatchComplex::is_triangle_split_ok(FaceRef f) const {
  if (f.patch < 0 || f.patch >= num_patches()) return false;
  const PatchMesh& m = patches_[f.patch];
  if (f.face < 0 || f.face >= m.faces_size() || m.is_deleted_face(f.face)) return false;
  const Tri t = m.face_points(f.face);
  const Vec3 x[3] = {positions_[t[0]], positions_[t[1]], positions_[t[2]]};
  const CapSplit s = cap_split(x);
  constexpr double kMargin = 1e-6;  // the foot must be strictly inside the long edge
  return s.t > kMargin && s.t < 1.0 - kMargin;
}

PointId PatchComplex::split_triangle(FaceRef f) {
  if (!is_triangle_split_ok(f)) throw TopologyError("split_triangle: no interior foot point");
  const Tri t = patches_[f.patch].face_points(f.face);
  const Vec3 x[3] = {positions_[t[0]], positions_[t[1]], positions_[t[2]]};
  const CapSplit s = cap_split(x);
  const Vec3 foot = x[s.edge] + s.t * (x[(s.edge + 1) % 3] - x[s.edge]);
  return split_edge(t[s.edge], t[(s.edge + 1) % 3], foot);
}

std::array<PointId, 2> PatchComplex::triangle_split_edge(FaceRef f) const {
  const Tri t = patches_[f.patch].face_points(f.face);
  const Vec3 x[3] = {positions_[t[0]], positions_[t[1]], positions_[t[2]]};
  const CapSplit s = cap_split(x);
  return {t[s.edge], t[(s.edge + 1) % 3]};
}

bool PatchComplex::has_garbage() const {
  for (const auto& p : patches_)
    if (p.has_garbage()) return true;
  for (const auto& u : users_)
    if (u.empty()) return true;
  return false;
}

CompactionMaps PatchComplex::garbage_collection() {
  CompactionMaps maps;
  maps.vertex_map.resize(patches_.size());
  maps.face_map.resize(patches_.size());
  for (std::size_t i = 0; i < patches_.size(); ++i)
    patches_[i].garbage_collection(maps.vertex_map[i], maps.face_map[i]);

  maps.point_map.assign(positions_.size(), kInvalid);
  std::vector<Vec3> kept;
  for (PointId p = 0; p < points_size(); ++p)
    if (!users_[p].empty()) {
      maps.point_map[p] = static_cast<PointId>(kept.size());
      kept.push_back(positions_[p]);
    }
  positions_ = std::move(kept);
  users_.assign(positions_.size(), {});
  for (PatchId i = 0; i < num_patches(); ++i) {
    PatchMesh& m = patches_[i];
    for (VertexId v = 0; v < m.vertices_size(); ++v) {
      const PointId np = maps.point_map[m.point(v)];
      m.set_point(v, np);
      users_[np].push_back(VertexRef{i, v});
    }
  }
  return maps;
}

void PatchComplex::validate() const {
  const auto np = static_cast<std::size_t>(points_size());
  if (users_.size() != np) throw TopologyError("point user table has the wrong size");
  for (const auto& m : patches_) m.validate(np);
  for (PatchId i = 0; i < num_patches(); ++i) {
    const PatchMesh& m = patches_[i];
    std::unordered_set<PointId> used;
    for (VertexId v = 0; v < m.vertices_size(); ++v) {
      if (m.is_deleted_vertex(v)) continue;
      const std::string where = "patch '" + m.name + "' vertex " + std::to_string(v);
      if (m.is_isolated(v)) throw TopologyError(where + " is isolated");
      const PointId p = m.point(v);
      if (!used.insert(p).second)
        throw TopologyError(where + " uses point " + std::to_string(p) + " a second time");
      const auto& u = users_[p];
      if (std::find(u.begin(), u.end(), VertexRef{i, v}) == u.end())
        throw TopologyError(where + " is missing from the users of point " + std::to_string(p));
    }
  }
  for (PointId p = 0; p < points_size(); ++p) {
    const auto& u = users_[p];
    if (!u.empty() && !positions_[p].allFinite())
      throw TopologyError("point " + std::to_string(p) + " has a non-finite position");
    for (std::size_t k = 0; k < u.size(); ++k) {
      const std::string where = "point " + std::to_string(p) + " user " + std::to_string(k);
      if (u[k].patch < 0 || u[k].patch >= num_patches())
        throw TopologyError(where + " names an invalid patch");
      const PatchMesh& m = patches_[u[k].patch];
      if (u[k].vertex < 0 || u[k].vertex >= m.vertices_size() || m.is_deleted_vertex(u[k].vertex))
        throw TopologyError(where + " names an invalid vertex");
      if (m.point(u[k].vertex) != p) throw TopologyError(where + " maps to another point");
      for (std::size_t j = 0; j < k; ++j)
        if (u[j].patch == u[k].patch) throw TopologyError(where + ": two users in one patch");
    }
  }
}

}  // namespace whet
