// Welding: exact by default, relative tolerance through a hash grid, deterministic.
#include <doctest/doctest.h>

#include <random>

#include "io/weld.h"
#include "kernel/errors.h"

TEST_CASE("io: exact weld merges only identical coordinates (and -0 with +0)") {
  whet::MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0, 0, 0}, {1, 0, 1e-300}, {1, 0, 0}};
  s.triangles = {{0, 1, 2}, {3, 5, 4}};
  const auto r = whet::weld(s);
  CHECK(r.input_points == 6);
  CHECK(r.output_points == 4);
  CHECK(r.merged_points == 2);
  CHECK(s.triangles[1][0] == 0);
  CHECK(s.triangles[1][1] == 1);
  CHECK(s.triangles[1][2] == 3);  // 1e-300 is not 0: kept apart
  CHECK(r.point_map == std::vector<whet::PointId>{0, 1, 2, 0, 3, 1});
}

TEST_CASE("io: tolerance weld merges within tol x diagonal, deterministically") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0), noise(-1e-7, 1e-7);
  whet::MeshSoup s;
  for (int i = 0; i < 500; ++i) {
    const whet::Vec3 p(u(rng), u(rng), u(rng));
    s.positions.push_back(p);
    s.positions.push_back(p + whet::Vec3(noise(rng), noise(rng), noise(rng)));
  }
  for (int i = 0; i + 2 < 1000; i += 3) s.triangles.push_back({i, i + 1, i + 2});
  whet::MeshSoup a = s, b = s;
  const auto ra = whet::weld(a, {1e-6});
  const auto rb = whet::weld(b, {1e-6});
  CHECK(ra.point_map == rb.point_map);
  CHECK(ra.output_points == 500);  // every pair merged, no two random points that close
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const auto& orig = s.positions[i];
    CHECK((a.positions[static_cast<std::size_t>(ra.point_map[i])] - orig).norm() <= ra.tolerance_abs);
  }
  // A tolerance too small to reach the noise merges nothing.
  whet::MeshSoup c = s;
  CHECK(whet::weld(c, {1e-12}).merged_points == 0);
}

TEST_CASE("io: weld rejects bad tolerances and non-finite points") {
  whet::MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 2}};
  CHECK_THROWS_AS(whet::weld(s, {-1.0}), whet::InvalidInput);
  CHECK_THROWS_AS(whet::weld(s, {std::nan("")}), whet::InvalidInput);
  s.positions[1].x() = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(whet::weld(s), whet::InvalidInput);
}
