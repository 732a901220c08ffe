#pragma once
// PatchComplex: a (possibly non-manifold) model as a union of two-manifold patches,
// M = U M_i (Eq. 7 of the paper). The complex owns one position per geometric point;
// each patch (PatchMesh) holds its own half-edge connectivity over those points. A point
// used by several patches is a *common vertex*: it has one position, so patches never
// drift apart, and it knows every (patch, local vertex) that uses it.
//
// Topological operators act on the whole complex: every patch that holds the edge or
// point changes with it, or none does (all-or-nothing). See docs/kernel.md.
#include <string>
#include <vector>

#include "kernel/mesh_soup.h"
#include "kernel/patch_mesh.h"
#include "kernel/types.h"

namespace whet {

/// What PatchComplex::from_soup() found and did while building.
struct BuildReport {
  std::size_t input_triangles = 0;
  std::size_t dropped_degenerate = 0;  ///< repeated index or zero area (exactly)
  std::size_t split_collinear = 0;     ///< zero-area triangles of 3 distinct collinear points
                                       ///< removed by splitting the triangles on their long
                                       ///< edge (a slit otherwise; kernel/collinear_split.h)
  std::size_t dropped_duplicate = 0;   ///< same three points as an earlier triangle
  std::size_t orientation_cuts = 0;    ///< edges cut because their two triangles disagree
                                       ///< in orientation (faces are never flipped)
  std::size_t nonmanifold_edges = 0;   ///< edges of the input union with 3+ triangles
  std::size_t nonmanifold_vertices = 0;  ///< points whose triangles form 2+ fans (bow-ties)
  std::size_t unused_points = 0;       ///< input points used by no kept triangle
};

/// How a point sits in the complex.
enum class PointKind {
  Unused,    ///< no patch uses it (deleted, or isolated in the input)
  Inner,     ///< used by one patch, inside it
  Boundary,  ///< used by one patch, on its boundary
  Common     ///< used by two or more patches
};

/// Old->new index maps returned by garbage_collection(); kInvalid marks removed items.
struct CompactionMaps {
  std::vector<PointId> point_map;
  std::vector<std::vector<VertexId>> vertex_map;  ///< per patch
  std::vector<std::vector<FaceId>> face_map;      ///< per patch
};

/// Applies an old->new map to per-element data so it stays aligned after
/// garbage_collection(): out[map[i]] = data[i] for every kept i; kept elements beyond the
/// end of `data` (made after the data was last sized) get `fill`. Pass an explicit fill
/// for Eigen types, whose default constructor leaves them uninitialised.
template <class T>
std::vector<T> compact_by_map(const std::vector<T>& data, const std::vector<std::int32_t>& map,
                              const T& fill) {
  std::int32_t n = 0;
  for (auto m : map) n = std::max(n, m + 1);
  std::vector<T> out(static_cast<std::size_t>(n), fill);
  for (std::size_t i = 0; i < map.size() && i < data.size(); ++i)
    if (map[i] != kInvalid) out[static_cast<std::size_t>(map[i])] = data[i];
  return out;
}
template <class T>
std::vector<T> compact_by_map(const std::vector<T>& data, const std::vector<std::int32_t>& map) {
  return compact_by_map(data, map, T{});
}

class PatchComplex {
 public:
  PatchComplex() = default;

  /// Builds a complex from an indexed soup. Without labels the soup is decomposed into
  /// two-manifold, consistently oriented patches (cut at edges with 3+ triangles, at
  /// bow-tie vertices and across orientation folds); with labels each label becomes one
  /// patch, itself split where it is not two-manifold (extra pieces are named
  /// "NAME#2", ...). Faces are never flipped (their orientation says which material is
  /// on which side). A zero-area triangle of three distinct collinear points whose short
  /// edges are both shared is removed by splitting the triangles on its long edge at its
  /// middle corner (split_collinear_triangles: no slit); other degenerate and duplicate
  /// triangles are dropped. All are counted in the report.
  /// Point ids equal the soup's position indices; points no kept triangle uses stay as
  /// PointKind::Unused until garbage_collection().
  /// Throws InvalidInput for out-of-range indices, non-finite positions or bad labels.
  static PatchComplex from_soup(const MeshSoup& soup, BuildReport* report = nullptr);

  /// The complex as a labelled soup over its live points (point ids compacted).
  MeshSoup to_soup() const;

  // ---- points ----
  std::int32_t points_size() const { return static_cast<std::int32_t>(positions_.size()); }
  /// Live points (used by at least one patch).
  std::int32_t num_points() const;
  const Vec3& position(PointId p) const { return positions_[p]; }
  void set_position(PointId p, const Vec3& x) { positions_[p] = x; }
  const std::vector<Vec3>& positions() const { return positions_; }
  /// Mutable positions, for filters that move many points at once. Moving a point moves
  /// it for every patch that uses it.
  std::vector<Vec3>& positions() { return positions_; }

  /// Every (patch, local vertex) using p.
  const std::vector<VertexRef>& users(PointId p) const { return users_[p]; }
  PointKind kind(PointId p) const;
  bool is_common(PointId p) const { return users_[p].size() > 1; }
  /// The patches around p, sorted.
  std::vector<PatchId> patches_around(PointId p) const;
  /// The local vertex of p in patch i, or kInvalid.
  VertexId vertex_in(PatchId i, PointId p) const;

  // ---- patches ----
  std::int32_t num_patches() const { return static_cast<std::int32_t>(patches_.size()); }
  const PatchMesh& patch(PatchId i) const { return patches_[i]; }
  /// Mutable access for names and materials. Changing connectivity through this
  /// reference bypasses the complex's links: use the complex's operators instead.
  PatchMesh& patch(PatchId i) { return patches_[i]; }
  std::int32_t num_faces() const;
  /// The three points of a face.
  Tri face_points(FaceRef f) const { return patches_[f.patch].face_points(f.face); }

  /// Every copy of the geometric edge {a, b}: one half-edge per patch holding the edge
  /// (the one from a to b when it exists, else its opposite is a->b's twin).
  std::vector<HalfedgeRef> edge_copies(PointId a, PointId b) const;
  /// The points adjacent to p in any patch (the one-ring across patches), sorted.
  std::vector<PointId> point_neighbours(PointId p) const;

  // ---- operators (all-or-nothing across patches) ----
  /// True when collapsing point `from` into point `to` keeps every patch two-manifold
  /// and its topology unchanged: the edge {from,to} exists in every patch holding
  /// `from`, the patches around `from` are a subset of those around `to` (a common
  /// vertex only slides along its junction), pmp's link condition holds in each, and no
  /// surviving face ends up with the three points of a face of another patch (two
  /// patches would share a triangle: a material region of zero volume).
  /// Nor may two patches newly share an edge: the patches holding each edge {to, x} after
  /// the collapse must be those that held {from, x} or {to, x} before (shares_new_edge()).
  bool is_collapse_ok(PointId from, PointId to) const;
  /// True when collapsing `from` into `to` would make an edge {to, x} held by a set of
  /// patches (two or more) that held neither {from, x} nor {to, x}: patches would then
  /// touch along an edge interior to one of them. Part of is_collapse_ok().
  bool shares_new_edge(PointId from, PointId to) const;
  /// Collapses `from` into `to` in every patch and moves `to` to `position`.
  /// Throws TopologyError when !is_collapse_ok(from, to); nothing changes then.
  void collapse(PointId from, PointId to, const Vec3& position);

  /// True when {a, b} is an edge of some patch.
  bool is_split_ok(PointId a, PointId b) const;
  /// Splits the edge {a, b} at `position` in every patch that holds it; returns the new
  /// point. Throws TopologyError when !is_split_ok(a, b).
  PointId split_edge(PointId a, PointId b, const Vec3& position);

  /// MeshSlicing's triangle split (Sec. 4.2): a cap f is split across its longest edge
  /// at the foot of its apex (the apex's orthogonal projection onto that edge).
  /// False when f has no interior foot point (its longest edge has zero length).
  bool is_triangle_split_ok(FaceRef f) const;
  PointId split_triangle(FaceRef f);
  /// The edge that split_triangle(f) splits (f's longest edge), as its two points.
  /// Pre-condition: f is a live face.
  std::array<PointId, 2> triangle_split_edge(FaceRef f) const;

  /// Removes deleted points, vertices, edges and faces; returns the maps that keep the
  /// caller's per-element data aligned (see compact_by_map()).
  CompactionMaps garbage_collection();
  bool has_garbage() const;

  /// Checks every invariant: indices in range, finite positions, each patch two-manifold
  /// and consistently oriented, point->user links symmetric and complete, each patch
  /// using a point at most once. Throws TopologyError naming what broke.
  void validate() const;

 private:
  friend class ComplexBuilder;
  void add_user(PointId p, VertexRef r);
  void remove_user(PointId p, VertexRef r);

  std::vector<Vec3> positions_;
  std::vector<std::vector<VertexRef>> users_;
  std::vector<PatchMesh> patches_;
};

}  // namespace whet
