#pragma once
// Contacts that count_self_intersections never sees because the two triangles share
// points (task si14, session 14; docs/quality.md "Crossings beyond a shared point and
// folds across a shared edge"):
// - a shared-point crossing: two triangles sharing exactly one point index that
//   intersect by the kernel/triangle_intersection.h rule (a shared point alone is
//   touching, so the pair has a common point interior to one of them beyond the shared
//   point: an edge of one, opposite the shared point, passes through the other, or the two
//   overlap coplanarly), exact;
// - an edge fold: two triangles sharing exactly two point indices (an edge) whose
//   half-planes from that edge make a wedge of less than `fold_wedge_deg` degrees (they
//   lie nearly on top of each other, whatever the orientation, also at a non-manifold
//   junction edge), or that overlap exactly (coplanar, on the same side of the edge: the
//   only way two triangles sharing an edge can intersect by the rule).
#include <utility>
#include <vector>

#include "kernel/mesh_soup.h"

namespace whet {

/// The pairs (i < j, sorted) of the two kinds above in a welded soup. Degenerate
/// triangles (is_degenerate_triangle) and triangles with a repeated index are skipped;
/// pairs sharing all three points are neither.
struct SharedContacts {
  std::vector<std::pair<FaceId, FaceId>> point_crossings;
  std::vector<std::pair<FaceId, FaceId>> edge_folds;
};

/// Finds the shared-point crossings (exact) and the edge folds (wedge under
/// `fold_wedge_deg`, degrees in [0, 180); exact coplanar overlaps always count) of a welded
/// soup through the point-to-triangle adjacency (each pair is visited at its shared
/// points only), in parallel over points; the result does not depend on `threads`
/// (0 = all cores). Throws InvalidInput for an index out of range or a bad angle.
SharedContacts find_shared_contacts(const MeshSoup& soup, double fold_wedge_deg = 10.0,
                                    unsigned threads = 0);

/// The wedge (degrees, [0, 180]) between the half-planes from the line ab through c and
/// through d: 180 for a flat continuation, near 0 when the two triangles abc and abd are
/// folded onto each other. Floating point (atan2 form). Pre-condition: a != b and c, d not
/// on the line ab (else 180 is returned).
double edge_wedge_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace whet
