// Crossings beyond a shared point and folds across a shared edge (task si14).
#include "kernel/shared_point_crossings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "kernel/errors.h"
#include "kernel/parallel.h"
#include "kernel/triangle_intersection.h"

namespace whet {

double edge_wedge_deg(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 e = b - a;
  const double ee = e.squaredNorm();
  if (!(ee > 0.0)) return 180.0;
  const Vec3 u = (c - a) - ((c - a).dot(e) / ee) * e;
  const Vec3 v = (d - a) - ((d - a).dot(e) / ee) * e;
  if (!(u.squaredNorm() > 0.0) || !(v.squaredNorm() > 0.0)) return 180.0;
  return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / 3.14159265358979323846;
}

SharedContacts find_shared_contacts(const MeshSoup& soup, double fold_wedge_deg, unsigned threads) {
  if (!(fold_wedge_deg >= 0.0 && fold_wedge_deg < 180.0))
    throw InvalidInput("find_shared_contacts: fold_wedge_deg must be in [0, 180)");
  const std::size_t np = soup.positions.size(), nf = soup.triangles.size();
  const auto P = [&](std::int32_t i) -> const Vec3& { return soup.positions[static_cast<std::size_t>(i)]; };
  std::vector<char> skip(nf, 0);
  std::vector<std::uint32_t> start(np + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const Tri& t = soup.triangles[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= np)
        throw InvalidInput("triangle " + std::to_string(f) + ": point index out of range");
    skip[f] = t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || is_degenerate_triangle(P(t[0]), P(t[1]), P(t[2]));
    if (skip[f]) continue;
    for (int k = 0; k < 3; ++k) ++start[static_cast<std::size_t>(t[k]) + 1];
  }
  for (std::size_t p = 0; p < np; ++p) start[p + 1] += start[p];
  std::vector<FaceId> around(start[np]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < nf; ++f) {
      if (skip[f]) continue;
      for (int k = 0; k < 3; ++k) around[fill[static_cast<std::size_t>(soup.triangles[f][k])]++] = static_cast<FaceId>(f);
    }
  }
  std::vector<std::vector<std::pair<FaceId, FaceId>>> crossings(np), folds(np);
  parallel_for(np, static_cast<int>(threads), [&](std::size_t b, std::size_t e) {
    for (std::size_t p = b; p < e; ++p) {
      for (std::uint32_t x = start[p]; x < start[p + 1]; ++x) {
        for (std::uint32_t y = x + 1; y < start[p + 1]; ++y) {
          FaceId i = around[x], j = around[y];
          if (i > j) std::swap(i, j);
          const Tri& ti = soup.triangles[static_cast<std::size_t>(i)];
          const Tri& tj = soup.triangles[static_cast<std::size_t>(j)];
          int shared = 0;
          std::int32_t other = -1;  // the second shared point, if any
          for (int u = 0; u < 3; ++u)
            for (int v = 0; v < 3; ++v)
              if (ti[u] == tj[v]) {
                ++shared;
                if (ti[u] != static_cast<std::int32_t>(p)) other = ti[u];
              }
          const std::array<Vec3, 3> a{P(ti[0]), P(ti[1]), P(ti[2])};
          const std::array<Vec3, 3> c{P(tj[0]), P(tj[1]), P(tj[2])};
          if (shared == 1) {
            if (triangles_intersect(a, c)) crossings[p].push_back({i, j});
          } else if (shared == 2 && other > static_cast<std::int32_t>(p)) {  // once, at the lower point
            std::int32_t ci = -1, dj = -1;
            for (int u = 0; u < 3; ++u) {
              if (ti[u] != static_cast<std::int32_t>(p) && ti[u] != other) ci = ti[u];
              if (tj[u] != static_cast<std::int32_t>(p) && tj[u] != other) dj = tj[u];
            }
            if (triangles_intersect(a, c) ||
                edge_wedge_deg(P(static_cast<std::int32_t>(p)), P(other), P(ci), P(dj)) < fold_wedge_deg)
              folds[p].push_back({i, j});
          }
        }
      }
    }
  }, 256);
  SharedContacts out;
  for (std::size_t p = 0; p < np; ++p) {
    out.point_crossings.insert(out.point_crossings.end(), crossings[p].begin(), crossings[p].end());
    out.edge_folds.insert(out.edge_folds.end(), folds[p].begin(), folds[p].end());
  }
  std::sort(out.point_crossings.begin(), out.point_crossings.end());
  std::sort(out.edge_folds.begin(), out.edge_folds.end());
  return out;
}

}  // namespace whet
