// Bilateral sharp-feature recognition, Sec. 3 of the paper. See recover/recognition.h.
#include "recover/recognition.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <thread>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/parallel.h"
#include "kernel/patch_orientation.h"
#include "kernel/spatial_grid.h"
#include "recover/bilateral_filter.h"
#include "recover/laplacian_relaxation.h"
#include "recover/recognition_sides.h"
#include "recover/recognition_tau.h"

namespace whet {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1 : static_cast<int>(h);
}

/// Runs fn(begin, end) over sub-ranges of [0, n) (kernel/parallel.h; every caller writes
/// per-index outputs, so the result does not depend on the thread count).
template <class Fn>
void parallel_chunks(std::size_t n, int threads, Fn&& fn) {
  parallel_for(n, threads, std::forward<Fn>(fn), 64);
}

void check_option(bool ok, const std::string& message) {
  if (!ok) throw InvalidInput("recognition option " + message);
}

std::array<PointId, 2> edge_key(PointId a, PointId b) {
  return a < b ? std::array<PointId, 2>{a, b} : std::array<PointId, 2>{b, a};
}

void sort_unique(std::vector<std::array<PointId, 2>>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Unmarks sharp points with fewer than `min_neighbours` other sharp points within
/// `radius` (at the input positions; decisions on the unpruned mask, Jacobi style).
/// Returns how many were unmarked.
std::size_t prune_isolated(const PatchComplex& complex, double radius, int min_neighbours,
                           std::vector<char>& sharp) {
  std::vector<Vec3> pts;
  std::vector<PointId> ids;
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (sharp[static_cast<std::size_t>(p)] && !complex.users(p).empty()) {
      pts.push_back(complex.position(p));
      ids.push_back(p);
    }
  if (pts.empty()) return 0;
  const PointGrid grid(pts, radius);
  std::vector<std::int32_t> near;
  std::vector<PointId> drop;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    near.clear();
    grid.points_within(pts[i], radius, near);
    if (static_cast<int>(near.size()) - 1 < min_neighbours) drop.push_back(ids[i]);
  }
  for (PointId p : drop) sharp[static_cast<std::size_t>(p)] = 0;
  return drop.size();
}

}  // namespace

bool SharpRegions::is_sharp_region_edge(PointId a, PointId b) const {
  return std::binary_search(sharp_region_edges.begin(), sharp_region_edges.end(),
                            edge_key(a, b));
}

std::size_t SharpRegions::num_sharp_points() const {
  return static_cast<std::size_t>(std::count_if(sharp_point.begin(), sharp_point.end(),
                                                [](char c) { return c != 0; }));
}

std::vector<double> compute_tau(const PatchComplex& complex, double radius,
                                double degenerate_min_angle_deg,
                                double degenerate_max_angle_deg, int threads,
                                std::size_t* degenerate_faces) {
  TauOptions o;
  o.degenerate_min_angle_deg = degenerate_min_angle_deg;
  o.degenerate_max_angle_deg = degenerate_max_angle_deg;
  o.threads = threads;
  return compute_tau(complex, radius, o, degenerate_faces);
}

namespace recognition_detail {

RecognitionTauNormals tau_face_normals(const PatchComplex& complex, const TauOptions& options) {
  const double deg = std::numbers::pi / 180.0;
  const double min_angle = options.degenerate_min_angle_deg * deg;
  const double max_angle = options.degenerate_max_angle_deg * deg;
  const int threads = options.threads;
  RecognitionTauNormals out;
  // Per face (patch offsets into flat arrays): unit normal, and whether it takes part.
  auto& offset = out.offset;
  offset.assign(static_cast<std::size_t>(complex.num_patches()) + 1, 0);
  for (PatchId i = 0; i < complex.num_patches(); ++i)
    offset[static_cast<std::size_t>(i) + 1] =
        offset[static_cast<std::size_t>(i)] +
        static_cast<std::size_t>(complex.patch(i).faces_size());
  auto& normal = out.normal;
  auto& usable = out.usable;
  normal.assign(offset.back(), Vec3::Zero());
  usable.assign(offset.back(), 0);
  std::size_t degenerate = 0;
  // Normals oriented consistently across seams where the builder cut an inverted piece
  // off (kernel/patch_orientation.h): such a seam is not a 180-degree fold.
  const auto seam_sign = seam_consistent_face_signs(complex);
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      const Vec3& a = complex.position(t[0]);
      const Vec3& b = complex.position(t[1]);
      const Vec3& c = complex.position(t[2]);
      const std::size_t k = offset[static_cast<std::size_t>(i)] + static_cast<std::size_t>(f);
      const auto ang = triangle_angles(a, b, c);
      const double lo = std::min({ang[0], ang[1], ang[2]});
      const double hi = std::max({ang[0], ang[1], ang[2]});
      const Vec3 n = triangle_normal(a, b, c);
      if (lo < min_angle || hi > max_angle || n.squaredNorm() == 0.0) {
        ++degenerate;
        continue;
      }
      normal[k] = seam_sign[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] * n;
      usable[k] = 1;
    }
  }
  out.degenerate = degenerate;

  const double ns_radius = options.normal_smoothing_radius;
  if (!std::isfinite(ns_radius) || ns_radius < 0.0)
    throw InvalidInput("compute_tau: normal_smoothing_radius must be finite and >= 0, got " +
                       std::to_string(ns_radius));
  if (ns_radius > 0.0) {
    const SpatialGrid ngrid(complex, ns_radius);
    std::vector<Vec3> smoothed(normal.size(), Vec3::Zero());
    std::vector<double> area(normal.size(), 0.0);
    std::vector<Vec3> centroid(normal.size(), Vec3::Zero());
    for (PatchId i = 0; i < complex.num_patches(); ++i) {
      const PatchMesh& m = complex.patch(i);
      for (FaceId f = 0; f < m.faces_size(); ++f) {
        const std::size_t k = offset[static_cast<std::size_t>(i)] + static_cast<std::size_t>(f);
        if (!usable[k]) continue;
        const Tri t = m.face_points(f);
        area[k] = triangle_area(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
        centroid[k] = triangle_centroid(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      }
    }
    std::vector<std::size_t> jobs;
    for (std::size_t k = 0; k < normal.size(); ++k)
      if (usable[k]) jobs.push_back(k);
    std::vector<PatchId> face_patch(normal.size(), 0);
    for (PatchId i = 0; i < complex.num_patches(); ++i)
      for (std::size_t k = offset[static_cast<std::size_t>(i)]; k < offset[static_cast<std::size_t>(i) + 1]; ++k)
        face_patch[k] = i;
    parallel_chunks(jobs.size(), resolve_threads(threads), [&](std::size_t b, std::size_t e) {
      std::vector<FaceRef> near;
      for (std::size_t j = b; j < e; ++j) {
        const std::size_t k = jobs[j];
        const PatchId only[1] = {face_patch[k]};
        near.clear();
        ngrid.faces_with_centroid_within(complex, centroid[k], ns_radius, near, only);
        Vec3 sum = area[k] * normal[k];
        for (const FaceRef f : near) {
          const std::size_t q = offset[static_cast<std::size_t>(f.patch)] + static_cast<std::size_t>(f.face);
          if (q != k && usable[q]) sum += area[q] * normal[q];
        }
        smoothed[k] = sum.squaredNorm() > 0.0 ? Vec3(sum.normalized()) : normal[k];
      }
    });
    for (std::size_t k : jobs) normal[k] = smoothed[k];
  }
  return out;
}

std::vector<double> evaluate_tau(const PatchComplex& complex, const RecognitionTauNormals& normals,
                                 double radius, const TauOptions& options,
                                 std::vector<std::array<Vec3, 2>>* extreme_pairs) {
  const int min_agreeing = options.min_agreeing;
  const double agree_cos = options.agree_cos;
  const SpatialGrid grid(complex, radius);
  std::vector<double> tau(static_cast<std::size_t>(complex.points_size()), 1.0);
  if (extreme_pairs) extreme_pairs->assign(tau.size(), {Vec3::Zero(), Vec3::Zero()});
  parallel_chunks(tau.size(), resolve_threads(options.threads), [&](std::size_t b, std::size_t e) {
    std::vector<FaceRef> faces;
    std::vector<Vec3> ns, kept;
    std::vector<double> dots;
    faces.reserve(128);
    ns.reserve(128);
    for (std::size_t p = b; p < e; ++p) {
      if (complex.users(static_cast<PointId>(p)).empty()) continue;
      faces.clear();
      support_faces(complex, grid, static_cast<PointId>(p), radius, faces);
      ns.clear();
      for (const FaceRef f : faces) {
        const std::size_t k = normals.index(f);
        if (normals.usable[k]) ns.push_back(normals.normal[k]);
      }
      if (min_agreeing > 0) {
        // Keep the normals that enough others agree with (robust variant).
        const std::size_t n = ns.size();
        dots.assign(n * n, 1.0);
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = i + 1; j < n; ++j) dots[i * n + j] = dots[j * n + i] = ns[i].dot(ns[j]);
        kept.clear();
        for (std::size_t i = 0; i < n; ++i) {
          int agree = 0;
          for (std::size_t j = 0; j < n; ++j)
            if (j != i && dots[i * n + j] >= agree_cos) ++agree;
          if (agree >= min_agreeing) kept.push_back(ns[i]);
        }
        ns.swap(kept);
      }
      double t = 1.0;
      std::size_t bi = 0, bj = 0;
      for (std::size_t i = 0; i < ns.size(); ++i)
        for (std::size_t j = i + 1; j < ns.size(); ++j) {
          const double d = ns[i].dot(ns[j]);
          if (d < t) {
            t = d;
            bi = i;
            bj = j;
          }
        }
      tau[p] = t;
      if (extreme_pairs && t < 1.0) (*extreme_pairs)[p] = {ns[bi], ns[bj]};
    }
  });
  return tau;
}

}  // namespace recognition_detail

std::vector<double> compute_tau(const PatchComplex& complex, double radius,
                                const TauOptions& options, std::size_t* degenerate_faces) {
  if (!std::isfinite(radius) || radius <= 0.0)
    throw InvalidInput("compute_tau: radius must be finite and > 0, got " +
                       std::to_string(radius));
  const auto normals = recognition_detail::tau_face_normals(complex, options);
  if (degenerate_faces) *degenerate_faces = normals.degenerate;
  return recognition_detail::evaluate_tau(complex, normals, radius, options, nullptr);
}

SharpRegions recognize_sharp_features(const PatchComplex& complex,
                                      const RecognitionOptions& options,
                                      RecognitionReport* report) {
  check_option(std::isfinite(options.cos_theta) && options.cos_theta > -1.0 &&
                   options.cos_theta < 1.0,
               "cos_theta must be in (-1, 1), got " + std::to_string(options.cos_theta));
  check_option(options.mollification_passes >= 0,
               "mollification_passes must be >= 0, got " +
                   std::to_string(options.mollification_passes));
  check_option(std::isfinite(options.degenerate_min_angle_deg) &&
                   options.degenerate_min_angle_deg >= 0.0 &&
                   options.degenerate_min_angle_deg < 60.0,
               "degenerate_min_angle_deg must be in [0, 60), got " +
                   std::to_string(options.degenerate_min_angle_deg));
  check_option(std::isfinite(options.degenerate_max_angle_deg) &&
                   options.degenerate_max_angle_deg > 60.0 &&
                   options.degenerate_max_angle_deg <= 180.0,
               "degenerate_max_angle_deg must be in (60, 180], got " +
                   std::to_string(options.degenerate_max_angle_deg));
  check_option(options.tau_min_agreeing >= 0,
               "tau_min_agreeing must be >= 0, got " + std::to_string(options.tau_min_agreeing));
  check_option(std::isfinite(options.agree_cos) && options.agree_cos >= -1.0 &&
                   options.agree_cos <= 1.0,
               "agree_cos must be in [-1, 1], got " + std::to_string(options.agree_cos));
  check_option(std::isfinite(options.normal_smoothing_rel) && options.normal_smoothing_rel >= 0.0,
               "normal_smoothing_rel must be >= 0, got " + std::to_string(options.normal_smoothing_rel));
  check_option(options.area_reference_passes >= 0,
               "area_reference_passes must be >= 0, got " +
                   std::to_string(options.area_reference_passes));
  check_option(std::isfinite(options.edge_stretch_tolerance),
               "edge_stretch_tolerance must be finite, got " +
                   std::to_string(options.edge_stretch_tolerance));
  check_option(options.plain_check_passes >= 0,
               "plain_check_passes must be >= 0, got " + std::to_string(options.plain_check_passes));
  check_option(std::isfinite(options.plain_check_radius_rel) && options.plain_check_radius_rel >= 0.0,
               "plain_check_radius_rel must be >= 0, got " +
                   std::to_string(options.plain_check_radius_rel));
  check_option(std::isfinite(options.feature_side_cos) && options.feature_side_cos > -1.0 &&
                   options.feature_side_cos < 1.0,
               "feature_side_cos must be in (-1, 1), got " + std::to_string(options.feature_side_cos));
  check_option(options.min_sharp_neighbours >= 0,
               "min_sharp_neighbours must be >= 0, got " +
                   std::to_string(options.min_sharp_neighbours));
  check_option(std::isfinite(options.area_growth_tolerance) &&
                   options.area_growth_tolerance >= 0.0,
               "area_growth_tolerance must be >= 0, got " +
                   std::to_string(options.area_growth_tolerance));

  RecognitionReport rep;
  rep.mean_edge = mean_edge_length(complex);
  if (!(rep.mean_edge > 0.0)) throw InvalidInput("recognition: the mesh has no edges");
  const BilateralParams params =
      absolute_parameters(rep.mean_edge, RelativeParameters{options.sigma_c_rel, options.sigma_s_rel});
  rep.sigma_c = params.sigma_c;
  rep.sigma_s = params.sigma_s;

  // 1. Bilateral mollification, on a copy.
  auto t0 = Clock::now();
  PatchComplex mollified = complex;
  FilterPassOptions pass;
  pass.threads = options.threads;
  const int reference_passes = std::min(options.area_reference_passes, options.mollification_passes);
  bilateral_passes(mollified, params, reference_passes, pass);
  const std::vector<Vec3> reference = mollified.positions();  // the area test's "before"
  bilateral_passes(mollified, params, options.mollification_passes - reference_passes, pass);
  rep.seconds_mollify = seconds_since(t0);

  // 2. Sharp vertices, Eq. 8 over faces within sigma_c.
  t0 = Clock::now();
  SharpRegions out;
  TauOptions tau_options;
  tau_options.degenerate_min_angle_deg = options.degenerate_min_angle_deg;
  tau_options.degenerate_max_angle_deg = options.degenerate_max_angle_deg;
  tau_options.min_agreeing = options.tau_min_agreeing;
  tau_options.agree_cos = options.agree_cos;
  tau_options.normal_smoothing_radius = options.normal_smoothing_rel * rep.mean_edge;
  tau_options.threads = options.threads;
  const auto tau_normals = recognition_detail::tau_face_normals(mollified, tau_options);
  rep.degenerate_faces = tau_normals.degenerate;
  std::vector<std::array<Vec3, 2>> extreme_pairs;
  out.tau = recognition_detail::evaluate_tau(mollified, tau_normals, params.sigma_c, tau_options,
                                             options.split_feature_sides ? &extreme_pairs : nullptr);
  out.sharp_point.assign(out.tau.size(), 0);
  for (std::size_t p = 0; p < out.tau.size(); ++p)
    if (out.tau[p] < options.cos_theta) out.sharp_point[p] = 1;
  if (options.plain_check_passes > 0) {
    // The plain mollification: umbrella-Laplacian passes over every point (lambda 0.5,
    // patch-aware and flip-guarded, recover/laplacian_relaxation.h).
    PatchComplex plain = complex;
    LaplacianRelaxationOptions smooth;
    smooth.passes = options.plain_check_passes;
    smooth.lambda = 0.5;
    relax_sharp_points(plain, std::vector<char>(static_cast<std::size_t>(plain.points_size()), 1), smooth);
    const std::vector<double> plain_tau = compute_tau(plain, params.sigma_c, tau_options);
    // A point passes when a point sharp on the plain copy lies within
    // plain_check_radius_rel * ||e|| of it (input positions): the plain mollification may
    // shift or thin the band of a weak crease, but it leaves none on a blend.
    std::vector<Vec3> plain_sharp;
    for (PointId p = 0; p < complex.points_size(); ++p)
      if (plain_tau[static_cast<std::size_t>(p)] < options.cos_theta && !complex.users(p).empty())
        plain_sharp.push_back(complex.position(p));
    const double radius = options.plain_check_radius_rel * rep.mean_edge;
    std::vector<std::int32_t> near;
    const PointGrid grid(plain_sharp, std::max(radius, rep.mean_edge));
    for (PointId p = 0; p < complex.points_size(); ++p) {
      const auto i = static_cast<std::size_t>(p);
      if (!out.sharp_point[i] || plain_tau[i] < options.cos_theta) continue;
      near.clear();
      if (radius > 0.0 && !plain_sharp.empty()) grid.points_within(complex.position(p), radius, near);
      if (near.empty()) {
        out.sharp_point[i] = 0;
        ++rep.unmarked_by_plain_check;
      }
    }
  }
  if (options.min_sharp_neighbours > 0)
    rep.pruned_points = prune_isolated(complex, params.sigma_c, options.min_sharp_neighbours,
                                       out.sharp_point);
  rep.sharp_points = out.num_sharp_points();
  rep.seconds_tau = seconds_since(t0);

  // 3. Pseudo-sharp triangles and edges; the area test; sharp-region edges and faces.
  t0 = Clock::now();
  std::vector<std::array<PointId, 2>> pseudo, unmarked;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      if (!out.sharp_point[static_cast<std::size_t>(t[0])] ||
          !out.sharp_point[static_cast<std::size_t>(t[1])] ||
          !out.sharp_point[static_cast<std::size_t>(t[2])])
        continue;
      ++rep.pseudo_sharp_faces;
      const auto at = [&](int k) { return reference[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])]; };
      const double before = triangle_area(at(0), at(1), at(2));
      const double after = triangle_area(mollified.position(t[0]), mollified.position(t[1]),
                                         mollified.position(t[2]));
      const bool grew = after > (1.0 + options.area_growth_tolerance) * before;
      if (grew) ++rep.unmarked_by_area;
      for (int k = 0; k < 3; ++k) {
        const auto e = edge_key(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]);
        (grew ? unmarked : pseudo).push_back(e);
      }
    }
  }
  sort_unique(pseudo);
  sort_unique(unmarked);
  if (options.edge_stretch_tolerance >= 0.0) {
    std::vector<std::array<PointId, 2>> stretched;
    for (const auto& e : pseudo) {
      const auto i = static_cast<std::size_t>(e[0]), j = static_cast<std::size_t>(e[1]);
      const double before = (reference[i] - reference[j]).norm();
      const double after = (mollified.position(e[0]) - mollified.position(e[1])).norm();
      if (after > (1.0 + options.edge_stretch_tolerance) * before &&
          !std::binary_search(unmarked.begin(), unmarked.end(), e))
        stretched.push_back(e);
    }
    rep.unmarked_by_stretch = stretched.size();
    unmarked.insert(unmarked.end(), stretched.begin(), stretched.end());
    sort_unique(unmarked);
  }
  std::set_difference(pseudo.begin(), pseudo.end(), unmarked.begin(), unmarked.end(),
                      std::back_inserter(out.sharp_region_edges));
  if (options.split_feature_sides) {
    // Feature-side test: drop the edges whose two ends belong to different features.
    const std::vector<char> joining = recognition_detail::edges_joining_features(
        mollified, tau_normals, extreme_pairs, params.sigma_c, options.feature_side_cos,
        out.sharp_region_edges, resolve_threads(options.threads));
    std::size_t kept = 0;
    for (std::size_t i = 0; i < joining.size(); ++i)
      if (!joining[i]) out.sharp_region_edges[kept++] = out.sharp_region_edges[i];
    rep.unmarked_by_sides = out.sharp_region_edges.size() - kept;
    out.sharp_region_edges.resize(kept);
  }
  rep.sharp_region_edges = out.sharp_region_edges.size();

  out.sharp_region_face.resize(static_cast<std::size_t>(complex.num_patches()));
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    auto& flags = out.sharp_region_face[static_cast<std::size_t>(i)];
    flags.assign(static_cast<std::size_t>(m.faces_size()), 0);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      if (out.is_sharp_region_edge(t[0], t[1]) && out.is_sharp_region_edge(t[1], t[2]) &&
          out.is_sharp_region_edge(t[2], t[0])) {
        flags[static_cast<std::size_t>(f)] = 1;
        ++rep.sharp_region_faces;
      }
    }
  }
  rep.seconds_regions = seconds_since(t0);
  if (report) *report = rep;
  return out;
}

}  // namespace whet
