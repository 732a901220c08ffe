// Tests of recover_sharp_edges(), the whole pipeline, on sampled models: a rotated cube
// from marching cubes, a three-material box, and a noisy input.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <set>

#include <Eigen/Geometry>

#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/noise.h"
#include "kernel/patch_complex.h"
#include "recover/recover_sharp_edges.h"

using namespace whet;

namespace {

// The rotation used for the tilted cube (generic: no face is aligned with the grid).
Eigen::Matrix3d test_rotation() {
  return (Eigen::AngleAxisd(0.5, Vec3(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(0.3, Vec3::UnitX()))
      .toRotationMatrix();
}

// Marching cubes of the unit cube [-0.5, 0.5]^3 rotated by test_rotation(), `cells`
// cells along the longest side of its bounding box.
MeshSoup rotated_cube_mc(int cells) {
  const Eigen::Matrix3d R = test_rotation();
  const Vec3 h = Vec3::Constant(0.5);
  auto sdf = [&](const Vec3& p) {
    const Vec3 q = (R.transpose() * p).cwiseAbs() - h;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  };
  ScalarGrid g;
  g.spec = grid_for_bounds(Vec3::Constant(-0.87), Vec3::Constant(0.87), cells, 2);
  g.values.resize(g.spec.num_nodes());
  for (int k = 0; k < g.spec.dims[2]; ++k)
    for (int j = 0; j < g.spec.dims[1]; ++j)
      for (int i = 0; i < g.spec.dims[0]; ++i) g.at(i, j, k) = sdf(g.spec.node(i, j, k));
  return marching_cubes(g, 0.0);
}

struct Chains {
  int corners = 0;                  // points with three or more sharp edges
  std::vector<double> mean_turn_deg;  // per chain between corners
  std::vector<int> corner_degree;
  std::vector<int> chain_edges;       // edges per chain
  std::vector<std::array<PointId, 2>> chain_ends;
  std::vector<double> chain_length;
};

// Sharp edges (turn > acos 0.75) chained between corners (points of sharp degree != 2).
Chains sharp_chains(const PatchComplex& c) {
  std::map<std::pair<PointId, PointId>, std::vector<Vec3>> normals;
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) {
      if (c.patch(i).is_deleted_face(f)) continue;
      const Tri t = c.face_points(FaceRef{i, f});
      const Vec3 n = triangle_normal(c.position(t[0]), c.position(t[1]), c.position(t[2]));
      for (int k = 0; k < 3; ++k)
        normals[std::minmax(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)])]
            .push_back(n);
    }
  std::map<PointId, std::vector<std::pair<PointId, double>>> adj;
  for (const auto& [e, ns] : normals) {
    if (ns.size() != 2) continue;
    const double turn = std::acos(std::clamp(ns[0].dot(ns[1]), -1.0, 1.0)) * 180.0 / std::numbers::pi;
    if (std::cos(turn * std::numbers::pi / 180.0) >= 0.75) continue;
    adj[e.first].push_back({e.second, turn});
    adj[e.second].push_back({e.first, turn});
  }
  Chains out;
  std::set<std::pair<PointId, PointId>> used;
  for (const auto& [p, nb] : adj) {
    if (nb.size() == 2) continue;
    ++out.corners;
    out.corner_degree.push_back(static_cast<int>(nb.size()));
    for (const auto& [q0, turn0] : nb) {
      if (used.count(std::minmax(p, q0))) continue;
      PointId prev = p, cur = q0;
      double sum = turn0;
      double length = (c.position(p) - c.position(q0)).norm();
      int n = 1;
      used.insert(std::minmax(p, q0));
      while (adj[cur].size() == 2) {
        const auto& two = adj[cur];
        const auto& next = two[0].first == prev ? two[1] : two[0];
        used.insert(std::minmax(cur, next.first));
        sum += next.second;
        length += (c.position(cur) - c.position(next.first)).norm();
        ++n;
        prev = cur;
        cur = next.first;
      }
      out.mean_turn_deg.push_back(sum / n);
      out.chain_edges.push_back(n);
      out.chain_ends.push_back({p, cur});
      out.chain_length.push_back(length);
    }
  }
  return out;
}

// The signed volume of every closed patch of a complex, summed.
double total_volume(const PatchComplex& c) {
  double v = 0.0;
  for (PatchId i = 0; i < c.num_patches(); ++i) v += signed_volume(c, i);
  return v;
}

}  // namespace

TEST_CASE("recover: a rotated cube at 32^3 gets 12 sharp chains meeting in 8 corners") {
  PatchComplex c = PatchComplex::from_soup(rotated_cube_mc(32));
  const double v0 = total_volume(c);
  const double e = mean_edge_length(c);
  RecoverOptions o;
  o.validate_each_step = true;  // every operator keeps validate() and the topology
  const RecoverReport r = recover_sharp_edges(c, o);
  CHECK(r.valid);
  CHECK(r.topology_unchanged);
  CHECK(r.sharp_points > 0);
  const Chains ch = sharp_chains(c);
  if (std::getenv("WHET_DEBUG_CHAINS"))
    for (std::size_t i = 0; i < ch.chain_edges.size(); ++i)
      MESSAGE("chain " << i << ": " << ch.chain_edges[i] << " edges, length " << ch.chain_length[i]
                       << ", mean turn " << ch.mean_turn_deg[i]);
  // The true corners of the cube.
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k)
    corners.push_back(test_rotation() * Vec3(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5));
  // The long chains (at least a third of a cube edge) are the cube's edges: 12 of them,
  // turning by 90 degrees within 5, each ending near true corners, every corner reached.
  int long_chains = 0;
  double long_length = 0.0, total_length = 0.0;
  std::vector<int> corner_hits(8, 0);
  for (std::size_t i = 0; i < ch.chain_edges.size(); ++i) {
    total_length += ch.chain_length[i];
    if (ch.chain_length[i] < 1.0 / 3.0) continue;
    ++long_chains;
    long_length += ch.chain_length[i];
    CHECK(ch.mean_turn_deg[i] == doctest::Approx(90.0).epsilon(5.0 / 90.0));
    for (const PointId end : ch.chain_ends[i])
      for (int k = 0; k < 8; ++k)
        if ((c.position(end) - corners[static_cast<std::size_t>(k)]).norm() < 2.5 * e)
          ++corner_hits[static_cast<std::size_t>(k)];
  }
  CHECK(long_chains >= 12);
  CHECK(long_chains <= 14);  // a corner defect may cut one edge in two
  // Every corner is reached, and nearly every chain end is at a corner (3 per corner
  // ideally; a defect near a corner may stop a chain short of it).
  int hits = 0;
  for (const int h : corner_hits) {
    CHECK(h >= 1);
    hits += h;
  }
  CHECK(hits >= 20);
  // Whatever else is sharp (spurs at defects) is short.
  CHECK(long_length == doctest::Approx(12.0).epsilon(0.08));
  CHECK(total_length < 12.0 * 1.15);
  CHECK(total_volume(c) == doctest::Approx(v0).epsilon(0.005));
}

TEST_CASE("recover: bad options are rejected with the field's name") {
  PatchComplex c = PatchComplex::from_soup(rotated_cube_mc(8));
  RecoverOptions o;
  o.alpha = -1.0;
  CHECK_THROWS_WITH_AS(recover_sharp_edges(c, o), doctest::Contains("alpha"), InvalidInput);
  o = {};
  o.rounds = -2;
  CHECK_THROWS_WITH_AS(recover_sharp_edges(c, o), doctest::Contains("rounds"), InvalidInput);
}

namespace {

// Two tilted boxes side by side, materials A and B, extracted at `cells`: three patches
// (A|outside, B|outside, A|B) meeting along the junction loop of the wall x_local = 0.
MeshSoup two_box_scene(int cells) {
  Transform t;
  t.rotation = test_rotation();
  ImplicitScene scene;
  scene.materials.push_back({"A", transformed(make_box(Vec3(-0.8, -0.4, -0.3), Vec3(0.0, 0.4, 0.3)), t)});
  scene.materials.push_back({"B", transformed(make_box(Vec3(0.0, -0.4, -0.3), Vec3(0.8, 0.4, 0.3)), t)});
  const Bounds b = scene_bounds(scene);
  const GridSpec spec = grid_for_bounds(b.min, b.max, cells, 2);
  return extract_multi_material(sample_scene_labels(scene, spec), sample_scene_fields(scene, spec));
}

// The junction: geometric edges held by three or more patches. Returns the number of its
// points whose junction degree is not 2 (0 when the junction is closed curves), and the
// points themselves.
int junction_defects(const PatchComplex& c, std::set<PointId>& points) {
  std::map<std::pair<PointId, PointId>, int> copies;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    const PatchMesh& m = c.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
      ++copies[std::minmax(m.point(m.from_vertex(h)), m.point(m.to_vertex(h)))];
    }
  }
  std::map<PointId, int> degree;
  for (const auto& [e, n] : copies)
    if (n >= 3) {
      ++degree[e.first];
      ++degree[e.second];
    }
  int defects = 0;
  for (const auto& [p, d] : degree) {
    points.insert(p);
    defects += d != 2;
  }
  return defects;
}

}  // namespace

TEST_CASE("recover: a three-material model keeps its junction curve") {
  PatchComplex c = PatchComplex::from_soup(two_box_scene(32));
  REQUIRE(c.num_patches() == 3);
  std::set<PointId> before;
  REQUIRE(junction_defects(c, before) == 0);
  REQUIRE(before.size() > 20);
  const double e = mean_edge_length(c);
  auto off_wall = [&](const std::set<PointId>& pts) {  // largest |x_local| of the junction
    double worst = 0.0;
    for (const PointId p : pts) worst = std::max(worst, std::abs((test_rotation().transpose() * c.position(p)).x()));
    return worst;
  };
  const double off_before = off_wall(before);
  std::vector<double> volumes;
  for (PatchId i = 0; i < c.num_patches(); ++i) volumes.push_back(signed_volume(c, i));
  RecoverOptions o;
  o.validate_each_step = true;
  const RecoverReport r = recover_sharp_edges(c, o);
  CHECK(r.valid);
  CHECK(r.topology_unchanged);
  CHECK(c.num_patches() == 3);
  std::set<PointId> after;
  CHECK(junction_defects(c, after) == 0);  // still closed curves, no branch, no gap
  CHECK(after.size() > 0.6 * before.size());
  // The junction stays on the wall between the materials, no worse than it was.
  CHECK(off_wall(after) <= std::max(off_before, 0.25 * e));
  // Every material keeps its volume (the wall patch has none: it is open).
  for (PatchId i = 0; i < c.num_patches(); ++i)
    if (patch_topology(c, i).closed())
      CHECK(signed_volume(c, i) == doctest::Approx(volumes[static_cast<std::size_t>(i)]).epsilon(0.01));
  // The outer box edges came out sharp: many more single-wide sharp edges than the
  // junction alone accounts for.
  CHECK(r.output_sharp_edges > after.size() + 50);
}

TEST_CASE("recover: a noisy input moves its non-sharp region only by the post-filter") {
  MeshSoup soup = rotated_cube_mc(24);
  NoiseOptions n;
  n.sigma_rel = 0.2;
  n.seed = 7;
  add_gaussian_noise(soup, n);
  const PatchComplex input = PatchComplex::from_soup(soup);
  std::set<std::array<double, 3>> input_positions;
  for (const Vec3& x : input.positions()) input_positions.insert({x.x(), x.y(), x.z()});

  RecoverOptions never;
  never.post_filter = PostFilter::Never;
  PatchComplex a = input;
  const RecoverReport ra = recover_sharp_edges(a, never);
  CHECK_FALSE(ra.post_filtered);
  CHECK(ra.noise_deg > never.noise_threshold_deg);  // the automatic rule sees the noise
  REQUIRE(ra.sharp_point.size() == static_cast<std::size_t>(a.points_size()));
  // Without the post-filter no non-sharp point moved at all; the only new ones are the
  // feet of the flat caps the sliver clean-up split (points on input edges).
  std::vector<char> non_sharp(static_cast<std::size_t>(a.points_size()), 0);
  std::size_t new_points = 0;
  for (PointId p = 0; p < a.points_size(); ++p) {
    if (ra.sharp_point[static_cast<std::size_t>(p)] || a.kind(p) == PointKind::Unused) continue;
    non_sharp[static_cast<std::size_t>(p)] = 1;
    const Vec3& x = a.position(p);
    new_points += input_positions.count({x.x(), x.y(), x.z()}) == 0;
  }
  CHECK(new_points <= ra.slivers.caps_split + ra.final_slivers.caps_split);
  // With it, the result is exactly that one post-filter pass (bilateral, mollified
  // normals) over the non-sharp points.
  PatchComplex b = input;
  const RecoverReport rb = recover_sharp_edges(b);  // automatic: noisy, so it runs
  CHECK(rb.post_filtered);
  CHECK(rb.sharp_point == ra.sharp_point);
  // The post-filter moves every inner and common point (post_filter_all_points).
  std::vector<char> filtered(static_cast<std::size_t>(a.points_size()), 0);
  for (PointId p = 0; p < a.points_size(); ++p)
    filtered[static_cast<std::size_t>(p)] = a.kind(p) == PointKind::Inner || a.kind(p) == PointKind::Common;
  PostFilterOptions pf;
  pf.params = ra.params;
  pf.mollification_passes = never.post_filter_mollification_passes;
  post_filter_pass(a, filtered, pf);
  REQUIRE(a.points_size() == b.points_size());
  int moved = 0;
  for (PointId p = 0; p < a.points_size(); ++p) {
    CHECK(a.position(p) == b.position(p));
    if (non_sharp[static_cast<std::size_t>(p)]) {
      const Vec3& x = b.position(p);
      moved += input_positions.count({x.x(), x.y(), x.z()}) == 0;
    }
  }
  CHECK(moved > 0);
  CHECK(rb.topology_unchanged);
  // A clean input does not trigger the automatic post-filter.
  PatchComplex clean = PatchComplex::from_soup(rotated_cube_mc(24));
  const RecoverReport rc = recover_sharp_edges(clean);
  CHECK_FALSE(rc.post_filtered);
}
