// The steps after the mesh-recovering loop run again where they left crossings beyond a
// shared point (task kw17, session 17): RecoverOptions::final_slivers_retry,
// recover/shared_point_retry.h. Unseen knife_wedge at rounded64 (one patch): the final
// sliver clean-up collapses the tiny triangles of a tangle VertexSharpen started and leaves
// two of them crossing beyond the point they then share (2 shared-point crossings), which
// the untangling cannot move; the retry with the sliver clean-ups' guard on every
// shared-point pair leaves none. A model whose first pass leaves none keeps that result
// exactly. Also the edge-fold collapse's own step time (RecoverTimings::fold_collapse, the
// report's seconds.fold_collapse; it was booked under the untangling's). docs/recover-notes.md
// "knife_wedge's shared-point crossings (session 17, kw17)".
#include <doctest/doctest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/resampling.h"
#include "recover/recover_sharp_edges.h"
#include "recover/shared_point_retry.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

// Session 24's second sweep of the final clean-ups (RecoverOptions::final_slivers_edge_rel)
// takes knife_wedge's tangle apart before a pair can cross (0 crossings without the retry):
// off here, so that the retry is measured on the mesh where it is needed.
RecoverOptions with_retry(bool retry) {
  RecoverOptions o;
  o.final_slivers_retry = retry;
  o.final_slivers_edge_rel = 0.0;
  return o;
}

}  // namespace

TEST_CASE("recover: the final steps run again where they left a crossing beyond a shared point (unseen knife_wedge rounded64)") {
  CHECK(RecoverOptions{}.final_slivers_retry);
  ResamplingOptions rounded;
  rounded.rounded = true;
  const MeshSoup input = test::harness_input("knife_wedge", rounded, 64, true);
  const MeshSoup truth = test::unseen_truth("knife_wedge");
  const test::Recovered off = test::recover_and_compare(input, truth, with_retry(false));
  const test::Recovered on = test::recover_and_compare(input, truth, with_retry(true));
  CHECK(off.quality.shared_point_crossings >= 1);  // 2 measured (the harness's row until session 23)
  CHECK_FALSE(off.report.shared_point_retry.retried);
  CHECK(on.quality.shared_point_crossings == 0);
  const SharedPointRetryReport& r = on.report.shared_point_retry;
  CHECK(r.retried);
  CHECK(r.kept);
  CHECK(r.crossings_first == off.quality.shared_point_crossings);  // counted as the metric counts
  CHECK(r.crossings_retry == 0);
  CHECK(on.quality.self_intersections == 0);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_shared_point_crossings == 0);
  CHECK(on.report.topology_unchanged);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.002);  // 0.8018 -> 0.8081 measured
  CHECK(on.quality.hausdorff <= off.quality.hausdorff * 1.001);
}

TEST_CASE("recover: final_slivers_retry leaves a model without such a crossing as it was (bundled rotated_cube mc64)") {
  const MeshSoup input = test::harness_input("rotated_cube");
  PatchComplex a = PatchComplex::from_soup(input), b = PatchComplex::from_soup(input);
  const RecoverReport ra = recover_sharp_edges(a, with_retry(false));
  const RecoverReport rb = recover_sharp_edges(b, with_retry(true));
  CHECK_FALSE(rb.shared_point_retry.retried);
  CHECK(rb.shared_point_retry.crossings_first == 0);
  REQUIRE(a.points_size() == b.points_size());
  bool same = true;
  for (PointId p = 0; p < a.points_size(); ++p) same = same && a.position(p) == b.position(p);
  CHECK(same);
  CHECK(ra.output_faces == rb.output_faces);
  CHECK(rb.seconds.fold_collapse >= 0.0);
}

TEST_CASE("keep_retry: fewer shared-point crossings and no more self-intersecting pairs") {
  SharedPointRetryReport r;
  r.crossings_first = 2;
  r.crossings_retry = 0;
  CHECK(keep_retry(r));
  r.self_intersections_retry = 1;  // a crossing traded for a counted pair
  CHECK_FALSE(keep_retry(r));
  r.self_intersections_first = 1;
  CHECK(keep_retry(r));
  r.crossings_retry = 2;  // no fewer
  CHECK_FALSE(keep_retry(r));
}

TEST_CASE("whet recover --final-slivers-retry and the report's seconds.fold_collapse, shared_point_retry and batch key") {
  const test::Scratch scratch("whet_shared_point_retry");
  const auto in = scratch.dir / "cube.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, test::harness_input("rotated_cube", ResamplingOptions{}, 32));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) ==
          0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  REQUIRE(j.at("seconds").contains("fold_collapse"));
  CHECK(j.at("seconds").at("fold_collapse").get<double>() >= 0.0);
  CHECK(j.at("seconds").at("untangle").get<double>() >= 0.0);
  CHECK(j.at("parameters").at("final_slivers_retry").get<bool>());
  CHECK(j.at("shared_point_retry").contains("retried"));
  CHECK(j.at("shared_point_retry").contains("kept"));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --final-slivers-retry false --report " +
                             report.string(),
                         log) == 0);
  const auto j0 = nlohmann::json::parse(test::slurp(report));
  CHECK_FALSE(j0.at("parameters").at("final_slivers_retry").get<bool>());
  CHECK(check_batch_options(nlohmann::json{{"recover", {{"final_slivers_retry", false}}}}, "/defaults").empty());
  CHECK(!check_batch_options(nlohmann::json{{"recover", {{"final_slivers_retry", 2}}}}, "/defaults").empty());
}
