#pragma once
// Seeded Gaussian noise on mesh vertices (the paper corrupts its inputs with sigma = 1/5
// of the mean edge length, Fig. 1b, 3, 11, 12, 14).
#include <cstddef>
#include <cstdint>
#include <random>

#include "kernel/mesh_soup.h"

namespace whet {

struct NoiseOptions {
  /// Standard deviation in units of the mean edge length ||e|| of the mesh (paper: 0.2).
  double sigma_rel = 0.2;
  std::uint64_t seed = 1;
  /// false: isotropic, each coordinate gets an independent N(0, sigma^2) displacement;
  /// true: one N(0, sigma^2) displacement along the area-weighted vertex normal.
  bool along_normals = false;
};

struct NoiseReport {
  double sigma = 0.0;             ///< absolute sigma used (model units)
  double mean_edge_length = 0.0;  ///< ||e|| of the input
  std::size_t displaced_points = 0;
};

/// Adds Gaussian noise to the positions used by triangles. Positions with exactly equal
/// coordinates get the same displacement (an unwelded soup stays closed). Deterministic
/// for a seed on every platform: std::mt19937_64 and our own Box-Muller transform (not
/// std::normal_distribution, which differs between standard libraries); points are
/// visited in order of first use by the triangles. Throws InvalidInput for sigma_rel < 0
/// or not finite, or an index out of range.
NoiseReport add_gaussian_noise(MeshSoup& mesh, const NoiseOptions& options);

/// A stream of standard normal deviates: std::mt19937_64 seeded with `seed`, two 53-bit
/// uniforms per pair, Box-Muller transform; the second value of each pair is returned by
/// the next call. Identical on every standard library. Exposed for tests.
class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed) : engine_(seed) {}
  /// The next N(0, 1) deviate.
  double next();
  /// A uniform deviate in (0, 1] with 53 random bits.
  double next_uniform();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace whet
