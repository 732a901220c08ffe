#pragma once
// Welding: coincident points of a soup become one point, so that triangles from
// different files (or STL's unshared corners) link into common vertices.
#include <vector>

#include "kernel/mesh_soup.h"

namespace whet {

struct WeldOptions {
  /// Points closer than tolerance_rel * (bounding-box diagonal) merge. 0 (the default)
  /// merges only bit-identical coordinates (with -0 == +0).
  double tolerance_rel = 0.0;
};

struct WeldReport {
  std::size_t input_points = 0;
  std::size_t output_points = 0;
  std::size_t merged_points = 0;       ///< input_points - output_points
  double tolerance_abs = 0.0;          ///< the absolute tolerance used (model units)
  std::vector<PointId> point_map;      ///< input point -> output point
};

/// Welds `soup` in place. Deterministic: points are visited in index order and each joins
/// the first earlier *representative* within the tolerance (looked up in a hash grid of
/// cell size = tolerance, 27 neighbour cells), else becomes a representative; a merged
/// point takes its representative's position (no averaging). Unused points are kept.
/// Triangles and labels are kept as they are (triangles whose corners merged become
/// degenerate; PatchComplex::from_soup drops and counts them).
/// Throws InvalidInput when tolerance_rel is negative or not finite, or a position is
/// not finite.
WeldReport weld(MeshSoup& soup, const WeldOptions& options = {});

}  // namespace whet
