#include "kernel/noise.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/measures.h"

namespace whet {

double GaussianStream::next_uniform() {
  // 53 random bits, shifted into (0, 1] so that log() is finite.
  return double((engine_() >> 11) + 1) * 0x1.0p-53;
}

double GaussianStream::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = next_uniform();
  const double u2 = next_uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

NoiseReport add_gaussian_noise(MeshSoup& mesh, const NoiseOptions& options) {
  if (!(options.sigma_rel >= 0.0) || !std::isfinite(options.sigma_rel))
    throw InvalidInput("add_gaussian_noise: sigma_rel must be a finite number >= 0");
  const std::size_t np = mesh.positions.size();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (std::int32_t v : mesh.triangles[f])
      if (v < 0 || std::size_t(v) >= np)
        throw InvalidInput("add_gaussian_noise: triangle " + std::to_string(f) + " has vertex index " +
                           std::to_string(v) + " out of range");
  NoiseReport report;
  if (mesh.triangles.empty()) return report;
  report.mean_edge_length = mean_edge_length(mesh);
  report.sigma = options.sigma_rel * report.mean_edge_length;

  // Groups of positions with exactly equal coordinates share one displacement.
  std::vector<std::int32_t> sorted(np);
  for (std::size_t i = 0; i < np; ++i) sorted[i] = std::int32_t(i);
  auto less = [&](std::int32_t a, std::int32_t b) {
    const Vec3 &p = mesh.positions[std::size_t(a)], &q = mesh.positions[std::size_t(b)];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(sorted.begin(), sorted.end(), less);
  std::vector<std::int32_t> group(np, -1);
  std::int32_t groups = 0;
  for (std::size_t m = 0; m < np; ++m) {
    if (m > 0 && mesh.positions[std::size_t(sorted[m])] == mesh.positions[std::size_t(sorted[m - 1])])
      group[std::size_t(sorted[m])] = group[std::size_t(sorted[m - 1])];
    else
      group[std::size_t(sorted[m])] = groups++;
  }
  // Visit groups in order of first use by the triangles (independent of the sort).
  std::vector<std::int32_t> rank(std::size_t(groups), -1);
  std::vector<std::int32_t> order;
  for (const Tri& t : mesh.triangles)
    for (std::int32_t v : t) {
      const std::int32_t g = group[std::size_t(v)];
      if (rank[std::size_t(g)] < 0) {
        rank[std::size_t(g)] = std::int32_t(order.size());
        order.push_back(g);
      }
    }
  std::vector<Vec3> normal;
  if (options.along_normals) {
    normal.assign(std::size_t(groups), Vec3::Zero());
    for (const Tri& t : mesh.triangles) {
      const Vec3 c = triangle_cross(mesh.positions[std::size_t(t[0])], mesh.positions[std::size_t(t[1])],
                                    mesh.positions[std::size_t(t[2])]);
      for (std::int32_t v : t) normal[std::size_t(group[std::size_t(v)])] += c;
    }
  }
  std::vector<Vec3> offset(std::size_t(groups), Vec3::Zero());
  GaussianStream rng(options.seed);
  for (std::int32_t g : order) {
    if (options.along_normals) {
      const double z = rng.next();
      const double len = normal[std::size_t(g)].norm();
      if (len > 0) offset[std::size_t(g)] = (report.sigma * z / len) * normal[std::size_t(g)];
    } else {
      const double x = rng.next(), y = rng.next(), z = rng.next();
      offset[std::size_t(g)] = report.sigma * Vec3(x, y, z);
    }
  }
  for (std::size_t i = 0; i < np; ++i) {
    if (rank[std::size_t(group[i])] < 0) continue;  // not used by any triangle
    mesh.positions[i] += offset[std::size_t(group[i])];
  }
  report.displaced_points = order.size();
  return report;
}

}  // namespace whet
