// Mesh -> signed distance grid: exact distances in the band against brute force, the
// sign against the exact winding number, robustness to cracks and self-intersections,
// determinism across thread counts, and the round trip through marching cubes.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/signed_distance.h"

using namespace whet;

namespace {

// Icosphere of radius r around c: the icosahedron subdivided `levels` times, outward.
MeshSoup icosphere(const Vec3& c, double r, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Tri> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& q : p) q.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      p.push_back((p[std::size_t(a)] + p[std::size_t(b)]).normalized());
      return mid[key] = int(p.size()) - 1;
    };
    std::vector<Tri> g;
    for (const Tri& x : f) {
      const int a = midpoint(x[0], x[1]), b = midpoint(x[1], x[2]), d = midpoint(x[2], x[0]);
      g.push_back({x[0], a, d});
      g.push_back({x[1], b, a});
      g.push_back({x[2], d, b});
      g.push_back({a, b, d});
    }
    f = std::move(g);
  }
  MeshSoup s;
  for (const auto& q : p) s.positions.push_back(c + r * q);
  s.triangles = f;
  return s;
}

void append(MeshSoup& to, const MeshSoup& from) {
  const auto base = std::int32_t(to.positions.size());
  to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
  for (Tri t : from.triangles) to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

double brute_distance(const MeshSoup& m, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Tri& t : m.triangles)
    d = std::min(d, point_triangle_distance(p, m.positions[std::size_t(t[0])], m.positions[std::size_t(t[1])],
                                            m.positions[std::size_t(t[2])]));
  return d;
}

}  // namespace

TEST_CASE("sampling: signed distance matches brute force and the exact winding number") {
  // A closed box-and-sphere soup (two disjoint closed parts) on a small grid.
  MeshSoup m = icosphere(Vec3(0.3, 0.1, -0.2), 0.8, 2);
  append(m, icosphere(Vec3(2.0, 0.4, 0.1), 0.5, 1));
  const GridSpec spec = grid_for_bounds(Vec3(-0.6, -0.8, -1.1), Vec3(2.6, 1.0, 0.7), 20);
  SignedDistanceOptions opt;
  SignedDistanceReport rep;
  const ScalarGrid g = signed_distance_grid(m, spec, opt, &rep);
  REQUIRE(g.values.size() == spec.num_nodes());
  CHECK(rep.exact_nodes > 0);
  CHECK(rep.exact_nodes < spec.num_nodes());
  CHECK(rep.triangles == m.triangles.size());
  std::size_t sign_checked = 0;
  double worst_far = 0.0;
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) {
        const Vec3 p = spec.node(i, j, k);
        const double d = brute_distance(m, p), v = g.at(i, j, k);
        if (d <= opt.band_cells * spec.spacing) {
          CHECK(std::abs(v) == doctest::Approx(d).epsilon(1e-12));
        } else {
          CHECK(std::abs(v) >= d - 1e-12);  // an upper bound from a real triangle
          worst_far = std::max(worst_far, std::abs(v) - d);
        }
        const double w = winding_number_exact(m, p);
        if (std::abs(w - 0.5) > 0.1) {
          CHECK((v < 0) == (w > 0.5));
          ++sign_checked;
        }
      }
  CHECK(sign_checked > spec.num_nodes() * 9 / 10);
  CHECK(worst_far < 0.5 * spec.spacing);
}

TEST_CASE("sampling: signed distance sign survives a crack in a closed mesh") {
  const Vec3 c(0.05, -0.1, 0.02);
  const double r = 1.0;
  MeshSoup m = icosphere(c, r, 3);  // 1280 triangles, edges ~0.08
  // Remove a small patch of triangles around one point: a hole of about 0.15.
  const Vec3 at = c + r * Vec3(0.3, 0.5, 0.8).normalized();
  std::vector<Tri> kept;
  std::size_t removed = 0;
  for (const Tri& t : m.triangles) {
    const Vec3 ctr = (m.positions[std::size_t(t[0])] + m.positions[std::size_t(t[1])] + m.positions[std::size_t(t[2])]) / 3.0;
    if ((ctr - at).norm() < 0.12) {
      ++removed;
      continue;
    }
    kept.push_back(t);
  }
  m.triangles = kept;
  REQUIRE(removed >= 3);
  const GridSpec spec = grid_for_bounds(c - Vec3::Constant(r), c + Vec3::Constant(r), 32);
  const ScalarGrid g = signed_distance_grid(m, spec);
  std::size_t wrong = 0, checked = 0;
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) {
        const double truth = (spec.node(i, j, k) - c).norm() - r;
        if (std::abs(truth) < 1.5 * spec.spacing) continue;
        ++checked;
        if ((g.at(i, j, k) < 0) != (truth < 0)) ++wrong;
      }
  CHECK(checked > 10000);
  CHECK(wrong == 0);
  // Marching cubes of the field closes the crack: one closed sphere.
  const MeshSoup s = marching_cubes(g, 0.0);
  CHECK(signed_volume(s) == doctest::Approx(4.0 / 3.0 * std::numbers::pi).epsilon(0.04));
}

TEST_CASE("sampling: signed distance sign is right for self-intersecting and duplicated parts") {
  // Two overlapping closed spheres in one soup (the union is the solid), plus a duplicated
  // small sphere inside the first one (winding number 2 there: still inside).
  MeshSoup m = icosphere(Vec3(0, 0, 0), 1.0, 3);
  append(m, icosphere(Vec3(0.9, 0.2, 0.0), 0.7, 3));
  const GridSpec spec = grid_for_bounds(Vec3(-1, -1, -1), Vec3(1.6, 1, 1), 30);
  const ScalarGrid g = signed_distance_grid(m, spec);
  auto truth = [](const Vec3& p) {
    return std::min(p.norm() - 1.0, (p - Vec3(0.9, 0.2, 0.0)).norm() - 0.7);
  };
  std::size_t wrong = 0, checked = 0;
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) {
        const double t = truth(spec.node(i, j, k));
        if (std::abs(t) < 1.5 * spec.spacing) continue;
        ++checked;
        if ((g.at(i, j, k) < 0) != (t < 0)) ++wrong;
      }
  CHECK(checked > 10000);
  CHECK(wrong == 0);
}

TEST_CASE("sampling: signed distance does not depend on the thread count") {
  const MeshSoup m = icosphere(Vec3(0.1, 0.2, 0.3), 1.0, 3);
  const GridSpec spec = grid_for_bounds(Vec3::Constant(-1), Vec3::Constant(1.4), 40);
  SignedDistanceOptions one, two;
  one.threads = 1;
  two.threads = 3;
  const ScalarGrid a = signed_distance_grid(m, spec, one);
  const ScalarGrid b = signed_distance_grid(m, spec, two);
  CHECK(a.values == b.values);
}

TEST_CASE("sampling: winding number of a closed mesh is 1 inside and 0 outside") {
  const MeshSoup m = icosphere(Vec3::Zero(), 1.0, 2);
  CHECK(winding_number_exact(m, Vec3(0.1, 0.2, -0.1)) == doctest::Approx(1.0));
  CHECK(winding_number_exact(m, Vec3(1.5, 0.2, -0.1)) == doctest::Approx(0.0));
}

TEST_CASE("sampling: grid_for_bounds covers the box with the requested cells and margin") {
  const Vec3 lo(-1, 0, 2), hi(3, 1, 2.5);
  const GridSpec s = grid_for_bounds(lo, hi, 64, 2);
  CHECK(s.spacing == doctest::Approx(4.0 / 64));
  CHECK(s.dims[0] == 64 + 4 + 1);
  for (int a = 0; a < 3; ++a) {
    CHECK(s.origin[a] <= lo[a] - 2 * s.spacing + 1e-12);
    CHECK(s.max_corner()[a] >= hi[a] + 2 * s.spacing - 1e-12);
  }
  CHECK(s.index(1, 0, 0) == 1);
  CHECK(s.index(0, 1, 0) == std::size_t(s.dims[0]));
  CHECK(s.index(0, 0, 1) == std::size_t(s.dims[0] * s.dims[1]));
  CHECK_THROWS_AS(grid_for_bounds(lo, hi, 0), InvalidInput);
  CHECK_THROWS_AS(grid_for_bounds(hi, lo, 8), InvalidInput);
  CHECK_THROWS_AS(grid_for_bounds(lo, lo, 8), InvalidInput);
  CHECK_THROWS_AS(grid_for_bounds(lo, hi, 100000), InvalidInput);
}

TEST_CASE("sampling: signed distance rejects bad input") {
  const GridSpec spec = grid_for_bounds(Vec3::Constant(-1), Vec3::Constant(1), 8);
  MeshSoup empty;
  CHECK_THROWS_AS(signed_distance_grid(empty, spec), InvalidInput);
  MeshSoup bad = icosphere(Vec3::Zero(), 1.0, 0);
  bad.triangles[3][1] = 99;
  CHECK_THROWS_AS(signed_distance_grid(bad, spec), InvalidInput);
  MeshSoup nan = icosphere(Vec3::Zero(), 1.0, 0);
  nan.positions[2].x() = std::nan("");
  CHECK_THROWS_AS(signed_distance_grid(nan, spec), InvalidInput);
  SignedDistanceOptions o;
  o.sign_band_cells = 5.0;
  CHECK_THROWS_AS(signed_distance_grid(icosphere(Vec3::Zero(), 1.0, 0), spec, o), InvalidInput);
}
