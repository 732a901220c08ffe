#pragma once
// Baseline sharp-feature detectors for comparison with recognize_sharp_features()
// (Fig. 3 of the paper): the dihedral-angle detector on the raw mesh, and the same after
// 30 passes of the bilateral filter. Both return a per-point mask like
// SharpRegions::sharp_point so coverage and purity can be computed the same way.
#include <vector>

#include "kernel/types.h"

#include "kernel/patch_complex.h"
#include "recover/parameters.h"

namespace whet {

/// Options of the dihedral detector.
struct DihedralOptions {
  /// An edge is sharp when two of the faces around it (across every patch holding the
  /// geometric edge) have normals with <n_i, n_j> < cos_theta (acos 0.75 = 41.4 deg).
  double cos_theta = 0.75;
  /// Edges with three or more faces (junctions of patches) are sharp as well.
  bool junctions_are_sharp = true;
};

/// Per PointId: nonzero when the point is an end of a sharp edge at the current positions.
std::vector<char> dihedral_sharp_points(const PatchComplex& complex,
                                        const DihedralOptions& options = {});

/// Options of the "filter then dihedral" baseline.
struct FilteredDihedralOptions {
  RelativeParameters filter;  ///< relative to the mean edge length
  int passes = 30;            ///< bilateral passes on a copy (Fig. 3f)
  DihedralOptions dihedral;
  int threads = 1;
};

/// dihedral_sharp_points() on a copy filtered by `passes` bilateral passes of every
/// point. The complex is unchanged.
std::vector<char> filtered_dihedral_sharp_points(const PatchComplex& complex,
                                                 const FilteredDihedralOptions& options = {});

/// A ground-truth feature segment (model units). `feature` groups segments into features
/// (e.g. the two sides of a thin slab) for separation checks.
struct FeatureSegment {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  int feature = 0;
};

/// Distance from p to the segment.
double segment_distance(const Vec3& p, const FeatureSegment& s);

/// Detection quality of a per-point sharp mask against ground-truth segments.
struct CoveragePurity {
  double coverage = 1.0;  ///< fraction of segment samples within cover_radius of a sharp point
  double purity = 1.0;    ///< fraction of sharp points within purity_radius of a segment
  std::size_t samples = 0, covered = 0;
  std::size_t sharp_points = 0, pure_points = 0;
};

/// Coverage and purity (issue 6): the segments are sampled every `spacing` (both ends
/// included); a sample is covered when a live point with sharp[p] != 0 lies within
/// `cover_radius`; a sharp point is pure when some segment lies within `purity_radius`.
/// Empty inputs give 1. Throws InvalidInput when sharp.size() != points_size() or a
/// length is not finite and > 0.
CoveragePurity coverage_purity(const PatchComplex& complex, const std::vector<char>& sharp,
                               const std::vector<FeatureSegment>& segments, double spacing,
                               double cover_radius, double purity_radius);

}  // namespace whet
