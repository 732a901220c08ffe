#pragma once
// Generators of hostile meshes for tests/hostile_mesh_test.cpp: the inputs other tools
// hand to whetstone (needles and caps, holes, duplicated and flipped faces, coincident
// points, zero-area triangles, shells of very different sizes, huge offsets and scales,
// a single triangle, nothing at all). Each returns a MeshSoup; the base model is a
// marching-cubes box (a feature-insensitive sampling with 12 sharp edges).
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "kernel/grid.h"
#include "kernel/marching_cubes.h"
#include "kernel/mesh_soup.h"

namespace whet::hostile {

/// Marching cubes of the box [-0.5, 0.5]^3 rotated generically, `cells` cells along the
/// grid's side (about 1.6 / cells apart), then scaled by `scale` and moved by `offset`.
inline Eigen::Matrix3d box_rotation() {
  return (Eigen::AngleAxisd(0.5, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Vec3::UnitX()))
      .toRotationMatrix();
}

inline MeshSoup sampled_box(int cells = 12, double scale = 1.0, const Vec3& offset = Vec3::Zero()) {
  const Eigen::Matrix3d R = box_rotation();
  ScalarGrid g;
  g.spec = grid_for_bounds(Vec3::Constant(-0.87), Vec3::Constant(0.87), cells, 2);
  g.values.resize(g.spec.num_nodes());
  for (int k = 0; k < g.spec.dims[2]; ++k)
    for (int j = 0; j < g.spec.dims[1]; ++j)
      for (int i = 0; i < g.spec.dims[0]; ++i) {
        const Vec3 q = (R.transpose() * g.spec.node(i, j, k)).cwiseAbs() - Vec3::Constant(0.5);
        g.at(i, j, k) = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
      }
  MeshSoup s = marching_cubes(g, 0.0);
  for (auto& p : s.positions) p = p * scale + offset;
  return s;
}

/// The exact box that sampled_box(cells, scale, offset) samples: 12 outward triangles
/// (the ground truth for flip counts: the sampled input itself is chamfered, so a
/// recovered edge lies where the input's nearest triangle belongs to the other face).
inline MeshSoup exact_box(double scale = 1.0, const Vec3& offset = Vec3::Zero()) {
  const Eigen::Matrix3d R = box_rotation();
  MeshSoup s;
  for (int c = 0; c < 8; ++c)
    s.positions.push_back(scale * (R * Vec3(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5)) + offset);
  // Corner c has bit 0 = +x, bit 1 = +y, bit 2 = +z; each face as two outward triangles.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

/// The axis-aligned box [0,1]^3 whose faces are nu x nv grids of quads, each quad split
/// around an extra point at (0.5, cap_height) of the quad (four triangles: with a small
/// cap_height, the one on the quad's first edge is a cap, its neighbours are needles).
/// nu >> nv gives needles without the extra point (cap_height < 0: two triangles per quad).
inline MeshSoup needle_cap_box(int nu, int nv, double cap_height) {
  MeshSoup s;
  s.patches = {{"box", "outside", "steel"}};
  auto add = [&](const Vec3& p) {
    s.positions.push_back(p);
    return static_cast<std::int32_t>(s.positions.size() - 1);
  };
  // Each face: origin o and axes u, v with u x v pointing outwards; points are shared
  // only inside a face, so the six faces are welded by the caller (exact coordinates).
  const Vec3 O[6] = {{0, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}};
  const Vec3 U[6] = {{0, 1, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}};
  const Vec3 V[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int f = 0; f < 6; ++f) {
    std::vector<std::int32_t> grid;
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) grid.push_back(add(O[f] + U[f] * (double(i) / nu) + V[f] * (double(j) / nv)));
    auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j * (nu + 1) + i)]; };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const auto a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        if (cap_height < 0) {
          s.triangles.push_back({a, b, c});
          s.triangles.push_back({a, c, d});
        } else {
          const auto m = add(O[f] + U[f] * ((i + 0.5) / nu) + V[f] * ((j + cap_height) / nv));
          s.triangles.push_back({a, b, m});
          s.triangles.push_back({b, c, m});
          s.triangles.push_back({c, d, m});
          s.triangles.push_back({d, a, m});
        }
      }
  }
  s.triangle_patch.assign(s.triangles.size(), 0);
  return s;
}

/// Removes every `period`-th triangle (holes; the result has open boundaries).
inline MeshSoup with_holes(MeshSoup s, std::size_t period) {
  MeshSoup out = s;
  out.triangles.clear();
  out.triangle_patch.clear();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (t % period == period / 2) continue;
    out.triangles.push_back(s.triangles[t]);
    if (!s.triangle_patch.empty()) out.triangle_patch.push_back(s.triangle_patch[t]);
  }
  return out;
}

/// Only the triangles whose centroid has x < cut: an open surface (one big boundary).
inline MeshSoup clipped(const MeshSoup& s, double cut) {
  MeshSoup out = s;
  out.triangles.clear();
  out.triangle_patch.clear();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tri = s.triangles[t];
    const double x = (s.positions[tri[0]].x() + s.positions[tri[1]].x() + s.positions[tri[2]].x()) / 3.0;
    if (x >= cut) continue;
    out.triangles.push_back(tri);
    if (!s.triangle_patch.empty()) out.triangle_patch.push_back(s.triangle_patch[t]);
  }
  return out;
}

/// Every `dup_period`-th triangle repeated (same corners, rotated order) and every
/// `flip_period`-th triangle flipped (two corners swapped): duplicated and
/// inconsistently oriented faces.
inline MeshSoup duplicated_and_flipped(MeshSoup s, std::size_t dup_period, std::size_t flip_period) {
  const std::size_t n = s.triangles.size();
  for (std::size_t t = 0; t < n; ++t) {
    if (t % flip_period == 0) std::swap(s.triangles[t][1], s.triangles[t][2]);
    if (t % dup_period == 1) {
      const auto tri = s.triangles[t];
      s.triangles.push_back({tri[1], tri[2], tri[0]});
      if (!s.triangle_patch.empty()) s.triangle_patch.push_back(s.triangle_patch[t]);
    }
  }
  return s;
}

/// Every triangle with its own three points (an unwelded soup: coincident points).
inline MeshSoup unwelded(const MeshSoup& s) {
  MeshSoup out;
  out.patches = s.patches;
  out.triangle_patch = s.triangle_patch;
  for (const auto& t : s.triangles) {
    const auto base = static_cast<std::int32_t>(out.positions.size());
    for (int c = 0; c < 3; ++c) out.positions.push_back(s.positions[t[c]]);
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

/// Near-coincident points: each point duplicated at a distance of `eps` (relative to
/// 1) and every `period`-th triangle moved onto the duplicates (a crack of width eps).
inline MeshSoup near_coincident(MeshSoup s, double eps, std::size_t period) {
  const std::size_t np = s.positions.size();
  for (std::size_t p = 0; p < np; ++p) s.positions.push_back(s.positions[p] + Vec3(eps, -eps, eps));
  for (std::size_t t = 0; t < s.triangles.size(); t += period)
    for (auto& i : s.triangles[t]) i += static_cast<std::int32_t>(np);
  return s;
}

/// Zero-area triangles: for every `period`-th triangle, a new point exactly at the
/// midpoint of its first edge and the sliver (a, b, midpoint) added; plus, with
/// near_zero, a sliver whose midpoint is lifted by 1e-9 of the edge (not exactly zero).
inline MeshSoup with_zero_area(MeshSoup s, std::size_t period, bool near_zero) {
  const std::size_t n = s.triangles.size();
  for (std::size_t t = 0; t < n; t += period) {
    const auto tri = s.triangles[t];
    const Vec3 a = s.positions[tri[0]], b = s.positions[tri[1]];
    Vec3 m = 0.5 * (a + b);
    if (near_zero) m += 1e-9 * (b - a).norm() * (b - a).unitOrthogonal();
    s.positions.push_back(m);
    s.triangles.push_back({tri[1], tri[0], static_cast<std::int32_t>(s.positions.size() - 1)});
    if (!s.triangle_patch.empty()) s.triangle_patch.push_back(s.triangle_patch[t]);
  }
  return s;
}

/// Appends soup b to a (labels: both unlabelled or both labelled).
inline MeshSoup concatenated(MeshSoup a, const MeshSoup& b) {
  const auto base = static_cast<std::int32_t>(a.positions.size());
  const auto pbase = static_cast<std::int32_t>(a.patches.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  for (const auto l : b.triangle_patch) a.triangle_patch.push_back(l + pbase);
  a.patches.insert(a.patches.end(), b.patches.begin(), b.patches.end());
  return a;
}

/// One triangle.
inline MeshSoup single_triangle() {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 2}};
  return s;
}

}  // namespace whet::hostile
