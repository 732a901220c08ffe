#pragma once
// Internals of Eq. 8 shared by recognize_sharp_features() and the feature-side test
// (recover/recognition_sides.h): the face normals tau compares, and tau with the pair of
// normals that attains it. Not a public API; see recover/recognition.h for compute_tau().
#include <array>
#include <cstddef>
#include <vector>

#include "kernel/patch_complex.h"
#include "kernel/spatial_grid.h"
#include "kernel/types.h"
#include "recover/recognition.h"

namespace whet::recognition_detail {

/// The face normals of Eq. 8 on a complex at its current positions, flat over patches.
struct RecognitionTauNormals {
  std::vector<std::size_t> offset;  ///< [patch] first flat index; back() = total
  std::vector<Vec3> normal;         ///< unit normal (seam-consistent, optionally mollified)
  std::vector<char> usable;         ///< 0 = deleted or degenerate: left out of Eq. 8
  std::size_t degenerate = 0;       ///< faces left out for their angles
  std::size_t index(FaceRef f) const {
    return offset[static_cast<std::size_t>(f.patch)] + static_cast<std::size_t>(f.face);
  }
};

/// Normals as compute_tau() uses them: degenerate faces (angles outside the options'
/// bounds) unusable, the normal mollification of TauOptions::normal_smoothing_radius
/// applied. Throws InvalidInput for a negative or non-finite smoothing radius.
RecognitionTauNormals tau_face_normals(const PatchComplex& complex, const TauOptions& options);

/// Eq. 8 at every point over the usable faces of its support within `radius` (> 0).
/// When extreme_pairs is not null it receives, per point, the two normals whose dot
/// product is tau (zero vectors where tau = 1: fewer than two faces or a flat support).
std::vector<double> evaluate_tau(const PatchComplex& complex, const RecognitionTauNormals& normals,
                                 double radius, const TauOptions& options,
                                 std::vector<std::array<Vec3, 2>>* extreme_pairs);

}  // namespace whet::recognition_detail
