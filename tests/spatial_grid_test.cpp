// Tests of kernel/spatial_grid.h: every query against brute force.
#include "kernel/spatial_grid.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "tests/recognition_test_meshes.h"

namespace {
using namespace whet;

bool less_ref(const FaceRef& a, const FaceRef& b) {
  return a.patch != b.patch ? a.patch < b.patch : a.face < b.face;
}

template <class Pred>
std::vector<FaceRef> brute(const PatchComplex& c, Pred&& keep, std::span<const PatchId> only) {
  std::vector<FaceRef> out;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    if (!only.empty() && !std::binary_search(only.begin(), only.end(), i)) continue;
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f)
      if (!c.patch(i).is_deleted_face(f) && keep(FaceRef{i, f})) out.push_back(FaceRef{i, f});
  }
  return out;
}

double face_distance(const PatchComplex& c, const Vec3& p, FaceRef f) {
  const Tri t = c.face_points(f);
  return point_triangle_distance(p, c.position(t[0]), c.position(t[1]), c.position(t[2]));
}

Vec3 face_centroid(const PatchComplex& c, FaceRef f) {
  const Tri t = c.face_points(f);
  return triangle_centroid(c.position(t[0]), c.position(t[1]), c.position(t[2]));
}

void check_against_brute(const PatchComplex& c, double width, double radius, unsigned seed,
                         std::span<const PatchId> only) {
  const SpatialGrid grid(c, width);
  CHECK(grid.num_faces() == static_cast<std::size_t>(c.num_faces()));
  const BoundingBox box = bounding_box(c);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  std::vector<FaceRef> got;
  int nonempty = 0;
  for (int q = 0; q < 300; ++q) {
    // Half the queries at mesh points (the real use), half anywhere around the box.
    Vec3 p;
    if (q % 2 == 0) {
      p = c.position(static_cast<PointId>(rng() % static_cast<unsigned>(c.points_size())));
    } else {
      p = box.min + (box.max - box.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    }
    got.clear();
    grid.faces_within(c, p, radius, got, only);
    const auto want = brute(c, [&](FaceRef f) { return face_distance(c, p, f) < radius; }, only);
    REQUIRE(got.size() == want.size());
    CHECK(got == want);
    CHECK(std::is_sorted(got.begin(), got.end(), less_ref));
    if (!got.empty()) ++nonempty;

    got.clear();
    grid.faces_with_centroid_within(c, p, radius, got, only);
    const auto want_c = brute(
        c, [&](FaceRef f) { return (face_centroid(c, f) - p).norm() < radius; }, only);
    CHECK(got == want_c);
  }
  CHECK(nonempty > 60);  // the test exercises real neighbourhoods
}

}  // namespace

TEST_CASE("spatial_grid: faces_within agrees with brute force on a jittered box") {
  auto soup = testmesh::box(6, 5, 4, 1.0);
  testmesh::jitter(soup, 0.2, 3);
  testmesh::transform(soup, testmesh::test_rotation(), Vec3(0.3, -2.0, 5.0));
  const PatchComplex c = PatchComplex::from_soup(soup);
  c.validate();
  check_against_brute(c, 1.5, 1.5, 11, {});   // r == cell width (the filter's use)
  check_against_brute(c, 1.5, 0.7, 12, {});   // r < cell width
  check_against_brute(c, 0.6, 2.3, 13, {});   // r > cell width: still exact
}

TEST_CASE("spatial_grid: patch filter agrees with brute force on a three-patch book") {
  const PatchComplex c = PatchComplex::from_soup(testmesh::book(6, 1.0));
  c.validate();
  REQUIRE(c.num_patches() == 3);
  const std::vector<PatchId> only1{1};
  const std::vector<PatchId> only02{0, 2};
  check_against_brute(c, 2.0, 2.0, 21, {});
  check_against_brute(c, 2.0, 2.0, 22, only1);
  check_against_brute(c, 2.0, 2.0, 23, only02);
}

TEST_CASE("spatial_grid: rebuild follows moved positions") {
  auto soup = testmesh::box(4, 4, 4, 1.0);
  PatchComplex c = PatchComplex::from_soup(soup);
  SpatialGrid grid(c, 1.0);
  for (PointId p = 0; p < c.points_size(); ++p) c.set_position(p, 3.0 * c.position(p));
  grid.rebuild(c);
  check_against_brute(c, 1.0, 1.0, 31, {});
  std::vector<FaceRef> got;
  grid.faces_within(c, Vec3(1e9, 0, 0), 1.0, got);
  CHECK(got.empty());
}

TEST_CASE("spatial_grid: a tiny cell width is enlarged and stays exact") {
  const PatchComplex c = PatchComplex::from_soup(testmesh::box(3, 3, 3, 1.0));
  const SpatialGrid grid(c, 1e-6);
  CHECK(grid.cell_width() > 1e-6);
  std::vector<FaceRef> got;
  grid.faces_within(c, Vec3(1.5, 1.5, 0.0), 0.5, got);
  const auto want = brute(c, [&](FaceRef f) { return face_distance(c, Vec3(1.5, 1.5, 0.0), f) < 0.5; }, {});
  CHECK(got == want);
}

TEST_CASE("spatial_grid: bad cell widths throw InvalidInput") {
  const PatchComplex c = PatchComplex::from_soup(testmesh::box(2, 2, 2, 1.0));
  CHECK_THROWS_AS(SpatialGrid(c, 0.0), InvalidInput);
  CHECK_THROWS_AS(SpatialGrid(c, -1.0), InvalidInput);
  CHECK_THROWS_AS(SpatialGrid(c, std::numeric_limits<double>::quiet_NaN()), InvalidInput);
  const std::vector<Vec3> pts{Vec3::Zero()};
  CHECK_THROWS_AS(PointGrid(pts, 0.0), InvalidInput);
  const std::vector<Vec3> bad{Vec3(0, std::numeric_limits<double>::infinity(), 0)};
  CHECK_THROWS_AS(PointGrid(bad, 1.0), InvalidInput);
}

TEST_CASE("spatial_grid: PointGrid agrees with brute force") {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Vec3> pts(2000);
  for (auto& p : pts) p = Vec3(u(rng), u(rng), 0.3 * u(rng));
  for (const double width : {0.5, 1.0, 3.0}) {
    const PointGrid grid(pts, width);
    std::vector<std::int32_t> got;
    for (int q = 0; q < 200; ++q) {
      const Vec3 p(u(rng) * 1.2 - 1.0, u(rng) * 1.2 - 1.0, u(rng) * 0.4);
      const double r = 1.0;
      got.clear();
      grid.points_within(p, r, got);
      std::vector<std::int32_t> want;
      for (std::size_t i = 0; i < pts.size(); ++i)
        if ((pts[i] - p).norm() < r) want.push_back(static_cast<std::int32_t>(i));
      CHECK(got == want);
    }
  }
  const PointGrid empty(std::vector<Vec3>{}, 1.0);
  std::vector<std::int32_t> got;
  empty.points_within(Vec3::Zero(), 1.0, got);
  CHECK(got.empty());
}
