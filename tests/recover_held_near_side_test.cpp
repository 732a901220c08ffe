// The edge ring and the keel collapse beside held regions (session 16, ff16;
// docs/recover-notes.md "The edge ring inwards and the side guard beside held regions
// (session 16, ff16)"): within edge_ring_rings + 1 rings of a point the region hold kept the
// edge ring's move loses its outward part along the point's input normal
// (RecoverOptions::edge_ring_held_inward, EdgeRingSharpenOptions::inward_*), and within
// keel_collapse_held_rings rings the keel-sliver collapse's bent rule stays only with the
// side guard (RecoverOptions::keel_collapse_near_flat_deg,
// KeelCollapseOptions::near_side_*): a bent collapse there that moves the surface towards
// the other side of the crease is refused. Sweep freeform at 48^3 was the last sweep model
// missing issue-7 targets on crease-sampled input (mc48 e_mean 1.046x, sn48 normal error
// 1.018x the input's); ff15's rule (no bent collapse there at all) met both but raised the
// hausdorff (mc48 0.57x -> 0.90x, bundled mc64 0.59x -> 0.755x): the collapses it lost are
// the ones that straighten the recovered crease towards the true one.
#include <doctest/doctest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "recover/edge_collapse_keel.h"
#include "recover/edge_ring_sharpen.h"
#include "recover/recover_sharp_edges.h"
#include "cli_test_support.h"
#include "cut_sphere.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

RecoverOptions before_ff16() {
  RecoverOptions o;
  o.edge_ring_held_inward = 0;
  o.keel_collapse_held_rings = 0;
  return o;
}

RecoverOptions ff15_rule() {  // inward edge ring, no bent collapse beside held points
  RecoverOptions o;
  o.keel_collapse_near_flat_deg = 0.0;
  return o;
}

}  // namespace

TEST_CASE("recover: held freeform at marching cubes 48^3, beside the held band (e_mean, hausdorff)") {
  const test::SweepInput in = test::sweep_input("freeform", 48, ResamplingOptions{});
  const QualityReport input = test::input_quality(in.input, in.truth);
  const test::Recovered on = test::recover_and_compare(in.input, in.truth);
  const test::Recovered off = test::recover_and_compare(in.input, in.truth, before_ff16());
  const test::Recovered ff15 = test::recover_and_compare(in.input, in.truth, ff15_rule());
  REQUIRE(on.report.hold_check.held_regions >= 2);
  CHECK(on.report.edge_ring.inward_held > 0);
  CHECK(off.report.edge_ring.inward_held == 0);
  CHECK(on.report.keel_collapse.refused_side > off.report.keel_collapse.refused_side);
  // measured (20000 samples, / input): off f1 0.977, e_mean 1.046x, hausdorff 0.57x;
  // on 1.000, 0.935x, 0.47x; ff15's rule 0.994, 0.941x, 0.90x
  CHECK(off.quality.e_mean > input.e_mean);
  CHECK(on.quality.e_mean < 0.97 * input.e_mean);
  CHECK(on.quality.hausdorff < 0.55 * input.hausdorff);
  CHECK(on.quality.hausdorff < off.quality.hausdorff);
  CHECK(ff15.quality.hausdorff > 0.8 * input.hausdorff);
  CHECK(on.quality.f1 > 0.99);
  CHECK(on.quality.normal_err_deg < off.quality.normal_err_deg);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->topology_kept);
  CHECK(on.report.valid);
}

TEST_CASE("recover: held freeform at surface nets 48^3, beside the held band (normal error)") {
  ResamplingOptions sn;
  sn.extractor = GridExtractor::SurfaceNets;
  const test::SweepInput in = test::sweep_input("freeform", 48, sn);
  const QualityReport input = test::input_quality(in.input, in.truth);
  const test::Recovered on = test::recover_and_compare(in.input, in.truth);
  const test::Recovered off = test::recover_and_compare(in.input, in.truth, before_ff16());
  // measured: off normal error 1.018x the input's, e_mean 0.920x; on 0.961x, 0.869x
  CHECK(off.quality.normal_err_deg > input.normal_err_deg);
  CHECK(on.quality.normal_err_deg < 0.98 * input.normal_err_deg);
  CHECK(on.quality.e_mean < off.quality.e_mean);
  CHECK(on.quality.f1 > 0.95);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->topology_kept);
}

TEST_CASE("recover: nothing changes beside held bands where nothing is held") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const PatchComplex input = PatchComplex::from_soup(test::harness_input("freeform", rounded));
  PatchComplex a = input, b = input;
  const RecoverReport ra = recover_sharp_edges(a, RecoverOptions{});
  recover_sharp_edges(b, before_ff16());
  CHECK(ra.hold_check.held_regions == 0);
  CHECK(ra.edge_ring.inward_held == 0);
  CHECK(a.positions() == b.positions());
}

TEST_CASE("whet recover --edge-ring-held-inward / --keel-collapse-held-rings / --keel-collapse-near-flat") {
  RecoverOptions r;
  CHECK(r.edge_ring_held_inward == 1);
  CHECK(r.keel_collapse_held_rings == 1);
  CHECK(r.keel_collapse_near_flat_deg == 90.0);
  PatchComplex empty;
  r.edge_ring_held_inward = 3;
  CHECK_THROWS_AS(recover_sharp_edges(empty, r), InvalidInput);
  r.edge_ring_held_inward = 1;
  r.keel_collapse_held_rings = -1;
  CHECK_THROWS_AS(recover_sharp_edges(empty, r), InvalidInput);
  r.keel_collapse_held_rings = 1;
  r.keel_collapse_near_flat_deg = 91.0;
  CHECK_THROWS_AS(recover_sharp_edges(empty, r), InvalidInput);
  double z0 = 0.0;
  const PatchComplex sphere = test::cut_sphere(z0);
  MeshRecoveringState state;
  KeelCollapseOptions k;
  k.cell = 1.0;
  k.near_side_flat_deg = -1.0;
  PatchComplex s = sphere;
  CHECK_THROWS_AS(collapse_keel_slivers(s, state, k), InvalidInput);
  const test::Scratch scratch("whet_held_near_side");
  const auto in = scratch.dir / "cut_sphere.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, sphere.to_soup());
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) == 0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("edge_ring_held_inward").get<int>() == 1);
  CHECK(j.at("parameters").at("keel_collapse_held_rings").get<int>() == 1);
  CHECK(j.at("parameters").at("keel_collapse_near_flat_deg").get<double>() == 90.0);
  CHECK(j.at("edge_ring").contains("inward_held"));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() +
                             " --edge-ring-held-inward 2 --keel-collapse-held-rings 0 --keel-collapse-near-flat 30 "
                             "--report " + report.string(),
                         log) == 0);
  const auto k2 = nlohmann::json::parse(test::slurp(report));
  CHECK(k2.at("parameters").at("edge_ring_held_inward").get<int>() == 2);
  CHECK(k2.at("parameters").at("keel_collapse_held_rings").get<int>() == 0);
  CHECK(k2.at("parameters").at("keel_collapse_near_flat_deg").get<double>() == 30.0);
  const nlohmann::json good = {{"recover",
                                {{"edge_ring_held_inward", 0},
                                 {"keel_collapse_held_rings", 2},
                                 {"keel_collapse_near_flat_deg", 45.0}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad = {{"recover", {{"edge_ring_held_inward", 3}}}};
  CHECK(!check_batch_options(bad, "/defaults").empty());
  const nlohmann::json bad2 = {{"recover", {{"keel_collapse_near_flat_deg", 95.0}}}};
  CHECK(!check_batch_options(bad2, "/defaults").empty());
}
