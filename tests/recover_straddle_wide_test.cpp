// Geometry recovering's wide straddle (GeometryRecoveringOptions::straddle_wide_max_deg,
// RecoverOptions::geometry_straddle_wide_deg; session 13, geo13): where a shallow face cuts
// a box's 90-degree edge short (two creases of 26-67 degrees, not recognised), the box
// faces ran on 0.7-1.0 ||e|| past the cut face and the hausdorff distance came out above
// the input's. Random seed 2 rand_poly_4 at marching cubes 64^3 (the quality harness's
// mc64 of `whet make-models --set random --count 12 --seed 2`): hausdorff 0.0080 without
// the wide straddle, 0.0044 with it (input 0.0054). Its rule on the point's own flat face
// keeps seed 2 rand_poly_2 at rounded 64^3 free of the new flipped triangle that the wide
// range alone made at a 65-degree blend (docs/recover-notes.md "Cut corners: the straddle
// slide's wide range by the own flat face").
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"
#include "kernel/shape_generators_random.h"
#include "recover/geometry_recovering.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

/// Random seed 2's model `name` as the harness's mc64 (or, with `rounded`, rounded64).
const BundledModel& seed2_model(const std::string& name) {
  static const std::vector<BundledModel> models = random_models(RandomModelOptions{12, 2});
  const auto it = std::find_if(models.begin(), models.end(), [&](const BundledModel& m) { return m.name == name; });
  REQUIRE(it != models.end());
  return *it;
}

MeshSoup seed2_input(const std::string& name, bool rounded) {
  ResamplingOptions sampling;
  sampling.rounded = rounded;
  return resample_scene(seed2_model(name).scene, 64, sampling);
}

test::Recovered seed2_recovered(const std::string& name, bool rounded, double wide_deg) {
  RecoverOptions o;
  o.geometry_straddle_wide_deg = wide_deg;
  return test::recover_and_compare(seed2_input(name, rounded), seed2_model(name).ground_truth, o);
}

}  // namespace

TEST_CASE("recover: a box edge cut short by a shallow face does not run on past it (random seed 2 rand_poly_4, mc64)") {
  const MeshSoup input = seed2_input("rand_poly_4", false);
  QualityOptions q;
  q.samples = 20000;
  const double input_hausdorff = compare_quality(input, seed2_model("rand_poly_4").ground_truth, q).hausdorff;
  const test::Recovered off = seed2_recovered("rand_poly_4", false, 0.0);
  const test::Recovered on = seed2_recovered("rand_poly_4", false, RecoverOptions{}.geometry_straddle_wide_deg);
  MESSAGE("hausdorff input / off / on: " << input_hausdorff << " / " << off.quality.hausdorff << " / "
          << on.quality.hausdorff << ", sliding points " << off.report.geometry.sliding_points << " / "
          << on.report.geometry.sliding_points);
  CHECK(RecoverOptions{}.geometry_straddle_wide_deg > 0.0);  // on by default
  CHECK(off.quality.hausdorff > input_hausdorff);             // 0.0080 against 0.0054 measured
  CHECK(on.quality.hausdorff <= input_hausdorff);             // 0.0044
  CHECK(on.report.geometry.sliding_points > off.report.geometry.sliding_points);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.report.topology_unchanged);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.002);
  CHECK(on.quality.normal_err_deg <= off.quality.normal_err_deg + 0.01);
}

TEST_CASE("recover: the wide straddle leaves a rounded blend's flank alone (random seed 2 rand_poly_2, rounded64)") {
  // The wide range without the own-flat-face rule (straddle max 50, plane within 2 sigma_s)
  // made 1 new flipped triangle here; the rule keeps it at 0.
  const test::Recovered on = seed2_recovered("rand_poly_2", true, RecoverOptions{}.geometry_straddle_wide_deg);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.report.topology_unchanged);
}

TEST_CASE("recover: the wide straddle's options are checked") {
  GeometryRecoveringOptions g;
  g.straddle_slide_cone_deg = 30.0;
  g.straddle_wide_max_deg = 50.0;
  CHECK_NOTHROW(check_side_lock(g, "test"));
  g.straddle_wide_max_deg = 40.0;  // not above straddle_slide_max_deg (41.4)
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.straddle_wide_max_deg = 50.0;
  g.straddle_wide_h_rel = 0.0;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.straddle_wide_h_rel = 2.0;
  g.straddle_wide_chamfer_deg = 4.0;  // not above straddle_wide_own_deg (5)
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.straddle_wide_chamfer_deg = 40.0;
  g.straddle_slide_cone_deg = 0.0;  // the wide straddle needs the straddle slide
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  RecoverOptions o;
  o.geometry_straddle_wide_deg = 30.0;
  PatchComplex c = PatchComplex::from_soup(seed2_input("rand_poly_4", false));
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
}

TEST_CASE("whet recover --straddle-wide: the option, its report and its batch key") {
  const test::Scratch scratch("whet_straddle_wide");
  const auto in = scratch.dir / "poly.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, seed2_input("rand_poly_4", false));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) ==
          0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("geometry_straddle_wide_deg").get<double>() == 50.0);
  const std::size_t sliding = j.at("geometry_recovering").at("sliding_points").get<std::size_t>();
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --straddle-wide 0 --report " +
                             report.string(),
                         log) == 0);
  const auto j0 = nlohmann::json::parse(test::slurp(report));
  CHECK(j0.at("parameters").at("geometry_straddle_wide_deg").get<double>() == 0.0);
  CHECK(j0.at("geometry_recovering").at("sliding_points").get<std::size_t>() < sliding);
  const auto bad = scratch.dir / "bad.obj";
  CHECK(test::run_whet("recover " + in.string() + " -q -o " + bad.string() + " --straddle-wide 30", log) != 0);
  CHECK(!std::filesystem::exists(bad));
  const nlohmann::json good = {{"recover", {{"geometry_straddle_wide_deg", 50.0}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad_key = {{"recover", {{"geometry_straddle_wide_deg", 190.0}}}};
  CHECK(!check_batch_options(bad_key, "/defaults").empty());
}
