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
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of untangle_self_intersections().
struct UntangleOptions {
  int rounds = 8;           ///< halvings of the way back (>= 0)
  /// Halvings of the binary search that shortens a step back which would flip a
  /// triangle (flip_safe_position); 0: such a point does not move.
  int bisection_steps = 6;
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

/// The reference positions untangling uses, one per PointId: `reference[p]` where it is
/// finite; for a point without one (made by a split after the references were taken)
/// its current position shifted by the mean of its neighbours' shifts back to their
/// references (a split point goes back with the points around it); NaN when no
/// neighbour has a reference either.
std::vector<Vec3> complete_references(const PatchComplex& complex, std::span<const Vec3> reference);

/// Resolves self-intersections by moving points back towards `reference` (per PointId,
/// the positions before the recovery, completed by complete_references(); a point still
/// without one stays). Each move goes half way back, shortened by a binary search
/// (options.bisection_steps) when the half way would flip a triangle: a move is made only
/// when move_keeps_orientation() accepts it.
/// After the first full search, each round re-tests only the triangles around the points
/// it moved.
/// Pre-condition: the complex has no garbage (call garbage_collection() first).
UntangleReport untangle_self_intersections(PatchComplex& complex, const MeshRecoveringState& state,
                                           std::span<const Vec3> reference,
                                           const UntangleOptions& options = {});

}  // namespace whet
