#pragma once
// Connected components of a patch complex (points joined by the edges of every patch) and
// the mean edge length of each: the local length scale of a model made of shells of very
// different sizes, where the mean edge of the whole model fits none of them.
#include <cstdint>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// The connected components (joined across patches through their common points).
struct ComponentScales {
  std::vector<std::int32_t> component_of_point;  ///< per PointId; -1 for unused points
  std::vector<double> mean_edge;                 ///< per component, model units
  std::vector<std::size_t> faces;                ///< per component
};

/// Components numbered in the order of their smallest point. O(faces).
ComponentScales component_scales(const PatchComplex& complex);

/// Per point (indexed by PointId, size points_size()): the mean length of the edges of
/// its connected component (model units); 0 for unused points.
std::vector<double> component_mean_edge(const PatchComplex& complex);

}  // namespace whet
