#pragma once
// The bilateral filter of the paper (Eq. 4-6), Jones-style: every supporting triangle f
// predicts the projection of v onto its plane, p_f(v) = v + <c(f) - v, n(f)> n(f) (Eq. 5),
// weighted by a_f * W_c(|c(f) - v|) * W_s(|p_f(v) - v|) with Gaussian W_c, W_s (Eq. 2, 3);
// v' is the normalised weighted sum (Eq. 4, 6). Support (Sec. 2.1): triangles within
// 2 sigma_c of v, of v's own patch for an inner vertex and of every patch around it for
// a common vertex. See docs/bilateral-filter.md.
#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "kernel/patch_complex.h"
#include "kernel/spatial_grid.h"
#include "kernel/types.h"
#include "recover/hermite.h"

namespace whet {

/// Filter parameters as absolute lengths (model units). Both must be finite and > 0.
/// Build them from mean-edge-relative values with recover/parameters.h.
struct BilateralParams {
  double sigma_c = 0.0;  ///< spatial Gaussian W_c (Eq. 2); support radius is 2 sigma_c
  double sigma_s = 0.0;  ///< similarity Gaussian W_s (Eq. 3) on |p_f(v) - v|
};

/// The weight of one supporting plane in Eq. 4/6: a_f * W_c(|c(f) - v|) * W_s(|h|) with
/// d = c(f) - v and h = <d, n(f)> the signed distance of v to the plane (Eq. 5).
/// Shared by the filter and by geometry recovering's side lock, so both weigh alike.
class BilateralWeight {
 public:
  explicit BilateralWeight(const BilateralParams& p)
      : inv_2c2_(1.0 / (2.0 * p.sigma_c * p.sigma_c)), inv_2s2_(1.0 / (2.0 * p.sigma_s * p.sigma_s)) {}
  double operator()(const Vec3& d, double h, double area) const {
    return area * std::exp(-d.squaredNorm() * inv_2c2_ - h * h * inv_2s2_);
  }

 private:
  double inv_2c2_, inv_2s2_;
};

/// The step one supporting plane (unit normal n, signed distance h = <c - v, n> of v to
/// it) predicts for a point whose own side has unit normal m (zero: the paper's step
/// h n, Eq. 5): for a plane of another side (n.m < cone_cos) the step to the foot of v on
/// the line where v's tangent plane (normal m) meets the plane, h / sin(n, m) along the
/// unit part of n normal to m; h n when n is (anti)parallel to m. See
/// FilterPassOptions::own_normal.
inline Vec3 filter_step(double h, const Vec3& n, const Vec3& m, double cone_cos) {
  if (m == Vec3::Zero()) return h * n;
  const double nm = n.dot(m);
  if (!(nm < cone_cos)) return h * n;
  const Vec3 t = n - nm * m;
  const double t2 = t.squaredNorm();
  return t2 > 1e-12 ? Vec3((h / t2) * t) : Vec3(h * n);
}

/// Throws InvalidInput unless both sigmas are finite and > 0.
void check_bilateral_params(const BilateralParams& params);

/// Eq. 4-6 at v over the given units: the area-weighted bilateral average of the
/// projections of v onto the units' planes. Units with zero area or zero normal get no
/// weight. Returns v unchanged when the total weight is 0 (no support).
Vec3 bilateral_predict(const Vec3& v, std::span<const HermiteUnit> units,
                       const BilateralParams& params);

/// Same over faces of a complex at its current positions (no units are materialised).
Vec3 bilateral_predict(const PatchComplex& complex, const Vec3& v,
                       std::span<const FaceRef> faces, const BilateralParams& params);

/// The patches whose triangles may support point p (Sec. 2.1): the patches around p
/// (one for an inner or boundary vertex, all of them for a common vertex), sorted.
std::vector<PatchId> support_patches(const PatchComplex& complex, PointId p);

/// The faces supporting point p: faces of support_patches(p) whose exact distance to p's
/// position is < radius (2 sigma_c for the filter, sigma_c for tau of Eq. 8). Appends to
/// `out`, sorted by (patch, face). `grid` must be built on `complex` at its current
/// positions with a requested cell width >= radius for the 125-cell bound (any width is exact).
void support_faces(const PatchComplex& complex, const SpatialGrid& grid, PointId p,
                   double radius, std::vector<FaceRef>& out);

/// Options of one filter pass.
struct FilterPassOptions {
  /// Per PointId: nonzero = this point moves. Empty = every live point moves. Must be
  /// empty or exactly points_size() long (throws InvalidInput otherwise).
  std::span<const char> move_mask = {};
  /// Worker threads; 0 = std::thread::hardware_concurrency(). The result does not depend
  /// on it (Jacobi update).
  int threads = 1;
  /// Other-face slide (ours, geometry recovering; docs/recover-notes.md): per PointId, the
  /// point's own-side unit normal m at the positions the pass reads, or zero for the
  /// paper's step. Empty = the paper's step everywhere; else exactly points_size() long
  /// (throws InvalidInput otherwise). For a point with m != 0, a supporting plane whose
  /// normal n makes an angle with m whose cosine is below `slide_cone_cos` (another side
  /// of the model) predicts the foot of v on the line where the point's own tangent plane
  /// (through v, normal m) meets that plane, v + h / sin(n, m) t, t the unit part of n
  /// normal to m, instead of v + h n: its pull moves the point along its own side only.
  /// The weight is the paper's (Eq. 2, 3 on h). At a right angle both predictions agree.
  std::span<const Vec3> own_normal = {};
  double slide_cone_cos = 1.0;  ///< in (-1, 1]; only used with own_normal
  /// Per PointId, in [0, 1]: the share of the slide in such a plane's step (the rest is
  /// the paper's step). Empty = 1 everywhere; else points_size() long.
  std::span<const double> slide_weight = {};
  /// Optional: called once per selected point with the support the pass gathered for it
  /// (the faces of its support patches within 2 sigma_c of its position before the pass,
  /// sorted by (patch, face); empty when it has none), from the worker threads, before
  /// any position changes, so the complex may be read but not written. Lets a caller
  /// reuse the pass's queries (geometry recovering's side lock).
  std::function<void(PointId point, const Vec3& v, std::span<const FaceRef> faces)> on_support;
};

/// What a pass did.
struct FilterPassReport {
  std::size_t moved = 0;           ///< points whose position changed
  std::size_t unsupported = 0;     ///< selected points with no supporting triangle
  double max_displacement = 0.0;   ///< model units
  double mean_displacement = 0.0;  ///< over the selected points
};

/// One pass of the filter on the selected points, Jacobi style: every prediction uses
/// the positions from before the pass, so the result does not depend on order or thread
/// count. A common vertex has one position, so moving it moves it for every patch.
/// Connectivity is unchanged. Throws InvalidInput for bad parameters or mask size.
FilterPassReport bilateral_pass(PatchComplex& complex, const BilateralParams& params,
                                const FilterPassOptions& options);
/// Convenience overload: the mask only, one thread.
FilterPassReport bilateral_pass(PatchComplex& complex, const BilateralParams& params,
                                std::span<const char> move_mask = {});

/// `passes` passes of bilateral_pass() (the grid is rebuilt each pass). Returns the
/// report of the last pass with `moved` summed over the passes.
FilterPassReport bilateral_passes(PatchComplex& complex, const BilateralParams& params,
                                  int passes, const FilterPassOptions& options = {});

}  // namespace whet
