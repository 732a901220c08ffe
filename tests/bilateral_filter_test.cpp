// Tests of recover/bilateral_filter.h: Eq. 4-6, patch-aware support (Sec. 2.1), passes.
#include "recover/bilateral_filter.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "recover/parameters.h"
#include "tests/recognition_test_meshes.h"

namespace {
using namespace whet;

/// Eq. 4-6 written out directly from the paper, for comparison.
Vec3 direct_eq4(const Vec3& v, const std::vector<HermiteUnit>& units, double sc, double ss) {
  Vec3 num = Vec3::Zero();
  double k = 0.0;
  for (const auto& u : units) {
    const Vec3 pf = v + (u.center - v).dot(u.normal) * u.normal;                     // Eq. 5
    const double wc = std::exp(-(u.center - v).squaredNorm() / (2.0 * sc * sc));     // Eq. 2
    const double ws = std::exp(-(pf - v).squaredNorm() / (2.0 * ss * ss));           // Eq. 3
    num += pf * u.area * wc * ws;                                                    // Eq. 4
    k += u.area * wc * ws;                                                           // Eq. 6
  }
  return k > 0.0 ? Vec3(num / k) : v;
}

std::vector<HermiteUnit> units_of(const PatchComplex& c, const std::vector<FaceRef>& faces) {
  std::vector<HermiteUnit> u;
  for (const auto f : faces) u.push_back(make_hermite_unit(c, f));
  return u;
}

}  // namespace

TEST_CASE("bilateral: prediction equals a direct evaluation of Eq. 4-6 on random units") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<HermiteUnit> units;
    for (int i = 0; i < 12; ++i) {
      const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
      units.push_back(make_hermite_unit(a, b, c));
    }
    const Vec3 v(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
    const BilateralParams p{0.5 + 0.5 * std::abs(u(rng)), 0.1 + 0.5 * std::abs(u(rng))};
    const Vec3 got = bilateral_predict(v, units, p);
    const Vec3 want = direct_eq4(v, units, p.sigma_c, p.sigma_s);
    CHECK((got - want).norm() < 1e-12);
  }
  // No support: v is returned unchanged.
  const Vec3 v(1, 2, 3);
  CHECK(bilateral_predict(v, std::span<const HermiteUnit>{}, BilateralParams{1.0, 1.0}) == v);
}

TEST_CASE("bilateral: the complex overload matches the unit overload") {
  auto soup = testmesh::box(4, 4, 4, 1.0);
  testmesh::jitter(soup, 0.15, 9);
  const PatchComplex c = PatchComplex::from_soup(soup);
  const BilateralParams p{1.5, 0.5};
  const SpatialGrid grid(c, 2.0 * p.sigma_c);
  std::vector<FaceRef> faces;
  for (PointId q = 0; q < c.points_size(); q += 7) {
    faces.clear();
    support_faces(c, grid, q, 2.0 * p.sigma_c, faces);
    REQUIRE(!faces.empty());
    const Vec3 a = bilateral_predict(c, c.position(q), faces, p);
    const Vec3 b = direct_eq4(c.position(q), units_of(c, faces), p.sigma_c, p.sigma_s);
    CHECK((a - b).norm() < 1e-12);
  }
}

TEST_CASE("bilateral: a vertex on a plane stays on it") {
  auto soup = testmesh::plane(10, 1.0);
  // Tangential irregularity only.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (auto& x : soup.positions) x += Vec3(u(rng), u(rng), 0.0);
  const Eigen::Matrix3d r = testmesh::test_rotation();
  testmesh::transform(soup, r, Vec3(1, 2, 3));
  PatchComplex c = PatchComplex::from_soup(soup);
  const Vec3 n = r * Vec3::UnitZ();
  const double offset = n.dot(Vec3(1, 2, 3));
  bilateral_passes(c, BilateralParams{1.5, 0.5}, 3);
  c.validate();
  for (PointId q = 0; q < c.points_size(); ++q)
    CHECK(std::abs(n.dot(c.position(q)) - offset) < 1e-10);
}

TEST_CASE("bilateral: a chamfer vertex near a 90-degree edge moves toward the edge line") {
  // Solid quadrant x <= 0, z <= 0: faces z = 0 (x in [-6, 0]) and x = 0 (z in [-6, 0]),
  // y in [-6, 6]; the edge line is x = z = 0.
  std::vector<HermiteUnit> units;
  for (int i = 0; i < 6; ++i)
    for (int j = -6; j < 6; ++j) {
      const double x0 = -i - 1.0, x1 = -i, y0 = j, y1 = j + 1.0;
      units.push_back(make_hermite_unit(Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0)));
      units.push_back(make_hermite_unit(Vec3(x0, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0)));
      units.push_back(make_hermite_unit(Vec3(0, y0, x0), Vec3(0, y1, x0), Vec3(0, y1, x1)));
      units.push_back(make_hermite_unit(Vec3(0, y0, x0), Vec3(0, y1, x1), Vec3(0, y0, x1)));
    }
  for (const double d : {0.2, 0.4, 0.6}) {
    const Vec3 v(-d, 0.0, -d);  // on a chamfer x + z = -2d
    const Vec3 w = bilateral_predict(v, units, BilateralParams{1.5, 0.5});
    const double before = std::hypot(v.x(), v.z());
    const double after = std::hypot(w.x(), w.z());
    CHECK(after < before);
    CHECK(std::abs(w.y()) < 1e-9);           // symmetric support: no drift along the edge
    CHECK(std::abs(w.x() - w.z()) < 1e-9);   // symmetric about the bisector
    CHECK(w.x() <= 0.0);
    CHECK((w - direct_eq4(v, units, 1.5, 0.5)).norm() < 1e-12);
  }
}

TEST_CASE("bilateral: support is patch-aware (Sec. 2.1)") {
  const double h = 1.0;
  const PatchComplex c = PatchComplex::from_soup(testmesh::book(6, h));
  c.validate();
  REQUIRE(c.num_patches() == 3);
  const double radius = 3.0 * h;
  const SpatialGrid grid(c, radius);
  int commons = 0, inners = 0;
  for (PointId q = 0; q < c.points_size(); ++q) {
    std::vector<FaceRef> faces;
    support_faces(c, grid, q, radius, faces);
    std::vector<FaceRef> all;
    grid.faces_within(c, c.position(q), radius, all);
    std::vector<int> per_patch(3, 0);
    for (const auto f : faces) ++per_patch[static_cast<std::size_t>(f.patch)];
    if (c.is_common(q)) {
      ++commons;
      CHECK(support_patches(c, q).size() == 3);
      CHECK(faces == all);  // all three pages
      for (int k = 0; k < 3; ++k) CHECK(per_patch[static_cast<std::size_t>(k)] > 0);
    } else {
      const auto around = c.patches_around(q);
      REQUIRE(around.size() == 1);
      for (int k = 0; k < 3; ++k)
        if (k != around[0]) CHECK(per_patch[static_cast<std::size_t>(k)] == 0);
      CHECK(per_patch[static_cast<std::size_t>(around[0])] > 0);
      // Points two cells from the spine see other pages in space, but do not use them.
      const Vec3 x = c.position(q);
      if (std::hypot(x.x(), x.y()) < 2.1 * h && all.size() > faces.size()) ++inners;
    }
  }
  CHECK(commons == 7);
  CHECK(inners > 0);
}

TEST_CASE("bilateral: a pass is Jacobi (thread count and order do not matter) and masked") {
  auto soup = testmesh::box(5, 5, 5, 1.0);
  testmesh::jitter(soup, 0.2, 17);
  const PatchComplex input = PatchComplex::from_soup(soup);
  const BilateralParams p{1.5, 0.5};
  PatchComplex a = input, b = input;
  FilterPassOptions one, four;
  four.threads = 4;
  const auto ra = bilateral_pass(a, p, one);
  const auto rb = bilateral_pass(b, p, four);
  CHECK(ra.moved == rb.moved);
  CHECK(ra.moved > 0);
  CHECK(a.positions() == b.positions());
  a.validate();

  // A masked pass moves only the masked points, and a masked point moves exactly as in
  // the full pass (predictions use the old positions).
  PatchComplex m = input;
  std::vector<char> mask(static_cast<std::size_t>(m.points_size()), 0);
  for (std::size_t i = 0; i < mask.size(); i += 3) mask[i] = 1;
  bilateral_pass(m, p, mask);
  for (PointId q = 0; q < m.points_size(); ++q) {
    if (mask[static_cast<std::size_t>(q)])
      CHECK(m.position(q) == a.position(q));
    else
      CHECK(m.position(q) == input.position(q));
  }
  m.validate();

  std::vector<char> bad(3, 1);
  CHECK_THROWS_AS(bilateral_pass(m, p, bad), InvalidInput);
  CHECK_THROWS_AS(bilateral_pass(m, BilateralParams{0.0, 1.0}), InvalidInput);
  CHECK_THROWS_AS(bilateral_pass(m, BilateralParams{1.0, -1.0}), InvalidInput);
  CHECK_THROWS_AS(bilateral_passes(m, p, -1), InvalidInput);
}

TEST_CASE("bilateral: a common vertex moves for every patch; topology unchanged") {
  auto soup = testmesh::book(6, 1.0);
  testmesh::jitter(soup, 0.1, 4);
  PatchComplex c = PatchComplex::from_soup(soup);
  std::vector<PatchTopology> topo;
  for (PatchId i = 0; i < c.num_patches(); ++i) topo.push_back(patch_topology(c, i));
  const PatchComplex before = c;
  bilateral_passes(c, BilateralParams{1.5, 0.5}, 3);
  c.validate();
  for (PatchId i = 0; i < c.num_patches(); ++i) CHECK(patch_topology(c, i) == topo[static_cast<std::size_t>(i)]);
  int moved_common = 0;
  for (PointId q = 0; q < c.points_size(); ++q)
    if (c.is_common(q) && c.position(q) != before.position(q)) ++moved_common;
  CHECK(moved_common > 0);
  // Every patch's view of a common point is the one position of the complex.
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (VertexId v = 0; v < c.patch(i).vertices_size(); ++v) {
      const PointId q = c.patch(i).point(v);
      CHECK(c.vertex_in(i, q) == v);
    }
}

TEST_CASE("bilateral: relative parameters scale with the mean edge length") {
  const PatchComplex c = PatchComplex::from_soup(testmesh::plane(4, 2.0));
  const double e = mean_edge_length(c);
  const auto p = absolute_parameters(c, RelativeParameters{1.5, 0.25});
  CHECK(p.sigma_c == doctest::Approx(1.5 * e));
  CHECK(p.sigma_s == doctest::Approx(0.25 * e));
  CHECK_THROWS_AS(absolute_parameters(1.0, RelativeParameters{0.0, 1.0}), InvalidInput);
  CHECK_THROWS_AS(absolute_parameters(0.0, RelativeParameters{1.0, 1.0}), InvalidInput);
}
