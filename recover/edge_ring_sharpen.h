#pragma once
// Edge-ring sharpening (ours, issue 7): after the final VertexSharpen, the keel points
// right beside a recovered sharp edge whose input surface is curved at the filter's scale
// -- the top of a blend that recognition left out, as rounded sampling makes along a rim
// -- are moved once more by Eq. 4 against the Hermite units of their own side.
//
// Recognition marks a band of sharp points along each edge; on rounded input the blend
// is wider than that band at places, so its last row stays in the keel (never moves)
// while the edge is rebuilt next to it. The triangles between the edge and such a point
// then still follow the blend: on the rounded cylinder at 64^3 the rim points sit on the
// bottom plane 0.5 ||e|| inside the true side and the first keel point above them 0.45
// ||e|| inside, 1.25 ||e|| up, where the side further up is within 0.1 ||e||: the side
// triangle between them stands on the rim within a degree of vertical, its centroid
// nearer the bottom than the side, and it counts as flipped (docs/recover-notes.md, Known
// limits). Projected onto its own side's units, the point goes back onto the side.
//
// Which points (every rule relative to the filter's scale, none to a model):
// - an inner point (one patch, not on an open boundary) that is not a sharp point and
//   is the apex of a triangle whose other two corners are points of a recovered sharp
//   edge (edge_collapse_keel.h is_recovered_sharp_edge between two sharp points): it
//   lies between a recovered edge and the keel; and, up to `rings` rings, the keel points
//   next to those (the blend's band is about two edges wide);
// - whose input surface bends: the one-sided curvature of the input triangles within
//   sigma_c (normals within `cone_deg` of the point's input normal; the side lock's
//   measure, geometry_recovering.h) turns by more than `curved_full` radians across the
//   support radius 2 sigma_c, with a full step above `curved_free` (linear between). At
//   the side lock's limits (0.25 / 0.5) a marching-cubes side flat at that scale (the
//   bundled cylinder's side: 0.17) does not move, and neither does any flat face, so the
//   keel stays the input there.
// The step: Eq. 4 on the units within 2 sigma_c whose normal is within `cone_deg` of the
// point's input normal (its own side: a keel point is not on a crease, so the other
// side's planes must not pull it onto their extension), times the curvature weight,
// shortened by VertexSharpen's binary search so that no triangle turns against its
// recorded or input normal.
#include <cstddef>
#include <span>
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/hermite.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of sharpen_edge_ring(). Lengths in model units.
struct EdgeRingSharpenOptions {
  BilateralParams params{};  ///< sigma_c, sigma_s of Sec. 4 (support 2 sigma_c)
  int passes = 2;            ///< Gauss-Seidel passes (the final VertexSharpen's count)
  /// Rings of keel points beside the edge (>= 1): ring 1 by the apex rule, ring k the keel
  /// points next to ring k - 1. 2: the band rounded sampling bends inwards by more than
  /// 0.1 ||e|| is about two edges wide beside the sharp region (docs/recover-notes.md).
  int rings = 2;
  int bisection_steps = 12;  ///< halvings of the flip-preventing binary search
  double min_area = 0.0;     ///< smallest area a moved triangle may keep (model units^2)
  double cos_theta = 0.75;   ///< a recovered sharp edge: dihedral cosine below this
  /// Curvature weight: radians the input surface turns across 2 sigma_c; no move at or
  /// below curved_full, a full step at or above curved_free. 0 <= full < free.
  double curved_full = 0.25;
  double curved_free = 0.5;
  /// Own side: input triangles (curvature) and Hermite units (Eq. 4) whose normal is
  /// within this of the point's input normal. In (0, 180]; 180 = every unit.
  double cone_deg = 30.0;
  // ---- task ff16 (session 16; ff15's candidate) ----
  /// Points (indexed by PointId; empty = none) whose move may not go outwards along the
  /// point's input normal n: inward_mode 1 drops the step's positive component along n
  /// (keeps its tangential part), 2 skips a step with a positive component. 0 = off.
  /// recover_sharp_edges() marks the movers within edge_ring_rings + 1 rings of a held
  /// point (RecoverOptions::edge_ring_held_inward): on a held convex side the units' planes
  /// lie outside a point, and Eq. 4 on them pushes the side out (docs/recover-notes.md
  /// "The edge ring inwards and the side guard beside held regions (session 16, ff16)").
  std::span<const char> inward_points{};
  int inward_mode = 0;
};

/// What sharpen_edge_ring() did.
struct EdgeRingSharpenReport {
  std::size_t candidates = 0;  ///< keel points in the rings beside a recovered edge
  std::size_t curved = 0;      ///< of those, with a curvature weight > 0 (the movers)
  std::size_t moves = 0, clamped = 0, blocked = 0;  ///< summed over passes, as VertexSharpen's
  /// Points moved back because their move made two triangles cross (undo_crossing_moves;
  /// set by recover_sharp_edges(), which runs that check after this step).
  std::size_t crossings_undone = 0;
  /// Steps limited to inwards (EdgeRingSharpenOptions::inward_points), summed over passes.
  std::size_t inward_held = 0;
};

/// Moves the points described in the file comment. `field`: the Hermite units of
/// geometry recovering; `input_units`: the input's triangles as units (the curvature is
/// measured on them around the point's current position, which for a keel point is its
/// input position: nothing before this step moves a non-sharp point); `state`: sharp
/// points, recorded and input normals (the flip guard). Sharp points and every other
/// point stay where they are. Throws InvalidInput for bad options (the message names
/// the field).
EdgeRingSharpenReport sharpen_edge_ring(PatchComplex& complex, const HermiteCollection& field,
                                        const MeshRecoveringState& state,
                                        const HermiteCollection& input_units,
                                        const EdgeRingSharpenOptions& options);

/// The curvature weight of sharpen_edge_ring() at a point whose input normal is `n` and
/// input position `v`: the one-sided turn per length of the units within sigma_c (of
/// `patches`, sorted; empty = all) whose normal is within cone_deg of n, times 2 sigma_c,
/// mapped linearly from [curved_full, curved_free] to [0, 1]. 0 without such units.
double edge_ring_curvature_weight(const HermiteCollection& input_units, const Vec3& v, const Vec3& n,
                                  std::span<const PatchId> patches, const EdgeRingSharpenOptions& options);

/// The curvature weight of sharpen_edge_ring() for point p as it is now: its input
/// normal (the area-weighted input normals of its faces, from `state`), its position and
/// its patches (support_patches). 0 when its faces have no input normal.
double edge_ring_point_weight(const PatchComplex& complex, const MeshRecoveringState& state,
                              const HermiteCollection& input_units, PointId p,
                              const EdgeRingSharpenOptions& options);

}  // namespace whet
