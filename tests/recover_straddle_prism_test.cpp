// Geometry recovering's straddle slide (GeometryRecoveringOptions::straddle_slide_cone_deg,
// RecoverOptions::geometry_straddle_slide_deg): the unseen shallow_prism at surface nets
// 64^3 had one new flipped triangle, a cap triangle whose corner round 1's VertexSharpen
// put 0.37 ||e|| outside the side face beside the prism's 40-degree edge (below
// recognition's 41.4 degrees): the units of that edge's band came out of geometry
// recovering outside the side (docs/recover-notes.md "The straddle slide (session 11, spr11)").
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "io/batch_format.h"
#include "io/implicit_scene.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/multi_material.h"
#include "kernel/quality_metrics.h"
#include "kernel/surface_nets.h"
#include "recover/geometry_recovering.h"
#include "recover/recover_sharp_edges.h"
#include "sampled_fields.h"
#include "tests/recovery_case.h"
#include "tests/scene_sampling.h"

namespace {
using namespace whet;

const std::string kUnseen = std::string(WHET_SOURCE_DIR) + "/bench/models_unseen/";

/// bench/models_unseen/shallow_prism.json sampled as the quality harness's sn64 variant.
MeshSoup shallow_prism_sn64() {
  std::ifstream in(kUnseen + "shallow_prism.json");
  REQUIRE(in);
  const nlohmann::json j = nlohmann::json::parse(in);
  return test::sample_scene_sn(parse_implicit_scene(j.at("ground_truth").at("implicit")), 64);
}

// cap: RecoverOptions::sharpen_convex_cap (ca19), which also keeps that cap corner inside
// the side face; off here so that the slide is measured alone.
// prune: RecoverOptions::rim_far_planes_prune_spurs (session 26), see the cap case below.
QualityReport recovered(const MeshSoup& input, double straddle_deg, RecoverReport& rep, bool cap = false,
                        bool prune = true) {
  RecoverOptions o;
  o.geometry_straddle_slide_deg = straddle_deg;
  o.sharpen_convex_cap = cap;
  o.rim_far_planes_prune_spurs = prune;
  o.corner_refit_deg = 0.0;  // the corner unit refit (session 20-21) removes the flip by itself
  o.rim_far_planes_corners = false;  // and so do the corner far planes (session 28)
  const test::Recovered r = test::recover_and_compare(input, test::unseen_truth("shallow_prism"), o);
  rep = r.report;
  return r.quality;
}

}  // namespace

TEST_CASE("recover: unseen shallow_prism sn64 gets no new flipped triangle (straddle slide)") {
  const MeshSoup input = shallow_prism_sn64();
  RecoverReport with_rep, without_rep;
  const QualityReport with = recovered(input, 30.0, with_rep);
  const QualityReport without = recovered(input, 0.0, without_rep);
  REQUIRE(with.input.has_value());
  REQUIRE(without.input.has_value());
  MESSAGE("new flipped without / with: " << without.input->new_flipped << " / " << with.input->new_flipped
          << ", sliding points " << without_rep.geometry.sliding_points << " / " << with_rep.geometry.sliding_points
          << ", normal error " << without.normal_err_deg << " / " << with.normal_err_deg);
  CHECK(without_rep.geometry.sliding_points == 0);
  CHECK(with_rep.geometry.sliding_points > 0);
  CHECK(with_rep.geometry.sliding_points < 20);  // only beside the 40-degree edge's corners
  CHECK(without.input->new_flipped == 1);        // the cap corner outside the side face
  CHECK(with.input->new_flipped == 0);
  CHECK(with.input->new_self_intersections == 0);
  CHECK(with_rep.topology_unchanged);
  CHECK(with.f1 >= without.f1 - 0.001);
  CHECK(with.normal_err_deg <= without.normal_err_deg);
  CHECK(with.hausdorff <= without.hausdorff);
  // ca19: the convex-corner cap alone (no slide, no corner refit) keeps the cap corner
  // inside too, in the pipeline it was measured in. Since session 26 a spur pruned from the
  // rim chain near that corner lets rim points 3-5 ||e|| from it move onto the far planes,
  // and the cap alone no longer keeps the corner in (the same triangle turns over); the
  // defaults' straddle slide and corner refit each do, which the last check holds.
  RecoverReport cap_rep;
  const QualityReport cap_only = recovered(input, 0.0, cap_rep, true, false);
  REQUIRE(cap_only.input.has_value());
  CHECK(cap_only.input->new_flipped == 0);
  const test::Recovered defaults = test::recover_and_compare(input, test::unseen_truth("shallow_prism"), RecoverOptions{});
  REQUIRE(defaults.quality.input.has_value());
  CHECK(defaults.report.rim_far_planes.spurs_pruned > 0);
  CHECK(defaults.quality.input->new_flipped == 0);
  CHECK(defaults.quality.flipped == 0);
}

TEST_CASE("recover: the straddle slide's options are checked") {
  GeometryRecoveringOptions g;
  g.straddle_slide_cone_deg = 30.0;
  CHECK_NOTHROW(check_side_lock(g, "test"));
  g.straddle_slide_cone_deg = 45.0;  // not below straddle_slide_max_deg (41.4)
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.straddle_slide_cone_deg = -1.0;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.straddle_slide_cone_deg = 30.0;
  g.straddle_slide_mates = 0;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.straddle_slide_mates = 5;
  g.straddle_slide_h_rel = 0.0;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  RecoverOptions o;
  o.geometry_straddle_slide_deg = 50.0;
  PatchComplex c = PatchComplex::from_soup(shallow_prism_sn64());
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
}

TEST_CASE("whet recover --straddle-slide: the option, its report and its batch key") {
  const test::Scratch scratch("whet_straddle_slide");
  const auto in = scratch.dir / "prism.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, shallow_prism_sn64());
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) ==
          0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("geometry_straddle_slide_deg").get<double>() == 30.0);
  CHECK(j.at("geometry_recovering").at("sliding_points").get<std::size_t>() > 0);
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --straddle-slide 0 --report " +
                             report.string(),
                         log) == 0);
  const auto j0 = nlohmann::json::parse(test::slurp(report));
  CHECK(j0.at("parameters").at("geometry_straddle_slide_deg").get<double>() == 0.0);
  CHECK(j0.at("geometry_recovering").at("sliding_points").get<std::size_t>() == 0);
  const auto bad = scratch.dir / "bad.obj";
  CHECK(test::run_whet("recover " + in.string() + " -q -o " + bad.string() + " --straddle-slide 60", log) != 0);
  CHECK(!std::filesystem::exists(bad));
  const nlohmann::json good = {{"recover", {{"geometry_straddle_slide_deg", 30.0}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad_key = {{"recover", {{"geometry_straddle_slide_deg", 45.0}}}};
  CHECK(!check_batch_options(bad_key, "/defaults").empty());
}
