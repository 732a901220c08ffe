#pragma once
// PatchMesh: the two-manifold connectivity of one patch (Eq. 7: M_i = (K, V)), as a
// half-edge structure over local vertices. Every local vertex maps to one PointId of the
// owning PatchComplex; the map is injective (a patch uses a point at most once).
// Positions live in the complex, never here.
//
// Handles are plain indices. The two half-edges of edge e are 2e and 2e+1, so
// opposite(h) == h ^ 1. Deleted elements stay in the arrays (flagged) until
// PatchComplex::garbage_collection() compacts them.
#include <string>
#include <vector>

#include "kernel/types.h"

namespace whet {

class PatchMesh {
 public:
  std::string name;
  std::string front_material = "outside";
  std::string back_material = "solid";

  // ---- sizes (including deleted elements) ----
  std::int32_t vertices_size() const { return static_cast<std::int32_t>(vertex_point_.size()); }
  std::int32_t halfedges_size() const { return static_cast<std::int32_t>(he_to_.size()); }
  std::int32_t edges_size() const { return halfedges_size() / 2; }
  std::int32_t faces_size() const { return static_cast<std::int32_t>(face_halfedge_.size()); }
  /// Counts of live (not deleted) elements.
  std::int32_t num_vertices() const { return vertices_size() - deleted_vertices_; }
  std::int32_t num_edges() const { return edges_size() - deleted_edges_; }
  std::int32_t num_faces() const { return faces_size() - deleted_faces_; }
  bool has_garbage() const { return deleted_vertices_ + deleted_edges_ + deleted_faces_ > 0; }

  bool is_deleted_vertex(VertexId v) const { return vertex_deleted_[v] != 0; }
  bool is_deleted_edge(EdgeId e) const { return edge_deleted_[e] != 0; }
  bool is_deleted_face(FaceId f) const { return face_deleted_[f] != 0; }

  // ---- navigation ----
  PointId point(VertexId v) const { return vertex_point_[v]; }
  /// An outgoing half-edge of v; a boundary one when v is on the boundary; kInvalid for
  /// an isolated vertex.
  HalfedgeId halfedge(VertexId v) const { return vertex_halfedge_[v]; }
  HalfedgeId face_halfedge(FaceId f) const { return face_halfedge_[f]; }
  VertexId to_vertex(HalfedgeId h) const { return he_to_[h]; }
  VertexId from_vertex(HalfedgeId h) const { return he_to_[opposite(h)]; }
  static HalfedgeId opposite(HalfedgeId h) { return h ^ 1; }
  static EdgeId edge(HalfedgeId h) { return h >> 1; }
  static HalfedgeId edge_halfedge(EdgeId e, int i) { return 2 * e + i; }
  HalfedgeId next(HalfedgeId h) const { return he_next_[h]; }
  HalfedgeId prev(HalfedgeId h) const { return he_prev_[h]; }
  /// The face of h, kInvalid for a boundary half-edge.
  FaceId face(HalfedgeId h) const { return he_face_[h]; }
  bool is_boundary(HalfedgeId h) const { return he_face_[h] == kInvalid; }
  bool is_boundary_edge(EdgeId e) const {
    return is_boundary(2 * e) || is_boundary(2 * e + 1);
  }
  bool is_boundary_vertex(VertexId v) const {
    const HalfedgeId h = vertex_halfedge_[v];
    return h == kInvalid || is_boundary(h);
  }
  bool is_isolated(VertexId v) const { return vertex_halfedge_[v] == kInvalid; }
  /// Rotates an outgoing half-edge of a vertex to the next outgoing one (clockwise).
  HalfedgeId cw_rotated(HalfedgeId h) const { return next(opposite(h)); }
  /// Rotates an outgoing half-edge counter-clockwise (the inverse of cw_rotated).
  HalfedgeId ccw_rotated(HalfedgeId h) const { return opposite(prev(h)); }

  /// The three local vertices of a triangle, in counter-clockwise order.
  std::array<VertexId, 3> face_vertices(FaceId f) const;
  /// The three points of a triangle, in counter-clockwise order.
  Tri face_points(FaceId f) const;
  /// The outgoing half-edges of v, in rotation order starting at halfedge(v).
  std::vector<HalfedgeId> outgoing(VertexId v) const;
  /// Calls fn(h) for every outgoing half-edge of v without allocating.
  template <class Fn>
  void for_each_outgoing(VertexId v, Fn&& fn) const {
    const HalfedgeId start = vertex_halfedge_[v];
    if (start == kInvalid) return;
    HalfedgeId h = start;
    do {
      fn(h);
      h = cw_rotated(h);
    } while (h != start);
  }
  /// The half-edge from a to b, or kInvalid.
  HalfedgeId find_halfedge(VertexId a, VertexId b) const;
  /// Number of live edges around v.
  int valence(VertexId v) const;

  // ---- topology ----
  /// Boundary loops as sequences of boundary half-edges (each loop in next order).
  std::vector<std::vector<HalfedgeId>> boundary_loops() const;
  /// Number of connected components (by edge adjacency; isolated vertices count).
  int num_components() const;
  /// V - E + F over live elements.
  int euler_characteristic() const;
  /// Genus of a connected patch from chi = 2c - 2g - b; -1 when it is not integral.
  int genus() const;

  // ---- construction (used by PatchComplex) ----
  /// Adds a vertex that maps to point p; returns its handle.
  VertexId add_vertex(PointId p);
  /// Builds the whole connectivity from triangles over local vertices 0..n-1, given
  /// as CCW triples, in which every pair of triangles sharing an edge is joined when
  /// they are consistently oriented and the vertex fans are single (pre-condition:
  /// the caller has decomposed the soup; see decompose.cpp). Throws TopologyError if not.
  void build(const std::vector<std::array<VertexId, 3>>& faces);
  void set_point(VertexId v, PointId p) { vertex_point_[v] = p; }

  // ---- local operators (PatchComplex coordinates them across patches) ----
  /// pmp's link condition for collapsing h (from_vertex(h) is removed, to_vertex stays).
  bool is_collapse_ok(HalfedgeId h) const;
  /// Collapses h: from_vertex(h) is deleted, its half-edges re-attached to to_vertex(h),
  /// degenerate faces removed. Pre-condition: is_collapse_ok(h).
  void collapse(HalfedgeId h);
  /// Splits edge e at the new vertex v (already added), triangulating both sides.
  /// Afterwards edge_halfedge(e,0) starts at v; returns the new half-edge from v to the
  /// old from_vertex(edge_halfedge(e,0)).
  HalfedgeId split_edge(EdgeId e, VertexId v);

  /// Removes deleted elements. Fills old->new maps (kInvalid for removed elements).
  void garbage_collection(std::vector<VertexId>& vertex_map, std::vector<FaceId>& face_map);

  /// Checks this patch's invariants (links consistent, every vertex a single fan,
  /// faces are triangles, handles in range); throws TopologyError naming the element.
  void validate(std::size_t num_points) const;

 private:
  HalfedgeId new_edge(VertexId from, VertexId to);
  FaceId new_face(HalfedgeId h);
  void set_next(HalfedgeId h, HalfedgeId n) {
    he_next_[h] = n;
    he_prev_[n] = h;
  }
  void adjust_outgoing_halfedge(VertexId v);
  void remove_edge_helper(HalfedgeId h);
  void remove_loop_helper(HalfedgeId h);
  void delete_vertex(VertexId v);
  void delete_edge(EdgeId e);
  void delete_face(FaceId f);

  std::vector<PointId> vertex_point_;
  std::vector<HalfedgeId> vertex_halfedge_;
  std::vector<VertexId> he_to_;
  std::vector<HalfedgeId> he_next_;
  std::vector<HalfedgeId> he_prev_;
  std::vector<FaceId> he_face_;
  std::vector<HalfedgeId> face_halfedge_;
  std::vector<char> vertex_deleted_;
  std::vector<char> edge_deleted_;
  std::vector<char> face_deleted_;
  std::int32_t deleted_vertices_ = 0;
  std::int32_t deleted_edges_ = 0;
  std::int32_t deleted_faces_ = 0;
};

}  // namespace whet
