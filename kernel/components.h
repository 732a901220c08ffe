#pragma once
// Connected components of a patch complex (points joined by the edges of every patch) and
// the mean edge length of each: the local length scale of a model made of shells of very
// different sizes, where the mean edge of the whole model fits none of them.
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// Per point (indexed by PointId, size points_size()): the mean length of the edges of
/// its connected component (model units); 0 for unused points. Components are joined
/// across patches through their common points.
std::vector<double> component_mean_edge(const PatchComplex& complex);

}  // namespace whet
