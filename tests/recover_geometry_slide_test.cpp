// Geometry recovering's other-face slide (GeometryRecoveringOptions::slide_cone_deg, off
// by default): a plane of another side pulls a filtered point along its own tangent plane
// only, to the line where the two planes meet. At a crease that turns by less than 90
// degrees between a curved side and a flat face, the paper's step moves the side points
// off their side onto the flat face's extension (docs/recover-notes.md, Known limits).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
#include "recover/bilateral_filter.h"
#include "recover/geometry_recovering.h"
#include "recover/parameters.h"
#include "recover/recover_sharp_edges.h"
#include "cut_sphere.h"
#include "scene_sampling.h"
#include "sampled_fields.h"

namespace {
using namespace whet;

constexpr double kTurnDeg = test::kCutSphereTurnDeg;
using test::crease_distance;
using test::cut_sphere;

/// Mean angle (degrees) between the units on the sphere side within `band` of the crease
/// and the sphere's normal at their centre.
double side_normal_error(const HermiteCollection& field, double z0, double band, double below) {
  double sum = 0.0, area = 0.0;
  for (const HermiteUnit& u : field.units()) {
    if (!(u.area > 0.0) || u.center.z() > z0 - below || crease_distance(u.center, z0) > band) continue;
    const double c = std::clamp(u.normal.dot(u.center.normalized()), -1.0, 1.0);
    sum += u.area * std::acos(c) * 180.0 / std::numbers::pi;
    area += u.area;
  }
  REQUIRE(area > 0.0);
  return sum / area;
}

}  // namespace

TEST_CASE("recover: the slide step stays in the point's tangent plane and reaches the other plane") {
  const Vec3 m(0.0, 0.0, 1.0);
  const double a = kTurnDeg * std::numbers::pi / 180.0;
  const Vec3 n(std::sin(a), 0.0, std::cos(a));  // another side, 57 degrees away
  const double h = 0.3;
  const double cone = std::cos(30.0 * std::numbers::pi / 180.0);
  const Vec3 s = filter_step(h, n, m, cone);
  CHECK(std::abs(s.dot(m)) < 1e-12);     // never off the point's own tangent plane
  CHECK(std::abs(s.dot(n) - h) < 1e-12);  // ends on the other plane, as the paper's step
  CHECK(s.norm() == doctest::Approx(h / std::sin(a)));
  // at a right angle the slide is the paper's step; within the cone and without an own
  // normal it is the paper's step exactly
  const Vec3 right(1.0, 0.0, 0.0);
  CHECK((filter_step(h, right, m, cone) - h * right).norm() < 1e-15);
  const Vec3 near(std::sin(0.2), 0.0, std::cos(0.2));
  CHECK(filter_step(h, near, m, cone) == h * near);
  CHECK(filter_step(h, n, Vec3::Zero(), cone) == h * n);
  CHECK(filter_step(h, -m, m, cone) == -h * m);  // opposite planes: no line, the paper's step
}

TEST_CASE("recover: the geometry slide keeps a curved side beside a 57-degree crease on its surface") {
  double z0 = 0.0;
  PatchComplex complex = cut_sphere(z0);
  const double edge = mean_edge_length(complex);
  const BilateralParams params = absolute_parameters(complex, RelativeParameters{});
  // the sharp band recognition marks: points within 1.5 mean edges of the crease
  std::vector<char> sharp(static_cast<std::size_t>(complex.points_size()), 0);
  for (PointId p = 0; p < complex.points_size(); ++p)
    sharp[static_cast<std::size_t>(p)] = crease_distance(complex.position(p), z0) < 1.5 * edge;
  const std::vector<Vec3> before = complex.positions();
  GeometryRecoveringOptions paper;  // no side lock: the paper's filter
  GeometryRecoveringOptions slide = paper;
  slide.slide_cone_deg = 30.0;  // the option's gate (5 / 10 degrees)
  GeometryRecoveringReport rp, rs;
  const HermiteCollection f_paper = recover_geometry(complex, sharp, params, paper, &rp);
  const HermiteCollection f_slide = recover_geometry(complex, sharp, params, slide, &rs);
  CHECK(complex.positions() == before);  // positions restored
  CHECK(rp.sliding_points == 0);
  CHECK(rs.sliding_points > 0);
  const HermiteCollection f_input(encode_hermite_units(complex), 2.0 * params.sigma_c);
  const double band = 2.0 * edge, below = 0.3 * edge;
  const double e_in = side_normal_error(f_input, z0, band, below);
  const double e_paper = side_normal_error(f_paper, z0, band, below);
  const double e_slide = side_normal_error(f_slide, z0, band, below);
  CAPTURE(edge);
  CAPTURE(e_in);
  CAPTURE(e_paper);
  CAPTURE(e_slide);
  // The paper's passes tilt the side units beside the crease towards the top plane
  // (measured: input 4.0 degrees off the sphere, paper 19.9); the slide takes back part
  // of it (15.3; 13.3 with the slide at every point): the crease points themselves still
  // run onto the top plane's extension, and the side triangles touching them tilt.
  CHECK(e_paper > e_in + 10.0);
  CHECK(e_slide < e_paper - 3.0);
}

TEST_CASE("recover: the geometry slide puts freeform's 57-degree creases back on their true line") {
  const auto models = bundled_models();
  const PatchComplex input = PatchComplex::from_soup(test::sample_scene_mc(test::model_named(models, "freeform").scene, 64));
  const MeshSoup input_soup = input.to_soup();
  const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/freeform.obj");
  QualityOptions q;
  q.samples = 20000;
  PatchComplex plain = input, slid = input;
  // the slide acts in geometry recovering's passes: both runs without the region hold
  // (since session 12 the outcome-checked hold, on by default, keeps freeform's creases out
  // of those passes and gives f1 0.986 by itself)
  RecoverOptions no_hold;
  no_hold.geometry_hold_check_deg = 0.0;
  const RecoverReport r_plain = recover_sharp_edges(plain, no_hold);
  RecoverOptions o = no_hold;
  o.geometry_slide_cone_deg = 30.0;
  const RecoverReport r_slid = recover_sharp_edges(slid, o);
  CHECK(r_plain.geometry.sliding_points == 0);
  CHECK(r_slid.geometry.sliding_points > 0);
  const QualityReport a = compare_quality(plain.to_soup(), truth, q, &input_soup);
  const QualityReport c = compare_quality(slid.to_soup(), truth, q, &input_soup);
  CAPTURE(a.f1);
  CAPTURE(c.f1);
  CAPTURE(a.hausdorff);
  CAPTURE(c.hausdorff);
  CAPTURE(a.normal_err_deg);
  CAPTURE(c.normal_err_deg);
  // Measured at 64^3 (default -> slide): f1 0.951 -> 0.989, normal error 2.27 -> 2.15 deg,
  // hausdorff 0.0054 -> 0.004 (the input's 0.0034).
  // (session 8: 0.955 -> 0.989 on main). The slide must make the difference, not the
  // default's shortfall: a better default must not fail this test.
  CHECK(c.f1 >= 0.98);
  CHECK(c.f1 > a.f1 + 0.02);
  CHECK(c.normal_err_deg < a.normal_err_deg);
  CHECK(c.hausdorff < a.hausdorff);
  CHECK(c.e_mean < a.e_mean);
  CHECK(c.input->new_flipped == 0);
  CHECK(c.input->new_self_intersections == 0);
  CHECK(c.input->topology_kept);
}

TEST_CASE("recover: the geometry slide's options are checked") {
  GeometryRecoveringOptions o;
  o.slide_cone_deg = -1.0;
  CHECK_THROWS_AS(check_side_lock(o, "t"), InvalidInput);
  o.slide_cone_deg = 30.0;
  o.slide_keel_full_deg = 10.0;
  o.slide_keel_free_deg = 5.0;
  CHECK_THROWS_AS(check_side_lock(o, "t"), InvalidInput);
  o.slide_keel_free_deg = 20.0;
  CHECK_NOTHROW(check_side_lock(o, "t"));
}
