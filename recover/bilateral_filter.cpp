// The bilateral filter, Eq. 4-6 of the paper. See recover/bilateral_filter.h.
#include "recover/bilateral_filter.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/parallel.h"

namespace whet {
namespace {

/// Accumulates Eq. 4 and Eq. 6 for one supporting plane (center c, unit normal n, area a).
struct Accumulator {
  Vec3 sum = Vec3::Zero();
  double k = 0.0;
  BilateralWeight weight;

  explicit Accumulator(const BilateralParams& p) : weight(p) {}

  void add(const Vec3& v, const Vec3& c, const Vec3& n, double a) {
    if (!(a > 0.0)) return;
    const Vec3 d = c - v;
    const double h = d.dot(n);  // signed distance of v to the plane, Eq. 5
    const double w = weight(d, h, a);
    if (!(w > 0.0)) return;
    sum += w * (v + h * n);  // p_f(v) = v + <c(f) - v, n(f)> n(f)
    k += w;
  }
  /// The same plane for a point whose own side has unit normal m: a plane of another
  /// side (n.m < cone_cos) predicts the foot of v on the line where the point's tangent
  /// plane (through v, normal m) meets it (FilterPassOptions::own_normal).
  void add_slide(const Vec3& v, const Vec3& c, const Vec3& n, double a, const Vec3& m, double cone_cos,
                 double share) {
    if (!(n.dot(m) < cone_cos)) return add(v, c, n, a);  // bit for bit the paper's step
    if (!(a > 0.0)) return;
    const Vec3 d = c - v;
    const double h = d.dot(n);
    const double w = weight(d, h, a);
    if (!(w > 0.0)) return;
    sum += w * (v + (1.0 - share) * h * n + share * filter_step(h, n, m, cone_cos));
    k += w;
  }
  Vec3 result(const Vec3& v) const { return k > 0.0 ? Vec3(sum / k) : v; }
};

/// The plane of every face slot at the current positions, computed once per pass (the
/// same arithmetic as bilateral_predict(complex, ...) so the sums are bit for bit equal).
struct FacePlanes {
  std::vector<std::size_t> offset;  ///< per patch: first slot; size patches + 1
  std::vector<Vec3> center, normal;
  std::vector<double> area;  ///< 0 for a degenerate or deleted face (no weight)

  explicit FacePlanes(const PatchComplex& complex, int threads) {
    offset.assign(static_cast<std::size_t>(complex.num_patches()) + 1, 0);
    for (PatchId i = 0; i < complex.num_patches(); ++i)
      offset[static_cast<std::size_t>(i) + 1] =
          offset[static_cast<std::size_t>(i)] + static_cast<std::size_t>(complex.patch(i).faces_size());
    center.resize(offset.back());
    normal.resize(offset.back());
    area.assign(offset.back(), 0.0);
    for (PatchId i = 0; i < complex.num_patches(); ++i) {
      const PatchMesh& m = complex.patch(i);
      const std::size_t base = offset[static_cast<std::size_t>(i)];
      parallel_for(static_cast<std::size_t>(m.faces_size()), threads, [&](std::size_t b, std::size_t e) {
        for (std::size_t f = b; f < e; ++f) {
          if (m.is_deleted_face(static_cast<FaceId>(f))) continue;
          const Tri t = m.face_points(static_cast<FaceId>(f));
          const Vec3& a = complex.position(t[0]);
          const Vec3& bb = complex.position(t[1]);
          const Vec3& c = complex.position(t[2]);
          const Vec3 cr = triangle_cross(a, bb, c);
          const double n2 = cr.norm();
          if (!(n2 > 0.0)) continue;
          center[base + f] = triangle_centroid(a, bb, c);
          normal[base + f] = cr / n2;
          area[base + f] = 0.5 * n2;
        }
      }, 1024);
    }
  }
  std::size_t slot(FaceRef f) const {
    return offset[static_cast<std::size_t>(f.patch)] + static_cast<std::size_t>(f.face);
  }
};

/// support_patches() without allocating: the sorted, unique patches of p's users.
void support_patches_into(const PatchComplex& complex, PointId p, std::vector<PatchId>& out) {
  out.clear();
  for (const VertexRef& r : complex.users(p)) out.push_back(r.patch);
  if (out.size() > 1) {
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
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
    const HermiteUnit u = make_hermite_unit(complex, f);
    acc.add(v, u.center, u.normal, u.area);  // a degenerate face has area 0: no weight
  }
  return acc.result(v);
}

std::vector<PatchId> support_patches(const PatchComplex& complex, PointId p) {
  return complex.patches_around(p);
}

void support_faces(const PatchComplex& complex, const SpatialGrid& grid, PointId p,
                   double radius, std::vector<FaceRef>& out) {
  thread_local std::vector<PatchId> patches;  // no allocation per query
  support_patches_into(complex, p, patches);
  if (patches.empty()) return;
  grid.faces_within(complex, complex.position(p), radius, out, patches);
}

namespace {

/// One pass; `grid` (may be null) is rebuilt in place instead of constructed, so the
/// passes of bilateral_passes() reuse its memory.
FilterPassReport filter_pass(PatchComplex& complex, const BilateralParams& params,
                             const FilterPassOptions& options, SpatialGrid* grid);

}  // namespace

FilterPassReport bilateral_pass(PatchComplex& complex, const BilateralParams& params,
                                const FilterPassOptions& options) {
  return filter_pass(complex, params, options, nullptr);
}

namespace {

FilterPassReport filter_pass(PatchComplex& complex, const BilateralParams& params,
                             const FilterPassOptions& options, SpatialGrid* reuse) {
  check_bilateral_params(params);
  const std::size_t n = static_cast<std::size_t>(complex.points_size());
  if (!options.move_mask.empty() && options.move_mask.size() != n)
    throw InvalidInput("bilateral_pass: move_mask has " +
                       std::to_string(options.move_mask.size()) + " entries, the complex has " +
                       std::to_string(n) + " points");
  if (!options.own_normal.empty() && options.own_normal.size() != n)
    throw InvalidInput("bilateral_pass: own_normal has " + std::to_string(options.own_normal.size()) +
                       " entries, the complex has " + std::to_string(n) + " points");
  if (!options.slide_weight.empty() && options.slide_weight.size() != n)
    throw InvalidInput("bilateral_pass: slide_weight has " + std::to_string(options.slide_weight.size()) +
                       " entries, the complex has " + std::to_string(n) + " points");
  if (!options.own_normal.empty() && !(options.slide_cone_cos > -1.0 && options.slide_cone_cos <= 1.0))
    throw InvalidInput("bilateral_pass: slide_cone_cos must be in (-1, 1], got " +
                       std::to_string(options.slide_cone_cos));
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
  SpatialGrid local;
  if (reuse && reuse->cell_width() > 0.0) reuse->rebuild(complex);
  else (reuse ? *reuse : local) = SpatialGrid(complex, radius);
  const SpatialGrid& grid = reuse ? *reuse : local;
  const FacePlanes planes(complex, options.threads);
  std::vector<Vec3> predicted(selected.size());
  std::vector<char> supported(selected.size(), 0);

  const PatchComplex& cc = complex;
  // Jacobi: every prediction reads the positions from before the pass and writes its
  // own slot, so the chunking (and the thread count) cannot change the result.
  parallel_for(selected.size(), options.threads, [&](std::size_t begin, std::size_t end) {
    std::vector<FaceRef> faces;
    std::vector<PatchId> patches;
    faces.reserve(256);
    for (std::size_t k = begin; k < end; ++k) {
      const PointId p = selected[k];
      faces.clear();
      support_patches_into(cc, p, patches);
      const Vec3& v = cc.position(p);
      if (!patches.empty()) grid.faces_within(cc, v, radius, faces, patches);
      supported[k] = faces.empty() ? 0 : 1;
      if (options.on_support) options.on_support(p, v, faces);
      Accumulator acc(params);
      const Vec3 m = options.own_normal.empty() ? Vec3::Zero() : options.own_normal[static_cast<std::size_t>(p)];
      const double share = options.slide_weight.empty() ? 1.0 : options.slide_weight[static_cast<std::size_t>(p)];
      const bool slide = m != Vec3::Zero() && share > 0.0;
      for (const FaceRef f : faces) {
        const std::size_t q = planes.slot(f);
        if (!(planes.area[q] > 0.0)) continue;
        if (slide) acc.add_slide(v, planes.center[q], planes.normal[q], planes.area[q], m, options.slide_cone_cos,
                                 share);
        else acc.add(v, planes.center[q], planes.normal[q], planes.area[q]);
      }
      predicted[k] = acc.result(v);
    }
  });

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

}  // namespace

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
  SpatialGrid grid;  // rebuilt by every pass, its memory kept
  for (int i = 0; i < passes; ++i) {
    last = filter_pass(complex, params, options, &grid);
    moved += last.moved;
  }
  last.moved = moved;
  return last;
}

}  // namespace whet
