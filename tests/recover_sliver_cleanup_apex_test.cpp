// The needle cone's apex in the final sliver clean-ups (recover/sliver_cleanup.h,
// SliverCleanupOptions::apex_max_rel, RecoverOptions::final_slivers_apex_rel; session 18,
// tg18): a point of three triangles over a base of three edges under the sliver limit makes
// the link condition refuse every base edge (the base's three points all share the apex
// besides the edge's own two triangles), so the sliver stays. At the other-samplers sweep's
// rounded 48^3 two_grooves the V bottom kept such a cone (apex 0.09 ||e|| over a base of
// 0.002 / 0.02 / 0.022 ||e||), which the untangling then opened into an 11-degree pleat with
// a GT-flipped triangle (f5481 of docs/recover-notes.md, tg17 and tg18).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"
#include "recover/sliver_cleanup.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

// A flat hexagon (radius 1, open) around a tiny base triangle a, b, x (edges 0.01) filled by
// a needle cone: the apex c 0.06 above the base's centre, three triangles. The base edges
// are refused by the link condition (c is in both ends' links besides the edge's own two
// triangles, one of the cone and one of the ring).
PatchComplex needle_cone_in_hexagon() {
  MeshSoup s;
  const double r = 0.01 / std::sqrt(3.0);  // circumradius of the base
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 3; ++i) s.positions.push_back({r * std::cos(2 * pi * i / 3), r * std::sin(2 * pi * i / 3), 0});
  for (int i = 0; i < 6; ++i) s.positions.push_back({std::cos(pi * i / 3), std::sin(pi * i / 3), 0});
  s.positions.push_back({0, 0, 0.06});  // 9: the apex
  // a 0, b 1, x 2 at 0, 120, 240 degrees; o0..o5 = 3..8 at 0, 60, .., 300; counter-clockwise from +z
  s.triangles = {{0, 3, 4}, {0, 4, 1}, {1, 4, 5}, {1, 5, 6}, {1, 6, 2}, {2, 6, 7},
                 {2, 7, 8}, {2, 8, 0}, {0, 8, 3}, {9, 0, 1}, {9, 1, 2}, {9, 2, 0}};
  return PatchComplex::from_soup(s);
}

}  // namespace

TEST_CASE("collapse_slivers: the needle cone's apex goes into its base, then the base edges are free") {
  SliverCleanupOptions o;  // limit 0.05 x the mean edge 1 (x the component's scale)
  {
    PatchComplex c = needle_cone_in_hexagon();
    const SliverCleanupReport off = collapse_slivers(c, 1.0, o);
    CHECK(off.candidates == 3);
    CHECK(off.collapsed == 0);
    CHECK(off.refused_topology == 3);
    CHECK(off.apexes_collapsed == 0);
    CHECK(c.num_faces() == 12);
  }
  o.apex_max_rel = 0.25;
  PatchComplex c = needle_cone_in_hexagon();
  const SliverCleanupReport on = collapse_slivers(c, 1.0, o);
  CHECK(on.apexes_collapsed == 1);
  CHECK(on.collapsed == 2);  // then the base, a sliver triangle, into one point
  c.garbage_collection();
  c.validate();
  CHECK(c.num_faces() == 6);  // the flat hexagon's fan
  // the surviving points kept their positions: the apex is the one removed
  for (PointId p = 0; p < c.points_size(); ++p) CHECK(c.position(p).z() == 0.0);
  // an apex farther than the limit stays
  o.apex_max_rel = 0.05;
  PatchComplex far = needle_cone_in_hexagon();
  CHECK(collapse_slivers(far, 1.0, o).apexes_collapsed == 0);
  CHECK(far.num_faces() == 12);
  o.apex_max_rel = -1.0;
  CHECK_THROWS_AS(collapse_slivers(far, 1.0, o), InvalidInput);
}

TEST_CASE("recover: rounded 48^3 two_grooves' needle cone at the V bottom goes, and the flip it became") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("two_grooves", 48, rounded);
  RecoverOptions o;
  CHECK(o.final_slivers_apex_rel == doctest::Approx(0.25));  // on by default
  // The corner unit refit (session 20-21) removes the needle cone by itself: off in both
  // runs, so that this checks the apex rule.
  o.corner_refit_deg = 0.0;
  RecoverOptions defaults = o;
  o.final_slivers_apex_rel = 0.0;
  const test::Recovered off = test::recover_and_compare(sweep.input, sweep.truth, o);
  const test::Recovered on = test::recover_and_compare(sweep.input, sweep.truth, defaults);
  for (const test::Recovered* r : {&off, &on}) {
    CHECK(r->report.topology_unchanged);
    CHECK(r->report.valid);
    CHECK(r->quality.input->new_self_intersections == 0);
  }
  CHECK(off.report.final_slivers.apexes_collapsed == 0);
  CHECK(on.report.final_slivers.apexes_collapsed >= 1);
  INFO("flipped " << off.quality.flipped << " -> " << on.quality.flipped << ", f1 " << off.quality.f1 << " -> "
                  << on.quality.f1);
  CHECK(on.quality.input->new_flipped < off.quality.input->new_flipped);
  CHECK(on.quality.f1 >= off.quality.f1);
  RecoverOptions bad;
  bad.final_slivers_apex_rel = -0.1;
  PatchComplex c = PatchComplex::from_soup(sweep.input);
  CHECK_THROWS_AS(recover_sharp_edges(c, bad), InvalidInput);
}

TEST_CASE("whet recover --final-slivers-apex: the option, its report and its batch key") {
  const test::Scratch scratch("whet_final_slivers_apex");
  const auto in = scratch.dir / "tg.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  ResamplingOptions rounded;
  rounded.rounded = true;
  write_mesh(in, test::sweep_input("two_grooves", 48, rounded).input);
  // (--corner-refit 0: the corner unit refit removes the needle cone by itself, session 20-21)
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --corner-refit 0 --report " +
                             report.string(),
                         log) == 0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("final_slivers_apex_rel").get<double>() == doctest::Approx(0.25));
  CHECK(j.at("slivers").at("final").at("apexes_collapsed").get<std::size_t>() >= 1);
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --final-slivers-apex 0 --corner-refit 0 --report " +
                             report.string(),
                         log) == 0);
  const auto j0 = nlohmann::json::parse(test::slurp(report));
  CHECK(j0.at("parameters").at("final_slivers_apex_rel").get<double>() == 0.0);
  CHECK(j0.at("slivers").at("final").at("apexes_collapsed").get<std::size_t>() == 0);
  const nlohmann::json good = {{"recover", {{"final_slivers_apex_rel", 0.5}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad = {{"recover", {{"final_slivers_apex_rel", -1.0}}}};
  CHECK(!check_batch_options(bad, "/defaults").empty());
}
