// The far-keel rim planes' moves guarded at cut faces (recover/rim_cut_guard.h,
// RecoverOptions::rim_cut_guard; session 17, ca17): where a shallow face cuts a recovered
// 90-degree edge short, the far planes' line (the two box faces 3-6 ||e|| away) runs on past
// the cut face and the far-keel rim planes moved the rim points there, which already stood 0.6 ||e||
// out of it, up to 0.2 ||e|| further; the hausdorff distance came out above the input's. Random seed 3 rand_poly_0 at
// marching cubes 64^3 (the quality harness's mc64 of `whet make-models --set random --count 12
// --seed 3`): hausdorff 0.0064 without the guard, 0.0051 with it (input 0.0057)
// (docs/recover-notes.md "Cut corners whose hausdorff is above the input's (session 17, ca17)").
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
#include "recover/recover_sharp_edges.h"
#include "recover/rim_cut_guard.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

const BundledModel& seed3_poly0() {
  static const BundledModel model = test::random_model(3, "rand_poly_0");
  return model;
}

MeshSoup seed3_input() { return resample_scene(seed3_poly0().scene, 64, ResamplingOptions{}); }

test::Recovered seed3_recovered(bool guard) {
  RecoverOptions o;
  o.rim_cut_guard = guard;
  return test::recover_and_compare(seed3_input(), seed3_poly0().ground_truth, o);
}

}  // namespace

TEST_CASE("recover: the far-keel rim planes do not take a cut corner past the cut face (random seed 3 rand_poly_0, mc64)") {
  const MeshSoup input = seed3_input();
  QualityOptions q;
  q.samples = 20000;
  const double input_hausdorff = compare_quality(input, seed3_poly0().ground_truth, q).hausdorff;
  const test::Recovered off = seed3_recovered(false);
  const test::Recovered on = seed3_recovered(true);
  MESSAGE("hausdorff input / off / on: " << input_hausdorff << " / " << off.quality.hausdorff << " / "
          << on.quality.hausdorff << ", clamped " << on.report.rim_cut_guard.clamped << " of "
          << on.report.rim_cut_guard.moved);
  CHECK(RecoverOptions{}.rim_cut_guard);                    // on by default
  CHECK(off.quality.hausdorff > input_hausdorff);           // 0.0064 against 0.0057 measured
  CHECK(on.quality.hausdorff <= input_hausdorff);           // 0.0051
  CHECK(off.report.rim_cut_guard.clamped == 0);
  CHECK(on.report.rim_cut_guard.clamped > 0);
  CHECK(on.report.rim_cut_guard.clamped < on.report.rim_cut_guard.moved);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.report.topology_unchanged);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.002);
  CHECK(on.quality.normal_err_deg <= off.quality.normal_err_deg + 0.01);
}

TEST_CASE("rim_cut_guard: a move further out of a flat face the point stands out of goes back, others stay") {
  // a flat square of 4 x 4 cells in z = 0 (normal +z), ||e|| = 1
  MeshSoup s;
  const int n = 4;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back(Vec3(i, j, 0.0));
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  PatchComplex c = PatchComplex::from_soup(s);
  std::vector<Vec3> before = c.positions();
  RimCutGuardOptions o;
  o.mean_edge = 1.0;
  const PointId out = id(0, 0), flat = id(4, 4), inner = id(2, 2);
  before[static_cast<std::size_t>(out)] = Vec3(0.0, 0.0, 0.6);  // stood out by 0.6 > stand_out_rel
  c.set_position(out, Vec3(-0.3, -0.2, 1.0));                   // ... and goes further out: back
  c.set_position(flat, Vec3(4.2, 4.1, 0.5));                    // off a plane it lay on: stays
  c.set_position(inner, Vec3(2.2, 2.1, 0.0));                   // along the plane: stays
  const RimCutGuardReport r = guard_rim_cut_corners(c, before, o);
  CHECK(r.moved == 3);
  CHECK(r.clamped == 1);
  CHECK(r.kept == 0);
  const double step = o.tol_rel / 0.4;  // (0.6 + tol - 0.6) / (1.0 - 0.6)
  CHECK(c.position(out).z() == doctest::Approx(0.6 + o.tol_rel));
  CHECK(c.position(out).x() == doctest::Approx(-0.3 * step));
  CHECK(c.position(flat).z() == doctest::Approx(0.5));
  CHECK(c.position(inner).x() == doctest::Approx(2.2));
  o.mates = 0;
  CHECK_THROWS_AS(guard_rim_cut_corners(c, before, o), InvalidInput);
  o.mates = 5;
  o.stand_out_rel = 0.01;  // below tol_rel
  CHECK_THROWS_AS(guard_rim_cut_corners(c, before, o), InvalidInput);
  o.stand_out_rel = 0.5;
  CHECK_THROWS_AS(guard_rim_cut_corners(c, std::vector<Vec3>(3), o), InvalidInput);
}

TEST_CASE("whet recover --rim-cut-guard: the option, its report and its batch key") {
  const test::Scratch scratch("whet_rim_cut_guard");
  const auto in = scratch.dir / "poly.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, seed3_input());
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) ==
          0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("rim_cut_guard").get<bool>());
  CHECK(j.at("rim_cut_guard").at("clamped").get<std::size_t>() > 0);
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --rim-cut-guard false --report " +
                             report.string(),
                         log) == 0);
  const auto j0 = nlohmann::json::parse(test::slurp(report));
  CHECK(!j0.at("parameters").at("rim_cut_guard").get<bool>());
  CHECK(j0.at("rim_cut_guard").at("clamped").get<std::size_t>() == 0);
  const nlohmann::json good = {{"recover", {{"rim_cut_guard", false}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad_key = {{"recover", {{"rim_cut_guard", 3.0}}}};
  CHECK(!check_batch_options(bad_key, "/defaults").empty());
}
