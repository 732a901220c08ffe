// Tests of recover/recognition.h and recover/baselines.h (Sec. 3 of the paper).
#include "recover/recognition.h"

#include <doctest/doctest.h>

#include <cmath>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "recover/baselines.h"
#include "tests/recognition_sampled.h"
#include "tests/recognition_test_meshes.h"

namespace {
using namespace whet;

/// Structural invariants of SharpRegions on complex c.
void check_regions(const PatchComplex& c, const SharpRegions& r) {
  REQUIRE(r.sharp_point.size() == static_cast<std::size_t>(c.points_size()));
  REQUIRE(r.tau.size() == static_cast<std::size_t>(c.points_size()));
  CHECK(std::is_sorted(r.sharp_region_edges.begin(), r.sharp_region_edges.end()));
  CHECK(std::adjacent_find(r.sharp_region_edges.begin(), r.sharp_region_edges.end()) ==
        r.sharp_region_edges.end());
  for (const auto& e : r.sharp_region_edges) {
    CHECK(e[0] < e[1]);
    CHECK(r.sharp_point[static_cast<std::size_t>(e[0])]);
    CHECK(r.sharp_point[static_cast<std::size_t>(e[1])]);
    CHECK(!c.edge_copies(e[0], e[1]).empty());  // a real edge of the complex
    CHECK(r.is_sharp_region_edge(e[1], e[0]));
  }
  REQUIRE(r.sharp_region_face.size() == static_cast<std::size_t>(c.num_patches()));
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f)
      if (r.sharp_region_face[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)]) {
        const Tri t = c.face_points(FaceRef{i, f});
        CHECK(r.is_sharp_region_edge(t[0], t[1]));
        CHECK(r.is_sharp_region_edge(t[1], t[2]));
        CHECK(r.is_sharp_region_edge(t[2], t[0]));
      }
  for (PointId p = 0; p < c.points_size(); ++p)
    if (r.sharp_point[static_cast<std::size_t>(p)]) CHECK(r.tau[static_cast<std::size_t>(p)] < 0.75);
}

}  // namespace

TEST_CASE("recognition: a rotated marching-cubes cube has its 12 edges found, positions kept bit for bit") {
  const Vec3 lo(-1, -1, -1), hi(1, 1, 1);
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  const MeshSoup soup =
      testmesh::sample_solid(transformed(make_box(lo, hi), t), Vec3::Constant(-1.8), Vec3::Constant(1.8), 32);
  const PatchComplex c = PatchComplex::from_soup(soup);
  c.validate();
  const std::vector<Vec3> before = c.positions();
  RecognitionReport rep;
  const SharpRegions r = recognize_sharp_features(c, {}, &rep);
  CHECK(c.positions() == before);  // bit for bit (operator== on Eigen vectors is exact)
  c.validate();
  check_regions(c, r);
  const double e = rep.mean_edge;
  CHECK(e == doctest::Approx(mean_edge_length(c)));
  const auto segs = testmesh::box_edges(lo, hi, t);
  // Every one of the 12 edges is covered along its whole length.
  for (const auto& s : segs) {
    const auto cp = coverage_purity(c, r.sharp_point, {s}, 0.1 * e, 1.0 * e, 2.0 * e);
    CHECK(cp.coverage >= 0.97);
  }
  const auto all = coverage_purity(c, r.sharp_point, segs, 0.1 * e, 1.0 * e, 2.0 * e);
  CHECK(all.purity >= 0.95);
  CHECK(rep.sharp_points == r.num_sharp_points());
  CHECK(rep.sharp_region_edges == r.sharp_region_edges.size());
  CHECK(rep.sharp_region_edges > 0);
  CHECK(rep.sharp_region_faces > 0);
  // No face far from an edge is a sharp-region face.
  for (FaceId f = 0; f < c.patch(0).faces_size(); ++f)
    if (r.sharp_region_face[0][static_cast<std::size_t>(f)]) {
      const Tri tr = c.face_points(FaceRef{0, f});
      const Vec3 cen = triangle_centroid(c.position(tr[0]), c.position(tr[1]), c.position(tr[2]));
      double d = 1e9;
      for (const auto& s : segs) d = std::min(d, segment_distance(cen, s));
      CHECK(d < 2.0 * e);
    }
}

TEST_CASE("recognition: the two sides of a thin slab are isolated") {
  // 64^3 over [-1.8, 1.8]: cells of 0.056, slab 0.2 thick (about 3.5 cells, 3.6 mean edges).
  const Vec3 lo(-1, -1, -0.1), hi(1, 1, 0.1);
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  const MeshSoup soup =
      testmesh::sample_solid(transformed(make_box(lo, hi), t), Vec3::Constant(-1.8), Vec3::Constant(1.8), 64);
  const PatchComplex c = PatchComplex::from_soup(soup);
  const SharpRegions r = recognize_sharp_features(c);
  check_regions(c, r);
  const double e = mean_edge_length(c);
  std::size_t joins = 0, thin_side_links = 0;
  for (const auto& ed : r.sharp_region_edges) {
    const Vec3 a = t.to_local(c.position(ed[0])), b = t.to_local(c.position(ed[1]));
    if ((a.z() > 0.25 * e && b.z() < -0.25 * e) || (a.z() < -0.25 * e && b.z() > 0.25 * e)) ++joins;
  }
  // Pseudo-sharp edges across the thin side exist (both rims' sharp bands touch) ...
  for (PointId p = 0; p < c.points_size(); ++p) {
    if (!r.sharp_point[static_cast<std::size_t>(p)]) continue;
    for (const PointId q : c.point_neighbours(p)) {
      if (q < p || !r.sharp_point[static_cast<std::size_t>(q)]) continue;
      const Vec3 a = t.to_local(c.position(p)), b = t.to_local(c.position(q));
      if ((a.z() > 0.25 * e && b.z() < -0.25 * e) || (a.z() < -0.25 * e && b.z() > 0.25 * e)) ++thin_side_links;
    }
  }
  CHECK(thin_side_links > 0);
  // ... but no sharp-region edge joins the two rims.
  CHECK(joins == 0);
}

TEST_CASE("recognition: a flat plane has no sharp vertex; a book's spine is sharp") {
  auto plane = testmesh::plane(12, 1.0);
  testmesh::jitter(plane, 0.0, 1);
  const PatchComplex cp = PatchComplex::from_soup(plane);
  const SharpRegions rp = recognize_sharp_features(cp);
  CHECK(rp.num_sharp_points() == 0);
  CHECK(rp.sharp_region_edges.empty());

  const PatchComplex cb = PatchComplex::from_soup(testmesh::book(8, 1.0));
  const SharpRegions rb = recognize_sharp_features(cb);
  check_regions(cb, rb);
  for (PointId p = 0; p < cb.points_size(); ++p)
    if (cb.is_common(p)) CHECK(rb.sharp_point[static_cast<std::size_t>(p)]);  // pages meet at 120 deg
  // Inner page vertices far from the spine gather only their own flat page.
  for (PointId p = 0; p < cb.points_size(); ++p) {
    const Vec3 x = cb.position(p);
    if (std::hypot(x.x(), x.y()) > 1.1) CHECK(rb.tau[static_cast<std::size_t>(p)] > 0.999);
  }
}

TEST_CASE("recognition: bad options throw InvalidInput") {
  const PatchComplex c = PatchComplex::from_soup(testmesh::box(3, 3, 3, 1.0));
  RecognitionOptions o;
  o.cos_theta = 1.5;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), InvalidInput);
  o = {};
  o.mollification_passes = -1;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), InvalidInput);
  o = {};
  o.sigma_c_rel = 0.0;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), InvalidInput);
  o = {};
  o.degenerate_max_angle_deg = 30.0;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), InvalidInput);
  o = {};
  o.tau_min_agreeing = -1;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), InvalidInput);
  o = {};
  o.min_sharp_neighbours = -2;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), InvalidInput);
  o = {};
  o.normal_smoothing_rel = -0.5;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), InvalidInput);
  o = {};
  o.plain_check_passes = -1;
  CHECK_THROWS_WITH_AS(recognize_sharp_features(c, o), doctest::Contains("plain_check_passes"), InvalidInput);
  o = {};
  o.plain_check_radius_rel = std::nan("");
  CHECK_THROWS_WITH_AS(recognize_sharp_features(c, o), doctest::Contains("plain_check_radius_rel"), InvalidInput);
  o = {};
  o.area_reference_passes = -1;
  CHECK_THROWS_WITH_AS(recognize_sharp_features(c, o), doctest::Contains("area_reference_passes"), InvalidInput);
  o = {};
  o.edge_stretch_tolerance = INFINITY;
  CHECK_THROWS_WITH_AS(recognize_sharp_features(c, o), doctest::Contains("edge_stretch_tolerance"), InvalidInput);
  o = {};
  o.area_reference_passes = 9;  // more than mollification_passes: clamped, not an error
  CHECK_NOTHROW(recognize_sharp_features(c, o));
  CHECK_THROWS_AS(recognize_sharp_features(PatchComplex{}), InvalidInput);
}

TEST_CASE("recognition: baselines on a sharp box and on a marching-cubes cube") {
  const PatchComplex box = PatchComplex::from_soup(testmesh::box(4, 4, 4, 1.0));
  const auto d = dihedral_sharp_points(box);
  for (PointId p = 0; p < box.points_size(); ++p) {
    const Vec3 x = box.position(p);
    int on = 0;
    for (int k = 0; k < 3; ++k) on += (x[k] == 0.0 || x[k] == 4.0) ? 1 : 0;
    CHECK((d[static_cast<std::size_t>(p)] != 0) == (on >= 2));  // exactly the box-edge points
  }
  const Vec3 lo(-1, -1, -1), hi(1, 1, 1);
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  const PatchComplex c = PatchComplex::from_soup(
      testmesh::sample_solid(transformed(make_box(lo, hi), t), Vec3::Constant(-1.8), Vec3::Constant(1.8), 24));
  const std::vector<Vec3> before = c.positions();
  FilteredDihedralOptions fo;
  fo.passes = 3;
  const auto f = filtered_dihedral_sharp_points(c, fo);
  CHECK(c.positions() == before);
  CHECK(f.size() == static_cast<std::size_t>(c.points_size()));
  CHECK(std::count(f.begin(), f.end(), 1) > 0);
  CHECK_THROWS_AS(coverage_purity(c, std::vector<char>(3, 0), {}, 0.1, 1.0, 1.0), InvalidInput);
}

TEST_CASE("recognition: robust tau ignores one tilted triangle; pruning drops an isolated sharp vertex") {
  // A flat plane with one vertex lifted: its triangles tilt, the plain min of Eq. 8 sees
  // them, the robust variant (normals need agreeing neighbours) does not.
  auto plane = testmesh::plane(12, 1.0);
  PointId centre = 0;
  double best = 1e9;
  Vec3 mid = Vec3::Zero();
  for (const Vec3& x : plane.positions) mid += x;
  mid /= static_cast<double>(plane.positions.size());
  for (std::size_t i = 0; i < plane.positions.size(); ++i)
    if ((plane.positions[i] - mid).norm() < best) best = (plane.positions[i] - mid).norm(), centre = static_cast<PointId>(i);
  plane.positions[static_cast<std::size_t>(centre)].z() += 0.6;
  const PatchComplex c = PatchComplex::from_soup(plane);
  const double e = mean_edge_length(c);
  TauOptions plain;
  plain.degenerate_min_angle_deg = 0.0;
  plain.degenerate_max_angle_deg = 180.0;
  const auto t0 = compute_tau(c, 1.5 * e, plain);
  CHECK(t0[static_cast<std::size_t>(centre)] < 0.75);
  TauOptions robust = plain;
  robust.min_agreeing = 3;
  robust.agree_cos = std::cos(20.0 * 3.14159265358979 / 180.0);
  const auto t1 = compute_tau(c, 1.5 * e, robust);
  for (PointId p = 0; p < c.points_size(); ++p) {
    CHECK(t1[static_cast<std::size_t>(p)] >= t0[static_cast<std::size_t>(p)] - 1e-12);  // fewer pairs
    if ((c.position(p) - c.position(centre)).norm() > 3.0 * e) CHECK(t1[static_cast<std::size_t>(p)] > 0.999);
  }
  CHECK(t1[static_cast<std::size_t>(centre)] >= 0.75);  // no longer sharp
  // The old overload equals the options overload with defaults.
  CHECK(compute_tau(c, 1.5 * e, 0.0, 180.0) == t0);
  // Pruning: the bump's few sharp vertices are a small cluster; a requirement of more
  // sharp neighbours than the cluster has removes all of them.
  RecognitionOptions o;
  o.mollification_passes = 0;
  o.normal_smoothing_rel = 0.0;  // the raw normals: the bump is what pruning must see
  o.plain_check_passes = 0;      // (a plain pass would smooth the bump away before pruning)
  o.degenerate_min_angle_deg = 0.0;
  o.degenerate_max_angle_deg = 180.0;
  RecognitionReport rep;
  const SharpRegions r0 = recognize_sharp_features(c, o, &rep);
  const std::size_t n0 = r0.num_sharp_points();
  REQUIRE(n0 > 0);
  o.min_sharp_neighbours = static_cast<int>(n0);
  const SharpRegions r1 = recognize_sharp_features(c, o, &rep);
  CHECK(r1.num_sharp_points() == 0);
  CHECK(rep.pruned_points == n0);
  CHECK(r1.tau == r0.tau);
  check_regions(c, r1);
  // A box's edges are long clusters: pruning with a small requirement keeps them.
  const PatchComplex b = PatchComplex::from_soup(testmesh::box(6, 6, 6, 1.0));
  RecognitionOptions ob;
  const std::size_t nb = recognize_sharp_features(b, ob).num_sharp_points();
  ob.min_sharp_neighbours = 2;
  CHECK(recognize_sharp_features(b, ob).num_sharp_points() == nb);
}
