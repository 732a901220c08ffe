// The region hold decided by its outcome (recover/geometry_hold_outcome.h,
// RecoverOptions::geometry_hold_check_deg, on by default since session 12 with the far-keel
// gate; docs/recover-notes.md "The region hold decided by its outcome"): a candidate region keeps
// its input faces as units only where the mesh-recovering rounds form its crease from them.
// Crease-sampled freeform (marching cubes at 64^3) passes and gets the forced hold's result;
// rounded freeform does not and keeps the result of the check off bit for bit.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"
#include "cut_sphere.h"
#include "tests/recovery_case.h"

namespace {
using namespace whet;

/// freeform as the harness samples it at 64^3 (marching cubes, or rounded sampling).
PatchComplex freeform64(bool rounded) {
  ResamplingOptions sampling;
  sampling.rounded = rounded;
  return PatchComplex::from_soup(test::harness_input("freeform", sampling));
}

}  // namespace

TEST_CASE("recover: the outcome check holds crease-sampled freeform and rejects rounded freeform") {
  const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/freeform.obj");
  QualityOptions q;
  q.samples = 20000;
  RecoverOptions check;
  check.geometry_hold_check_deg = 70.0;
  RecoverOptions off;
  off.geometry_hold_check_deg = 0.0;
  RecoverOptions forced;
  forced.geometry_hold_turn_full_deg = 70.0;

  // marching cubes: every candidate region passes; the result is the forced hold's
  const PatchComplex mc = freeform64(false);
  const MeshSoup mc_soup = mc.to_soup();
  PatchComplex a = mc, f = mc, d = mc;
  const RecoverReport ra = recover_sharp_edges(a, check);
  recover_sharp_edges(f, forced);
  const RecoverReport rd = recover_sharp_edges(d, off);
  CHECK(rd.hold_check.candidate_regions == 0);  // off
  CHECK(ra.hold_check.candidate_regions >= 2);  // the two creases
  CHECK(ra.hold_check.held_regions >= 2);
  CHECK(ra.hold_check.pooled_ratio > 0.9);      // measured 1.18
  CHECK(ra.geometry.held_points == ra.hold_check.held_points);
  CHECK(a.positions() == f.positions());
  const QualityReport in = compare_quality(mc_soup, truth, q);
  const QualityReport c = compare_quality(a.to_soup(), truth, q, &mc_soup);
  CAPTURE(c.e_mean);
  CAPTURE(in.e_mean);
  // measured (harness input): f1 0.955 -> 0.986, e_mean 1.74x -> 1.06x, hausdorff 1.57x -> 0.50x
  CHECK(c.f1 >= 0.98);
  CHECK(c.e_mean < 1.2 * in.e_mean);
  CHECK(c.hausdorff < 0.75 * in.hausdorff);
  CHECK(c.input->new_flipped == 0);
  CHECK(c.input->topology_kept);

  // rounded sampling: the input faces leave the blends round, so nothing is held and the
  // result is the default's (the forced hold takes f1 0.495 -> 0.094 here)
  const PatchComplex rd64 = freeform64(true);
  PatchComplex b = rd64, e = rd64;
  const RecoverReport rb = recover_sharp_edges(b, check);
  recover_sharp_edges(e, off);
  CHECK(rb.hold_check.candidate_regions > 0);
  CHECK(rb.hold_check.held_regions == 0);
  CHECK(rb.hold_check.rejected_regions == rb.hold_check.candidate_regions);
  CHECK(rb.hold_check.pooled_ratio < 0.3);  // measured 0.10
  CHECK(rb.geometry.held_points == 0);
  CHECK(b.positions() == e.positions());
}

TEST_CASE("recover: the outcome check's options are checked") {
  double z0 = 0.0;
  PatchComplex c = test::cut_sphere(z0);
  RecoverOptions o;
  o.geometry_hold_check_deg = -1.0;
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
  o.geometry_hold_check_deg = 70.0;
  o.geometry_hold_check_ratio = -0.5;
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
  o.geometry_hold_check_ratio = 0.5;
  o.geometry_hold_check_rounds = 0;
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
}

TEST_CASE("whet recover --geometry-hold check: the option, its report and its batch keys") {
  double z0 = 0.0;
  const PatchComplex sphere = test::cut_sphere(z0);
  const test::Scratch scratch("whet_geometry_hold_check");
  const auto in = scratch.dir / "cut_sphere.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, sphere.to_soup());
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --geometry-hold check --report " +
                             report.string(),
                         log) == 0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("geometry_hold_check_deg").get<double>() == 70.0);
  CHECK(j.at("parameters").at("geometry_hold_check_ratio").get<double>() == 0.35);  // hold13 (was 0.5)
  CHECK(j.at("parameters").at("geometry_hold_pool_min_points").get<std::size_t>() == 20);
  CHECK(j.at("hold_check").at("candidate_regions").get<std::size_t>() >= 1);  // its 57-degree crease
  CHECK(j.at("hold_check").at("held_regions").get<std::size_t>() + j.at("hold_check").at("rejected_regions").get<std::size_t>() ==
        j.at("hold_check").at("candidate_regions").get<std::size_t>());
  // check is the default (session 12); off and forced values still work; a bad word is
  // refused before writing
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) == 0);
  const auto jd = nlohmann::json::parse(test::slurp(report));
  CHECK(jd.at("hold_check").at("candidate_regions").get<std::size_t>() ==
        j.at("hold_check").at("candidate_regions").get<std::size_t>());
  CHECK(jd.at("parameters").at("geometry_hold_gate_deg").get<double>() == 75.0);
  CHECK(jd.at("parameters").at("geometry_hold_gate_share").get<double>() == 0.25);
  CHECK(jd.at("hold_check").contains("gated_regions"));
  CHECK(jd.at("hold_check").contains("right_share"));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --geometry-hold off --report " +
                             report.string(),
                         log) == 0);
  CHECK(nlohmann::json::parse(test::slurp(report)).at("hold_check").at("candidate_regions").get<std::size_t>() == 0);
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --geometry-hold 70 --report " +
                             report.string(),
                         log) == 0);
  const auto jf = nlohmann::json::parse(test::slurp(report));
  CHECK(jf.at("hold_check").at("candidate_regions").get<std::size_t>() == 0);  // forced: no check
  CHECK(jf.at("geometry_recovering").at("held_points").get<std::size_t>() > 0);
  const auto bad = scratch.dir / "bad.obj";
  CHECK(test::run_whet("recover " + in.string() + " -q -o " + bad.string() + " --geometry-hold sometimes", log) != 0);
  CHECK(!std::filesystem::exists(bad));
  const nlohmann::json good = {{"recover", {{"geometry_hold_check_deg", 70.0}, {"geometry_hold_check_ratio", 0.5}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad_key = {{"recover", {{"geometry_hold_check_ratio", -1.0}}}};
  CHECK(!check_batch_options(bad_key, "/defaults").empty());
}

TEST_CASE("recover: the outcome check holds surface-nets freeform at 48^3 (small regions follow the pool)") {
  // bench/other_samplers.sh's sn48: surface nets cut freeform's creases into two regions of
  // 379 points (held / filtered length 0.44) and 48 of 1-14 points (mostly 0; pooled over
  // all 0.36, rejected at 0.5 until session 13). hold13: the small regions neither pool nor
  // need their own ratio, and the ratio is 0.35.
  ResamplingOptions sn;
  sn.extractor = GridExtractor::SurfaceNets;
  const test::SweepInput in = test::sweep_input("freeform", 48, sn);
  RecoverOptions before;  // the rule of sessions 11-12
  before.geometry_hold_pool_min_points = 0;
  before.geometry_hold_check_ratio = 0.5;
  const test::Recovered a = test::recover_and_compare(in.input, in.truth);
  const test::Recovered b = test::recover_and_compare(in.input, in.truth, before);
  CHECK(b.report.hold_check.held_regions == 0);
  CHECK(b.report.hold_check.pooled_ratio < 0.4);  // measured 0.36
  CHECK(a.report.hold_check.held_regions > 2);
  CHECK(a.report.hold_check.pooled_ratio > 0.4);  // measured 0.44 (the two creases)
  CHECK(a.report.hold_check.gated_regions == 0);
  // measured (20000 samples): f1 0.314 -> 0.879, e_mean 1.88x -> 1.00x the input's,
  // hausdorff 3.43x -> 0.90x
  CHECK(b.quality.f1 < 0.4);
  CHECK(a.quality.f1 > 0.85);
  CHECK(a.quality.e_mean < 0.6 * b.quality.e_mean);
  CHECK(a.quality.hausdorff < 0.5 * b.quality.hausdorff);
  CHECK(a.quality.input->new_flipped == 0);
  CHECK(a.quality.input->new_self_intersections == 0);
  CHECK(a.quality.input->topology_kept);
}

TEST_CASE("recover: rounded freeform stays unheld with the small-region rule (sweep rd48)") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const PatchComplex input = PatchComplex::from_soup(test::sweep_input("freeform", 48, rounded).input);
  RecoverOptions off;
  off.geometry_hold_check_deg = 0.0;
  PatchComplex a = input, b = input;
  const RecoverReport ra = recover_sharp_edges(a, RecoverOptions{});
  recover_sharp_edges(b, off);
  CHECK(ra.hold_check.candidate_regions > 0);
  CHECK(ra.hold_check.held_regions == 0);
  CHECK(ra.hold_check.pooled_ratio < 0.2);  // measured 0.10
  CHECK(a.positions() == b.positions());
}
