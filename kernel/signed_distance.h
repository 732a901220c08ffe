#pragma once
// Mesh -> signed distance field on a regular grid (feature-insensitive sampling, the
// input side of the paper's experiments, Sec. 5 and Fig. 15). Method: docs/sampling.md.
#include <cstddef>

#include "kernel/grid.h"
#include "kernel/mesh_soup.h"

namespace whet {

struct SignedDistanceOptions {
  /// Nodes within band_cells * spacing of the mesh get the exact Euclidean distance to
  /// the nearest triangle; farther nodes get the distance to the nearest triangle found
  /// by propagating closest-triangle indices from the band (an upper bound, exact in
  /// practice away from medial axes). Must be >= 1.
  double band_cells = 3.0;
  /// Nodes within sign_band_cells * spacing take their sign from the generalised
  /// winding number w (inside when w > 0.5, Barill et al. 2018 fast evaluation); every
  /// other node takes the sign of the nearest such node reached without crossing the
  /// band (breadth-first propagation). Must be in [1, band_cells].
  double sign_band_cells = 2.0;
  /// Fast winding number accuracy: a BVH node of radius r is replaced by its dipole
  /// when the query is farther than beta * r from its centre. Must be > 1.
  double winding_beta = 2.0;
  /// Worker threads (0 = std::thread::hardware_concurrency()). The result does not
  /// depend on the number of threads.
  int threads = 0;
};

struct SignedDistanceReport {
  double seconds = 0.0;           ///< wall-clock time of the whole call
  double band_seconds = 0.0;      ///< of which: exact distances in the band
  double winding_seconds = 0.0;   ///< of which: winding numbers (tree build and queries)
  double propagate_seconds = 0.0; ///< of which: sign and distance propagation
  std::size_t exact_nodes = 0;    ///< nodes with an exact distance (the band)
  std::size_t winding_nodes = 0;  ///< nodes whose sign came from the winding number
  std::size_t inside_nodes = 0;   ///< nodes with a negative value
  std::size_t triangles = 0;      ///< non-degenerate triangles used
};

/// Signed distance of the nodes of `spec` to the surface of `mesh` (every triangle,
/// labels ignored): negative inside, where the generalised winding number of the soup
/// exceeds 1/2, so small cracks, gaps, duplicated or self-intersecting triangles and
/// inconsistent patches of a closed model still give the right sign. Triangles must be
/// oriented outwards (CCW seen from outside); degenerate triangles are skipped.
/// Deterministic for any thread count. Throws InvalidInput for an empty mesh, an index
/// out of range, a non-finite position or an invalid grid/options.
ScalarGrid signed_distance_grid(const MeshSoup& mesh, const GridSpec& spec,
                                const SignedDistanceOptions& options = {},
                                SignedDistanceReport* report = nullptr);

/// Generalised winding number of the soup at point q (exact sum of solid angles / 4 pi,
/// O(#triangles)); 1 inside a closed outward-oriented surface, 0 outside. For tests and
/// small meshes.
double winding_number_exact(const MeshSoup& mesh, const Vec3& q);

}  // namespace whet
