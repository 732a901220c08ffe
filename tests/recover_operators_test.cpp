// Tests of the mesh-recovering operators of Sec. 4 (VertexSharpen, MeshSlicing,
// EdgeCollapse, Laplacian relaxation, geometry recovering): invariants, not counts.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/edge_collapse.h"
#include "recover/geometry_recovering.h"
#include "recover/laplacian_relaxation.h"
#include "recover/mesh_slicing.h"
#include "recover/vertex_sharpen.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

// The topological invariants of every patch (element counts change with the operators).
std::vector<std::array<int, 4>> topologies(const PatchComplex& c) {
  std::vector<std::array<int, 4>> t;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    const PatchTopology p = patch_topology(c, i);
    t.push_back({p.euler_characteristic, p.boundary_loops, p.components, p.genus});
  }
  return t;
}

// Number of faces whose current normal has a non-positive dot product with the recorded one.
int flipped_against_record(const PatchComplex& c, const MeshRecoveringState& s) {
  int n = 0;
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) {
      if (c.patch(i).is_deleted_face(f)) continue;
      const Tri t = c.face_points(FaceRef{i, f});
      const Vec3 cr = triangle_cross(c.position(t[0]), c.position(t[1]), c.position(t[2]));
      const Vec3 r = s.normal(FaceRef{i, f});
      if (!r.isZero(0.0) && !(cr.dot(r) > 0.0)) ++n;
    }
  return n;
}

// A jittered torus: a closed genus-1 surface with irregular triangles.
PatchComplex random_torus(std::uint64_t seed, double jitter) {
  MeshSoup s = test::torus_soup(16, 10);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, jitter);
  for (auto& p : s.positions) p += Vec3(g(rng), g(rng), g(rng));
  return PatchComplex::from_soup(s);
}

// Marks every edge between two sharp points as a sharp-region edge.
void mark_all_sharp_edges(const PatchComplex& c, MeshRecoveringState& s) {
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    const PatchMesh& m = c.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
      const PointId a = m.point(m.from_vertex(h)), b = m.point(m.to_vertex(h));
      if (s.is_sharp_point(a) && s.is_sharp_point(b)) s.add_sharp_edge(a, b);
    }
  }
}

}  // namespace

TEST_CASE("recover: VertexSharpen never flips a triangle (property test on random meshes)") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    PatchComplex c = random_torus(seed, 0.03);
    const auto topo = topologies(c);
    MeshRecoveringState state;
    std::mt19937_64 rng(seed * 7919);
    std::uniform_int_distribution<int> coin(0, 1);
    state.sharp_point.resize(static_cast<std::size_t>(c.points_size()));
    for (auto& s : state.sharp_point) s = static_cast<char>(coin(rng));
    state.record_normals(c);
    // Hostile Hermite data: the true units with random normals and shifted centres, so the
    // predictions pull vertices far across their neighbours.
    std::vector<HermiteUnit> units = encode_hermite_units(c);
    std::normal_distribution<double> g(0.0, 1.0);
    for (auto& u : units) {
      u.normal = Vec3(g(rng), g(rng), g(rng)).normalized();
      u.center += 0.4 * Vec3(g(rng), g(rng), g(rng));
    }
    const double e = mean_edge_length(c);
    HermiteCollection field(std::move(units), 6.0 * e);
    VertexSharpenOptions o;
    o.params = {3.0 * e, 3.0 * e};
    o.passes = 10;
    const auto rep = vertex_sharpen(c, field, state, o);
    CAPTURE(seed);
    CHECK(rep.moves + rep.clamped > 0);
    CHECK(flipped_against_record(c, state) == 0);
    CHECK_NOTHROW(c.validate());
    CHECK(topologies(c) == topo);
  }
}

TEST_CASE("recover: flip_safe_position shortens a move that would flip") {
  PatchComplex c = PatchComplex::from_soup(test::disk_soup(2, 8));
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 1);
  state.record_normals(c);
  // Moving the centre far outside its ring flips triangles; the binary search stops inside.
  const Vec3 target(5.0, 0.0, 0.0);
  CHECK_FALSE(move_keeps_orientation(c, state, 0, target, 0.0));
  const Vec3 x = flip_safe_position(c, state, 0, target, 0.0, 20);
  CHECK(x.x() > 0.5);
  CHECK(x.x() < 1.0);  // the ring has radius 1
  CHECK(move_keeps_orientation(c, state, 0, x, 0.0));
  // An in-plane move inside the ring is kept whole.
  CHECK(flip_safe_position(c, state, 0, Vec3(0.2, 0.1, 0.0), 0.0, 20) == Vec3(0.2, 0.1, 0.0));
}

TEST_CASE("recover: EdgeCollapse refuses collapses that break the link condition or flip") {
  PatchComplex c = random_torus(3, 0.02);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 1);
  state.record_normals(c);
  mark_all_sharp_edges(c, state);
  int refused_topology = 0, planned = 0;
  for (const std::uint64_t k : state.sharp_edges) {
    const auto a = static_cast<PointId>(k >> 32), b = static_cast<PointId>(k & 0xffffffffu);
    CollapsePlan plan;
    bool topo = false;
    const bool ok = plan_collapse(c, state, a, b, 0.0, plan, &topo);
    if (!c.is_collapse_ok(a, b) && !c.is_collapse_ok(b, a)) {
      CHECK_FALSE(ok);
      CHECK(topo);
      ++refused_topology;
    }
    if (!ok) continue;
    ++planned;
    CHECK(c.is_collapse_ok(plan.from, plan.to));
    // Carrying the plan out flips nothing and keeps the topology.
    PatchComplex copy = c;
    copy.collapse(plan.from, plan.to, plan.position);
    CHECK(flipped_against_record(copy, state) == 0);
    CHECK_NOTHROW(copy.validate());
    CHECK(topologies(copy) == topologies(c));
  }
  CHECK(planned > 0);
  // A recorded normal that the merged position would contradict blocks the collapse.
  {
    const std::uint64_t k = *state.sharp_edges.begin();
    const auto a = static_cast<PointId>(k >> 32), b = static_cast<PointId>(k & 0xffffffffu);
    MeshRecoveringState hostile = state;
    for (const VertexRef& r : c.users(a))
      c.patch(r.patch).for_each_outgoing(r.vertex, [&](HalfedgeId h) {
        const FaceId f = c.patch(r.patch).face(h);
        if (f != kInvalid) hostile.recorded_normal[static_cast<std::size_t>(r.patch)][static_cast<std::size_t>(f)] *= -1.0;
      });
    CollapsePlan plan;
    bool topo = true;
    CHECK_FALSE(plan_collapse(c, hostile, a, b, 0.0, plan, &topo));
  }
  // The tetrahedron: whatever the kernel allows, the result stays valid with its topology.
  {
    MeshSoup t;
    t.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    t.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    PatchComplex tc = PatchComplex::from_soup(t);
    MeshRecoveringState ts;
    ts.sharp_point.assign(4, 1);
    ts.record_normals(tc);
    mark_all_sharp_edges(tc, ts);
    EdgeCollapseOptions o;
    o.max_length = 10.0;
    const auto topo = topologies(tc);
    collapse_short_edges(tc, ts, o);
    CHECK_NOTHROW(tc.validate());
    CHECK(topologies(tc) == topo);
  }
  INFO("refused by topology: " << refused_topology);
}

TEST_CASE("recover: EdgeCollapse keeps validate(), topology and orientation on a whole run") {
  PatchComplex c = random_torus(5, 0.05);
  const auto topo = topologies(c);
  MeshRecoveringState state;
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coin(0, 2);
  state.sharp_point.resize(static_cast<std::size_t>(c.points_size()));
  for (auto& s : state.sharp_point) s = coin(rng) != 0;
  state.record_normals(c);
  mark_all_sharp_edges(c, state);
  EdgeCollapseOptions o;
  o.max_length = 0.8 * mean_edge_length(c);
  const auto non_sharp_before = c.positions();
  const auto rep = collapse_short_edges(c, state, o);
  CHECK(rep.collapsed > 0);
  CHECK_NOTHROW(c.validate());
  CHECK(topologies(c) == topo);
  CHECK(flipped_against_record(c, state) == 0);
  // The keel never moves: every live non-sharp point is where it was.
  for (PointId p = 0; p < c.points_size(); ++p)
    if (c.kind(p) != PointKind::Unused && !state.is_sharp_point(p))
      CHECK(c.position(p) == non_sharp_before[static_cast<std::size_t>(p)]);
  const auto maps = c.garbage_collection();
  state.compact(maps);
  CHECK_NOTHROW(c.validate());
  CHECK(state.sharp_point.size() == static_cast<std::size_t>(c.points_size()));
  CHECK(flipped_against_record(c, state) == 0);
}

TEST_CASE("recover: MeshSlicing splits pseudo-sharp caps only and copies recorded normals") {
  // A flat strip with one cap: apex (0.5, 0.05) above the long edge (0,0)-(1,0).
  MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.05, 0}, {0.5, -1, 0}, {0.5, 1, 0}, {2, 0, 0}};
  s.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 4}, {2, 1, 4}, {1, 3, 5}};
  PatchComplex c = PatchComplex::from_soup(s);
  const auto topo = topologies(c);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 1);
  state.sharp_point[5] = 0;
  state.record_normals(c);
  mark_all_sharp_edges(c, state);

  // Not sharp: not sliced.
  MeshRecoveringState none = state;
  none.sharp_point.assign(none.sharp_point.size(), 0);
  PatchComplex c0 = c;
  CHECK(slice_caps(c0, none).sliced == 0);

  const auto rep = slice_caps(c, state);
  CHECK(rep.caps == 1);
  CHECK(rep.sliced == 1);
  CHECK_NOTHROW(c.validate());
  CHECK(topologies(c) == topo);
  CHECK(c.num_faces() == 7);
  const PointId m = c.points_size() - 1;
  CHECK(c.position(m).isApprox(Vec3(0.5, 0.0, 0.0)));
  CHECK(state.is_sharp_point(m));
  CHECK(state.is_sharp_edge(0, m));
  CHECK(state.is_sharp_edge(m, 1));
  CHECK(state.is_sharp_edge(m, 2));
  CHECK_FALSE(state.is_sharp_edge(0, 1));
  // Every face has a recorded normal, equal to +z, and no cap is left.
  for (FaceId f = 0; f < c.patch(0).faces_size(); ++f) {
    CHECK(state.normal(FaceRef{0, f}).isApprox(Vec3::UnitZ()));
    const Tri t = c.face_points(FaceRef{0, f});
    CHECK(triangle_max_angle(c.position(t[0]), c.position(t[1]), c.position(t[2])) < 2.7);
  }
}

TEST_CASE("recover: Laplacian relaxation moves sharp points only, flips nothing") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    PatchComplex c = random_torus(seed, 0.06);
    const auto topo = topologies(c);
    std::vector<char> sharp(static_cast<std::size_t>(c.points_size()));
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> coin(0, 1);
    for (auto& s : sharp) s = static_cast<char>(coin(rng));
    MeshRecoveringState before;
    before.record_normals(c);
    const auto x0 = c.positions();
    LaplacianRelaxationOptions o;
    o.passes = 5;
    const auto rep = relax_sharp_points(c, sharp, o);
    CHECK(rep.moves > 0);
    for (PointId p = 0; p < c.points_size(); ++p)
      if (!sharp[static_cast<std::size_t>(p)]) CHECK(c.position(p) == x0[static_cast<std::size_t>(p)]);
    CHECK(flipped_against_record(c, before) == 0);
    CHECK_NOTHROW(c.validate());
    CHECK(topologies(c) == topo);
  }
  // Bad options are named.
  PatchComplex c = random_torus(1, 0.0);
  std::vector<char> wrong(3, 1);
  CHECK_THROWS_AS(relax_sharp_points(c, wrong), whet::InvalidInput);
}

TEST_CASE("recover: geometry recovering restores positions and records every triangle") {
  PatchComplex c = random_torus(2, 0.02);
  std::vector<char> sharp(static_cast<std::size_t>(c.points_size()), 0);
  for (std::size_t i = 0; i < sharp.size(); i += 3) sharp[i] = 1;
  const auto x0 = c.positions();
  const double e = mean_edge_length(c);
  GeometryRecoveringReport rep;
  const HermiteCollection field = recover_geometry(c, sharp, {1.5 * e, 0.5 * e}, {}, &rep);
  CHECK(c.positions() == x0);
  CHECK(field.units().size() == static_cast<std::size_t>(c.num_faces()));
  CHECK(rep.passes == 10);
  CHECK(rep.max_displacement > 0.0);
  for (const auto& u : field.units()) {
    CHECK(u.patch == 0);
    CHECK(u.area > 0.0);
    CHECK(u.normal.norm() == doctest::Approx(1.0));
  }
  std::vector<char> wrong(2, 0);
  CHECK_THROWS_AS(recover_geometry(c, wrong, {1.5 * e, 0.5 * e}), whet::InvalidInput);
}
