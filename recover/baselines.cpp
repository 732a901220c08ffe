// Baseline sharp-feature detectors (Fig. 3 of the paper). See recover/baselines.h.
#include "recover/baselines.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/spatial_grid.h"
#include "recover/bilateral_filter.h"

namespace whet {

std::vector<char> dihedral_sharp_points(const PatchComplex& complex,
                                        const DihedralOptions& options) {
  if (!std::isfinite(options.cos_theta) || options.cos_theta <= -1.0 || options.cos_theta >= 1.0)
    throw InvalidInput("dihedral detector: cos_theta must be in (-1, 1), got " +
                       std::to_string(options.cos_theta));
  struct Entry {
    std::array<PointId, 2> key;
    std::int32_t face;  // index into normals
  };
  std::vector<Vec3> normals;
  std::vector<Entry> entries;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      const auto id = static_cast<std::int32_t>(normals.size());
      normals.push_back(triangle_normal(complex.position(t[0]), complex.position(t[1]),
                                        complex.position(t[2])));
      for (int k = 0; k < 3; ++k) {
        PointId a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
        if (a > b) std::swap(a, b);
        entries.push_back(Entry{{a, b}, id});
      }
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  std::vector<char> sharp(static_cast<std::size_t>(complex.points_size()), 0);
  for (std::size_t b = 0; b < entries.size();) {
    std::size_t e = b + 1;
    while (e < entries.size() && entries[e].key == entries[b].key) ++e;
    bool is_sharp = options.junctions_are_sharp && e - b >= 3;
    for (std::size_t i = b; i < e && !is_sharp; ++i)
      for (std::size_t j = i + 1; j < e && !is_sharp; ++j)
        if (normals[static_cast<std::size_t>(entries[i].face)].dot(
                normals[static_cast<std::size_t>(entries[j].face)]) < options.cos_theta)
          is_sharp = true;
    if (is_sharp) {
      sharp[static_cast<std::size_t>(entries[b].key[0])] = 1;
      sharp[static_cast<std::size_t>(entries[b].key[1])] = 1;
    }
    b = e;
  }
  return sharp;
}

std::vector<char> filtered_dihedral_sharp_points(const PatchComplex& complex,
                                                 const FilteredDihedralOptions& options) {
  const BilateralParams params = absolute_parameters(complex, options.filter);
  PatchComplex copy = complex;
  FilterPassOptions pass;
  pass.threads = options.threads;
  bilateral_passes(copy, params, options.passes, pass);
  return dihedral_sharp_points(copy, options.dihedral);
}

double segment_distance(const Vec3& p, const FeatureSegment& s) {
  const Vec3 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (s.a + t * d - p).norm();
}

CoveragePurity coverage_purity(const PatchComplex& complex, const std::vector<char>& sharp,
                               const std::vector<FeatureSegment>& segments, double spacing,
                               double cover_radius, double purity_radius) {
  if (sharp.size() != static_cast<std::size_t>(complex.points_size()))
    throw InvalidInput("coverage_purity: mask has " + std::to_string(sharp.size()) +
                       " entries, the complex has " + std::to_string(complex.points_size()) +
                       " points");
  for (const double x : {spacing, cover_radius, purity_radius})
    if (!std::isfinite(x) || x <= 0.0)
      throw InvalidInput("coverage_purity: lengths must be finite and > 0, got " +
                         std::to_string(x));
  std::vector<Vec3> pts;
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (sharp[static_cast<std::size_t>(p)] && !complex.users(p).empty())
      pts.push_back(complex.position(p));
  CoveragePurity r;
  r.sharp_points = pts.size();
  std::vector<std::int32_t> near;
  if (!pts.empty()) {
    const PointGrid grid(pts, cover_radius);
    for (const auto& s : segments) {
      const double len = (s.b - s.a).norm();
      const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
      for (int i = 0; i <= n; ++i) {
        const Vec3 q = s.a + (s.b - s.a) * (static_cast<double>(i) / n);
        ++r.samples;
        near.clear();
        // points_within is strict (<); widen by a rounding margin for "within".
        grid.points_within(q, cover_radius * (1.0 + 1e-12), near);
        if (!near.empty()) ++r.covered;
      }
    }
  } else {
    for (const auto& s : segments)
      r.samples += static_cast<std::size_t>(
                       std::max(1, static_cast<int>(std::ceil((s.b - s.a).norm() / spacing)))) + 1;
  }
  // Purity: exact point-segment distances (sharp points x segments).
  for (const auto& p : pts) {
    for (const auto& s : segments)
      if (segment_distance(p, s) <= purity_radius) {
        ++r.pure_points;
        break;
      }
  }
  r.coverage = r.samples ? static_cast<double>(r.covered) / static_cast<double>(r.samples) : 1.0;
  r.purity = pts.empty() ? 1.0 : static_cast<double>(r.pure_points) / static_cast<double>(pts.size());
  return r;
}

}  // namespace whet
