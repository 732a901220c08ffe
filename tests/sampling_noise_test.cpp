// Seeded Gaussian noise (deterministic, requested sigma, isotropic or along normals) and
// rounded sampling by relaxation inside the grid cells.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "kernel/cell_relaxation.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/noise.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

MeshSoup sampled_sphere(double r, int cells) {
  const GridSpec spec = grid_for_bounds(Vec3::Constant(-r), Vec3::Constant(r), cells);
  ScalarGrid g;
  g.spec = spec;
  g.values.resize(spec.num_nodes());
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) g.at(i, j, k) = spec.node(i, j, k).norm() - r;
  return marching_cubes(g, 0.0);
}

struct BoxSample {
  GridSpec spec;
  MeshSoup mesh;
};

// A rotated box sampled by marching cubes (chamfered edges, no feature on the grid).
BoxSample sampled_box(int cells) {
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(0.2, Vec3::UnitX())).toRotationMatrix();
  const Vec3 half(0.8, 0.6, 0.5);
  BoxSample b;
  b.spec = grid_for_bounds(Vec3::Constant(-1.1), Vec3::Constant(1.1), cells);
  ScalarGrid g;
  g.spec = b.spec;
  g.values.resize(b.spec.num_nodes());
  for (int k = 0; k < b.spec.dims[2]; ++k)
    for (int j = 0; j < b.spec.dims[1]; ++j)
      for (int i = 0; i < b.spec.dims[0]; ++i) {
        const Vec3 q = (R.transpose() * b.spec.node(i, j, k)).cwiseAbs() - half;
        g.at(i, j, k) = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
      }
  b.mesh = marching_cubes(g, 0.0);
  return b;
}

// Total length of the edges whose two triangles turn by more than acos(0.75) (the sharp
// edges of docs metrics), as a fraction of the total edge length.
double sharp_length_fraction(const MeshSoup& m) {
  std::map<std::pair<int, int>, std::vector<Vec3>> normals;
  for (const Tri& t : m.triangles) {
    const Vec3 n = triangle_normal(m.positions[std::size_t(t[0])], m.positions[std::size_t(t[1])],
                                   m.positions[std::size_t(t[2])]);
    for (int c = 0; c < 3; ++c) normals[std::minmax(t[std::size_t(c)], t[std::size_t((c + 1) % 3)])].push_back(n);
  }
  double sharp = 0.0, total = 0.0;
  for (const auto& [e, ns] : normals) {
    const double len = (m.positions[std::size_t(e.first)] - m.positions[std::size_t(e.second)]).norm();
    total += len;
    if (ns.size() == 2 && ns[0].dot(ns[1]) < 0.75) sharp += len;
  }
  return sharp / total;
}

}  // namespace

TEST_CASE("sampling: gaussian stream has mean 0 and variance 1") {
  GaussianStream g(42);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = g.next();
    REQUIRE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
  }
  CHECK(std::abs(sum / n) < 0.01);
  CHECK(sum2 / n == doctest::Approx(1.0).epsilon(0.01));
}

TEST_CASE("sampling: noise is deterministic per seed") {
  const MeshSoup base = sampled_sphere(1.0, 16);
  MeshSoup a = base, b = base, c = base;
  NoiseOptions o;
  o.seed = 7;
  add_gaussian_noise(a, o);
  add_gaussian_noise(b, o);
  o.seed = 8;
  add_gaussian_noise(c, o);
  CHECK(a.positions == b.positions);
  CHECK(a.positions != c.positions);
  CHECK(a.triangles == base.triangles);
  CHECK(a.triangle_patch == base.triangle_patch);
}

TEST_CASE("sampling: isotropic noise has the requested sigma per coordinate") {
  const MeshSoup base = sampled_sphere(1.0, 48);
  REQUIRE(base.positions.size() > 10000);
  MeshSoup m = base;
  NoiseOptions o;
  o.sigma_rel = 0.2;
  o.seed = 3;
  const NoiseReport rep = add_gaussian_noise(m, o);
  CHECK(rep.mean_edge_length == doctest::Approx(mean_edge_length(base)));
  CHECK(rep.sigma == doctest::Approx(0.2 * rep.mean_edge_length));
  CHECK(rep.displaced_points == base.positions.size());
  double sum2[3] = {0, 0, 0}, sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      const double d = m.positions[i][a] - base.positions[i][a];
      sum[a] += d;
      sum2[a] += d * d;
    }
  const double n = double(m.positions.size());
  for (int a = 0; a < 3; ++a) {
    CHECK(std::abs(sum[a] / n) < 0.05 * rep.sigma);
    CHECK(std::sqrt(sum2[a] / n) == doctest::Approx(rep.sigma).epsilon(0.04));
  }
}

TEST_CASE("sampling: noise along normals moves along the vertex normals with sigma") {
  const MeshSoup base = sampled_sphere(1.0, 48);
  MeshSoup m = base;
  NoiseOptions o;
  o.sigma_rel = 0.2;
  o.along_normals = true;
  const NoiseReport rep = add_gaussian_noise(m, o);
  double sum2 = 0.0, tangential = 0.0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 d = m.positions[i] - base.positions[i];
    const Vec3 radial = base.positions[i].normalized();  // the sphere's normal
    sum2 += d.squaredNorm();
    tangential = std::max(tangential, (d - d.dot(radial) * radial).norm() / std::max(d.norm(), 1e-300));
  }
  CHECK(std::sqrt(sum2 / double(m.positions.size())) == doctest::Approx(rep.sigma).epsilon(0.04));
  CHECK(tangential < 0.2);  // vertex normals of a sampled sphere are nearly radial
}

TEST_CASE("sampling: noise keeps an unwelded soup closed and rejects bad options") {
  MeshSoup m = whet::test::cube_soup(3);
  // Unweld: three positions per triangle.
  MeshSoup u;
  for (const Tri& t : m.triangles) {
    const auto b = std::int32_t(u.positions.size());
    for (auto v : t) u.positions.push_back(m.positions[std::size_t(v)]);
    u.triangles.push_back({b, b + 1, b + 2});
  }
  add_gaussian_noise(u, {});
  std::map<std::int32_t, Vec3> moved;  // welded vertex -> its noisy position
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const auto v = m.triangles[f][std::size_t(c)];
      const Vec3& p = u.positions[std::size_t(u.triangles[f][std::size_t(c)])];
      auto [it, fresh] = moved.emplace(v, p);
      if (!fresh) CHECK(it->second == p);
    }
  NoiseOptions bad;
  bad.sigma_rel = -1;
  CHECK_THROWS_AS(add_gaussian_noise(m, bad), InvalidInput);
  m.triangles[0][0] = 1000;
  CHECK_THROWS_AS(add_gaussian_noise(m, {}), InvalidInput);
}

TEST_CASE("sampling: relaxation in cells rounds edges, stays in the cells, keeps topology") {
  const BoxSample b = sampled_box(24);
  MeshSoup r = b.mesh;
  relax_in_cells(r, b.spec, 10);
  CHECK(r.triangles == b.mesh.triangles);
  CHECK(r.triangle_patch == b.mesh.triangle_patch);
  const double h = b.spec.spacing;
  double moved = 0.0;
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    const Vec3 d = r.positions[i] - b.mesh.positions[i];
    CHECK(d.cwiseAbs().maxCoeff() <= 2.0 * h + 1e-12);  // inside the cells of the edge
    moved = std::max(moved, d.norm());
  }
  CHECK(moved > 0.05 * h);
  // Rounded: the sharpest turn between neighbouring triangles gets smaller, and the
  // corners are cut (less volume), by less than a cell layer.
  CHECK(sharp_length_fraction(r) < 0.6 * sharp_length_fraction(b.mesh));
  std::size_t flipped = 0;
  for (const Tri& t : r.triangles) {
    const Vec3 n0 = triangle_cross(b.mesh.positions[std::size_t(t[0])], b.mesh.positions[std::size_t(t[1])],
                                   b.mesh.positions[std::size_t(t[2])]);
    const Vec3 n1 = triangle_cross(r.positions[std::size_t(t[0])], r.positions[std::size_t(t[1])],
                                   r.positions[std::size_t(t[2])]);
    if (n0.dot(n1) < 0) ++flipped;
  }
  CHECK(flipped == 0);
  const double v0 = signed_volume(b.mesh), v1 = signed_volume(r);
  CHECK(v1 < v0);
  CHECK(v1 > v0 - 0.5 * h * 2.0 * (0.8 * 0.6 + 0.6 * 0.5 + 0.8 * 0.5) * 4.0);
  MeshSoup z = b.mesh;
  relax_in_cells(z, b.spec, 0);
  CHECK(z.positions == b.mesh.positions);
  CHECK_THROWS_AS(relax_in_cells(z, b.spec, -1), InvalidInput);
}

TEST_CASE("sampling: relaxation keeps multi-patch junction curves on their curves") {
  // Two materials with a wall x = 1; the lattice spacing is the grid spacing.
  MeshSoup m = whet::test::two_material_cube_soup(4);
  GridSpec spec;
  spec.spacing = 0.25;
  spec.origin = Vec3::Constant(-1.0);
  spec.dims = {20, 20, 20};
  const MeshSoup before = m;
  relax_in_cells(m, spec, 10);
  CHECK(m.triangles == before.triangles);
  CHECK(m.triangle_patch == before.triangle_patch);
  CHECK(m.patches == before.patches);
  bool moved = false;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    if (before.positions[i].x() == 1.0) {
      // On the junction loop or the wall: stays in the plane x = 1 only for the loop.
      bool on_outer = false;
      for (int a = 1; a < 3; ++a)
        on_outer = on_outer || before.positions[i][a] == 0.0 || before.positions[i][a] == 1.0;
      if (on_outer) CHECK(m.positions[i].x() == doctest::Approx(1.0));
    }
    moved = moved || m.positions[i] != before.positions[i];
  }
  CHECK(moved);
}
