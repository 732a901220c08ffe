// The bilateral filter, Eq. 4-6 of the paper. See recover/bilateral_filter.h.
#include "recover/bilateral_filter.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "kernel/errors.h"
#include "kernel/measures.h"

namespace whet {
namespace {

/// Accumulates Eq. 4 and Eq. 6 for one supporting plane (center c, unit normal n, area a).
struct Accumulator {
  Vec3 sum = Vec3::Zero();
  double k = 0.0;
  double inv_2c2 = 0.0, inv_2s2 = 0.0;

  explicit Accumulator(const BilateralParams& p)
      : inv_2c2(1.0 / (2.0 * p.sigma_c * p.sigma_c)),
        inv_2s2(1.0 / (2.0 * p.sigma_s * p.sigma_s)) {}

  void add(const Vec3& v, const Vec3& c, const Vec3& n, double a) {
    if (!(a > 0.0)) return;
    const Vec3 d = c - v;
    const double h = d.dot(n);  // signed distance of v to the plane, Eq. 5
    const double w = a * std::exp(-d.squaredNorm() * inv_2c2 - h * h * inv_2s2);
    if (!(w > 0.0)) return;
    sum += w * (v + h * n);  // p_f(v) = v + <c(f) - v, n(f)> n(f)
    k += w;
  }
  Vec3 result(const Vec3& v) const { return k > 0.0 ? Vec3(sum / k) : v; }
};

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1 : static_cast<int>(h);
}

}  // namespace

void check_bilateral_params(const BilateralParams& params) {
  if (!std::isfinite(params.sigma_c) || params.sigma_c <= 0.0)
    throw InvalidInput("bilateral filter: sigma_c must be finite and > 0, got " +
                       std::to_string(params.sigma_c));
  if (!std::isfinite(params.sigma_s) || params.sigma_s <= 0.0)
    throw InvalidInput("bilateral filter: sigma_s must be finite and > 0, got " +
                       std::to_string(params.sigma_s));
}

Vec3 bilateral_predict(const Vec3& v, std::span<const HermiteUnit> units,
                       const BilateralParams& params) {
  Accumulator acc(params);
  for (const HermiteUnit& u : units) acc.add(v, u.center, u.normal, u.area);
  return acc.result(v);
}

Vec3 bilateral_predict(const PatchComplex& complex, const Vec3& v,
                       std::span<const FaceRef> faces, const BilateralParams& params) {
  Accumulator acc(params);
  for (const FaceRef f : faces) {
    const Tri t = complex.face_points(f);
    const Vec3& a = complex.position(t[0]);
    const Vec3& b = complex.position(t[1]);
    const Vec3& c = complex.position(t[2]);
    const Vec3 cr = triangle_cross(a, b, c);
    const double n2 = cr.norm();
    if (!(n2 > 0.0)) continue;
    acc.add(v, triangle_centroid(a, b, c), cr / n2, 0.5 * n2);
  }
  return acc.result(v);
}

std::vector<PatchId> support_patches(const PatchComplex& complex, PointId p) {
  return complex.patches_around(p);
}

void support_faces(const PatchComplex& complex, const SpatialGrid& grid, PointId p,
                   double radius, std::vector<FaceRef>& out) {
  const std::vector<PatchId> patches = support_patches(complex, p);
  if (patches.empty()) return;
  grid.faces_within(complex, complex.position(p), radius, out, patches);
}

FilterPassReport bilateral_pass(PatchComplex& complex, const BilateralParams& params,
                                const FilterPassOptions& options) {
  check_bilateral_params(params);
  const std::size_t n = static_cast<std::size_t>(complex.points_size());
  if (!options.move_mask.empty() && options.move_mask.size() != n)
    throw InvalidInput("bilateral_pass: move_mask has " +
                       std::to_string(options.move_mask.size()) + " entries, the complex has " +
                       std::to_string(n) + " points");
  std::vector<PointId> selected;
  selected.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!options.move_mask.empty() && options.move_mask[i] == 0) continue;
    if (complex.users(static_cast<PointId>(i)).empty()) continue;
    selected.push_back(static_cast<PointId>(i));
  }
  FilterPassReport report;
  if (selected.empty()) return report;

  const double radius = 2.0 * params.sigma_c;
  const SpatialGrid grid(complex, radius);
  std::vector<Vec3> predicted(selected.size());
  std::vector<char> supported(selected.size(), 0);

  const PatchComplex& cc = complex;
  auto work = [&](std::size_t begin, std::size_t end) {
    std::vector<FaceRef> faces;
    faces.reserve(256);
    for (std::size_t k = begin; k < end; ++k) {
      const PointId p = selected[k];
      faces.clear();
      support_faces(cc, grid, p, radius, faces);
      supported[k] = faces.empty() ? 0 : 1;
      predicted[k] = bilateral_predict(cc, cc.position(p), faces, params);
    }
  };
  const int threads =
      std::min<int>(resolve_threads(options.threads), static_cast<int>(selected.size()));
  if (threads <= 1) {
    work(0, selected.size());
  } else {
    std::vector<std::thread> pool;
    const std::size_t chunk = (selected.size() + static_cast<std::size_t>(threads) - 1) /
                              static_cast<std::size_t>(threads);
    for (int t = 0; t < threads; ++t) {
      const std::size_t b = static_cast<std::size_t>(t) * chunk;
      const std::size_t e = std::min(selected.size(), b + chunk);
      if (b < e) pool.emplace_back(work, b, e);
    }
    for (auto& th : pool) th.join();
  }

  double total = 0.0;
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const PointId p = selected[k];
    if (!supported[k]) ++report.unsupported;
    const double d = (predicted[k] - complex.position(p)).norm();
    if (predicted[k] != complex.position(p)) ++report.moved;
    total += d;
    report.max_displacement = std::max(report.max_displacement, d);
    complex.set_position(p, predicted[k]);
  }
  report.mean_displacement = total / static_cast<double>(selected.size());
  return report;
}

FilterPassReport bilateral_pass(PatchComplex& complex, const BilateralParams& params,
                                std::span<const char> move_mask) {
  FilterPassOptions options;
  options.move_mask = move_mask;
  return bilateral_pass(complex, params, options);
}

FilterPassReport bilateral_passes(PatchComplex& complex, const BilateralParams& params,
                                  int passes, const FilterPassOptions& options) {
  if (passes < 0)
    throw InvalidInput("bilateral_passes: passes must be >= 0, got " + std::to_string(passes));
  check_bilateral_params(params);
  FilterPassReport last;
  std::size_t moved = 0;
  for (int i = 0; i < passes; ++i) {
    last = bilateral_pass(complex, params, options);
    moved += last.moved;
  }
  last.moved = moved;
  return last;
}

}  // namespace whet
