#pragma once
// Random test models with exact ground truths, for robustness sweeps beyond the bundled and
// unseen sets (docs/quality.md, "Random models"): convex polyhedra (a box with corners and
// edges cut off by random planes, so the dihedral angles are arbitrary) and rotated
// multi-material box assemblies (a base, a block on it, a neighbour, a pocket). Same
// contract as bundled_models(): an implicit scene and an exact ground truth from one
// description. Written by `whet make-models --set random --count N --seed S -o DIR`.
#include <cstdint>
#include <vector>

#include "kernel/shape_generators.h"

namespace whet {

struct RandomModelOptions {
  int count = 12;           ///< models made (alternately polyhedron and assembly)
  std::uint64_t seed = 1;   ///< the same seed gives the same models (std::mt19937_64)
  /// The feature size, relative to the model's bounding-box diagonal: a polyhedron's
  /// shortest ground-truth edge and an assembly's smallest box side, and the narrowest face
  /// of an assembly (the block's insets from the base's sides, the step between the
  /// neighbour's top and the base's, the pocket's depth and its distances from the sides and
  /// the block; against the diagonal in the assembly's own frame), where a narrower gap is
  /// closed or widened to the feature size without drawing again. 0.06 keeps every face at
  /// least about 3 cells wide at 64^3, so the sampler itself sees every feature.
  double min_feature_rel = 0.06;
};

/// `options.count` random models named rand_poly_K / rand_mm_K (K = 0, 1, ...), each with
/// a description giving its parameters. Throws InvalidInput for count < 1 or
/// min_feature_rel outside (0, 0.3).
std::vector<BundledModel> random_models(const RandomModelOptions& options = {});

}  // namespace whet
