#pragma once
// Zero-area triangles with three distinct corners (three collinear points) in an indexed
// soup, as other marching-cubes implementations make where the surface passes exactly
// through grid nodes (scikit-image's Lewiner marching cubes on a distance field whose zero
// set contains nodes: a corner interpolated at t = 0 lands on the node, between two
// others on a grid line). Dropping such a triangle opens a slit when its two short edges
// are shared with other triangles; splitting the triangles on its long edge at its middle
// corner closes the surface instead (a T-junction repair). Used by
// PatchComplex::from_soup() before degenerate triangles are dropped; docs/kernel.md.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/types.h"

namespace whet {

/// Whether `tris` holds a triangle of three distinct, exactly collinear points (what
/// split_collinear_triangles() works on). Pre-condition: indices in range of `positions`.
bool has_collinear_triangles(const std::vector<Vec3>& positions, const std::vector<Tri>& tris);

/// Resolves the exactly-zero-area triangles of `tris` whose corners are three distinct
/// points and whose two short edges each have another triangle: every other triangle on
/// the long edge (a, b) is replaced by its two halves through the middle corner c (same
/// orientation and label), and the collinear triangle is removed, so the edges (a, c) and
/// (c, b) pair up with the triangles that shared them. Other collinear triangles (a free
/// short edge: dropping them leaves no hole) are left for the caller to drop. A collinear
/// triangle whose long edge holds another collinear triangle waits for that one (chains
/// of points on one line resolve one per pass), at most `max_passes` passes. `labels` (empty, or one per triangle) follows the triangles.
/// Pre-condition: indices in range of `positions`. Returns the number of triangles removed.
std::size_t split_collinear_triangles(const std::vector<Vec3>& positions, std::vector<Tri>& tris,
                                      std::vector<std::int32_t>& labels, int max_passes = 8);

}  // namespace whet
