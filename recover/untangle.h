#pragma once
// Self-intersection repair (ours, after the mesh-recovering loop). The operators refuse
// flips triangle by triangle, but two sheets can still pass through each other where
// patches meet at a junction or where a sharpened edge folds onto a neighbouring face.
// Every pair of triangles that intersect (exact predicates) and have a point the
// recovery moved sends those points back towards where they started, half the way at a
// time, as long as the move flips no triangle; a sharp edge is a little less sharp there
// rather than the surface passing through itself.
#include <cstddef>
#include <span>

#include "kernel/patch_complex.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of untangle_self_intersections().
struct UntangleOptions {
  int rounds = 8;           ///< halvings of the way back (>= 0)
  double min_area = 0.0;    ///< smallest area a moved triangle may keep (model units^2)
  int threads = 1;          ///< for the intersection search; the result does not depend on it
};

/// What untangle_self_intersections() did.
struct UntangleReport {
  /// Intersecting pairs with a triangle the recovery moved (pairs of unmoved triangles
  /// are the input's own and are not counted), at the start and at the end.
  std::size_t pairs_before = 0;
  std::size_t pairs_after = 0;
  std::size_t moves = 0;         ///< point moves made
};

/// Resolves self-intersections by moving points back towards `reference` (per PointId,
/// the positions before the recovery; a non-finite entry or a missing one = no reference,
/// the point stays). A move is made only when move_keeps_orientation() accepts it.
/// After the first full search, each round re-tests only the triangles around the points
/// it moved.
/// Pre-condition: the complex has no garbage (call garbage_collection() first).
UntangleReport untangle_self_intersections(PatchComplex& complex, const MeshRecoveringState& state,
                                           std::span<const Vec3> reference,
                                           const UntangleOptions& options = {});

}  // namespace whet
