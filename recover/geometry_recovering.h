#pragma once
// Geometry recovering (Sec. 4.1 of the paper): the bilateral filter (Eq. 4-6) is iterated
// on the sharp vertices only while the non-sharp vertices stay where they are (the keel
// that prevents shrinkage); the deformed triangles are then encoded as Hermite data units
// (centre, area, unit normal; Sec. 4.2) and the sharp vertices are restored, so the
// complex comes back unchanged and the units describe the sharpened shape.
#include <span>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/hermite.h"

namespace whet {

/// Options of geometry recovering.
struct GeometryRecoveringOptions {
  int passes = 10;  ///< filter passes on the sharp vertices ("several passes", Sec. 4.1)
  /// Threads for the filter passes (0 = all cores); the result does not depend on it.
  int threads = 1;
};

/// What geometry recovering did.
struct GeometryRecoveringReport {
  int passes = 0;
  std::size_t filtered_points = 0;  ///< sharp points the filter was allowed to move
  double max_displacement = 0.0;    ///< largest distance a sharp point travelled (model units)
  double mean_displacement = 0.0;   ///< over the filtered points (model units)
};

/// Sec. 4.1: filters the sharp points (`sharp_point[p] != 0`, except points on an open
/// patch boundary, which never move) `options.passes` times, encodes every triangle as a
/// Hermite data unit of its patch, and restores every position: the complex's positions
/// are bit for bit the same on return. The collection's grid is built for queries of
/// radius 2 sigma_c. Throws InvalidInput when sharp_point has the wrong size or the
/// parameters are not positive.
HermiteCollection recover_geometry(PatchComplex& complex, std::span<const char> sharp_point,
                                   const BilateralParams& params,
                                   const GeometryRecoveringOptions& options = {},
                                   GeometryRecoveringReport* report = nullptr);

/// The points the filter may move among the sharp ones: sharp, used, and not on an open
/// patch boundary (a boundary point keeps the patch's outline). Sized points_size().
std::vector<char> movable_sharp_points(const PatchComplex& complex,
                                       std::span<const char> sharp_point);

}  // namespace whet
