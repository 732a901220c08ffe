#pragma once
// Far-keel planes at recovered rims (ours, session 10, issue 7, task rnd10): after the
// final VertexSharpen, a point of a recovered sharp edge goes to the line where the
// planes of the keel far beside the edge meet, and optionally the sharp points of the
// band beside the edge onto their side's far plane.
//
// Why: on input whose sampler rounds every edge, the band 2-4 ||e|| beside an edge is
// bent inwards (0.04-0.11 ||e|| at 2-4 ||e||, 0.3 at 0-2), so the Hermite units of Sec.
// 4.1-4.2 (and the held keel next to the sharp region) meet inside the true corner and
// the rims are rebuilt 0.26-0.36 ||e|| inside along the bisector (docs/recover.md,
// "Rounded rims sit inside the true ones"). The keel 3-6 ||e|| from the edge is beyond
// the bent band; planes fitted there meet on the true edge.
//
// Per point p of a recovered edge (an inner point with exactly two neighbours along
// recovered sharp edges, so not at a corner or a junction): t the edge's direction, the
// two sides' current normals n_a, n_b from the two faces of one of its edges, u_s the
// direction in side s away from the edge. The keel units (faces with no sharp corner, of
// p's patch) whose centre lies in the strip |(c - p).t| <= strip_rel ||e||, (c - p).u_s in
// [near_rel, far_rel] ||e||, within `cone_deg` of n_s and within far_rel ||e|| of side s's
// plane through p, give side s's plane (area-weighted mean normal and offset). It is
// used only when the side is flat across the strip (the mean normals of its near and
// far halves within `flat_deg`: a curved profile such as a fillet or a bulge is not
// extrapolated), the two planes turn by more than acos(cos_theta) (a sharp edge), and
// the move is at most max_move_rel ||e||. The move is VertexSharpen's flip-safe binary
// search (no triangle turns against its recorded or input normal).
#include <cstddef>
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of move_rims_to_far_planes(). Lengths relative to `mean_edge` (||e||).
struct RimFarPlaneOptions {
  double mean_edge = 0.0;     ///< ||e|| of the complex (model units, > 0)
  double near_rel = 3.0;      ///< keel units from this distance beside the edge (x ||e||)
  double far_rel = 6.0;       ///< up to this distance (x ||e||), > near_rel
  double strip_rel = 1.5;     ///< half-width of the strip along the edge (x ||e||)
  double cone_deg = 30.0;     ///< a unit of side s: normal within this of n_s
  double flat_deg = 3.0;      ///< near and far halves of a side: mean normals within this
  double max_move_rel = 1.0;  ///< largest move (x ||e||); a longer one is not made
  double min_area_rel = 1.0;  ///< least keel area per side (x ||e||^2)
  double cos_theta = 0.75;    ///< a recovered sharp edge: dihedral cosine below this
  bool band = false;          ///< also project the sharp points beside the edge onto their plane
  int passes = 2;             ///< Gauss-Seidel passes of the flip-safe moves
  int bisection_steps = 12;   ///< halvings of the flip-preventing binary search
  double min_area = 0.0;      ///< smallest area a moved triangle may keep (model units^2)
};

/// What move_rims_to_far_planes() did.
struct RimFarPlaneReport {
  std::size_t edge_points = 0;  ///< chain points of recovered edges (two edge neighbours)
  std::size_t fitted = 0;       ///< of those, with both far planes accepted
  std::size_t band_points = 0;  ///< band sharp points with a plane (when band is on)
  std::size_t moves = 0, clamped = 0, blocked = 0;  ///< summed over passes
  double mean_move = 0.0;       ///< mean length of the planned edge-point moves (x ||e||)
};

/// Moves the points described in the file comment. Pre-condition: `state` is aligned with
/// the complex (sharp points, recorded and input normals). Only sharp points move.
/// Throws InvalidInput for bad options.
RimFarPlaneReport move_rims_to_far_planes(PatchComplex& complex, const MeshRecoveringState& state,
                                          const RimFarPlaneOptions& options);

}  // namespace whet
