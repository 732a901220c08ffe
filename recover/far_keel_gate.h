#pragma once
// The far-keel gate of the region hold's outcome check (ours, session 12, kgt12;
// docs/recover-notes.md "The far-keel gate: the outcome-checked hold by default"). The region
// hold exists for geometry recovering's runaway at creases turning well below 90 degrees;
// at a right angle the filter is right. Rounded sampling's 90-degree blends read 56-83
// degrees within sigma_c and pass the outcome check's length test, so the check alone
// cannot be the default. Their far keel tells them: 3-6 ||e|| beside the blend, past the
// band the sampler bends, lie the two flat faces, meeting at about 90 degrees. Crease-
// sampled freeform's curved side bends its far keel (no flat plane there), and a truly
// obtuse flat crease shows its own turn (random polyhedra: 51-65 degrees).
//
// Per point p of a region: the keel units (faces with no sharp corner, at the input) of
// p's patches whose centre lies within 2 sigma_c of p give the two sides (2-means of their
// area-weighted normals, seeded with the two most different); the keel units 3-6 ||e||
// from p within cone_deg of a side's normal are that side's far units, split at 4.5 ||e||
// into a near and a far half. p shows a right angle when both sides have at least
// min_area_rel ||e||^2 in both halves, each side's halves' mean normals are within flat_deg
// (the far keel is flat), and the two sides' mean normals turn by at least right_deg.
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// Options of far_keel_right_share(). Lengths relative to mean_edge (||e||).
struct FarKeelGateOptions {
  double mean_edge = 0.0;     ///< ||e|| (model units, > 0)
  double near_radius = 0.0;   ///< support of the near keel that names the sides (model units, > 0; 2 sigma_c)
  double far_min_rel = 3.0;   ///< far keel from this distance (x ||e||)
  double far_max_rel = 6.0;   ///< up to this distance (x ||e||), > far_min_rel
  double cone_deg = 60.0;     ///< a far unit belongs to the side whose normal is within this
  double flat_deg = 5.0;      ///< a side is flat when its near and far halves' mean normals are within this
  double right_deg = 75.0;    ///< a point shows a right angle when its flat far sides turn by at least this
  double min_area_rel = 0.5;  ///< least keel area per half-side (x ||e||^2)
};

/// Per region: its points and the share of them whose far keel shows a right angle.
struct FarKeelRegion {
  std::size_t points = 0;
  std::size_t right_points = 0;  ///< points whose flat far sides turn by at least right_deg
  double share() const { return points > 0 ? static_cast<double>(right_points) / static_cast<double>(points) : 0.0; }
};

/// Measures every region of `region_of` (per PointId, -1 = none; 0..num_regions-1) at the
/// current positions. `sharp_point` (per PointId) marks the points whose faces are not
/// keel. The complex is not changed. Throws InvalidInput for sizes that do not match or
/// bad options.
std::vector<FarKeelRegion> far_keel_right_share(const PatchComplex& complex, std::span<const char> sharp_point,
                                                std::span<const std::int32_t> region_of, std::size_t num_regions,
                                                const FarKeelGateOptions& options);

}  // namespace whet
