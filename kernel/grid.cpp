#include "kernel/grid.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "kernel/errors.h"

namespace whet {

namespace {
constexpr double kMaxNodes = 2147483647.0;  // 2^31 - 1: node indices fit an int32
// Smallest spacing relative to the largest coordinate magnitude of the grid (about 4500
// units in the last place of a double).
constexpr double kMinSpacingToCoordinate = 1e-12;
}  // namespace

std::array<int, 3> GridSpec::cells() const {
  return {std::max(dims[0] - 1, 0), std::max(dims[1] - 1, 0), std::max(dims[2] - 1, 0)};
}

Vec3 GridSpec::max_corner() const { return node(dims[0] - 1, dims[1] - 1, dims[2] - 1); }

GridSpec grid_for_bounds(const Vec3& lo, const Vec3& hi, int cells_longest, int margin_cells) {
  if (cells_longest < 1)
    throw InvalidInput("grid_for_bounds: cells_longest must be >= 1 (got " +
                       std::to_string(cells_longest) + ")");
  if (margin_cells < 0)
    throw InvalidInput("grid_for_bounds: margin_cells must be >= 0 (got " +
                       std::to_string(margin_cells) + ")");
  if (!lo.allFinite() || !hi.allFinite())
    throw InvalidInput("grid_for_bounds: the box corners are not finite");
  if (!(lo.array() <= hi.array()).all())
    throw InvalidInput("grid_for_bounds: the box is empty (lo > hi on some axis)");
  const Vec3 size = hi - lo;
  const double longest = size.maxCoeff();
  if (!(longest > 0.0)) throw InvalidInput("grid_for_bounds: the box has zero size");
  GridSpec spec;
  spec.spacing = longest / cells_longest;
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    // Cells needed to cover the box on this axis (at least one), plus the margins.
    const double need = std::ceil(size[a] / spec.spacing - 1e-9);
    const int cells = std::max(1, int(need)) + 2 * margin_cells;
    spec.dims[a] = cells + 1;
    total *= double(spec.dims[a]);
    // Centre the box in the grid.
    const double extent = cells * spec.spacing;
    spec.origin[a] = lo[a] - 0.5 * (extent - size[a]);
  }
  if (total > kMaxNodes)
    throw InvalidInput("grid_for_bounds: " + std::to_string(cells_longest) +
                       " cells along the longest side give more than 2^31 nodes");
  return spec;
}

void check_grid_spec(const GridSpec& spec, const char* what) {
  const std::string w = what;
  if (!(spec.spacing > 0.0) || !std::isfinite(spec.spacing))
    throw InvalidInput(w + ": spacing must be positive and finite");
  if (!spec.origin.allFinite()) throw InvalidInput(w + ": origin is not finite");
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (spec.dims[a] < 2)
      throw InvalidInput(w + ": dims[" + std::to_string(a) + "] = " + std::to_string(spec.dims[a]) +
                         ", need at least 2 nodes per axis");
    total *= double(spec.dims[a]);
  }
  if (total > kMaxNodes) throw InvalidInput(w + ": more than 2^31 nodes");
  // The nodes must be distinct (and far enough apart for interpolation) in double
  // precision: a spacing of 0.5 at coordinates of 1e37 puts every node on one value, and
  // marching cubes then makes folded, non-manifold output (found by fuzz_volume).
  for (int a = 0; a < 3; ++a) {
    const double far = std::max(std::abs(spec.origin[a]),
                                std::abs(spec.origin[a] + spec.spacing * double(spec.dims[a] - 1)));
    if (!(spec.spacing >= kMinSpacingToCoordinate * far)) {
      std::ostringstream os;
      os << w << ": spacing " << spec.spacing << " is too small for coordinates of magnitude " << far
         << " on axis " << a << " (the grid nodes would not be distinct in double precision)";
      throw InvalidInput(os.str());
    }
  }
}

void check_scalar_grid(const ScalarGrid& grid, const char* what) {
  check_grid_spec(grid.spec, what);
  const std::string w = what;
  if (grid.values.size() != grid.spec.num_nodes())
    throw InvalidInput(w + ": " + std::to_string(grid.values.size()) + " values for " +
                       std::to_string(grid.spec.num_nodes()) + " nodes");
  for (std::size_t n = 0; n < grid.values.size(); ++n) {
    if (!std::isfinite(grid.values[n])) {
      const std::size_t nx = std::size_t(grid.spec.dims[0]), ny = std::size_t(grid.spec.dims[1]);
      std::ostringstream os;
      os << w << ": value at node (" << n % nx << ", " << (n / nx) % ny << ", " << n / (nx * ny)
         << ") is " << grid.values[n];
      throw InvalidInput(os.str());
    }
  }
}

}  // namespace whet
