// Topological operators of the patch complex: edge split, edge collapse with the link
// condition (all-or-nothing across patches), the cap split of MeshSlicing, and garbage
// collection (issue 2).
#include <doctest/doctest.h>

#include <random>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

std::vector<PatchTopology> topologies(const PatchComplex& c) {
  std::vector<PatchTopology> out;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    PatchTopology t = patch_topology(c, i);
    t.vertices = t.edges = t.faces = 0;  // counts change; the topology must not
    out.push_back(t);
  }
  return out;
}

// All live geometric edges {a, b} with a < b.
std::vector<std::array<PointId, 2>> all_edges(const PatchComplex& c) {
  std::vector<std::array<PointId, 2>> out;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    const PatchMesh& m = c.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      PointId a = m.point(m.to_vertex(2 * e)), b = m.point(m.to_vertex(2 * e + 1));
      if (a > b) std::swap(a, b);
      out.push_back({a, b});
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Random splits and collapses; after each: validate() and unchanged topology.
void random_operations(MeshSoup soup, std::uint64_t seed, int operations) {
  PatchComplex c = PatchComplex::from_soup(soup);
  c.validate();
  const auto before = topologies(c);
  std::mt19937_64 rng(seed);
  int splits = 0, collapses = 0, refused = 0;
  for (int op = 0; op < operations; ++op) {
    const auto edges = all_edges(c);
    REQUIRE(!edges.empty());
    const auto e = edges[rng() % edges.size()];
    const Vec3 mid = 0.5 * (c.position(e[0]) + c.position(e[1]));
    if (rng() % 2 == 0) {
      REQUIRE(c.is_split_ok(e[0], e[1]));
      c.split_edge(e[0], e[1], mid);
      ++splits;
    } else {
      const bool forward = rng() % 2 == 0;
      const PointId from = forward ? e[0] : e[1], to = forward ? e[1] : e[0];
      if (c.is_collapse_ok(from, to)) {
        c.collapse(from, to, c.position(to));
        ++collapses;
      } else {
        ++refused;
      }
    }
    c.validate();
    REQUIRE(topologies(c) == before);
    if (op % 50 == 49) {
      c.garbage_collection();
      c.validate();
      REQUIRE(!c.has_garbage());
      REQUIRE(topologies(c) == before);
    }
  }
  CHECK(splits > 0);
  CHECK(collapses > 0);
  MESSAGE("splits " << splits << ", collapses " << collapses << ", refused " << refused);
}

PatchId patch_named(const PatchComplex& c, const std::string& name) {
  for (PatchId i = 0; i < c.num_patches(); ++i)
    if (c.patch(i).name == name) return i;
  return kInvalid;
}

}  // namespace

TEST_CASE("kernel: random splits and collapses keep validate() and topology") {
  random_operations(test::cube_soup(3), 1, 300);
  random_operations(test::two_material_cube_soup(2), 2, 400);
  random_operations(test::torus_soup(10, 6), 3, 300);
  random_operations(test::book_soup(), 4, 200);
  random_operations(test::disk_soup(3, 8), 5, 300);
  random_operations(test::bowtie_soup(), 6, 100);
}

TEST_CASE("kernel: a collapse along a junction shared by three patches changes all three") {
  PatchComplex c = PatchComplex::from_soup(test::two_material_cube_soup(2));
  std::vector<int> before;
  for (PatchId i = 0; i < c.num_patches(); ++i) before.push_back(c.patch(i).num_vertices());
  // Two neighbouring common points on the loop x = 1, not at a corner of the box.
  PointId from = kInvalid, to = kInvalid;
  for (PointId p = 0; p < c.points_size() && from == kInvalid; ++p) {
    if (!c.is_common(p)) continue;
    for (PointId q : c.point_neighbours(p))
      if (c.is_common(q) && c.is_collapse_ok(p, q)) {
        from = p;
        to = q;
        break;
      }
  }
  REQUIRE(from != kInvalid);
  CHECK(c.edge_copies(from, to).size() == 3);
  c.collapse(from, to, c.position(to));
  c.validate();
  for (PatchId i = 0; i < c.num_patches(); ++i) CHECK(c.patch(i).num_vertices() == before[i] - 1);
  CHECK(c.kind(from) == PointKind::Unused);
  CHECK(c.patches_around(to).size() == 3);
}

TEST_CASE("kernel: a refused collapse changes nothing") {
  PatchComplex c = PatchComplex::from_soup(test::two_material_cube_soup(2));
  const PatchId wall = patch_named(c, "A|B");
  // A common point and an inner neighbour in the wall: moving the junction into the
  // wall's interior would change the complex, so it is refused in that direction.
  PointId common = kInvalid, inner = kInvalid;
  for (PointId p = 0; p < c.points_size() && common == kInvalid; ++p) {
    if (!c.is_common(p)) continue;
    for (PointId q : c.point_neighbours(p))
      if (c.kind(q) == PointKind::Inner && c.patches_around(q) == std::vector<PatchId>{wall}) {
        common = p;
        inner = q;
        break;
      }
  }
  REQUIRE(common != kInvalid);
  const MeshSoup before = c.to_soup();
  CHECK_FALSE(c.is_collapse_ok(common, inner));
  CHECK_THROWS_AS(c.collapse(common, inner, c.position(inner)), TopologyError);
  const MeshSoup after = c.to_soup();
  CHECK(after.triangles == before.triangles);
  CHECK(after.positions == before.positions);
  c.validate();
  // The other direction slides an inner point onto the junction: allowed.
  CHECK(c.is_collapse_ok(inner, common));
}

TEST_CASE("kernel: link condition refuses collapses that would pinch") {
  // A tetrahedron's edges cannot be collapsed (the result would be degenerate).
  MeshSoup tet;
  tet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const PatchComplex t = PatchComplex::from_soup(tet);
  t.validate();
  CHECK_FALSE(t.is_collapse_ok(0, 1));
  // A single triangle: collapsing would leave a dangling edge.
  MeshSoup tri;
  tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.triangles = {{0, 1, 2}};
  CHECK_FALSE(PatchComplex::from_soup(tri).is_collapse_ok(0, 1));
  // An interior edge joining two boundary points of a strip would cut it in two.
  MeshSoup strip;
  strip.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  strip.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  const PatchComplex s = PatchComplex::from_soup(strip);
  CHECK_FALSE(s.is_collapse_ok(1, 4));
  CHECK(s.is_collapse_ok(0, 1));
  // Not an edge at all.
  CHECK_FALSE(s.is_collapse_ok(0, 5));
}

TEST_CASE("kernel: edge split on a junction splits every patch") {
  PatchComplex c = PatchComplex::from_soup(test::two_material_cube_soup(1));
  PointId a = kInvalid, b = kInvalid;
  for (PointId p = 0; p < c.points_size() && a == kInvalid; ++p)
    if (c.is_common(p))
      for (PointId q : c.point_neighbours(p))
        if (c.is_common(q) && c.edge_copies(p, q).size() == 3) {
          a = p;
          b = q;
          break;
        }
  REQUIRE(a != kInvalid);
  const int faces = c.num_faces();
  const PointId m = c.split_edge(a, b, 0.5 * (c.position(a) + c.position(b)));
  c.validate();
  CHECK(c.num_faces() == faces + 3);  // the edge bounds one triangle in each patch
  CHECK(c.patches_around(m).size() == 3);
  CHECK(c.edge_copies(a, m).size() == 3);
  CHECK_FALSE(c.is_split_ok(a, b));
  CHECK_THROWS_AS(c.split_edge(a, b, c.position(a)), TopologyError);
}

TEST_CASE("kernel: cap split at the foot of the apex") {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {2, 0, 0}, {1, 0.05, 0}, {1, -1, 0}};
  s.triangles = {{0, 1, 2}, {1, 0, 3}};
  PatchComplex c = PatchComplex::from_soup(s);
  const FaceRef cap{0, 0};
  REQUIRE(c.is_triangle_split_ok(cap));
  const PointId foot = c.split_triangle(cap);
  c.validate();
  CHECK(c.position(foot).isApprox(Vec3(1, 0, 0)));
  CHECK(c.num_faces() == 4);
  CHECK(patch_topology(c, 0).euler_characteristic == 1);
  // A right triangle's foot lies on a vertex: no split.
  MeshSoup r;
  r.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  r.triangles = {{0, 1, 2}};
  const PatchComplex rc = PatchComplex::from_soup(r);
  CHECK(rc.is_triangle_split_ok(FaceRef{0, 0}));  // the hypotenuse's foot is interior
  MeshSoup obtuse;
  obtuse.positions = {{0, 0, 0}, {3, 0, 0}, {3.5, 0.2, 0}};
  obtuse.triangles = {{0, 1, 2}};
  const PatchComplex oc = PatchComplex::from_soup(obtuse);
  CHECK(oc.is_triangle_split_ok(FaceRef{0, 0}));
}

TEST_CASE("kernel: garbage collection keeps per-element data aligned") {
  PatchComplex c = PatchComplex::from_soup(test::cube_soup(3));
  // Per-point data: the point's original position.
  std::vector<Vec3> data = c.positions();
  int done = 0;
  for (const auto& e : all_edges(c)) {
    if (done == 5) break;
    if (c.kind(e[0]) != PointKind::Unused && c.kind(e[1]) != PointKind::Unused &&
        c.is_collapse_ok(e[0], e[1])) {
      c.collapse(e[0], e[1], c.position(e[1]));
      ++done;
    }
  }
  REQUIRE(done == 5);
  REQUIRE(c.has_garbage());
  const int faces = c.num_faces();
  const CompactionMaps maps = c.garbage_collection();
  c.validate();
  CHECK_FALSE(c.has_garbage());
  CHECK(c.num_faces() == faces);
  CHECK(c.points_size() == 56 - 5);
  data = compact_by_map(data, maps.point_map, Vec3::Zero().eval());
  REQUIRE(data.size() == static_cast<std::size_t>(c.points_size()));
  for (PointId p = 0; p < c.points_size(); ++p) CHECK(data[p] == c.position(p));
  CHECK(patch_topology(c, 0).euler_characteristic == 2);
}

TEST_CASE("kernel: collapses that would fold a small component are refused") {
  // Regression: a tetrahedral component inside a larger patch used to collapse into a
  // two-face "pillow", after which a split made a multi-edge and a collapse a loop edge.
  MeshSoup s = test::cube_soup(2);
  const auto base = static_cast<std::int32_t>(s.positions.size());
  s.positions.insert(s.positions.end(), {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1}});
  for (const Tri& t : std::vector<Tri>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
    s.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  s.patches = {PatchInfo{"all"}};
  s.triangle_patch.assign(s.triangles.size(), 0);
  PatchComplex c = PatchComplex::from_soup(s);
  REQUIRE(c.num_patches() == 1);  // two components, one patch
  for (PointId a = base; a < base + 4; ++a)
    for (PointId b = base; b < base + 4; ++b) CHECK_FALSE(c.is_collapse_ok(a, b));
  // The cube itself still collapses: the rule only refuses folds.
  int allowed = 0;
  for (const auto& e : all_edges(c))
    if (e[0] < base && e[1] < base) allowed += c.is_collapse_ok(e[0], e[1]);
  CHECK(allowed > 0);
}
