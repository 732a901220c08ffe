#pragma once
// ca19 (session 19): VertexSharpen's moves capped at the third face of a convex corner
// (class A's cut corners). Where a short face F cuts a convex edge A-B short, Eq. 4 at the
// tip of F follows the two faces A and B (F's units are 3-10 % of the weight there) and
// the point runs on along the A-B line 0.6-0.8 ||e|| out of F's plane. ca18's flat cap
// (every flat face's plane) fixed those rows but held groove walls short of their concave
// edges; this form caps only at convex corners, where "the point lies below the plane of
// each of its faces" holds: A, B and F pairwise convex, the point on or below A and B, and
// the A-B line crossing F's plane. ca19b: only where that line runs into F's plane at a
// shallow angle (the tip of a cut face tapering along the edge); at box-like corners, where
// it runs in steeply, the cap moved right points but changed which sliver later operators
// leave (new flipped triangles). Ours (issue 7), not in the paper: Eq. 4 places the point,
// the cap only shortens the move. docs/recover-notes.md "Cut corners ..., third part" (ca19)
// and "..., fourth part" (session 19, ca19b).
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/types.h"
#include "recover/hermite.h"

namespace whet {

/// Options of the convex-corner flat cap. Lengths as multiples of ||e|| (mean_edge).
struct SharpenFlatCapOptions {
  double mean_edge = 0.0;    ///< ||e|| (model units); 0 = the cap is off
  int mates = 3;             ///< a flat unit: this many units (itself included) of its patch
                             ///< within the support radius, mate_deg of its normal and
                             ///< plane_rel ||e|| of its plane
  double mate_deg = 2.0;     ///< degrees, in (0, 90)
  double plane_rel = 0.05;   ///< x ||e||, > 0
  double spread_rel = 0.7;   ///< the mates' centres spread at least this (the smaller standard
                             ///< deviation of their in-plane positions, x ||e||) both ways
  double tol_rel = 0.06;     ///< a move may rise this far (x ||e||) over a capping plane
                             ///< (0.06-0.08 fix class A's rows without a new flip; 0.05
                             ///< flips two random rows, 0.1 leaves seed-2 rand_poly_4 above)
  double group_deg = 5.0;    ///< flat units within this of a face's seed normal ...
  double group_plane_rel = 0.2;  ///< ... and this far (x ||e||) of its plane are one face
  double min_turn_deg = 10.0;    ///< the three faces' normals at least this far apart, and the
                                 ///< A-B line at least this far out of F's plane
  double convex_rel = 0.1;   ///< convex pair: each face's units lie on average this far (x ||e||)
                             ///< below the other's plane, and none more than plane_rel above it
  double on_rel = 0.1;       ///< the point lies at most this far (x ||e||) above A's and B's planes
  double max_cross_deg = 45.0;   ///< ca19b: and at most this steeply (degrees, in [min_turn_deg,
                                 ///< 90]; 90 = any crossing): the tip of a short cut face that
                                 ///< tapers along the A-B edge (class A: 24 and 39 degrees),
                                 ///< not a box-like corner (90; the corners where ca19's cap made
                                 ///< new flips: 51-84)
};

/// Flags (one per unit of `field`) of the flat units (SharpenFlatCapOptions::mates,
/// mate_deg, plane_rel, spread_rel) with mates searched within `radius` (model units, the
/// VertexSharpen support, 2 sigma_c) in the unit's own patch. Degenerate units are not flat.
std::vector<char> find_flat_units(const HermiteCollection& field, double radius,
                                  const SharpenFlatCapOptions& options);

/// A capping plane: height h(x) = normal . x - offset (model units), and the move limit.
struct FlatCapPlane {
  Vec3 normal = Vec3::Zero();
  double offset = 0.0;
  double height(const Vec3& x) const { return normal.dot(x) - offset; }
};

/// The planes of the flat units (of `support`, indices into `units`, the units within
/// 2 sigma_c of v) that are the third face F of a convex corner at v: the support's flat
/// units grouped into faces (largest area first; group_deg, group_plane_rel), and F
/// counts when two other faces A and B exist with (1) the three normals pairwise at least
/// min_turn_deg apart, (2) every pair of the three convex (each face's units on average at
/// least convex_rel ||e|| below the other's plane, none more than plane_rel ||e|| above),
/// (3) v at most on_rel ||e|| above A's and B's planes (on or below a convex edge line) and
/// (4) the A-B line crossing F's plane at least min_turn_deg and at most max_cross_deg
/// (sin min_turn_deg <= |n_F . (n_A x n_B)| / |n_A x n_B| <= sin max_cross_deg: F's tip, ca19b).
/// A concave pair (a groove's wall and floor, whose units stand above each
/// other's planes) never takes part. Appends to `out`; GT-free.
void convex_corner_planes(const Vec3& v, std::span<const std::int32_t> support,
                          std::span<const HermiteUnit> units, const std::vector<char>& flat,
                          const SharpenFlatCapOptions& options, std::vector<FlatCapPlane>& out);

/// The fraction t in [0, 1] of the move v -> target that keeps the point within the cap
/// of every plane: h(v + t (target - v)) <= max(max(h(v0), 0) + tol_rel ||e||, h(v)), v0
/// the point's position at the start of the VertexSharpen call (ca18's limit: never higher
/// than it was, nor than the plane plus tol, whichever is more). 1 = no cap.
double flat_cap_fraction(const Vec3& v, const Vec3& v0, const Vec3& target,
                         std::span<const FlatCapPlane> planes, const SharpenFlatCapOptions& options);

}  // namespace whet
