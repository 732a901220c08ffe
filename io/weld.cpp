#include "io/weld.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>

#include "kernel/errors.h"
#include "kernel/measures.h"

namespace whet {

namespace {

struct KeyHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (auto v : k) {
      h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

std::int64_t exact_bits(double x) {
  if (x == 0.0) x = 0.0;  // -0 -> +0
  std::int64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Bounding box of all points (unused ones too, so the tolerance is well defined).
double all_points_diagonal(const MeshSoup& soup) {
  BoundingBox box;
  for (const auto& p : soup.positions) box.extend(p);
  return box.diagonal();
}

}  // namespace

WeldReport weld(MeshSoup& soup, const WeldOptions& options) {
  if (!(options.tolerance_rel >= 0.0) || !std::isfinite(options.tolerance_rel))
    throw InvalidInput("weld tolerance must be a finite number >= 0, got " +
                       std::to_string(options.tolerance_rel));
  for (std::size_t i = 0; i < soup.positions.size(); ++i)
    if (!soup.positions[i].allFinite())
      throw InvalidInput("weld: point " + std::to_string(i) + " has a non-finite coordinate");

  WeldReport report;
  const std::size_t n = soup.positions.size();
  report.input_points = n;
  report.point_map.assign(n, kInvalid);
  std::vector<Vec3> out;
  out.reserve(n);

  const double diagonal = all_points_diagonal(soup);
  // Finite coordinates can still span more than DBL_MAX (fuzz_ply: 0 * inf = NaN took the
  // grid path and NaN reached a double -> int64 conversion, undefined).
  if (options.tolerance_rel > 0.0 && !std::isfinite(diagonal))
    throw InvalidInput("weld: the bounding-box diagonal overflows a double; a relative weld "
                       "tolerance cannot be applied");
  const double tol = options.tolerance_rel > 0.0 ? options.tolerance_rel * diagonal : 0.0;
  report.tolerance_abs = tol;
  using Key = std::array<std::int64_t, 3>;
  // Grid cell of a coordinate, clamped so that the conversion is always defined (points
  // within tol still land in the same or adjacent cells: clamping only merges far cells).
  auto cell = [tol](double v) {
    const double c = std::floor(v / tol);
    return static_cast<std::int64_t>(std::clamp(c, -4.0e18, 4.0e18));
  };
  if (tol <= 0.0) {
    std::unordered_map<Key, PointId, KeyHash> seen;
    seen.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& p = soup.positions[i];
      const Key k{exact_bits(p.x()), exact_bits(p.y()), exact_bits(p.z())};
      auto [it, inserted] = seen.try_emplace(k, static_cast<PointId>(out.size()));
      if (inserted) out.push_back(p);
      report.point_map[i] = it->second;
    }
  } else {
    std::unordered_map<Key, std::vector<PointId>, KeyHash> grid;
    grid.reserve(n);
    const double tol2 = tol * tol;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& p = soup.positions[i];
      const Key c{cell(p.x()), cell(p.y()), cell(p.z())};
      PointId found = kInvalid;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            auto it = grid.find(Key{c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == grid.end()) continue;
            for (PointId r : it->second)
              if ((out[static_cast<std::size_t>(r)] - p).squaredNorm() <= tol2 &&
                  (found == kInvalid || r < found))
                found = r;
          }
      if (found == kInvalid) {
        found = static_cast<PointId>(out.size());
        out.push_back(p);
        grid[c].push_back(found);
      }
      report.point_map[i] = found;
    }
  }
  for (auto& t : soup.triangles)
    for (auto& v : t)
      if (v >= 0 && static_cast<std::size_t>(v) < n) v = report.point_map[static_cast<std::size_t>(v)];
  soup.positions = std::move(out);
  report.output_points = soup.positions.size();
  report.merged_points = n - report.output_points;
  return report;
}

}  // namespace whet
