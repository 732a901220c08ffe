#pragma once
// Marching cubes on a ScalarGrid: the feature-insensitive extractor whose chamfered
// edges the paper recovers. Ambiguity rule and proofs of the invariants: docs/sampling.md.
#include <cstddef>

#include "kernel/grid.h"
#include "kernel/mesh_soup.h"

namespace whet {

struct MarchingCubesOptions {
  /// Share one vertex per crossed grid edge (welded by grid edge id, no tolerance).
  /// false: three vertices per triangle (a raw soup, for testing welders).
  bool weld = true;
  /// Treat the outside of the grid as outside, so a field that is inside at the grid's
  /// border still gives a closed surface (it closes 1e-3 cells beyond the border).
  /// false: the surface is open where it meets the border.
  bool close_at_border = true;
  /// Crossing points are kept at least this fraction of a cell away from grid nodes,
  /// so vertices of different grid edges never coincide (values equal to the iso-value
  /// count as outside). In (0, 0.5).
  double min_edge_fraction = 1e-3;
  /// Name and materials of the single patch of the output (front = outside).
  PatchInfo patch{"isosurface", "outside", "solid"};
};

struct MarchingCubesReport {
  std::size_t crossed_edges = 0;  ///< grid edges with a sign change (= vertices when welded)
  std::size_t ambiguous_faces = 0;  ///< cube faces resolved by the asymptotic decider (an inner face counts once per cube)
  std::size_t centroid_fans = 0;    ///< loops with no admissible chord set, fanned around an added centroid vertex
  std::size_t triangles = 0;
};

/// Iso-surface {f = iso} of `field`, inside where f < iso, triangles CCW seen from the
/// outside (f >= iso). Each cube's surface polygons are traced from per-face segments,
/// ambiguous faces are resolved by the asymptotic decider (Nielson & Hamann 1991), which
/// depends on the face's four values only, so neighbouring cubes agree. The result is
/// watertight (with close_at_border), consistently oriented and two-manifold: every edge
/// has exactly two triangles and every vertex a single disk of triangles. Output is one
/// labelled patch (options.patch). Throws InvalidInput for a bad grid, a value count
/// mismatch, a non-finite value or iso, or bad options.
MeshSoup marching_cubes(const ScalarGrid& field, double iso, const MarchingCubesOptions& options = {},
                        MarchingCubesReport* report = nullptr);

}  // namespace whet
