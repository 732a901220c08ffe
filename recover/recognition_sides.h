#pragma once
// Feature-side test of the sharp regions (ours, RecognitionOptions::split_feature_sides).
// Two close parallel features -- the rims of a thin slab, the rims of the ridge between
// two grooves -- leave a strip whose every vertex is rightly sharp, so pseudo-sharp
// triangles can cross the strip and join the two features' regions. Each sharp vertex
// knows which faces meet at it: the pair of normals attaining tau in Eq. 8 (the two
// sides of its feature). A rim of the strip is where face A meets face B, the opposite
// rim where B meets C; an edge between an A|B point and a B|C point joins two features
// when each end has a side that the other end's support does not see at all (no normal
// within acos(same_side_cos), about 37 degrees, of it). Along one feature both ends see
// both sides; at a corner the vertex nearer the corner sees every side of its
// neighbour, so neither is cut. Only edges are removed; no vertex changes.
#include <array>
#include <cstddef>
#include <vector>

#include "kernel/patch_complex.h"
#include "kernel/types.h"
#include "recover/recognition_tau.h"

namespace whet::recognition_detail {

/// Per edge {a, b} of `edges` (point pairs of `mollified`, both ends sharp): 1 when the
/// edge joins two different features, i.e. a normal of pairs[a] has no normal of b's
/// support (the usable faces of support_patches(b) within `radius`: the support of tau)
/// with a dot product >= same_side_cos, and the same holds with a and b swapped.
/// `normals` and `pairs` are evaluate_tau()'s on `mollified` with the same radius. A
/// point whose pair is zero (tau = 1) never cuts. Pre-condition: radius finite and > 0;
/// threads as kernel/parallel.h (the result does not depend on it).
std::vector<char> edges_joining_features(const PatchComplex& mollified,
                                         const RecognitionTauNormals& normals,
                                         const std::vector<std::array<Vec3, 2>>& pairs,
                                         double radius, double same_side_cos,
                                         const std::vector<std::array<PointId, 2>>& edges,
                                         int threads);

}  // namespace whet::recognition_detail
