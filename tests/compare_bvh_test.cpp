// The AabbTree / TriangleBvh against brute force.
#include <doctest/doctest.h>

#include <random>

#include "kernel/bvh.h"
#include "kernel/measures.h"

using whet::Vec3;

TEST_CASE("compare: BVH closest triangle agrees with brute force on random points") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<Vec3> pos;
  std::vector<whet::Tri> tris;
  for (int f = 0; f < 600; ++f) {
    const Vec3 c(uni(rng), uni(rng), uni(rng));
    const auto base = static_cast<int>(pos.size());
    for (int k = 0; k < 3; ++k) pos.push_back(c + 0.05 * Vec3(uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5));
    tris.push_back({base, base + 1, base + 2});
  }
  // shared vertices and exact ties: a fan of triangles around one point
  const auto hub = static_cast<int>(pos.size());
  pos.push_back(Vec3(0.5, 0.5, 0.5));
  for (int k = 0; k < 6; ++k) {
    pos.push_back(Vec3(0.5 + std::cos(k), 0.5 + std::sin(k), 0.5) * 1.0);
    if (k > 0) tris.push_back({hub, hub + k, hub + k + 1});
  }
  const whet::TriangleBvh bvh(pos, tris);
  for (int i = 0; i < 3000; ++i) {
    const double spread = i % 10 == 0 ? 5.0 : 1.2;
    const Vec3 p = Vec3(uni(rng), uni(rng), uni(rng)) * spread - Vec3::Constant((spread - 1.0) / 2);
    const Vec3 q = i % 7 == 0 ? Vec3(0.5, 0.5, 0.5) : p;  // the hub: many exact ties
    double best = std::numeric_limits<double>::infinity();
    int face = -1;
    for (std::size_t f = 0; f < tris.size(); ++f) {
      const double d = whet::point_triangle_distance(q, pos[tris[f][0]], pos[tris[f][1]], pos[tris[f][2]]);
      if (d < best) {
        best = d;
        face = static_cast<int>(f);
      }
    }
    const whet::ClosestPoint c = bvh.closest(q);
    CHECK(c.distance == best);
    CHECK(c.face == face);
    CHECK(bvh.distance(q) == best);
    CHECK((c.point - q).norm() == doctest::Approx(best).epsilon(1e-12));
  }
}

TEST_CASE("compare: BVH overlap query reports exactly the overlapping boxes") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<whet::Aabb> boxes(400);
  for (auto& b : boxes) {
    const Vec3 c(uni(rng), uni(rng), uni(rng));
    b.extend(c);
    b.extend(c + 0.1 * Vec3(uni(rng), uni(rng), uni(rng)));
  }
  const whet::AabbTree tree(boxes);
  for (int q = 0; q < 200; ++q) {
    whet::Aabb query;
    const Vec3 c(uni(rng), uni(rng), uni(rng));
    query.extend(c);
    query.extend(c + 0.2 * Vec3(uni(rng), uni(rng), uni(rng)));
    std::vector<int> got, want;
    tree.for_each_overlap(query, [&](std::int32_t i) { got.push_back(i); });
    for (int i = 0; i < 400; ++i)
      if (boxes[static_cast<std::size_t>(i)].overlaps(query)) want.push_back(i);
    std::sort(got.begin(), got.end());
    CHECK(got == want);
  }
  const whet::AabbTree empty;
  CHECK(empty.nearest(Vec3::Zero(), [](std::int32_t) { return 0.0; }).index == whet::kInvalid);
}
