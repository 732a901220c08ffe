// The held band on its own side (session 14, ff14; docs/recover-notes.md "The held band on
// its own side (session 14, ff14)"): a sharp point the region hold kept whose input faces
// are flat (off the chamfer) is moved by VertexSharpen against its own side's units only
// (VertexSharpenOptions::own_side_*, RecoverOptions::sharpen_held_own_side_deg /
// sharpen_held_flat_deg), and the keel-sliver collapse's bent rule does not apply at held
// points (RecoverOptions::keel_collapse_held_bent false). On freeform at marching cubes
// 48^3 (the sweep's mc48) the end plane's units otherwise pull the held band's outer points
// on the curved side onto the plane's extension: sharp edges 2-4 ||e|| from the crease
// (precision 0.71, f1 0.83) and e_mean 1.16x the input's.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"
#include "recover/vertex_sharpen.h"
#include "cli_test_support.h"
#include "cut_sphere.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

RecoverOptions before_ff14() {
  RecoverOptions o;
  o.sharpen_held_own_side_deg = 0.0;
  o.keel_collapse_held_bent = true;
  return o;
}

}  // namespace

TEST_CASE("recover: held freeform's band on its own side (sweep mc48: precision, f1, e_mean)") {
  const test::SweepInput in = test::sweep_input("freeform", 48, ResamplingOptions{});
  const QualityReport input = test::input_quality(in.input, in.truth);
  const test::Recovered on = test::recover_and_compare(in.input, in.truth);
  const test::Recovered off = test::recover_and_compare(in.input, in.truth, before_ff14());
  RecoverOptions own_only;
  own_only.keel_collapse_held_bent = true;
  const test::Recovered own = test::recover_and_compare(in.input, in.truth, own_only);
  REQUIRE(on.report.hold_check.held_regions >= 2);  // the two creases are held in every run
  REQUIRE(off.report.hold_check.held_regions == on.report.hold_check.held_regions);
  CHECK(on.report.rounds.at(0).sharpen.own_side > 0);
  CHECK(off.report.rounds.at(0).sharpen.own_side == 0);
  // measured (20000 samples): off precision 0.711, f1 0.831, e_mean 1.162x, hausdorff 0.58x;
  // own side alone 0.934 / 0.966 / 1.108x; both 0.955 / 0.977 / 1.046x, hausdorff 0.57x
  CHECK(off.quality.precision_10 < 0.8);
  CHECK(off.quality.f1 < 0.87);
  CHECK(own.quality.precision_10 > 0.9);
  CHECK(own.quality.f1 > 0.95);
  CHECK(on.quality.precision_10 > 0.93);
  CHECK(on.quality.recall_strict > 0.98);
  CHECK(on.quality.f1 > 0.96);
  CHECK(off.quality.e_mean > 1.12 * input.e_mean);
  CHECK(on.quality.e_mean < 1.08 * input.e_mean);
  CHECK(on.quality.e_mean < own.quality.e_mean);
  CHECK(on.quality.hausdorff < input.hausdorff);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.quality.input->topology_kept);
  CHECK(on.report.valid);
}

TEST_CASE("recover: the own-side rule does nothing where nothing is held") {
  // rounded freeform is rejected by the outcome check: neither rule may touch it
  ResamplingOptions rounded;
  rounded.rounded = true;
  const PatchComplex input = PatchComplex::from_soup(test::harness_input("freeform", rounded));
  PatchComplex a = input, b = input;
  const RecoverReport ra = recover_sharp_edges(a, RecoverOptions{});
  recover_sharp_edges(b, before_ff14());
  CHECK(ra.hold_check.held_regions == 0);
  CHECK(ra.rounds.at(0).sharpen.own_side == 0);
  CHECK(a.positions() == b.positions());
}

TEST_CASE("vertex_sharpen: own-side points use only the units near their input normal") {
  // The cut sphere's 57-degree crease: with every sharp point marked and no flat limit,
  // the points on the crease keep only one side's units and cannot form it: the result
  // differs from the plain operator's; with no point marked it is the plain operator's.
  double z0 = 0.0;
  const PatchComplex sphere = test::cut_sphere(z0);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(sphere.points_size()), 0);
  for (PointId p = 0; p < sphere.points_size(); ++p)
    state.sharp_point[static_cast<std::size_t>(p)] = test::crease_distance(sphere.position(p), z0) < 0.1;
  state.record_input_normals(sphere);
  state.record_normals(sphere);
  const HermiteCollection field(encode_hermite_units(sphere), mean_edge_length(sphere));
  VertexSharpenOptions v;
  v.params = BilateralParams{1.5 * mean_edge_length(sphere), 0.5 * mean_edge_length(sphere)};
  v.passes = 2;
  PatchComplex plain = sphere, none = sphere, all = sphere, flat = sphere;
  const VertexSharpenReport rp = vertex_sharpen(plain, field, state, v);
  std::vector<char> marks(static_cast<std::size_t>(sphere.points_size()), 0);
  v.own_side_cone_deg = 15.0;
  v.own_side_points = marks;
  const VertexSharpenReport rn = vertex_sharpen(none, field, state, v);
  CHECK(rn.own_side == 0);
  CHECK(none.positions() == plain.positions());
  marks.assign(marks.size(), 1);
  v.own_side_points = marks;
  const VertexSharpenReport ra = vertex_sharpen(all, field, state, v);
  CHECK(rp.own_side == 0);
  CHECK(ra.own_side > 0);
  CHECK(all.positions() != plain.positions());
  // a flat limit of 1 degree: no point of the crease band has all its faces that flat
  v.own_side_flat_deg = 1.0;
  const VertexSharpenReport rf = vertex_sharpen(flat, field, state, v);
  CHECK(rf.own_side < ra.own_side);
}

TEST_CASE("whet recover --sharpen-held-own-side / --sharpen-held-flat / --keel-collapse-held-bent") {
  RecoverOptions r;
  CHECK(r.sharpen_held_own_side_deg > 0.0);  // on by default
  CHECK(!r.keel_collapse_held_bent);
  PatchComplex empty;
  r.sharpen_held_own_side_deg = -1.0;
  CHECK_THROWS_AS(recover_sharp_edges(empty, r), InvalidInput);
  r.sharpen_held_own_side_deg = 15.0;
  r.sharpen_held_flat_deg = 200.0;
  CHECK_THROWS_AS(recover_sharp_edges(empty, r), InvalidInput);
  double z0 = 0.0;
  const PatchComplex sphere = test::cut_sphere(z0);
  const test::Scratch scratch("whet_held_own_side");
  const auto in = scratch.dir / "cut_sphere.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, sphere.to_soup());
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) == 0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("sharpen_held_own_side_deg").get<double>() == 15.0);
  CHECK(j.at("parameters").at("sharpen_held_flat_deg").get<double>() == 10.0);
  CHECK(!j.at("parameters").at("keel_collapse_held_bent").get<bool>());
  CHECK(j.at("final_sharpen").contains("own_side"));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() +
                             " --sharpen-held-own-side 0 --sharpen-held-flat 5 --keel-collapse-held-bent true --report " +
                             report.string(),
                         log) == 0);
  const auto k = nlohmann::json::parse(test::slurp(report));
  CHECK(k.at("parameters").at("sharpen_held_own_side_deg").get<double>() == 0.0);
  CHECK(k.at("parameters").at("sharpen_held_flat_deg").get<double>() == 5.0);
  CHECK(k.at("parameters").at("keel_collapse_held_bent").get<bool>());
  CHECK(k.at("final_sharpen").at("own_side").get<std::size_t>() == 0);
  const nlohmann::json good = {{"recover",
                                {{"sharpen_held_own_side_deg", 20.0},
                                 {"sharpen_held_flat_deg", 8.0},
                                 {"keel_collapse_held_bent", true}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad = {{"recover", {{"sharpen_held_own_side_deg", 181.0}}}};
  CHECK(!check_batch_options(bad, "/defaults").empty());
  const nlohmann::json bad2 = {{"recover", {{"keel_collapse_held_bent", 1.0}}}};
  CHECK(!check_batch_options(bad2, "/defaults").empty());
}
