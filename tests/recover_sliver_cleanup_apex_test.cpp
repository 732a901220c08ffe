// The needle cone's apex in the final sliver clean-ups (recover/sliver_cleanup.h,
// SliverCleanupOptions::apex_max_rel, RecoverOptions::final_slivers_apex_rel; session 18,
// tg18): a point of three triangles over a base of three edges under the sliver limit makes
// the link condition refuse every base edge (the base's three points all share the apex
// besides the edge's own two triangles), so the sliver stays. At the other-samplers sweep's
// rounded 48^3 two_grooves the V bottom kept such a cone (apex 0.09 ||e|| over a base of
// 0.002 / 0.02 / 0.022 ||e||), which the untangling then opened into an 11-degree pleat with
// a GT-flipped triangle (f5481 of docs/recover-notes.md, tg17 and tg18).
#include <doctest/doctest.h>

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

// A closed bipyramid over a tiny base triangle (edges 0.01): the top apex 1 above it, the
// bottom apex 0.06 below. Every point but the top has a short edge; the base edges are
// refused by the link condition (both apexes are in both ends' links).
PatchComplex needle_bipyramid() {
  MeshSoup s;
  const double r = 0.01 / std::sqrt(3.0);  // circumradius of the base
  s.positions = {{r, 0, 0}, {-0.5 * r, 0.8660254 * r, 0}, {-0.5 * r, -0.8660254 * r, 0}, {0, 0, 1}, {0, 0, -0.06}};
  // base 0, 1, 2 counter-clockwise seen from the top 3; the bottom 4
  s.triangles = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {1, 0, 4}, {2, 1, 4}, {0, 2, 4}};
  return PatchComplex::from_soup(s);
}

}  // namespace

TEST_CASE("collapse_slivers: the needle cone's apex goes into its base, then the base edges are free") {
  SliverCleanupOptions o;  // limit 0.05 x the mean edge 1
  {
    PatchComplex c = needle_bipyramid();
    const SliverCleanupReport off = collapse_slivers(c, 1.0, o);
    CHECK(off.candidates == 3);
    CHECK(off.collapsed == 0);
    CHECK(off.refused_topology == 3);
    CHECK(off.apexes_collapsed == 0);
    CHECK(c.num_faces() == 6);
  }
  o.apex_max_rel = 0.25;
  PatchComplex c = needle_bipyramid();
  const SliverCleanupReport on = collapse_slivers(c, 1.0, o);
  CHECK(on.apexes_collapsed == 1);
  c.garbage_collection();
  c.validate();
  CHECK(c.num_faces() == 4);  // the tetrahedron over the base: no collapse can go further
  // the surviving points kept their positions: the bottom apex is the one removed
  for (PointId p = 0; p < c.points_size(); ++p) CHECK(c.position(p).z() > -0.01);
  // an apex farther than the limit stays
  o.apex_max_rel = 0.05;
  PatchComplex far = needle_bipyramid();
  CHECK(collapse_slivers(far, 1.0, o).apexes_collapsed == 0);
  o.apex_max_rel = -1.0;
  CHECK_THROWS_AS(collapse_slivers(far, 1.0, o), InvalidInput);
}

TEST_CASE("recover: rounded 48^3 two_grooves' needle cone at the V bottom goes, and the flip it became") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("two_grooves", 48, rounded);
  RecoverOptions o;
  CHECK(o.final_slivers_apex_rel == doctest::Approx(0.25));  // on by default
  o.final_slivers_apex_rel = 0.0;
  const test::Recovered off = test::recover_and_compare(sweep.input, sweep.truth, o);
  const test::Recovered on = test::recover_and_compare(sweep.input, sweep.truth, RecoverOptions{});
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
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) ==
          0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("final_slivers_apex_rel").get<double>() == doctest::Approx(0.25));
  CHECK(j.at("slivers").at("final").at("apexes_collapsed").get<std::size_t>() >= 1);
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --final-slivers-apex 0 --report " +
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
