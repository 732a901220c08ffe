// Counts deciding the final steps' retry. See recover/shared_point_retry.h.
#include "recover/shared_point_retry.h"

#include "kernel/quality_metrics.h"
#include "kernel/shared_point_crossings.h"

namespace whet {

CrossingCounts count_crossings(const PatchComplex& complex, bool with_self_intersections,
                               unsigned threads) {
  const MeshSoup soup = weld_exact(complex.to_soup());
  CrossingCounts c;
  c.shared_point = find_shared_contacts(soup, 10.0, threads).point_crossings.size();
  if (with_self_intersections) c.self_intersections = count_self_intersections(soup, threads);
  return c;
}

}  // namespace whet
