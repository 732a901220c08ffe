#pragma once
// Sharp-region profile (ours, docs/recover-notes.md "Per-region decisions for freeform's obtuse
// creases"): the connected sharp regions and figures per region, for decisions made over a
// whole region instead of point by point: its median turn (the region hold of geometry
// recovering uses it) and its turn concentration, which tells a crease cut by a narrow
// chamfer (the normals turn in one or two steps) from a blend spread over several rings
// (measured: it separates the harness's marching cubes from its rounded sampling at 64^3,
// but not every sampler and resolution, so nothing decides on it by default).
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// The figures of one sharp region (a connected component of the marked points).
struct SharpRegionStats {
  std::size_t points = 0;      ///< marked points in the region
  double turn_deg = 0.0;       ///< median over its points of the largest angle between two
                               ///< face normals within `radius` of the point (degrees)
  double step_deg = 0.0;       ///< turn-weighted mean dihedral angle of the edges of the
                               ///< region's faces: sum l d^2 / sum l d (degrees)
  double concentration = 0.0;  ///< step_deg / turn_deg (0 when turn_deg is 0)
};

/// The regions and each marked point's region.
struct SharpRegionProfile {
  std::vector<std::int32_t> region_of;  ///< per PointId: region index, -1 for unmarked points
  std::vector<SharpRegionStats> regions;
  std::vector<double> point_turn_deg;  ///< per PointId: the point's turn (as turn_deg), 0 for unmarked points
};

/// Splits the marked points (`mark[p] != 0`, sized points_size()) into connected regions
/// (edges between marked points, across patches) and measures each at the current
/// positions. `radius` (model units, > 0) is the support of turn_deg (the filter's
/// 2 sigma_c). The faces of a region are the faces with a marked corner; the edges are
/// the interior edges of a patch between two such faces.
SharpRegionProfile sharp_region_profile(const PatchComplex& complex, std::span<const char> mark, double radius);

}  // namespace whet
