// The patch complex: construction and decomposition, per-patch topology, common
// vertices, validation and errors (issue 2).
#include <doctest/doctest.h>

#include <algorithm>
#include <limits>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {
int count_common(const PatchComplex& c) {
  int n = 0;
  for (PointId p = 0; p < c.points_size(); ++p) n += c.kind(p) == PointKind::Common;
  return n;
}
PatchId patch_named(const PatchComplex& c, const std::string& name) {
  for (PatchId i = 0; i < c.num_patches(); ++i)
    if (c.patch(i).name == name) return i;
  return kInvalid;
}
}  // namespace

TEST_CASE("kernel: closed cube is one closed genus-0 patch") {
  for (int n : {1, 3}) {
    BuildReport report;
    const PatchComplex c = PatchComplex::from_soup(test::cube_soup(n), &report);
    c.validate();
    REQUIRE(c.num_patches() == 1);
    const PatchTopology t = patch_topology(c, 0);
    CHECK(t.euler_characteristic == 2);
    CHECK(t.boundary_loops == 0);
    CHECK(t.genus == 0);
    CHECK(t.faces == 12 * n * n);
    CHECK(count_common(c) == 0);
    CHECK(signed_volume(c, 0) == doctest::Approx(1.0));
    CHECK(report.nonmanifold_edges == 0);
    CHECK(report.dropped_degenerate == 0);
    CHECK(mean_edge_length(c) > 0.0);
  }
}

TEST_CASE("kernel: two-material cube has three patches meeting along a loop") {
  const int n = 3;
  const PatchComplex c = PatchComplex::from_soup(test::two_material_cube_soup(n));
  c.validate();
  REQUIRE(c.num_patches() == 3);
  for (PatchId i = 0; i < 3; ++i) {
    const PatchTopology t = patch_topology(c, i);
    CHECK(t.euler_characteristic == 1);  // each patch is a disk
    CHECK(t.boundary_loops == 1);
    CHECK(t.genus == 0);
  }
  // The common vertices are exactly the loop x = 1 around the wall.
  CHECK(count_common(c) == 4 * n);
  for (PointId p = 0; p < c.points_size(); ++p)
    if (c.kind(p) == PointKind::Common) {
      CHECK(c.position(p).x() == doctest::Approx(1.0));
      CHECK(c.patches_around(p).size() == 3);
    }
  const PatchId wall = patch_named(c, "A|B");
  REQUIRE(wall != kInvalid);
  CHECK(c.patch(wall).front_material == "B");
  CHECK(c.patch(wall).back_material == "A");
  // The shells of A and B, each closed by the wall with the right orientation.
  const PatchId a = patch_named(c, "A|outside");
  const PatchId b = patch_named(c, "B|outside");
  // The wall's normal points from A into B: outward for A, inward for B.
  CHECK(signed_volume(c, a) + signed_volume(c, wall) == doctest::Approx(1.0));
  CHECK(signed_volume(c, b) - signed_volume(c, wall) == doctest::Approx(1.0));
  // The 4n loop edges have a copy in each of the three patches; other edges joining two
  // common points (diagonals across the wall's corners) are in the wall only.
  int junction_edges = 0;
  for (PointId p = 0; p < c.points_size(); ++p) {
    if (!c.is_common(p)) continue;
    for (PointId q : c.point_neighbours(p)) {
      if (!c.is_common(q) || q < p) continue;
      const auto copies = c.edge_copies(p, q).size();
      CHECK((copies == 3 || copies == 1));
      junction_edges += copies == 3;
    }
  }
  CHECK(junction_edges == 4 * n);
}

TEST_CASE("kernel: a book of three pages is split at its spine") {
  BuildReport report;
  const PatchComplex c = PatchComplex::from_soup(test::book_soup(), &report);
  c.validate();
  CHECK(c.num_patches() == 3);
  CHECK(report.nonmanifold_edges == 1);
  CHECK(count_common(c) == 2);
  for (PatchId i = 0; i < 3; ++i) {
    CHECK(patch_topology(c, i).euler_characteristic == 1);
    CHECK(patch_topology(c, i).boundary_loops == 1);
  }
  CHECK(c.edge_copies(0, 1).size() == 3);
}

TEST_CASE("kernel: a bow-tie becomes two patches with one common vertex") {
  BuildReport report;
  const PatchComplex c = PatchComplex::from_soup(test::bowtie_soup(), &report);
  c.validate();
  CHECK(c.num_patches() == 2);
  CHECK(report.nonmanifold_vertices == 1);
  CHECK(count_common(c) == 1);
  CHECK(c.kind(0) == PointKind::Common);
  CHECK(c.kind(1) == PointKind::Boundary);
}

TEST_CASE("kernel: a pinched surface (two cones apex to apex joined at the rim) is split") {
  // Two fans around point 0 that are connected elsewhere: a single edge-connected piece
  // meeting point 0 twice must be cut so each patch uses the point once.
  MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 1}, {0, 1, 1}, {-1, 0, 1}, {1, 0, -1}, {0, 1, -1}, {-1, 0, -1}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 5, 4}, {0, 6, 5}, {1, 4, 5}, {1, 5, 2}};
  BuildReport report;
  const PatchComplex c = PatchComplex::from_soup(s, &report);
  c.validate();
  CHECK(c.num_patches() >= 2);
  CHECK(report.nonmanifold_vertices == 1);
  CHECK(c.num_faces() == 6);
}

TEST_CASE("kernel: open disk and torus") {
  {
    const PatchComplex c = PatchComplex::from_soup(test::disk_soup());
    c.validate();
    REQUIRE(c.num_patches() == 1);
    const PatchTopology t = patch_topology(c, 0);
    CHECK(t.euler_characteristic == 1);
    CHECK(t.boundary_loops == 1);
    CHECK(t.genus == 0);
    CHECK(c.kind(0) == PointKind::Inner);
    CHECK(c.kind(1 + 2 * 8) == PointKind::Boundary);
  }
  {
    const PatchComplex c = PatchComplex::from_soup(test::torus_soup());
    c.validate();
    REQUIRE(c.num_patches() == 1);
    const PatchTopology t = patch_topology(c, 0);
    CHECK(t.euler_characteristic == 0);
    CHECK(t.boundary_loops == 0);
    CHECK(t.genus == 1);
    CHECK(signed_volume(c, 0) > 0.0);
  }
}

TEST_CASE("kernel: degenerate and duplicate triangles are dropped and counted") {
  MeshSoup s = test::cube_soup(1);
  s.positions.emplace_back(5, 5, 5);
  s.triangles.push_back({0, 0, 1});                                   // repeated index
  s.triangles.push_back(s.triangles[0]);                              // duplicate
  s.triangles.push_back({s.triangles[1][2], s.triangles[1][1], s.triangles[1][0]});  // reversed duplicate
  const auto first = static_cast<std::int32_t>(s.positions.size());
  s.positions.emplace_back(7.0, 0.0, 0.0);
  s.positions.emplace_back(7.0, 0.5, 0.0);
  s.positions.emplace_back(7.0, 1.0, 0.0);
  s.triangles.push_back({first, first + 1, first + 2});  // zero area: collinear points
  BuildReport report;
  const PatchComplex c = PatchComplex::from_soup(s, &report);
  c.validate();
  CHECK(report.dropped_duplicate == 2);
  CHECK(report.dropped_degenerate >= 1);
  CHECK(c.num_faces() == 12);
  CHECK(report.unused_points == 4);
  CHECK(c.to_soup().positions.size() == 8);
}

TEST_CASE("kernel: inconsistent orientation is cut, never flipped") {
  MeshSoup s = test::disk_soup(2, 6);
  std::swap(s.triangles[0][1], s.triangles[0][2]);  // flip one triangle
  BuildReport report;
  const PatchComplex c = PatchComplex::from_soup(s, &report);
  c.validate();
  CHECK(report.orientation_cuts == 3);  // the flipped triangle disagrees with 3 neighbours
  CHECK(c.num_patches() == 2);
  // Every output triangle keeps the cyclic order it had in the input (point ids are kept).
  const MeshSoup out = c.to_soup();
  REQUIRE(out.positions.size() == s.positions.size());
  auto same_cycle = [](const Tri& a, const Tri& b) {
    for (int r = 0; r < 3; ++r)
      if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
    return false;
  };
  std::size_t matched = 0;
  for (const auto& t : out.triangles)
    for (const auto& u : s.triangles) matched += same_cycle(t, u);
  CHECK(matched == out.triangles.size());
}

TEST_CASE("kernel: labelled input keeps its labels and splits a label only where needed") {
  MeshSoup s = test::book_soup();
  s.patches = {PatchInfo{"pages", "outside", "paper"}};
  s.triangle_patch.assign(s.triangles.size(), 0);
  const PatchComplex c = PatchComplex::from_soup(s);
  c.validate();
  REQUIRE(c.num_patches() == 3);  // the spine has three triangles of one label
  CHECK(c.patch(0).name == "pages");
  CHECK(c.patch(1).name == "pages#2");
  CHECK(c.patch(2).back_material == "paper");

  // Two disjoint shells with one label stay one patch.
  MeshSoup two = test::cube_soup(1);
  MeshSoup other = test::cube_soup(1);
  const auto off = static_cast<std::int32_t>(two.positions.size());
  for (auto p : other.positions) two.positions.push_back(p + Vec3(3, 0, 0));
  for (auto t : other.triangles) two.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  two.patches = {PatchInfo{"parts", "outside", "steel"}};
  two.triangle_patch.assign(two.triangles.size(), 0);
  const PatchComplex c2 = PatchComplex::from_soup(two);
  c2.validate();
  CHECK(c2.num_patches() == 1);
  CHECK(patch_topology(c2, 0).components == 2);
  CHECK(patch_topology(c2, 0).euler_characteristic == 4);
  CHECK(patch_topology(c2, 0).genus == 0);
}

TEST_CASE("kernel: bad soups give InvalidInput naming the item") {
  MeshSoup s = test::cube_soup(1);
  s.triangles.push_back({0, 1, 99});
  CHECK_THROWS_WITH_AS(PatchComplex::from_soup(s), doctest::Contains("point 99"), InvalidInput);

  MeshSoup nan = test::cube_soup(1);
  nan.positions[3].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(PatchComplex::from_soup(nan), doctest::Contains("point 3"), InvalidInput);

  MeshSoup neg = test::cube_soup(1);
  neg.triangles[2][1] = -4;
  CHECK_THROWS_AS(PatchComplex::from_soup(neg), InvalidInput);

  MeshSoup labels = test::cube_soup(1);
  labels.triangle_patch.assign(labels.triangles.size(), 0);
  labels.patches = {PatchInfo{"only"}};
  labels.triangle_patch[5] = 1;
  CHECK_THROWS_WITH_AS(PatchComplex::from_soup(labels), doctest::Contains("triangle 5"), InvalidInput);

  const PatchComplex empty = PatchComplex::from_soup(MeshSoup{});
  empty.validate();
  CHECK(empty.num_patches() == 0);
}

TEST_CASE("kernel: validate() detects broken links") {
  PatchComplex c = PatchComplex::from_soup(test::two_material_cube_soup(1));
  c.validate();
  c.patch(0).set_point(0, c.patch(0).point(1));  // two vertices of a patch on one point
  CHECK_THROWS_AS(c.validate(), TopologyError);

  PatchComplex d = PatchComplex::from_soup(test::cube_soup(1));
  d.positions()[2].x() = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(d.validate(), doctest::Contains("point 2"), TopologyError);
}

TEST_CASE("kernel: to_soup round trip keeps triangles, labels and materials") {
  const MeshSoup in = test::two_material_cube_soup(2);
  const PatchComplex c = PatchComplex::from_soup(in);
  const MeshSoup out = c.to_soup();
  CHECK(out.triangles.size() == in.triangles.size());
  CHECK(out.positions.size() == in.positions.size());
  const PatchComplex again = PatchComplex::from_soup(out);
  again.validate();
  REQUIRE(again.num_patches() == c.num_patches());
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    CHECK(again.patch(i).name == c.patch(i).name);
    CHECK(again.patch(i).front_material == c.patch(i).front_material);
    CHECK(patch_topology(again, i) == patch_topology(c, i));
  }
}

TEST_CASE("kernel: triangle measures") {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK(triangle_area(a, b, c) == doctest::Approx(0.5));
  CHECK(triangle_normal(a, b, c).z() == doctest::Approx(1.0));
  CHECK(triangle_centroid(a, b, c).x() == doctest::Approx(1.0 / 3.0));
  const auto ang = triangle_angles(a, b, c);
  CHECK(ang[0] == doctest::Approx(std::numbers::pi / 2));
  CHECK(ang[1] == doctest::Approx(std::numbers::pi / 4));
  CHECK(triangle_min_angle(a, b, c) == doctest::Approx(std::numbers::pi / 4));
  CHECK(triangle_normal(a, a, c) == Vec3::Zero());
  CHECK(point_triangle_distance(Vec3(0.2, 0.2, 3), a, b, c) == doctest::Approx(3.0));
  CHECK(point_triangle_distance(Vec3(2, 0, 0), a, b, c) == doctest::Approx(1.0));
  CHECK(point_triangle_distance(Vec3(-1, -1, 0), a, b, c) == doctest::Approx(std::sqrt(2.0)));
  CHECK(point_triangle_distance(Vec3(1, 1, 0), a, b, c) == doctest::Approx(std::sqrt(0.5)));
  const BoundingBox box = bounding_box(PatchComplex::from_soup(test::cube_soup(2)));
  CHECK(box.diagonal() == doctest::Approx(std::sqrt(3.0)));
}
