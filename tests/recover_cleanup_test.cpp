// Tests of the sliver clean-up and of the post-filter with mollified normals.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/parameters.h"
#include "kernel/quality_metrics.h"
#include "recover/post_filter.h"
#include "recover/recover_sharp_edges.h"
#include "recover/sliver_cleanup.h"
#include "recover/untangle.h"
#include "test_shapes.h"

using namespace whet;

namespace {

/// The square [0,n]^2 at z = 0 as n x n quads (two triangles each), unit edges.
MeshSoup flat_grid(int n) {
  MeshSoup s;
  test::LatticePoints P(s, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      test::add_quad(s, P(i, j, 0), P(i + 1, j, 0), P(i + 1, j + 1, 0), P(i, j + 1, 0));
  return s;
}

double rms_z(const PatchComplex& c, const std::vector<char>& mask) {
  double s = 0.0;
  int n = 0;
  for (PointId p = 0; p < c.points_size(); ++p)
    if (mask[static_cast<std::size_t>(p)]) {
      s += c.position(p).z() * c.position(p).z();
      ++n;
    }
  return std::sqrt(s / n);
}

}  // namespace

TEST_CASE("recover: sliver clean-up removes sampler slivers and moves no surviving point") {
  PatchComplex c = PatchComplex::from_soup(flat_grid(8));
  // Slivers as a marching-cubes clamp leaves them next to grid vertices: points a
  // hundredth of an edge from an interior vertex, lifted off the plane.
  int made = 0;
  for (PointId v : {20, 40}) {
    const std::vector<PointId> nb = c.point_neighbours(v);
    const PointId w = nb.front();
    const Vec3 x = c.position(v) + 0.01 * (c.position(w) - c.position(v)).normalized() +
                   Vec3(0.0, 0.0, 0.02);
    c.split_edge(v, w, x);
    ++made;
  }
  REQUIRE(made == 2);
  REQUIRE(count_sharp_edges(c) > 0);  // the tilted slivers read as sharp edges
  std::set<std::array<double, 3>> before;
  for (PointId p = 0; p < c.points_size(); ++p)
    before.insert({c.position(p).x(), c.position(p).y(), c.position(p).z()});
  const auto topo = patch_topology(c, 0);

  const double e = mean_edge_length(c);
  const SliverCleanupReport r = collapse_slivers(c, e);
  CHECK(r.collapsed == 2);
  c.garbage_collection();
  c.validate();
  CHECK(same_topology(patch_topology(c, 0), topo));
  CHECK(count_sharp_edges(c) == 0);
  const PatchMesh& m = c.patch(0);
  for (EdgeId k = 0; k < m.edges_size(); ++k) {
    const HalfedgeId h = PatchMesh::edge_halfedge(k, 0);
    CHECK((c.position(m.point(m.from_vertex(h))) - c.position(m.point(m.to_vertex(h)))).norm() >=
          0.05 * e);
  }
  for (PointId p = 0; p < c.points_size(); ++p)
    CHECK(before.count({c.position(p).x(), c.position(p).y(), c.position(p).z()}) == 1);
}

TEST_CASE("recover: sliver clean-up splits a flat cap and collapses it away") {
  PatchComplex c = PatchComplex::from_soup(flat_grid(6));
  // A point pushed onto (almost) the opposite edge of its neighbours makes flat caps.
  const PointId v = 17;  // interior vertex (2, 3) of the 7 x 7 lattice
  REQUIRE(c.kind(v) == PointKind::Inner);
  const std::vector<PointId> nb = c.point_neighbours(v);
  c.set_position(v, c.position(v) + Vec3(0.499, 0.0, 0.0));
  const double e = mean_edge_length(c);
  SliverCleanupOptions o;
  o.max_edge_rel = 0.05;
  const SliverCleanupReport r = collapse_slivers(c, e, o);
  c.garbage_collection();
  c.validate();
  double min_angle = 180.0;
  double max_angle = 0.0;
  for (FaceId f = 0; f < c.patch(0).faces_size(); ++f) {
    const Tri t = c.patch(0).face_points(f);
    for (double a : triangle_angles(c.position(t[0]), c.position(t[1]), c.position(t[2]))) {
      min_angle = std::min(min_angle, a * 180.0 / std::numbers::pi);
      max_angle = std::max(max_angle, a * 180.0 / std::numbers::pi);
    }
  }
  INFO("caps split " << r.caps_split << ", collapsed " << r.collapsed);
  CHECK(max_angle < 160.0);
  CHECK(min_angle > 0.0);
}

TEST_CASE("recover: the post-filter denoises more than a plain pass and holds masked points") {
  MeshSoup s = flat_grid(24);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.2);
  for (auto& x : s.positions) x.z() += noise(rng);
  const PatchComplex input = PatchComplex::from_soup(s);
  std::vector<char> mask(static_cast<std::size_t>(input.points_size()), 0);
  std::vector<char> inner(mask.size(), 0);
  for (PointId p = 0; p < input.points_size(); ++p) {
    const Vec3& x = input.position(p);
    mask[static_cast<std::size_t>(p)] = input.kind(p) == PointKind::Inner;
    // Away from the border, where both filters see a full support.
    inner[static_cast<std::size_t>(p)] = x.x() > 4 && x.x() < 20 && x.y() > 4 && x.y() < 20;
  }
  const BilateralParams params = absolute_parameters(input, RelativeParameters{});
  PatchComplex plain = input, jones = input;
  bilateral_pass(plain, params, mask);
  PostFilterOptions o;
  o.params = params;
  const PostFilterReport r = post_filter_pass(jones, mask, o);
  CHECK(r.moved > 0);
  const double before = rms_z(input, inner), after_plain = rms_z(plain, inner),
               after = rms_z(jones, inner);
  INFO("rms z: input " << before << ", plain pass " << after_plain << ", post-filter " << after);
  CHECK(after < 0.5 * after_plain);
  CHECK(after < 0.3 * before);
  for (PointId p = 0; p < input.points_size(); ++p)
    if (!mask[static_cast<std::size_t>(p)]) CHECK(jones.position(p) == input.position(p));
  jones.validate();
}

TEST_CASE("recover: untangling moves a point pushed through another sheet back") {
  MeshSoup a = flat_grid(4);
  const MeshSoup b = flat_grid(4);
  const auto offset = static_cast<std::int32_t>(a.positions.size());
  for (Vec3 x : b.positions) a.positions.push_back(x + Vec3(0.0, 0.0, 0.3));
  for (Tri t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  PatchComplex c = PatchComplex::from_soup(a);
  const std::vector<Vec3> reference = c.positions();
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
  state.record_normals(c);
  // An inner point of the upper sheet, pushed down through the lower one.
  const PointId p = offset + 12;  // lattice (2, 2) of the upper 5 x 5 points
  REQUIRE(c.kind(p) == PointKind::Inner);
  c.set_position(p, c.position(p) - Vec3(0.0, 0.0, 0.5));
  const UntangleReport r = untangle_self_intersections(c, state, reference);
  INFO("pairs " << r.pairs_before << " -> " << r.pairs_after << ", moves " << r.moves);
  CHECK(r.pairs_before > 0);
  CHECK(r.pairs_after == 0);
  CHECK(c.position(p).z() > 0.0);   // back above the lower sheet
  CHECK(c.position(p).z() < 0.3);   // but only as far as needed
  for (PointId q = 0; q < c.points_size(); ++q)
    if (q != p) CHECK(c.position(q) == reference[static_cast<std::size_t>(q)]);
}

TEST_CASE("recover: untangling re-tests only moved triangles and still counts every pair with one") {
  // Two sheets 0.3 apart, three upper points pushed through the lower sheet by different
  // depths (several rounds), and an unmoved vertical sheet that crosses both (pairs of
  // the input's own, never counted). After the run, the pairs the incremental search
  // reports must be exactly those a full search finds with a moved triangle.
  MeshSoup a = flat_grid(8);
  const MeshSoup b = flat_grid(8);
  const auto offset = static_cast<std::int32_t>(a.positions.size());
  for (Vec3 x : b.positions) a.positions.push_back(x + Vec3(0.0, 0.0, 0.3));
  for (Tri t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const auto wall = static_cast<std::int32_t>(a.positions.size());
  for (const Vec3& x : {Vec3(6.5, -1, -1), Vec3(6.5, 9, -1), Vec3(6.5, 9, 1), Vec3(6.5, -1, 1)}) a.positions.push_back(x);
  a.triangles.push_back({wall, wall + 1, wall + 2});
  a.triangles.push_back({wall, wall + 2, wall + 3});
  PatchComplex c = PatchComplex::from_soup(a);
  const std::vector<Vec3> reference = c.positions();
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
  state.record_normals(c);
  const int pushed[3][2] = {{2, 2}, {4, 5}, {5, 2}};
  const double depth[3] = {0.5, 1.2, 2.5};
  for (int k = 0; k < 3; ++k) {
    const PointId p = offset + pushed[k][1] * 9 + pushed[k][0];
    c.set_position(p, c.position(p) - Vec3(0.0, 0.0, depth[k]));
  }
  UntangleOptions o;
  o.rounds = 2;  // stop early: some pairs are left to count
  const UntangleReport r = untangle_self_intersections(c, state, reference, o);
  CHECK(r.pairs_before > 0);
  CHECK(r.moves > 0);
  // The full search on the result, keeping the pairs with a moved triangle.
  MeshSoup s;
  s.positions = c.positions();
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) s.triangles.push_back(c.patch(i).face_points(f));
  std::vector<std::pair<FaceId, FaceId>> pairs;
  count_self_intersections(s, 1, &pairs);
  auto moved = [&](FaceId f) {
    for (const PointId p : s.triangles[static_cast<std::size_t>(f)])
      if (c.position(p) != reference[static_cast<std::size_t>(p)]) return true;
    return false;
  };
  std::size_t with_moved = 0, without = 0;
  for (const auto& [x, y] : pairs) (moved(x) || moved(y) ? with_moved : without)++;
  CHECK(without > 0);  // the wall's crossings
  CHECK(r.pairs_after > 0);
  CHECK(r.pairs_after == with_moved);
  // Run to the end: nothing with a moved triangle is left.
  const UntangleReport r2 = untangle_self_intersections(c, state, reference);
  CHECK(r2.pairs_after == 0);
}

TEST_CASE("recover: a face with no recorded normal may still not turn over") {
  // Regression: faces without recorded or input normals (a split that found no triangle
  // to inherit from) were accepted in any orientation by the flip guard.
  PatchComplex c = PatchComplex::from_soup(flat_grid(3));
  MeshRecoveringState none;  // nothing recorded
  const PointId p = 5;       // lattice (1, 1): inner
  REQUIRE(c.kind(p) == PointKind::Inner);
  const Vec3 far = c.position(p) + Vec3(2.5, 0.0, 0.0);  // past its neighbours: folds
  CHECK_FALSE(move_keeps_orientation(c, none, p, far, 0.0));
  CHECK(move_keeps_orientation(c, none, p, c.position(p) + Vec3(0.1, 0.1, 0.0), 0.0));
}

TEST_CASE("recover: the sliver clean-up's cap splits are recorded and inherit the normals of their cap") {
  // Regression: the final sliver clean-up's cap splits left the new triangles without
  // recorded or input normals (the untangling's flip guard then only kept them from
  // turning over in one move) and the new points without a reference position.
  PatchComplex c = PatchComplex::from_soup(flat_grid(6));
  const PointId v = 17;  // interior: moved to 0.02 off the middle of an opposite edge (a cap)
  REQUIRE(c.kind(v) == PointKind::Inner);
  FaceId cap = kInvalid;
  for (FaceId f = 0; f < c.patch(0).faces_size() && cap == kInvalid; ++f) {
    const Tri t = c.patch(0).face_points(f);
    if (t[0] == v || t[1] == v || t[2] == v) cap = f;
  }
  REQUIRE(cap != kInvalid);
  {
    const Tri t = c.patch(0).face_points(cap);
    std::vector<PointId> other;
    for (const PointId q : t)
      if (q != v) other.push_back(q);
    const Vec3 mid = 0.5 * (c.position(other[0]) + c.position(other[1]));
    c.set_position(v, mid + 0.02 * (c.position(v) - mid).normalized());
  }
  const PointId points_before = c.points_size();
  MeshRecoveringState state;
  state.record_normals(c);
  state.record_input_normals(c);
  SliverCleanupOptions o;
  o.max_edge_rel = 0.05;
  const SliverCleanupReport r = collapse_slivers(c, mean_edge_length(c), o, {}, &state);
  REQUIRE(r.caps_split > 0);
  CHECK(r.splits.size() == r.caps_split);
  for (const MeshSlicingSplit& s : r.splits) {
    CHECK(s.point >= points_before);
    CHECK(s.a != s.b);
    CHECK((s.t >= 0.0 && s.t <= 1.0));
  }
  std::size_t faces = 0;
  for (FaceId f = 0; f < c.patch(0).faces_size(); ++f) {
    if (c.patch(0).is_deleted_face(f)) continue;
    ++faces;
    const FaceRef fr{0, f};
    // Every face lies in the plane z = 0, as did the cap it was cut from.
    CHECK(state.normal(fr).isApprox(Vec3::UnitZ()));
    CHECK(state.input_normal_of(fr).isApprox(Vec3::UnitZ()));
  }
  CHECK(faces > 0);
}
