#pragma once
// Far-keel planes at recovered rims (ours, session 10, issue 7): after the final
// VertexSharpen and the edge-ring sharpening, a point of a recovered sharp edge moves to
// the line where the planes of the keel far beside the edge meet.
//
// Why: on input whose sampler rounds every edge, the band 2-4 ||e|| beside an edge is
// bent inwards (0.04-0.11 ||e|| at 2-4 ||e||, more nearer), so the Hermite units of Sec.
// 4.1-4.2 and the held keel beside the sharp region meet inside the true corner and the
// rims are rebuilt 0.26-0.36 ||e|| inside along the bisector (docs/recover-notes.md, "Rounded
// rims sit inside the true ones"; 0.5-0.8 ||e|| at acute edges). The keel 3-6 ||e|| from
// the edge is beyond the bent band: planes fitted there meet on the true edge. On input
// whose faces reach the edge (marching cubes, surface nets) they are the faces' own
// planes, and the move is the small correction the units leave.
//
// Per point p of a recovered edge (an inner sharp point with exactly two neighbours along
// recovered sharp edges, none of the chain ends -- corners, junction meetings, spurs
// longer than one edge -- within corner_rel ||e||, 3): t the edge's direction, the two
// sides' current normals n_a, n_b from the two faces of one of its edges, u_s the
// direction in side s away from the edge. The keel units (faces with no sharp corner, of
// p's patch, at their current positions) whose centre lies in the strip |(c - p).t| <=
// strip_rel ||e||, (c - p).u_s in [near_rel, far_rel] ||e||, within cone_deg of n_s and
// within far_rel ||e|| of p along n_s, give side s's plane (area-weighted mean normal and
// offset; a least-squares plane of the units' centres with their normals as its
// orientation). A side is used only with at least min_area_rel ||e||^2 of such units and
// when it is flat across the strip (the mean normals of its near and far halves within
// flat_deg: a curved profile, a fillet or a bulge, is not extrapolated; a side curved only
// along the edge, a cylinder's side at a rim, is). The target, the point of the two
// planes' line nearest p, is used when the planes turn by more than acos(cos_theta) (still
// a sharp edge) and it is at most max_move_rel ||e|| away. Along a chain the moves are
// smoothed 1-2-1 (a neighbour without a target counts as not moving) and a point none of
// whose neighbours has a target does not move (an isolated move makes a kink whose
// triangles along the edge become caps or fins; two neighbours fitted to slightly
// different planes a zig-zag); with fill_gaps, a single unfitted point between two with
// targets takes their mean move before the smoothing (its staying put is such a kink, the
// other way). Every move is shortened by a binary search until no triangle around the
// point turns against its recorded or input normal (VertexSharpen's guard,
// move_keeps_orientation), keeps min_area, and no triangle around it turns by more than
// max_turn_deg.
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
  double corner_rel = 3.0;    ///< no move within this of a chain end (corner, junction meeting) (x ||e||)
  double max_turn_deg = 45.0; ///< no triangle around a moved point turns by more (180: off)
  /// Moves smoothed 1-2-1 along the chain (a neighbour without a target counts as 0), no
  /// move for a point none of whose chain neighbours has a target.
  bool chain_smooth = true;
  int passes = 2;             ///< Gauss-Seidel passes of the flip-safe moves
  int bisection_steps = 12;   ///< halvings of the flip-preventing binary search
  double min_area = 0.0;      ///< smallest area a moved triangle may keep (model units^2)
  // ---- task vol13 (session 13): one-sided rims ----
  /// When one side's far plane is accepted and the other side is narrow (at least
  /// min_area_rel ||e||^2 of keel in its strip, but none in one of the strip's halves: the
  /// side ends within far_rel ||e||, e.g. a flange's edge face), that other side's plane is
  /// its face at the edge through the point: the point slides along that face onto the
  /// accepted plane (the rest of the rule unchanged). A side with less keel (a feature
  /// lower than the strip) or a bent one (halves not flat: a fillet, a curved side) is
  /// never replaced (measured: replacing bent sides too made a new flipped triangle on
  /// rounded64 shallow_prism, replacing those with too little keel one on forming_plate).
  /// docs/recover-notes.md "One-sided far-keel rim planes (session 13, task vol13)".
  bool one_side = false;
  /// A chain point whose own far planes are not accepted, between two chain neighbours
  /// whose targets are, moves by the mean of their displacements (then smoothed and guarded
  /// like every move). Only single gaps: a longer run of unfitted points is a place the
  /// planes do not describe (a fillet, a feature ending), not one bad fit. Measured (session
  /// 25): s2 rand_poly_5 rounded64's flipped strip triangle at such a kink is gone, and
  /// normal error falls slightly on most rounded rows; docs/recover-notes.md "Gaps in the
  /// far-keel rim moves (session 25)".
  bool fill_gaps = false;
  /// A gap's point moves only as far as no triangle around it turns by more than this
  /// (degrees; the binary search of every move), tighter than max_turn_deg because no fit of
  /// its own supports the move. Measured on 23 probe rows: 20 and 25 leave no new flipped
  /// triangle; 45 (max_turn_deg) and 30 leave one on the sweep's rd48 cylinder (a strip
  /// sliver whose side point stands 0.29 ||e|| from the gap's point), 10 and 15 one on rd64r
  /// cylinder.
  double fill_max_turn_deg = 20.0;
  /// An inner chain point with one recovered edge, to a point with three or more, is a
  /// spur and leaves the chains: it is no chain end, and the point it hangs from counts its
  /// other two. Such an edge is sharp through a sliver beside the rim (a triangle nearly on edge
  /// between the rim and a side point), not a feature, and as a chain end it held every
  /// rim point within corner_rel ||e||. Measured (session 26): the sweep's rd64r cylinder
  /// keeps a rim point 0.19 ||e|| up the wall that way, and a later keel collapse tilts a
  /// cap triangle over it that ends 96 degrees from the truth; docs/recover-notes.md
  /// "Spurs in the rim chains (session 26)".
  bool prune_spurs = false;
  /// Corners from the chains' far planes (session 28): only the corners and the chain
  /// points beside them move, not the rims. A corner -- an inner or common sharp point where
  /// three or more recovered edges meet -- moves to the point nearest, in least squares,
  /// the accepted far planes of the planned rim points corner_near_rel .. corner_walk_rel
  /// ||e|| along its chains, those planes merged per face by normal (within
  /// corner_merge_deg); the chain points nearer the corner, which corner_rel held, move
  /// onto the line of their chain's two merged planes. Nothing is smoothed. Nearer rim
  /// points' strips (3-6 ||e|| beside them, +-1.5 ||e|| along) reach into the bent band of
  /// the face's other edge from the corner. Why: the chain ends kept the units' position,
  /// so on rounded input a corner and the 3 ||e|| of edge beside it stayed 0.3-0.55 ||e||
  /// inside while the rest of the rim came out (rotated_cube rounded64: the edge 0.10
  /// ||e|| from the truth beyond 6 ||e|| of a corner, 0.46 within 1; the corner points
  /// 0.40-0.74 ||e|| away). Only where the merged planes span a corner (their normal
  /// tensor's smallest over largest eigenvalue at least corner_share) and meet within
  /// corner_residual_rel ||e|| of each; the moves are guarded like every other. The
  /// pipeline calls it a second time, after the final clean-ups: at the rims' own step
  /// the corners' fans still hold slivers, and the flip guard refused most corner moves.
  bool corners_only = false;
  double corner_near_rel = 5.0;       ///< planes from rim points this far along the chain and more (x ||e||) ...
  double corner_walk_rel = 8.0;       ///< ... up to this far, >= corner_near_rel (x ||e||)
  double corner_merge_deg = 20.0;     ///< planes this close in normal are one face's (degrees)
  double corner_share = 0.1;          ///< least eigenvalue ratio of the merged normals' tensor
  double corner_residual_rel = 0.2;   ///< largest distance of the corner target to a plane (x ||e||)
};

/// What move_rims_to_far_planes() did.
struct RimFarPlaneReport {
  std::size_t edge_points = 0;  ///< chain points of recovered edges (two edge neighbours)
  std::size_t fitted = 0;       ///< of those, with both far planes accepted (or one, one_side)
  std::size_t moves = 0, clamped = 0, blocked = 0;  ///< summed over passes
  std::size_t planned = 0;      ///< of `fitted`, given a target (the planes' line within max_move_rel)
  /// Mean length of the planned targets' moves (x ||e||), over `planned`: before the chain
  /// smoothing, the guard and the gap fill, so it reads the fits alone.
  double mean_move = 0.0;
  std::size_t one_sided = 0;    ///< of `fitted`, with one far plane (RimFarPlaneOptions::one_side)
  std::size_t gap_filled = 0;   ///< unfitted points given their neighbours' mean move (fill_gaps)
  std::size_t spurs_pruned = 0; ///< single-edge spurs left out of the chains (prune_spurs)
  std::size_t corners = 0;          ///< corners seen (three or more recovered edges; corners_only)
  std::size_t corners_planned = 0;  ///< of those, given a target from their chains' planes
  std::size_t corner_chain_points = 0;  ///< chain points beside those corners given their rim's line
};

/// Moves the points described in the file comment (and RimFarPlaneOptions::one_side).
/// Pre-condition: `state` is aligned with the complex (sharp points, recorded and input
/// normals). Only sharp points move.
/// Throws InvalidInput for bad options.
RimFarPlaneReport move_rims_to_far_planes(PatchComplex& complex, const MeshRecoveringState& state,
                                          const RimFarPlaneOptions& options);

}  // namespace whet
