// Half-edge connectivity of one patch. The collapse and split operators follow the
// well-tested formulation of pmp-library's SurfaceMesh (Botsch et al.), re-derived here
// for triangle patches whose vertices map to points of a PatchComplex.
#include "kernel/patch_mesh.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <string>

#include "kernel/errors.h"

namespace whet {

namespace {
[[noreturn]] void fail(const std::string& patch, const std::string& what) {
  throw TopologyError("patch '" + patch + "': " + what);
}
}  // namespace

std::array<VertexId, 3> PatchMesh::face_vertices(FaceId f) const {
  const HalfedgeId h0 = face_halfedge_[f];
  const HalfedgeId h1 = he_next_[h0];
  const HalfedgeId h2 = he_next_[h1];
  return {he_to_[h2], he_to_[h0], he_to_[h1]};
}

Tri PatchMesh::face_points(FaceId f) const {
  const auto v = face_vertices(f);
  return {vertex_point_[v[0]], vertex_point_[v[1]], vertex_point_[v[2]]};
}

std::vector<HalfedgeId> PatchMesh::outgoing(VertexId v) const {
  std::vector<HalfedgeId> out;
  for_each_outgoing(v, [&](HalfedgeId h) { out.push_back(h); });
  return out;
}

HalfedgeId PatchMesh::find_halfedge(VertexId a, VertexId b) const {
  HalfedgeId found = kInvalid;
  for_each_outgoing(a, [&](HalfedgeId h) {
    if (found == kInvalid && he_to_[h] == b) found = h;
  });
  return found;
}

int PatchMesh::valence(VertexId v) const {
  int n = 0;
  for_each_outgoing(v, [&](HalfedgeId) { ++n; });
  return n;
}

std::vector<std::vector<HalfedgeId>> PatchMesh::boundary_loops() const {
  std::vector<std::vector<HalfedgeId>> loops;
  std::vector<char> seen(he_to_.size(), 0);
  for (HalfedgeId h = 0; h < halfedges_size(); ++h) {
    if (seen[h] || edge_deleted_[edge(h)] || !is_boundary(h)) continue;
    std::vector<HalfedgeId> loop;
    HalfedgeId g = h;
    do {
      seen[g] = 1;
      loop.push_back(g);
      g = he_next_[g];
    } while (g != h && !seen[g]);
    loops.push_back(std::move(loop));
  }
  return loops;
}

int PatchMesh::num_components() const {
  std::vector<VertexId> parent(vertex_point_.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](VertexId x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (EdgeId e = 0; e < edges_size(); ++e) {
    if (edge_deleted_[e]) continue;
    const VertexId a = find(he_to_[2 * e]), b = find(he_to_[2 * e + 1]);
    if (a != b) parent[a] = b;
  }
  int n = 0;
  for (VertexId v = 0; v < vertices_size(); ++v)
    if (!vertex_deleted_[v] && find(v) == v) ++n;
  return n;
}

int PatchMesh::euler_characteristic() const { return num_vertices() - num_edges() + num_faces(); }

int PatchMesh::genus() const {
  const int twice = 2 * num_components() - euler_characteristic() -
                    static_cast<int>(boundary_loops().size());
  return (twice % 2 == 0 && twice >= 0) ? twice / 2 : -1;
}

VertexId PatchMesh::add_vertex(PointId p) {
  vertex_point_.push_back(p);
  vertex_halfedge_.push_back(kInvalid);
  vertex_deleted_.push_back(0);
  return vertices_size() - 1;
}

HalfedgeId PatchMesh::new_edge(VertexId from, VertexId to) {
  const HalfedgeId h = halfedges_size();
  he_to_.push_back(to);
  he_to_.push_back(from);
  for (int i = 0; i < 2; ++i) {
    he_next_.push_back(kInvalid);
    he_prev_.push_back(kInvalid);
    he_face_.push_back(kInvalid);
  }
  edge_deleted_.push_back(0);
  return h;
}

FaceId PatchMesh::new_face(HalfedgeId h) {
  face_halfedge_.push_back(h);
  face_deleted_.push_back(0);
  return faces_size() - 1;
}

void PatchMesh::build(const std::vector<std::array<VertexId, 3>>& faces) {
  // Pair directed edges through a map; a directed edge used twice means inconsistent
  // orientation or a non-manifold edge, which the decomposition must have removed.
  std::map<std::pair<VertexId, VertexId>, HalfedgeId> directed;
  for (const auto& f : faces) {
    HalfedgeId hs[3];
    for (int k = 0; k < 3; ++k) {
      const VertexId a = f[k], b = f[(k + 1) % 3];
      if (a == b) fail(name, "degenerate face passed to build()");
      if (directed.count({a, b})) fail(name, "directed edge used twice in build()");
      auto it = directed.find({b, a});
      HalfedgeId h;
      if (it != directed.end()) {
        h = PatchMesh::opposite(it->second);
      } else {
        h = new_edge(a, b);
      }
      directed[{a, b}] = h;
      hs[k] = h;
    }
    const FaceId fid = new_face(hs[0]);
    for (int k = 0; k < 3; ++k) {
      he_face_[hs[k]] = fid;
      set_next(hs[k], hs[(k + 1) % 3]);
      vertex_halfedge_[f[k]] = hs[k];
    }
  }
  // Boundary half-edges: the next of a boundary half-edge ending at v is the unique
  // boundary half-edge leaving v (unique because every vertex is a single fan).
  std::vector<HalfedgeId> boundary_out(vertex_point_.size(), kInvalid);
  for (HalfedgeId h = 0; h < halfedges_size(); ++h) {
    if (!is_boundary(h)) continue;
    const VertexId from = he_to_[opposite(h)];
    if (boundary_out[from] != kInvalid) fail(name, "vertex with two boundary fans in build()");
    boundary_out[from] = h;
  }
  for (HalfedgeId h = 0; h < halfedges_size(); ++h) {
    if (!is_boundary(h)) continue;
    const HalfedgeId n = boundary_out[he_to_[h]];
    if (n == kInvalid) fail(name, "open boundary fan in build()");
    set_next(h, n);
  }
  for (VertexId v = 0; v < vertices_size(); ++v)
    if (boundary_out[v] != kInvalid) vertex_halfedge_[v] = boundary_out[v];
}

void PatchMesh::adjust_outgoing_halfedge(VertexId v) {
  const HalfedgeId start = vertex_halfedge_[v];
  if (start == kInvalid) return;
  HalfedgeId h = start;
  do {
    if (is_boundary(h)) {
      vertex_halfedge_[v] = h;
      return;
    }
    h = cw_rotated(h);
  } while (h != start);
}

bool PatchMesh::is_collapse_ok(HalfedgeId v0v1) const {
  if (v0v1 < 0 || v0v1 >= halfedges_size() || edge_deleted_[edge(v0v1)]) return false;
  const HalfedgeId v1v0 = opposite(v0v1);
  const VertexId v0 = to_vertex(v1v0);
  const VertexId v1 = to_vertex(v0v1);
  VertexId vl = kInvalid, vr = kInvalid;

  // The edges v1-vl and vl-v0 must not both be boundary edges (that would pinch).
  if (!is_boundary(v0v1)) {
    const HalfedgeId h1 = next(v0v1);
    const HalfedgeId h2 = next(h1);
    vl = to_vertex(h1);
    if (is_boundary(opposite(h1)) && is_boundary(opposite(h2))) return false;
  }
  if (!is_boundary(v1v0)) {
    const HalfedgeId h1 = next(v1v0);
    const HalfedgeId h2 = next(h1);
    vr = to_vertex(h1);
    if (is_boundary(opposite(h1)) && is_boundary(opposite(h2))) return false;
  }
  // An isolated edge, or the two opposite vertices coincide: refuse.
  if (vl == vr) return false;
  // An edge between two boundary vertices must be a boundary edge.
  if (is_boundary_vertex(v0) && is_boundary_vertex(v1) && !is_boundary(v0v1) &&
      !is_boundary(v1v0))
    return false;
  // Link condition: the one-rings of v0 and v1 share only vl and vr.
  bool ok = true;
  for_each_outgoing(v0, [&](HalfedgeId h) {
    const VertexId vv = to_vertex(h);
    if (ok && vv != v1 && vv != vl && vv != vr && find_halfedge(vv, v1) != kInvalid) ok = false;
  });
  if (!ok) return false;
  // An interior vl or vr of valence 3 would be left with valence 2: its two faces would
  // share all their edges (a fold, e.g. a tetrahedral component collapsing to a pillow).
  for (const VertexId w : {vl, vr})
    if (w != kInvalid && !is_boundary_vertex(w) && valence(w) <= 3) return false;
  return true;
}

void PatchMesh::collapse(HalfedgeId h) {
  const HalfedgeId h0 = h;
  const HalfedgeId h1 = prev(h0);
  const HalfedgeId o0 = opposite(h0);
  const HalfedgeId o1 = next(o0);
  remove_edge_helper(h0);
  if (next(next(h1)) == h1) remove_loop_helper(h1);
  if (next(next(o1)) == o1) remove_loop_helper(o1);
}

void PatchMesh::remove_edge_helper(HalfedgeId h) {
  const HalfedgeId hn = next(h);
  const HalfedgeId hp = prev(h);
  const HalfedgeId o = opposite(h);
  const HalfedgeId on = next(o);
  const HalfedgeId op = prev(o);
  const FaceId fh = face(h);
  const FaceId fo = face(o);
  const VertexId vh = to_vertex(h);
  const VertexId vo = to_vertex(o);

  // Every half-edge pointing to vo now points to vh.
  for_each_outgoing(vo, [&](HalfedgeId out) { he_to_[opposite(out)] = vh; });

  set_next(hp, hn);
  set_next(op, on);
  if (fh != kInvalid) face_halfedge_[fh] = hn;
  if (fo != kInvalid) face_halfedge_[fo] = on;
  if (vertex_halfedge_[vh] == o) vertex_halfedge_[vh] = hn;
  adjust_outgoing_halfedge(vh);
  vertex_halfedge_[vo] = kInvalid;
  delete_vertex(vo);
  delete_edge(edge(h));
}

void PatchMesh::remove_loop_helper(HalfedgeId h) {
  const HalfedgeId h0 = h;
  const HalfedgeId h1 = next(h0);
  const HalfedgeId o0 = opposite(h0);
  const HalfedgeId o1 = opposite(h1);
  const VertexId v0 = to_vertex(h0);
  const VertexId v1 = to_vertex(h1);
  const FaceId fh = face(h0);
  const FaceId fo = face(o0);

  set_next(h1, next(o0));
  set_next(prev(o0), h1);
  he_face_[h1] = fo;
  vertex_halfedge_[v0] = h1;
  adjust_outgoing_halfedge(v0);
  vertex_halfedge_[v1] = o1;
  adjust_outgoing_halfedge(v1);
  if (fo != kInvalid && face_halfedge_[fo] == o0) face_halfedge_[fo] = h1;
  if (fh != kInvalid) delete_face(fh);
  delete_edge(edge(h0));
}

HalfedgeId PatchMesh::split_edge(EdgeId e, VertexId v) {
  const HalfedgeId h0 = edge_halfedge(e, 0);
  const HalfedgeId o0 = edge_halfedge(e, 1);
  const VertexId v2 = to_vertex(o0);

  const HalfedgeId e1 = new_edge(v, v2);
  const HalfedgeId t1 = opposite(e1);
  const FaceId f0 = face(h0);
  const FaceId f3 = face(o0);

  vertex_halfedge_[v] = h0;
  he_to_[o0] = v;

  if (!is_boundary(h0)) {
    const HalfedgeId h1 = next(h0);
    const HalfedgeId h2 = next(h1);
    const VertexId v1 = to_vertex(h1);
    const HalfedgeId e0 = new_edge(v, v1);
    const HalfedgeId t0 = opposite(e0);
    const FaceId f1 = new_face(h2);
    face_halfedge_[f0] = h0;
    he_face_[h1] = f0;
    he_face_[t0] = f0;
    he_face_[h0] = f0;
    he_face_[h2] = f1;
    he_face_[t1] = f1;
    he_face_[e0] = f1;
    set_next(h0, h1);
    set_next(h1, t0);
    set_next(t0, h0);
    set_next(e0, h2);
    set_next(h2, t1);
    set_next(t1, e0);
  } else {
    set_next(prev(h0), t1);
    set_next(t1, h0);
  }

  if (!is_boundary(o0)) {
    const HalfedgeId o1 = next(o0);
    const HalfedgeId o2 = next(o1);
    const VertexId v3 = to_vertex(o1);
    const HalfedgeId e2 = new_edge(v, v3);
    const HalfedgeId t2 = opposite(e2);
    const FaceId f2 = new_face(o1);
    face_halfedge_[f3] = o0;
    he_face_[o1] = f2;
    he_face_[t2] = f2;
    he_face_[e1] = f2;
    he_face_[o2] = f3;
    he_face_[o0] = f3;
    he_face_[e2] = f3;
    set_next(e1, o1);
    set_next(o1, t2);
    set_next(t2, e1);
    set_next(o0, e2);
    set_next(e2, o2);
    set_next(o2, o0);
  } else {
    set_next(e1, next(o0));
    set_next(o0, e1);
    vertex_halfedge_[v] = e1;
  }

  if (vertex_halfedge_[v2] == h0) vertex_halfedge_[v2] = t1;
  return t1 ^ 1;  // e1: from v to v2
}

void PatchMesh::delete_vertex(VertexId v) {
  if (!vertex_deleted_[v]) {
    vertex_deleted_[v] = 1;
    ++deleted_vertices_;
  }
}
void PatchMesh::delete_edge(EdgeId e) {
  if (!edge_deleted_[e]) {
    edge_deleted_[e] = 1;
    ++deleted_edges_;
  }
}
void PatchMesh::delete_face(FaceId f) {
  if (!face_deleted_[f]) {
    face_deleted_[f] = 1;
    ++deleted_faces_;
  }
}

void PatchMesh::garbage_collection(std::vector<VertexId>& vertex_map,
                                   std::vector<FaceId>& face_map) {
  const std::int32_t nv = vertices_size(), ne = edges_size(), nf = faces_size();
  vertex_map.assign(nv, kInvalid);
  face_map.assign(nf, kInvalid);
  std::vector<HalfedgeId> he_map(2 * ne, kInvalid);
  std::int32_t kv = 0, ke = 0, kf = 0;
  for (VertexId v = 0; v < nv; ++v)
    if (!vertex_deleted_[v]) vertex_map[v] = kv++;
  for (EdgeId e = 0; e < ne; ++e)
    if (!edge_deleted_[e]) {
      he_map[2 * e] = 2 * ke;
      he_map[2 * e + 1] = 2 * ke + 1;
      ++ke;
    }
  for (FaceId f = 0; f < nf; ++f)
    if (!face_deleted_[f]) face_map[f] = kf++;

  auto remap_h = [&](HalfedgeId h) { return h == kInvalid ? kInvalid : he_map[h]; };
  auto remap_f = [&](FaceId f) { return f == kInvalid ? kInvalid : face_map[f]; };

  std::vector<PointId> vp(kv);
  std::vector<HalfedgeId> vh(kv);
  for (VertexId v = 0; v < nv; ++v)
    if (vertex_map[v] != kInvalid) {
      vp[vertex_map[v]] = vertex_point_[v];
      vh[vertex_map[v]] = remap_h(vertex_halfedge_[v]);
    }
  std::vector<VertexId> to(2 * ke);
  std::vector<HalfedgeId> nx(2 * ke), pv(2 * ke);
  std::vector<FaceId> fc(2 * ke);
  for (HalfedgeId h = 0; h < 2 * ne; ++h) {
    const HalfedgeId n = he_map[h];
    if (n == kInvalid) continue;
    to[n] = vertex_map[he_to_[h]];
    nx[n] = remap_h(he_next_[h]);
    pv[n] = remap_h(he_prev_[h]);
    fc[n] = remap_f(he_face_[h]);
  }
  std::vector<HalfedgeId> fh(kf);
  for (FaceId f = 0; f < nf; ++f)
    if (face_map[f] != kInvalid) fh[face_map[f]] = remap_h(face_halfedge_[f]);

  vertex_point_ = std::move(vp);
  vertex_halfedge_ = std::move(vh);
  he_to_ = std::move(to);
  he_next_ = std::move(nx);
  he_prev_ = std::move(pv);
  he_face_ = std::move(fc);
  face_halfedge_ = std::move(fh);
  vertex_deleted_.assign(kv, 0);
  edge_deleted_.assign(ke, 0);
  face_deleted_.assign(kf, 0);
  deleted_vertices_ = deleted_edges_ = deleted_faces_ = 0;
}

void PatchMesh::validate(std::size_t num_points) const {
  const std::int32_t nv = vertices_size(), nh = halfedges_size(), nf = faces_size();
  auto bad_h = [&](HalfedgeId h) { return h < 0 || h >= nh || edge_deleted_[edge(h)]; };
  for (HalfedgeId h = 0; h < nh; ++h) {
    if (edge_deleted_[edge(h)]) continue;
    const std::string hs = "half-edge " + std::to_string(h);
    if (he_to_[h] < 0 || he_to_[h] >= nv || vertex_deleted_[he_to_[h]])
      fail(name, hs + " points to an invalid vertex");
    if (bad_h(he_next_[h]) || bad_h(he_prev_[h])) fail(name, hs + " has an invalid next/prev");
    if (he_prev_[he_next_[h]] != h) fail(name, hs + ": prev(next(h)) != h");
    if (he_to_[opposite(h)] == he_to_[h]) fail(name, hs + " is a loop edge");
    if (from_vertex(he_next_[h]) != he_to_[h]) fail(name, hs + ": next does not start at to()");
    if (he_face_[h] != he_face_[he_next_[h]]) fail(name, hs + ": next is in another face");
    if (he_face_[h] != kInvalid) {
      if (he_face_[h] >= nf || face_deleted_[he_face_[h]])
        fail(name, hs + " belongs to an invalid face");
      if (he_next_[he_next_[he_next_[h]]] != h) fail(name, hs + " is in a non-triangle face");
    }
    if (is_boundary(h) && is_boundary(opposite(h))) fail(name, hs + " is an isolated edge");
  }
  for (FaceId f = 0; f < nf; ++f) {
    if (face_deleted_[f]) continue;
    const HalfedgeId h = face_halfedge_[f];
    if (bad_h(h) || he_face_[h] != f) fail(name, "face " + std::to_string(f) + " has a bad half-edge");
  }
  std::vector<int> seen_count(nv, 0);
  std::vector<VertexId> neighbours;
  for (HalfedgeId h = 0; h < nh; ++h)
    if (!edge_deleted_[edge(h)]) ++seen_count[he_to_[opposite(h)]];
  for (VertexId v = 0; v < nv; ++v) {
    if (vertex_deleted_[v]) continue;
    const std::string vs = "vertex " + std::to_string(v);
    if (vertex_point_[v] < 0 || static_cast<std::size_t>(vertex_point_[v]) >= num_points)
      fail(name, vs + " maps to an out-of-range point");
    const HalfedgeId start = vertex_halfedge_[v];
    if (start == kInvalid) {
      if (seen_count[v] != 0) fail(name, vs + " is marked isolated but has edges");
      continue;
    }
    if (bad_h(start) || from_vertex(start) != v) fail(name, vs + " has a bad outgoing half-edge");
    // Walking the fan must visit every outgoing half-edge exactly once (single fan), and a
    // boundary vertex must store its boundary half-edge.
    int count = 0, boundary = 0;
    HalfedgeId h = start;
    neighbours.clear();
    do {
      if (bad_h(h) || from_vertex(h) != v) fail(name, vs + ": broken rotation");
      ++count;
      if (is_boundary(h)) ++boundary;
      neighbours.push_back(he_to_[h]);
      h = cw_rotated(h);
      if (count > seen_count[v]) fail(name, vs + ": rotation does not close");
    } while (h != start);
    // Two edges between the same two vertices (a fold of two faces onto each other).
    std::sort(neighbours.begin(), neighbours.end());
    if (std::adjacent_find(neighbours.begin(), neighbours.end()) != neighbours.end())
      fail(name, vs + " has two edges to the same neighbour (multi-edge)");
    if (count != seen_count[v]) fail(name, vs + " is not a single fan (non-manifold vertex)");
    if (boundary > 1) fail(name, vs + " has several boundary gaps (non-manifold vertex)");
    if (boundary == 0 && count < 3) fail(name, vs + " is an interior vertex of valence " + std::to_string(count) + " (folded faces)");
    if (boundary == 1 && !is_boundary(start))
      fail(name, vs + " is a boundary vertex but its half-edge is not the boundary one");
  }
}

}  // namespace whet
