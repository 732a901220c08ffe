// Tests of the untangling's reference positions: points made by splits after the
// references were taken (MeshSlicing, the final sliver clean-up) go back too.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/hermite.h"
#include "recover/mesh_slicing.h"
#include "recover/untangle.h"
#include "recover/vertex_sharpen.h"
#include "test_shapes.h"

using namespace whet;

namespace {

/// The square [0,n]^2 at z (n x n quads, two triangles each, unit edges) appended to s.
void add_flat_grid(MeshSoup& s, int n, double z) {
  const auto offset = static_cast<std::int32_t>(s.positions.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back(Vec3(i, j, z));
  auto id = [&](int i, int j) { return offset + j * (n + 1) + i; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

std::size_t intersecting_pairs(const PatchComplex& c) {
  MeshSoup s;
  s.positions = c.positions();
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f)
      if (!c.patch(i).is_deleted_face(f)) s.triangles.push_back(c.patch(i).face_points(f));
  return count_self_intersections(s, 1);
}

}  // namespace

TEST_CASE("recover: complete_references shifts a point without a reference with its neighbours") {
  MeshSoup s;
  add_flat_grid(s, 4, 0.0);
  const PatchComplex c = PatchComplex::from_soup(s);
  const PointId p = 12;  // lattice (2, 2): inner, 6 neighbours with these diagonals
  std::vector<Vec3> reference = c.positions();
  for (const PointId q : c.point_neighbours(p)) reference[static_cast<std::size_t>(q)] += Vec3(0.0, 0.0, 0.4);
  reference[static_cast<std::size_t>(p)] = Vec3::Constant(std::nan(""));
  reference.resize(static_cast<std::size_t>(c.points_size()) - 1);  // the last point: none given
  const std::vector<Vec3> out = complete_references(c, reference);
  REQUIRE(out.size() == static_cast<std::size_t>(c.points_size()));
  CHECK((out[static_cast<std::size_t>(p)] - (c.position(p) + Vec3(0.0, 0.0, 0.4))).norm() < 1e-12);
  // The last point (lattice (4, 4)) has no reference either; of its neighbours (3, 4),
  // (4, 3) and (3, 3) only (3, 3) (a neighbour of p) was shifted: a third of 0.4.
  const PointId last = c.points_size() - 1;
  CHECK((out[static_cast<std::size_t>(last)] - (c.position(last) + Vec3(0.0, 0.0, 0.4 / 3.0))).norm() < 1e-12);
  // A point none of whose neighbours has a reference gets none.
  std::vector<Vec3> lone(static_cast<std::size_t>(c.points_size()), Vec3::Constant(std::nan("")));
  lone[0] = c.position(0);
  CHECK_FALSE(complete_references(c, lone)[static_cast<std::size_t>(last)].allFinite());
  // Given references are kept as they are.
  for (PointId q = 0; q < last; ++q)
    if (q != p) CHECK(out[static_cast<std::size_t>(q)] == reference[static_cast<std::size_t>(q)]);
}

TEST_CASE("recover: untangling moves back a point made after the references were taken") {
  // Regression (mm_stepped_shaft at 64^3 kept 3 new self-intersecting pairs): a point
  // made by a split has no reference position, so untangling could not move it, and the
  // triangles around it kept crossing the other sheet while its neighbours went back.
  MeshSoup s;
  add_flat_grid(s, 4, 0.0);
  const auto offset = static_cast<PointId>(s.positions.size());
  add_flat_grid(s, 4, 0.3);
  PatchComplex c = PatchComplex::from_soup(s);
  std::vector<Vec3> reference = c.positions();
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
  state.record_normals(c);
  // The upper sheet's point (2, 2) and its neighbours pushed through the lower sheet;
  // the point itself has no reference (as if a split had made it).
  const PointId p = offset + 12;
  REQUIRE(c.kind(p) == PointKind::Inner);
  c.set_position(p, c.position(p) - Vec3(0.0, 0.0, 0.5));
  for (const PointId q : c.point_neighbours(p)) c.set_position(q, c.position(q) - Vec3(0.0, 0.0, 0.5));
  reference[static_cast<std::size_t>(p)] = Vec3::Constant(std::nan(""));
  REQUIRE(intersecting_pairs(c) > 0);
  const UntangleReport r = untangle_self_intersections(c, state, reference);
  INFO("pairs " << r.pairs_before << " -> " << r.pairs_after << ", moves " << r.moves);
  CHECK(r.pairs_before > 0);
  CHECK(r.pairs_after == 0);
  CHECK(intersecting_pairs(c) == 0);
  CHECK(c.position(p).z() > 0.0);  // back above the lower sheet
  c.validate();
}

TEST_CASE("recover: MeshSlicing reports where each new point lies on its split edge") {
  // A flat strip whose middle point is pushed next to the opposite edge makes caps.
  MeshSoup s;
  add_flat_grid(s, 4, 0.0);
  PatchComplex c = PatchComplex::from_soup(s);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 1);
  state.record_normals(c);
  state.record_input_normals(c);
  const PointId p = 12;  // (2, 2), moved next to the edge (1, 3)-(2, 3): caps around it
  c.set_position(p, Vec3(1.98, 2.97, 0.0));
  const MeshSlicingReport r = slice_caps(c, state);
  REQUIRE(r.sliced > 0);
  CHECK(r.splits.size() == r.sliced);
  for (const MeshSlicingSplit& sp : r.splits) {
    CHECK(sp.t >= 0.0);
    CHECK(sp.t <= 1.0);
    const Vec3 on_edge = (1.0 - sp.t) * c.position(sp.a) + sp.t * c.position(sp.b);
    CHECK((c.position(sp.point) - on_edge).norm() < 1e-12);
  }
  c.validate();
}

TEST_CASE("recover: unfold_triangles sends the points of a folded triangle back") {
  // Regression (two_grooves at 64^3 kept a sliver turned 141 degrees from the truth): a
  // triangle can satisfy the flip guard (within its recorded normal's cone) and still
  // face away from the input surface it now lies on. Here the guard's recorded normal
  // (0.6, 0, 0.8) accepts both the flat plane and the fold; the local input surface is
  // the plane z = 0.
  MeshSoup s;
  add_flat_grid(s, 4, 0.0);
  PatchComplex c = PatchComplex::from_soup(s);
  const std::vector<Vec3> reference = c.positions();
  const HermiteCollection input(encode_hermite_units(c), 1.0);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
  state.record_normals(c);
  for (auto& normals : state.recorded_normal)
    for (Vec3& n : normals) n = Vec3(0.6, 0.0, 0.8);
  UnfoldOptions o;
  o.radius = 1.0;
  SUBCASE("nothing folded: nothing moves") {
    const UnfoldReport r = unfold_triangles(c, state, reference, input, o);
    CHECK(r.folded_before == 0);
    CHECK(r.moves == 0);
    CHECK(c.positions() == reference);
  }
  SUBCASE("a point moved past its neighbours' edge") {
    const PointId p = 12;  // lattice (2, 2), moved past the edge (3, 2)-(3, 3)
    c.set_position(p, Vec3(3.5, 2.5, 0.1));
    std::size_t folded = 0;
    for (FaceId f = 0; f < c.patch(0).faces_size(); ++f) folded += is_folded(c, input, FaceRef{0, f}, 1.0);
    REQUIRE(folded > 0);
    const UnfoldReport r = unfold_triangles(c, state, reference, input, o);
    INFO("folded " << r.folded_before << " -> " << r.folded_after << ", moves " << r.moves);
    CHECK(r.folded_before == folded);
    CHECK(r.folded_after == 0);
    CHECK(r.moves > 0);
    for (FaceId f = 0; f < c.patch(0).faces_size(); ++f) CHECK_FALSE(is_folded(c, input, FaceRef{0, f}, 1.0));
    for (PointId q = 0; q < c.points_size(); ++q)
      if (q != p) CHECK(c.position(q) == reference[static_cast<std::size_t>(q)]);  // only p's way back
    c.validate();
  }
  SUBCASE("a fold that fails the guard itself does not block its repair") {
    // Regression (two_grooves rounded64 kept 3 folded slivers): with the operators'
    // guard (move_keeps_orientation) every move of a point of a face that fails the guard
    // already was refused, so the fold could never be repaired.
    const PointId p = 12;
    c.set_position(p, Vec3(3.5, 2.5, 0.1));
    std::size_t folded = 0;
    for (FaceId f = 0; f < c.patch(0).faces_size(); ++f)
      if (is_folded(c, input, FaceRef{0, f}, 1.0)) {
        state.recorded_normal[0][static_cast<std::size_t>(f)] = Vec3(-1.0, 0.0, 0.0);  // fails now and after
        ++folded;
      }
    REQUIRE(folded > 0);
    REQUIRE_FALSE(move_keeps_orientation(c, state, p, 0.5 * (c.position(p) + reference[12]), 0.0));
    const UnfoldReport r = unfold_triangles(c, state, reference, input, o);
    INFO("folded " << r.folded_before << " -> " << r.folded_after << ", moves " << r.moves);
    CHECK(r.folded_after == 0);
    CHECK(r.moves > 0);
    c.validate();
  }
}

namespace {

/// The point of c at position x (the flat grids have integer corners; exact match).
PointId point_at(const PatchComplex& c, const Vec3& x) {
  for (PointId p = 0; p < c.points_size(); ++p)
    if (c.position(p) == x) return p;
  return kInvalid;
}

}  // namespace

TEST_CASE("recover: undo_crossing_moves puts back a move that makes two sheets cross and keeps the others") {
  MeshSoup s;
  add_flat_grid(s, 4, 0.0);
  add_flat_grid(s, 4, 1.0);
  PatchComplex c = PatchComplex::from_soup(s);
  REQUIRE(intersecting_pairs(c) == 0);
  const std::vector<Vec3> before = c.positions();
  const PointId through = point_at(c, Vec3(2, 2, 0));  // an inner point of the lower sheet
  const PointId nudged = point_at(c, Vec3(0, 0, 0));   // a corner far from it
  REQUIRE(through != kInvalid);
  REQUIRE(nudged != kInvalid);
  c.set_position(through, Vec3(2, 2, 1.5));  // through the upper sheet
  c.set_position(nudged, Vec3(0, 0, 0.1));
  REQUIRE(intersecting_pairs(c) > 0);
  PatchComplex halved = c;
  CHECK(undo_crossing_moves(c, before, 0) == 1);  // no halving: all the way back
  CHECK(intersecting_pairs(c) == 0);
  CHECK(c.position(through) == before[static_cast<std::size_t>(through)]);
  CHECK(c.position(nudged) == Vec3(0, 0, 0.1));
  // Half way back (z 0.75) already separates the sheets: the rest of the move stays.
  CHECK(undo_crossing_moves(halved, before) == 1);
  CHECK(intersecting_pairs(halved) == 0);
  CHECK(halved.position(through).isApprox(Vec3(2, 2, 0.75)));
  CHECK(halved.position(nudged) == Vec3(0, 0, 0.1));
}

TEST_CASE("recover: undo_crossing_moves keeps a move whose crossings were there before") {
  MeshSoup s;
  add_flat_grid(s, 4, 0.0);
  add_flat_grid(s, 4, 1.0);
  PatchComplex c = PatchComplex::from_soup(s);
  const PointId through = point_at(c, Vec3(2, 2, 0));
  REQUIRE(through != kInvalid);
  c.set_position(through, Vec3(2, 2, 1.5));
  const std::size_t crossing = intersecting_pairs(c);
  REQUIRE(crossing > 0);
  const std::vector<Vec3> before = c.positions();
  c.set_position(through, Vec3(2, 2, 1.6));  // the same triangles cross the same ones
  CHECK(undo_crossing_moves(c, before) == 0);
  CHECK(c.position(through) == Vec3(2, 2, 1.6));
  CHECK(intersecting_pairs(c) == crossing);
  CHECK_THROWS_AS(undo_crossing_moves(c, std::vector<Vec3>(3, Vec3::Zero())), InvalidInput);
}

TEST_CASE("recover: undo_crossing_moves finds the crossings when most of the mesh moved") {
  // Every point of the lower sheet moves (as VertexSharpen moves every sharp point), so the
  // incremental finder has more stale boxes than it scans per query and builds its tree
  // anew (PairFinder's kMaxDirty): the crossings must still be found and only they undone.
  MeshSoup s;
  add_flat_grid(s, 24, 0.0);  // 1152 triangles
  add_flat_grid(s, 24, 1.0);
  PatchComplex c = PatchComplex::from_soup(s);
  const std::vector<Vec3> before = c.positions();
  std::vector<PointId> through;
  for (PointId p = 0; p < c.points_size(); ++p) {
    const Vec3 x = c.position(p);
    if (x.z() != 0.0) continue;
    const bool inner = x.x() > 0 && x.x() < 24 && x.y() > 0 && x.y() < 24;
    if (inner && static_cast<int>(x.x()) % 6 == 3 && static_cast<int>(x.y()) % 6 == 3) {
      c.set_position(p, Vec3(x.x(), x.y(), 1.5));  // through the upper sheet
      through.push_back(p);
    } else {
      c.set_position(p, x + Vec3(0.0, 0.0, 0.01 * (1 + (p % 7))));  // a small lift, no crossing
    }
  }
  REQUIRE(through.size() == 16);
  REQUIRE(intersecting_pairs(c) > 0);
  const std::vector<Vec3> moved = c.positions();
  // Each through point and its 6 neighbours (points of its crossing triangles) go back:
  // 16 * 7; the other 513 lower points keep their lift.
  CHECK(undo_crossing_moves(c, before, 0) == 16 * 7);
  CHECK(intersecting_pairs(c) == 0);
  for (const PointId p : through) CHECK(c.position(p) == before[static_cast<std::size_t>(p)]);
  std::size_t kept = 0;
  for (PointId p = 0; p < c.points_size(); ++p) {
    const auto k = static_cast<std::size_t>(p);
    kept += c.position(p) == moved[k] && moved[k] != before[k];
  }
  CHECK(kept == 625 - 16 * 7);
}

TEST_CASE("recover: undo_crossing_moves finds a crossing of two triangles that were degenerate before the step") {
  // PairFinder builds its tree once, over each face's box swept from before the step to
  // after it (session 21); a face degenerate before the step must have its box there too,
  // or a crossing of two such faces is missed. Two triangles, each a segment before (its
  // third point on the other two's line), opened by the step so that they cross.
  MeshSoup s;
  s.positions = {{0, 0, 0}, {2, 0, 0}, {1, 2, 0}, {1, 1, -1}, {1, 1, 1}, {1, -1, 0}};
  s.triangles = {{0, 1, 2}, {3, 4, 5}};
  PatchComplex c = PatchComplex::from_soup(s);
  REQUIRE(intersecting_pairs(c) == 1);
  std::vector<Vec3> before = c.positions();
  before[2] = Vec3(1, 0, 0);  // on the segment 0-1
  before[5] = Vec3(1, 1, 0);  // on the segment 3-4
  CHECK(undo_crossing_moves(c, before, 0) == 2);
  CHECK(c.position(2) == before[2]);
  CHECK(c.position(5) == before[5]);
}
