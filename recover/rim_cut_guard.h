#pragma once
// ca17 (session 17): the far-keel rim planes at cut corners (class A). Where a shallow
// face cuts a recovered 90-degree edge short, the far planes' line (the two box faces
// 3-6 ||e|| away, recover/rim_far_planes.h) runs on past the cut face: the rim points
// there, which the sharpening already left 0.6 ||e|| out of the cut face, move another
// 0.2 ||e|| out (docs/recover-notes.md "Cut corners whose hausdorff is above the input's
// (session 17, ca17)"). This guard takes each such move back to the height it started
// from over the flat face it stands out of. Ours (issue 7), not in the paper (the paper's
// Eq. 4 places the points; this only limits a later move of ours).
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/vertex_sharpen.h"

namespace whet {

struct RimCutGuardOptions {
  double mean_edge = 0.0;      ///< ||e|| (model units), > 0
  double radius_rel = 4.0;     ///< faces within this many ||e|| of a moved point's old position
  int mates = 5;               ///< a flat face: this many faces of the neighbourhood (itself
                               ///< included) within mate_deg of its normal
  double mate_deg = 2.0;       ///< degrees, in (0, 90)
  double stand_out_rel = 0.5;  ///< only planes x0 already lies this far outside of (x ||e||), >= tol_rel
  double tol_rel = 0.05;       ///< slack outside a flat face's plane (x ||e||), >= 0
  double min_area = 0.0;       ///< smallest area a moved triangle may keep (model units^2)
};

struct RimCutGuardReport {
  std::size_t moved = 0;    ///< points the far-keel rim planes moved
  std::size_t clamped = 0;  ///< of those, taken back towards their old position
  std::size_t kept = 0;     ///< clamps refused (a triangle around would turn over)
};

/// After move_rims_to_far_planes: `before` holds every point's position before it
/// (aligned with the complex). For each point that moved from x0 to x1, the flat faces
/// (RimCutGuardOptions::mates) within radius_rel ||e|| of x0 whose corners did not move are
/// the local surface; when x0 already stands out of a flat face's plane by more than
/// stand_out_rel ||e|| (a corner the sharpening ran on past a cut face; a convex region,
/// e.g. a rounded rim, lies below its faces' planes) and x1 lies more than tol_rel ||e||
/// further out than x0, the point goes back along x1 - x0 to the largest step that keeps
/// it within tol_rel ||e|| of x0's height over every such plane (never behind x0). A step
/// back is refused when a triangle around the point would turn by 90 degrees or more from
/// its normal before the guard, or fall below min_area. GT-free; only points that moved are touched.
/// Throws InvalidInput for bad options or a size mismatch.
RimCutGuardReport guard_rim_cut_corners(PatchComplex& complex, const std::vector<Vec3>& before,
                                        const RimCutGuardOptions& options);

}  // namespace whet
