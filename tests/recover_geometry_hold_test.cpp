// Geometry recovering's region hold (GeometryRecoveringOptions::hold_turn_full_deg, off by
// default): a connected sharp region whose median turn is obtuse keeps its input faces as
// units (fewer filter passes), because at a crease turning by less than 90 degrees the
// passes run the points of a curved side onto the other face's extension
// (docs/recover-notes.md, Known limits and "Per-region decisions for freeform's obtuse creases").
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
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

/// Largest distance between a unit's centre and the centre of the input face it encodes
/// (units are in face order, one per live face).
double max_unit_shift(const HermiteCollection& field, const HermiteCollection& input) {
  REQUIRE(field.units().size() == input.units().size());
  double d = 0.0;
  for (std::size_t i = 0; i < field.units().size(); ++i)
    d = std::max(d, (field.units()[i].center - input.units()[i].center).norm());
  return d;
}

}  // namespace

TEST_CASE("recover: the region hold keeps the units of an obtuse crease's region and not of a right angle") {
  double z0 = 0.0;
  PatchComplex complex = cut_sphere(z0);
  const double edge = mean_edge_length(complex);
  const BilateralParams params = absolute_parameters(complex, RelativeParameters{});
  std::vector<char> sharp(static_cast<std::size_t>(complex.points_size()), 0);
  for (PointId p = 0; p < complex.points_size(); ++p)
    sharp[static_cast<std::size_t>(p)] = crease_distance(complex.position(p), z0) < 1.5 * edge;
  const std::vector<Vec3> before = complex.positions();
  const HermiteCollection input(encode_hermite_units(complex), 2.0 * params.sigma_c);
  GeometryRecoveringOptions paper;  // the paper's filter, every region moves
  GeometryRecoveringOptions hold = paper;
  hold.hold_turn_full_deg = 70.0;
  GeometryRecoveringReport rp, rh;
  const HermiteCollection f_paper = recover_geometry(complex, sharp, params, paper, &rp);
  const HermiteCollection f_hold = recover_geometry(complex, sharp, params, hold, &rh);
  CHECK(complex.positions() == before);
  CHECK(rp.held_points == 0);
  CHECK(rh.held_points == rh.filtered_points);  // one region, turning by about 57 degrees
  CHECK(rh.max_displacement == 0.0);
  CHECK(max_unit_shift(f_hold, input) == 0.0);
  CHECK(max_unit_shift(f_paper, input) > 0.1 * edge);

  // a right angle (a cube's edges) is not held: the passes move its points as before
  const GridSpec spec = grid_for_bounds(Vec3::Constant(-1.0), Vec3::Constant(1.0), 20);
  const ScalarGrid g = test::sample_field(spec, [&](const Vec3& p) {
    return std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}) - 0.7;
  });
  PatchComplex cube = PatchComplex::from_soup(marching_cubes(g, 0.0));
  const double e_cube = mean_edge_length(cube);
  const BilateralParams pc = absolute_parameters(cube, RelativeParameters{});
  std::vector<char> edges(static_cast<std::size_t>(cube.points_size()), 0);
  for (PointId p = 0; p < cube.points_size(); ++p) {
    const Vec3 a = cube.position(p).cwiseAbs();
    int near = 0;
    for (int k = 0; k < 3; ++k) near += a[k] > 0.7 - 1.5 * e_cube;
    edges[static_cast<std::size_t>(p)] = near >= 2;
  }
  GeometryRecoveringReport cp, ch;
  const HermiteCollection c_paper = recover_geometry(cube, edges, pc, paper, &cp);
  const HermiteCollection c_hold = recover_geometry(cube, edges, pc, hold, &ch);
  CHECK(ch.held_points == 0);
  CHECK(ch.max_displacement == cp.max_displacement);
}

TEST_CASE("recover: the region hold's options are checked") {
  GeometryRecoveringOptions o;
  CHECK_NOTHROW(check_side_lock(o, "t"));
  o.hold_turn_full_deg = -1.0;
  CHECK_THROWS_AS(check_side_lock(o, "t"), InvalidInput);
  o.hold_turn_full_deg = 90.0;  // free stays 85
  CHECK_THROWS_AS(check_side_lock(o, "t"), InvalidInput);
  o.hold_turn_full_deg = 70.0;
  CHECK_NOTHROW(check_side_lock(o, "t"));
  o.hold_turn_free_deg = 200.0;
  CHECK_THROWS_AS(check_side_lock(o, "t"), InvalidInput);
  RecoverOptions r;
  r.geometry_hold_turn_full_deg = 90.0;
  PatchComplex c = PatchComplex::from_soup(marching_cubes(
      test::sample_field(grid_for_bounds(Vec3::Constant(-1.0), Vec3::Constant(1.0), 8),
                         [](const Vec3& p) { return test::sd_sphere(p, Vec3::Zero(), 0.7); }),
      0.0));
  CHECK_THROWS_AS(recover_sharp_edges(c, r), InvalidInput);
}

TEST_CASE("recover: the region hold puts freeform's 57-degree creases back on their true line") {
  const auto models = bundled_models();
  const PatchComplex input = PatchComplex::from_soup(test::sample_scene_mc(test::model_named(models, "freeform").scene, 64));
  const MeshSoup input_soup = input.to_soup();
  const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/freeform.obj");
  QualityOptions q;
  q.samples = 20000;
  PatchComplex held = input;
  RecoverOptions o;
  o.geometry_hold_turn_full_deg = 70.0;
  const RecoverReport r = recover_sharp_edges(held, o);
  CHECK(r.geometry.held_points > 0);
  const QualityReport in = compare_quality(input_soup, truth, q);
  const QualityReport c = compare_quality(held.to_soup(), truth, q, &input_soup);
  CAPTURE(in.hausdorff);
  CAPTURE(c.hausdorff);
  CAPTURE(in.e_mean);
  CAPTURE(c.e_mean);
  CAPTURE(c.f1);
  CAPTURE(c.normal_err_deg);
  // Measured at 64^3 (harness, default -> hold 70): f1 0.955 -> 0.986, normal error 2.14 ->
  // 1.91 deg (input 2.17), hausdorff 1.57x -> 0.50x the input's, e_mean 1.74x -> 1.06x.
  CHECK(c.f1 >= 0.98);
  CHECK(c.normal_err_deg < in.normal_err_deg);
  CHECK(c.hausdorff < 0.75 * in.hausdorff);
  CHECK(c.e_mean < 1.2 * in.e_mean);
  CHECK(c.input->new_flipped == 0);
  CHECK(c.input->new_self_intersections == 0);
  CHECK(c.input->topology_kept);
}

TEST_CASE("whet recover --geometry-hold: the option, its report and its batch key") {
  double z0 = 0.0;
  const PatchComplex sphere = cut_sphere(z0);
  const test::Scratch scratch("whet_geometry_hold");
  const auto in = scratch.dir / "cut_sphere.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, sphere.to_soup());
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --geometry-hold 70 --report " +
                             report.string(),
                         log) == 0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("geometry_hold_turn_full_deg").get<double>() == 70.0);
  CHECK(j.at("parameters").at("geometry_hold_turn_free_deg").get<double>() == 85.0);
  CHECK(j.at("geometry_recovering").at("held_points").get<std::size_t>() > 0);
  // the default holds nothing; out of range is refused before anything is written
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) == 0);
  CHECK(nlohmann::json::parse(test::slurp(report)).at("geometry_recovering").at("held_points").get<std::size_t>() == 0);
  const auto bad = scratch.dir / "bad.obj";
  CHECK(test::run_whet("recover " + in.string() + " -q -o " + bad.string() + " --geometry-hold 90", log) != 0);
  CHECK(!std::filesystem::exists(bad));
  // the batch keys
  const nlohmann::json good = {{"recover", {{"geometry_hold_turn_full_deg", 70.0}, {"geometry_hold_turn_free_deg", 80.0}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad_key = {{"recover", {{"geometry_hold_turn_full_deg", -1.0}}}};
  CHECK(!check_batch_options(bad_key, "/defaults").empty());
}
