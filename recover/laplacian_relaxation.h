#pragma once
// Laplacian relaxation of the sharp vertices (Sec. 4.2/4.3 of the paper, after [40]):
// before the mesh-recovering loop the connectivity around the sharp vertices is relaxed
// with the uniform ("umbrella") Laplacian so that VertexSharpen starts from a regular
// mesh. Only sharp points move; no triangle is flipped (each step is shortened by binary
// search against the normals the triangles had before the relaxation).
#include <span>

#include "kernel/patch_complex.h"

namespace whet {

/// Options of the relaxation.
struct LaplacianRelaxationOptions {
  int passes = 3;            ///< Jacobi passes
  double lambda = 0.5;       ///< step towards the umbrella centroid, in (0, 1]
  int bisection_steps = 8;   ///< halvings of the flip-preventing search
  double min_area = 0.0;     ///< smallest area a moved triangle may keep (model units^2)
  /// A move is refused when it leaves a triangle whose normal has a cosine of at most
  /// this with its normal before the relaxation (0: only true flips are refused).
  double min_normal_cos = 0.0;
};

/// What the relaxation did.
struct LaplacianRelaxationReport {
  int passes = 0;
  std::size_t moves = 0;    ///< point moves (summed over passes)
  std::size_t clamped = 0;  ///< moves shortened or refused to prevent a flip
};

/// Relaxes the points with sharp_point[p] != 0. An inner point moves towards the mean of
/// its one-ring; a common point moves only along its junction: towards the mean of its
/// two neighbours that are common to the same patches, and not at all when it has any
/// other number of them (a corner, or a junction end); points on an open patch boundary
/// stay. Throws InvalidInput when sharp_point has the wrong size or lambda is not in (0,1].
LaplacianRelaxationReport relax_sharp_points(PatchComplex& complex,
                                             std::span<const char> sharp_point,
                                             const LaplacianRelaxationOptions& options = {});

}  // namespace whet
