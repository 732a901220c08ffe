#pragma once
// Sharp / feature edges of an indexed triangle soup by the turn of an edge (the largest
// angle between the normals of two of its faces), as docs/quality.md and
// ../shared/metrics.md define them:
//   - an edge with exactly one (non-degenerate) face is a boundary edge: never sharp;
//   - an edge with 3+ faces is non-manifold: sharp, turn 180 degrees;
//   - an edge with 2 faces is sharp when its turn exceeds the threshold angle.
// Edges are undirected index pairs, so weld the soup first (quality_metrics.h
// weld_exact). Faces with zero area (exactly zero cross product) have no normal and are
// ignored entirely (they neither add a face to an edge nor a normal).
#include <cmath>
#include <vector>

#include "kernel/mesh_soup.h"
#include "kernel/types.h"

namespace whet {

/// acos(0.75) in degrees (41.4096...): the paper's sharpness threshold (cos theta = 0.75).
inline double default_sharp_angle_deg() { return std::acos(0.75) * 180.0 / 3.14159265358979323846; }

struct FeatureEdgeOptions {
  /// An edge with two faces is sharp when its turn is strictly greater than this.
  double angle_deg = default_sharp_angle_deg();
  /// Report non-manifold edges (3+ faces) as sharp (metrics.md: yes).
  bool include_nonmanifold = true;
};

/// One sharp edge.
struct FeatureEdge {
  PointId a = kInvalid, b = kInvalid;  ///< a < b
  double turn_deg = 0.0;               ///< 180 for non-manifold edges
  int faces = 0;                       ///< incident non-degenerate faces
  bool nonmanifold() const { return faces >= 3; }
};

/// Every edge of the soup with its incident faces (non-degenerate faces only).
struct EdgeIncidence {
  PointId a = kInvalid, b = kInvalid;  ///< a < b
  std::vector<FaceId> faces;
};

/// All undirected edges of the soup's non-degenerate triangles, sorted by (a, b), each
/// with its faces in increasing order. Throws InvalidInput for an out-of-range index.
std::vector<EdgeIncidence> edge_incidence(const MeshSoup& soup);

/// Turn of an edge in degrees: largest angle between the unit normals of two of `faces`
/// (180 for 3+ faces, 0 for fewer than 2).
double edge_turn_deg(const MeshSoup& soup, const std::vector<FaceId>& faces);

/// The sharp edges of a soup, sorted by (a, b). Throws InvalidInput for an out-of-range
/// index or a threshold outside [0, 180].
std::vector<FeatureEdge> feature_edges(const MeshSoup& soup, const FeatureEdgeOptions& options = {});

/// Chains edges into polylines: a chain ends at a point where the number of edges is not
/// two (an end, a corner where 3+ sharp edges meet); closed loops start and end at the
/// same point. Each polyline is a list of point ids; every edge appears in exactly one
/// polyline. Deterministic (chains start at the smallest point id available).
std::vector<std::vector<PointId>> chain_polylines(const std::vector<FeatureEdge>& edges);

/// Sum of the lengths of the edges (model units).
double total_length(const MeshSoup& soup, const std::vector<FeatureEdge>& edges);

}  // namespace whet
