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
#include "recover/hermite.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of unfold_triangles().
struct UnfoldOptions {
  double radius = 0.0;      ///< the local input surface: units within this of a centroid (model units, > 0)
  int rounds = 8;           ///< halvings of the way back (>= 0)
  int bisection_steps = 6;  ///< as UntangleOptions::bisection_steps
  double min_area = 0.0;    ///< smallest area a moved triangle may keep (model units^2)
  /// A step back is cut down to the shortest one after which fewer triangles around the
  /// point have a fold_cosine() below this (60 degrees): a repaired triangle ends with
  /// a margin, not just past 90 degrees from the input surface.
  double repaired_cos = 0.5;
  /// For the search for crossings a repair must not add; the result does not depend on it.
  int threads = 1;
  // sp15 (session 15): crossings beyond a shared point.
  /// Also a crossing that a repair must not add: two triangles sharing exactly one point
  /// that intersect beyond it (exact, the shared_point_crossings rule of
  /// kernel/shared_point_crossings.h); pairs sharing an edge are never tested.
  bool shared_point_pairs = false;
};

/// What unfold_triangles() did.
struct UnfoldReport {
  std::size_t folded_before = 0;  ///< triangles folded against the local input surface
  std::size_t folded_after = 0;
  std::size_t moves = 0;          ///< point moves made
};

/// Options of untangle_self_intersections().
struct UntangleOptions {
  int rounds = 8;           ///< halvings of the way back (>= 0)
  /// Halvings of the binary search that shortens a step back which would flip a
  /// triangle (flip_safe_position); 0: such a point does not move.
  int bisection_steps = 6;
  double min_area = 0.0;    ///< smallest area a moved triangle may keep (model units^2)
  int threads = 1;          ///< for the intersection search; the result does not depend on it
  // sp15 (session 15): crossings beyond a shared point.
  /// Also repair pairs of triangles sharing exactly one point that intersect beyond it
  /// (exact, the shared_point_crossings rule of kernel/shared_point_crossings.h) and
  /// have a moved point; pairs sharing an edge are never tested.
  bool shared_point_pairs = false;
  // sp15b (session 15): the crossing repair guarded like the fold repair.
  /// After each round, a point of a pair that was not present at the round's start (the
  /// pairs this repair looks at, shared-point ones included with shared_point_pairs) goes
  /// half way back to where the round found it, up to `undo_halvings` times, then all the
  /// way, and is not moved again (undo_new_crossings, as in unfold_triangles()): the
  /// repair never adds a pair, and one that fails leaves the crossing where it was.
  bool undo_new_pairs = false;
  int undo_halvings = 0;  ///< >= 0; see undo_new_pairs
};

/// What untangle_self_intersections() did.
struct UntangleReport {
  /// Intersecting pairs with a triangle the recovery moved (pairs of unmoved triangles
  /// are the input's own and are not counted), at the start and at the end.
  std::size_t pairs_before = 0;
  std::size_t pairs_after = 0;
  std::size_t moves = 0;         ///< point moves made
  /// The fold repair that the recoverer runs just before (unfold_triangles()).
  UnfoldReport unfold;
};

/// Moves back towards `before` (one position per PointId, the positions before a step
/// that moved points without changing the connectivity) every point of a pair of
/// triangles that intersect (exact, as count_self_intersections) and did not intersect
/// at `before`: half way back, up to `halvings` times (>= 0), then all the way, repeating
/// until no such pair is left; pairs that intersected before stay allowed, the other
/// moves are kept. Returns how many points were moved back (part or all of the way).
/// Throws InvalidInput when before.size() != complex.points_size(). Pre-condition: the
/// complex has no garbage. `threads`: for the pair search; the result does not depend on it.
/// With `between_patches_only` (session 11, flpb11), only new pairs of triangles of two
/// different patches send points back (two sheets meeting at a junction pushed into each
/// other); a new pair within one patch stays.
std::size_t undo_crossing_moves(PatchComplex& complex, std::span<const Vec3> before, int halvings = 4,
                                int threads = 1, bool between_patches_only = false);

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

/// The normal of the input surface around x in patch `patch`: the area-weighted sum of
/// the normals of the `input` units of that patch whose centre is within r of x (zero
/// when there is none). Not normalised.
Vec3 local_input_normal(const HermiteCollection& input, const Vec3& x, PatchId patch, double r);

/// True when face f turns against the input surface around it: its normal has a
/// negative dot product with local_input_normal() at its centroid (degenerate faces and
/// faces with no input unit near them are not folded). Unlike the flip guard's per-face
/// normals, this does not depend on where the face was first: a face that collapses and
/// sharpening carried next to an edge is judged by the surface it now lies on.
bool is_folded(const PatchComplex& complex, const HermiteCollection& input, FaceRef f, double r);

/// The cosine between face f's normal and local_input_normal() at its centroid (1 for a
/// degenerate face or one with no input unit near it); is_folded() is fold_cosine() < 0.
double fold_cosine(const PatchComplex& complex, const HermiteCollection& input, FaceRef f, double r);

/// Fold repair (ours, after the final sliver clean-up): every triangle folded against the
/// local input surface (is_folded) sends its points back towards `reference` (completed
/// by complete_references()), half the way at a time, shortened (binary search) when the
/// step would make a triangle that passes the operators' guard now fail it
/// (MeshRecoveringState::keeps_orientation, area above min_area; a triangle that fails
/// already, as a fold often does, does not block) and refused when it would leave more
/// folded triangles around the point than before, for options.rounds rounds. A step
/// that leaves fewer folded triangles is cut down (binary search, bisection_steps) to the
/// shortest one that still leaves fewer triangles below options.repaired_cos. A round's
/// moves that make two triangles intersect (exact, as count_self_intersections) that did
/// not at the start are undone, and those points stay where they are from then on.
/// `input` holds the units of the input triangles (encode_hermite_units before any
/// operator). Pre-condition: the complex has no garbage; options.radius > 0.
UnfoldReport unfold_triangles(PatchComplex& complex, const MeshRecoveringState& state,
                              std::span<const Vec3> reference, const HermiteCollection& input,
                              const UnfoldOptions& options);

}  // namespace whet
