#pragma once
// Visiting the faces around a point of a patch complex, across every patch that uses it.
#include "kernel/patch_complex.h"

namespace whet {

/// Calls fn(FaceRef, Tri) for every live face around point p, in every patch using p
/// (patch order of complex.users(p), then the patch's outgoing half-edge order).
template <class Fn>
void for_each_face_around(const PatchComplex& complex, PointId p, Fn&& fn) {
  for (const VertexRef& r : complex.users(p)) {
    const PatchMesh& m = complex.patch(r.patch);
    m.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
      const FaceId f = m.face(h);
      if (f != kInvalid) fn(FaceRef{r.patch, f}, m.face_points(f));
    });
  }
}

}  // namespace whet

namespace whet {

/// True when face f of m has no neighbouring face across any of its three edges (a
/// triangle on its own, e.g. a sliver that the complex builder cut off onto a
/// non-manifold edge). Pre-condition: f is not deleted.
inline bool is_isolated_face(const PatchMesh& m, FaceId f) {
  const HalfedgeId h0 = m.face_halfedge(f);
  HalfedgeId h = h0;
  do {
    if (!m.is_boundary(PatchMesh::opposite(h))) return false;
    h = m.next(h);
  } while (h != h0);
  return true;
}

/// True when some patch holding the edge {a, b} has an isolated face (is_isolated_face)
/// on it. Splitting that edge would cut the isolated face in two: it cannot lose either
/// half without vanishing, so a split there only adds a sliver (and, for an inverted
/// triangle the builder cut off, one more flipped triangle).
inline bool edge_has_isolated_face(const PatchComplex& complex, PointId a, PointId b) {
  for (const HalfedgeRef& r : complex.edge_copies(a, b)) {
    const PatchMesh& m = complex.patch(r.patch);
    for (const HalfedgeId h : {r.halfedge, PatchMesh::opposite(r.halfedge)}) {
      const FaceId f = m.face(h);
      if (f != kInvalid && is_isolated_face(m, f)) return true;
    }
  }
  return false;
}

/// True when split_triangle(f) would cut an isolated face, f itself or one of another
/// patch across the split edge (edge_has_isolated_face). Pre-condition: f is live.
inline bool split_cuts_isolated_face(const PatchComplex& complex, FaceRef f) {
  const auto e = complex.triangle_split_edge(f);
  return edge_has_isolated_face(complex, e[0], e[1]);
}

}  // namespace whet

namespace whet {

/// Calls fn(PatchId, const PatchMesh&, EdgeId, PointId a, PointId b) for every live edge
/// of every patch (an edge shared by several patches is visited once per patch), a -> b
/// along the edge's first half-edge.
template <class Fn>
void for_each_patch_edge(const PatchComplex& complex, Fn&& fn) {
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
      fn(i, m, e, m.point(m.from_vertex(h)), m.point(m.to_vertex(h)));
    }
  }
}

}  // namespace whet
