#pragma once
// Small hand-made meshes for the spatial-grid, bilateral-filter and recognition tests.
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <tuple>
#include <vector>

#include "kernel/mesh_soup.h"
#include "kernel/patch_complex.h"

namespace whet::testmesh {

/// Closed box [0, n0 h] x [0, n1 h] x [0, n2 h] with a regular grid of n0 x n1 x n2 cells
/// on its faces (two triangles per square), welded, outward CCW, one patch.
inline MeshSoup box(int n0, int n1, int n2, double h) {
  MeshSoup s;
  std::map<std::tuple<int, int, int>, std::int32_t> ids;
  auto id = [&](std::array<int, 3> q) {
    const auto key = std::make_tuple(q[0], q[1], q[2]);
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    const auto i = static_cast<std::int32_t>(s.positions.size());
    s.positions.push_back(h * Vec3(q[0], q[1], q[2]));
    ids.emplace(key, i);
    return i;
  };
  const std::array<int, 3> n{n0, n1, n2};
  // (fixed axis, at max?, u axis, v axis) with u x v = outward normal.
  struct FaceDef { int a; bool hi; int u; int v; };
  const FaceDef defs[6] = {{2, false, 1, 0}, {2, true, 0, 1}, {0, false, 2, 1},
                           {0, true, 1, 2},  {1, false, 0, 2}, {1, true, 2, 0}};
  for (const auto& d : defs) {
    const auto nu = n[static_cast<std::size_t>(d.u)], nv = n[static_cast<std::size_t>(d.v)];
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        auto corner = [&](int di, int dj) {
          std::array<int, 3> q{};
          q[static_cast<std::size_t>(d.a)] = d.hi ? n[static_cast<std::size_t>(d.a)] : 0;
          q[static_cast<std::size_t>(d.u)] = i + di;
          q[static_cast<std::size_t>(d.v)] = j + dj;
          return id(q);
        };
        const auto p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1), p01 = corner(0, 1);
        s.triangles.push_back({p00, p10, p11});
        s.triangles.push_back({p00, p11, p01});
      }
  }
  return s;
}

/// Flat square [0, n h]^2 in the plane z = 0, normal +z, one open patch.
inline MeshSoup plane(int n, double h) {
  MeshSoup s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back(Vec3(i * h, j * h, 0.0));
  auto at = [&](int i, int j) { return static_cast<std::int32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return s;
}

/// Three labelled sheets ("pages") sharing the spine x = y = 0, z in [0, n h]: page k is
/// the half-plane at angle 2 pi k / 3, width n h. The spine points are common vertices.
inline MeshSoup book(int n, double h) {
  MeshSoup s;
  std::vector<std::int32_t> spine;
  for (int j = 0; j <= n; ++j) {
    spine.push_back(static_cast<std::int32_t>(s.positions.size()));
    s.positions.push_back(Vec3(0.0, 0.0, j * h));
  }
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3.0;
    const Vec3 dir(std::cos(a), std::sin(a), 0.0);
    std::vector<std::int32_t> idx((n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        if (i == 0) {
          idx[static_cast<std::size_t>(j * (n + 1) + i)] = spine[static_cast<std::size_t>(j)];
          continue;
        }
        idx[static_cast<std::size_t>(j * (n + 1) + i)] = static_cast<std::int32_t>(s.positions.size());
        s.positions.push_back(i * h * dir + Vec3(0.0, 0.0, j * h));
      }
    auto at = [&](int i, int j) { return idx[static_cast<std::size_t>(j * (n + 1) + i)]; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        s.triangle_patch.push_back(k);
        s.triangle_patch.push_back(k);
      }
    s.patches.push_back(PatchInfo{"page" + std::to_string(k), "outside", "outside"});
  }
  return s;
}

/// Moves every position by a uniform random offset of at most `amount` per coordinate.
inline void jitter(MeshSoup& s, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (auto& p : s.positions) p += Vec3(u(rng), u(rng), u(rng));
}

/// Applies x -> R x + t.
inline void transform(MeshSoup& s, const Eigen::Matrix3d& r, const Vec3& t) {
  for (auto& p : s.positions) p = r * p + t;
}

/// A fixed non-axis-aligned rotation.
inline Eigen::Matrix3d test_rotation() {
  return (Eigen::AngleAxisd(0.61, Vec3(1.0, 2.0, 3.0).normalized()) *
          Eigen::AngleAxisd(0.37, Vec3(-2.0, 1.0, 0.5).normalized()))
      .toRotationMatrix();
}

}  // namespace whet::testmesh
