#pragma once
// A regular sampling grid (nodes on a cubic lattice) and a scalar field on it. Used by
// the mesh -> signed distance sampler, marching cubes, rounded sampling, multi-material
// extraction and the volume file readers. Lengths are in model units.
#include <array>
#include <cstddef>
#include <vector>

#include "kernel/types.h"

namespace whet {

/// A cubic lattice of NODES: node (i, j, k) sits at origin + spacing * (i, j, k),
/// 0 <= i < dims[0], ... Node storage order is x fastest, then y, then z.
struct GridSpec {
  Vec3 origin = Vec3::Zero();
  double spacing = 1.0;               ///< edge length of a cell (> 0)
  std::array<int, 3> dims{0, 0, 0};   ///< number of NODES per axis

  /// Position of node (i, j, k); no range check.
  Vec3 node(int i, int j, int k) const {
    return origin + spacing * Vec3(double(i), double(j), double(k));
  }
  /// Linear index of node (i, j, k) (x fastest); no range check.
  std::size_t index(int i, int j, int k) const {
    return std::size_t(i) + std::size_t(dims[0]) * (std::size_t(j) + std::size_t(dims[1]) * std::size_t(k));
  }
  /// dims[0] * dims[1] * dims[2].
  std::size_t num_nodes() const {
    return std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]);
  }
  /// Number of cells per axis (dims - 1, never negative).
  std::array<int, 3> cells() const;
  /// Largest corner of the grid (the position of the last node).
  Vec3 max_corner() const;
  /// True when (i, j, k) is a node of the grid.
  bool contains(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < dims[0] && j < dims[1] && k < dims[2];
  }
  friend bool operator==(const GridSpec&, const GridSpec&) = default;
};

/// Grid covering the box [lo, hi] with `cells_longest` cells along the box's longest side
/// (spacing = longest side / cells_longest; the paper samples at 64, 128, 192, 256) plus
/// `margin_cells` cells on every side; the box is centred in the grid. Throws
/// InvalidInput when cells_longest < 1, margin_cells < 0, the box is empty or not finite,
/// or the grid would exceed 2^31 nodes.
GridSpec grid_for_bounds(const Vec3& lo, const Vec3& hi, int cells_longest, int margin_cells = 2);

/// Checks a GridSpec (spacing > 0 and finite, origin finite, every dim >= 2, node count
/// below 2^31); throws InvalidInput naming `what` and the bad field.
void check_grid_spec(const GridSpec& spec, const char* what = "grid");

/// A scalar field sampled at the nodes of `spec`; values.size() == spec.num_nodes().
/// For signed distances and implicit solids the convention is negative inside.
struct ScalarGrid {
  GridSpec spec;
  std::vector<double> values;

  double at(int i, int j, int k) const { return values[spec.index(i, j, k)]; }
  double& at(int i, int j, int k) { return values[spec.index(i, j, k)]; }
};

/// Checks that values.size() matches the spec and every value is finite; throws
/// InvalidInput naming `what`, the first bad node (i, j, k) and its value.
void check_scalar_grid(const ScalarGrid& grid, const char* what = "scalar grid");

}  // namespace whet
