#pragma once
// The steps after the mesh-recovering loop run again when they left crossings beyond a
// shared point (task kw17, session 17): the figures that decide it. The final sliver
// clean-ups' intersection guard tests pairs of two patches only by default
// (RecoverOptions::final_slivers_shared_point 1); on every pair (2) it removes the
// crossings a clean-up among a tangle's tiny triangles leaves on one patch (unseen rounded64
// knife_wedge), but everywhere it also refuses collapses that a later step would have
// made good (sweep sn48 forming_plate: 5 new flipped triangles). Run only where the
// first pass left such a crossing, models without one keep the first pass's result
// exactly. recover_sharp_edges decides (RecoverOptions::final_slivers_retry);
// docs/recover-notes.md "knife_wedge's shared-point crossings (session 17, kw17)".
#include <cstddef>
#include <utility>
#include <vector>

#include "kernel/mesh_soup.h"
#include "kernel/patch_complex.h"

namespace whet {

/// The contacts of a complex that decide the retry, counted as the quality metric counts
/// them on a result (kernel/quality_metrics.h: on the soup welded on exact coordinates).
struct CrossingCounts {
  /// Pairs of triangles sharing exactly one point that intersect beyond it
  /// (find_shared_contacts, exact).
  std::size_t shared_point = 0;
  /// Pairs sharing no point that intersect (count_self_intersections, exact); only
  /// counted when asked (the costly part).
  std::size_t self_intersections = 0;
};

/// Counts `complex`'s shared-point crossings and, when `with_self_intersections`, its
/// self-intersecting pairs; `threads` as count_self_intersections (0 = all cores; the
/// result does not depend on it). No pre-condition beyond a valid complex.
CrossingCounts count_crossings(const PatchComplex& complex, bool with_self_intersections,
                               unsigned threads = 0);

// ---- task rt18 (session 18): the counts limited to the triangles the tail changed ----
// Both contacts are properties of a pair of triangles alone, read on their exact
// coordinates: on the exactly welded soup two corners share a point index iff their
// coordinates are equal, and the degenerate / repeated-index skips, the intersection test
// and the shared-point classification use nothing else. So on two soups with a common
// part K (the same triangles, by exact coordinates, with multiplicity) the whole-soup
// counts differ exactly by the pairs that involve a triangle outside K, and a pair that
// intersects or shares a point has overlapping closed boxes: only the triangles outside K
// and those whose box overlaps one of theirs are needed.

/// 1 for the triangles of `a` and of `b` outside their common part: the multiset
/// intersection of their triangles by exact coordinates (-0 == +0; corner order counts,
/// which can only mark more). Which of several equal copies stays unmarked does not change
/// a count (equal copies share all three points, and each pairs with the rest alike).
/// O(n log n): triangles sorted by a hash of their coordinates, equal hashes compared
/// exactly. Pre-condition: indices in range.
std::pair<std::vector<char>, std::vector<char>> triangles_outside_common(const MeshSoup& a, const MeshSoup& b);

/// Counts, as count_crossings does on the whole soup, only the pairs of which at least
/// one triangle is `marked` (one flag per triangle of `soup`, an unwelded soup such as
/// PatchComplex::to_soup()): the marked triangles and every triangle whose box overlaps
/// one of theirs are welded into a sub-soup and counted there (find_shared_contacts,
/// count_self_intersections), keeping the pairs with a marked member. With the common
/// part of triangles_outside_common, count(A) - count(B) of two soups equals
/// count_crossings_near(A, outside A) - count_crossings_near(B, outside B), exactly, for
/// both figures. Throws InvalidInput when `marked` has the wrong size.
CrossingCounts count_crossings_near(const MeshSoup& soup, const std::vector<char>& marked,
                                    bool with_self_intersections, unsigned threads = 0);

/// What the retry did (RecoverReport::shared_point_retry).
/// The counts are local (rt18, count_crossings_near): before the retry, crossings_first
/// counts the first pass's crossings that involve a triangle its tail made (not in the
/// mesh before the tail; the retry runs when it is nonzero); after the retry, all four
/// count the pairs that involve a triangle where the two results differ, so their
/// differences are the whole-mesh counts' differences (the keep rule decides as on whole
/// counts).
struct SharedPointRetryReport {
  std::size_t crossings_first = 0;  ///< shared-point crossings after the first pass
  bool retried = false;             ///< the steps ran again with the guard on every pair
  std::size_t crossings_retry = 0;  ///< shared-point crossings after the retry
  /// self-intersecting pairs after the first pass and after the retry (when retried)
  std::size_t self_intersections_first = 0, self_intersections_retry = 0;
  bool kept = false;  ///< the retry's result was kept (fewer crossings, no more pairs)
  // ---- task rt18 (session 18): what the retry cost, wall-clock seconds ----
  /// The counts deciding it (the soups, their comparison and the local counts; booked in
  /// RecoverTimings::checks too).
  double seconds_counts = 0;
  /// The second pass: the copy of the first result, the restore and the tail again (its
  /// steps are booked under their own keys too); 0 when not retried.
  double seconds_retry = 0;
};

/// The rule that keeps the retry's result: strictly fewer shared-point crossings and no
/// more self-intersecting pairs than the first pass.
inline bool keep_retry(const SharedPointRetryReport& r) {
  return r.crossings_retry < r.crossings_first &&
         r.self_intersections_retry <= r.self_intersections_first;
}

}  // namespace whet
