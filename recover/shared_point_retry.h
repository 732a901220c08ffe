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

/// What the retry did (RecoverReport::shared_point_retry).
struct SharedPointRetryReport {
  std::size_t crossings_first = 0;  ///< shared-point crossings after the first pass
  bool retried = false;             ///< the steps ran again with the guard on every pair
  std::size_t crossings_retry = 0;  ///< shared-point crossings after the retry
  /// self-intersecting pairs after the first pass and after the retry (when retried)
  std::size_t self_intersections_first = 0, self_intersections_retry = 0;
  bool kept = false;  ///< the retry's result was kept (fewer crossings, no more pairs)
};

/// The rule that keeps the retry's result: strictly fewer shared-point crossings and no
/// more self-intersecting pairs than the first pass.
inline bool keep_retry(const SharedPointRetryReport& r) {
  return r.crossings_retry < r.crossings_first &&
         r.self_intersections_retry <= r.self_intersections_first;
}

}  // namespace whet
