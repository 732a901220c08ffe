#pragma once
// The post-filter for noisy inputs (end of Sec. 4.3): one pass of the bilateral filter on
// the non-sharp vertices. To make that single pass a denoiser rather than a nudge, the
// planes it projects onto use mollified normals, as in Jones et al. (2003), the filter
// Eq. 4-6 come from: each supporting triangle keeps its own centroid and area but its
// normal is replaced by the area-weighted mean of the normals of the triangles of its
// patch whose centroids lie within 2 sigma_c and whose normals are within 60 degrees of
// its own (so the two sides of a sharp edge are not averaged), a few times over. The noisy
// centroids then average out over the support while the normals no longer carry the
// noise. See docs/recover.md.
#include <cstddef>
#include <span>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"

namespace whet {

/// Options of post_filter_pass().
struct PostFilterOptions {
  BilateralParams params{};     ///< sigma_c, sigma_s in model units (support 2 sigma_c)
  int mollification_passes = 3; ///< normal-averaging iterations (>= 0; 0 = own normals)
  double mollification_cos = 0.5;  ///< neighbours' normals taken when within acos(this)
  int threads = 1;              ///< the result does not depend on it
};

/// What post_filter_pass() did.
struct PostFilterReport {
  std::size_t moved = 0;
  double max_displacement = 0.0, mean_displacement = 0.0;  ///< model units
};

/// One Jacobi pass on the points with move_mask[p] != 0 (size points_size()): each moves
/// to Eq. 4 over the faces within 2 sigma_c of it (patch-aware support, Sec. 2.1), each
/// face contributing the plane through its current centroid with its mollified normal.
/// Points with a zero mask never move. Throws InvalidInput
/// for bad parameters or mask size.
PostFilterReport post_filter_pass(PatchComplex& complex, std::span<const char> move_mask,
                                  const PostFilterOptions& options);

}  // namespace whet
