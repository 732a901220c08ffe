// The edge-fold collapse after the untangling (recover/fold_collapse.h, RecoverOptions::
// fold_collapse_rel; session 16, task sf16): the other-samplers sweep's rounded 48^3
// inputs of forming_plate and two_grooves each end with one edge fold, and a flipped
// triangle in it.
#include <doctest/doctest.h>

#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "recover/fold_collapse.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

struct Outcome {
  std::size_t new_flipped = 0, edge_folds = 0, folds_in_complex = 0;
  double f1 = 0.0;
  RecoverReport report;
};

Outcome run(const test::SweepInput& sweep, double fold_collapse_rel) {
  RecoverOptions o;
  o.fold_collapse_rel = fold_collapse_rel;
  // The fold collapse alone: two_grooves' fold comes from the needle cone that the final
  // sliver clean-ups' apex rule removes before the untangling (session 18, tg18;
  // tests/recover_sliver_cleanup_apex_test.cpp).
  o.final_slivers_apex_rel = 0.0;
  // The corner unit refit (session 20-21) removes these folds by itself: off, so that
  // this checks the fold collapse.
  o.corner_refit_deg = 0.0;
  const test::Recovered r = test::recover_and_compare(sweep.input, sweep.truth, o);
  CHECK(r.report.topology_unchanged);
  CHECK(r.report.valid);
  CHECK(r.quality.input->new_self_intersections == 0);
  Outcome out;
  out.new_flipped = r.quality.input->new_flipped;
  out.edge_folds = r.quality.edge_folds;
  out.folds_in_complex = count_edge_folds(r.complex);
  out.f1 = r.quality.f1;
  out.report = r.report;
  return out;
}

}  // namespace

TEST_CASE("recover: the edge fold on rounded 48^3 forming_plate is collapsed, and the flip in it goes") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("forming_plate", 48, rounded);
  const Outcome off = run(sweep, 0.0);
  CHECK(off.edge_folds == 1);
  CHECK(off.folds_in_complex == 1);
  CHECK(off.new_flipped == 1);  // by count: 6 flipped against the input's 5
  const Outcome on = run(sweep, RecoverOptions{}.fold_collapse_rel);
  CHECK(on.report.fold_collapse.folds_before == 1);
  CHECK(on.report.fold_collapse.collapsed >= 1);
  CHECK(on.report.fold_collapse.folds_after == 0);
  CHECK(on.edge_folds == 0);
  CHECK(on.new_flipped == 0);
  CHECK(on.f1 > off.f1 - 0.005);
}

TEST_CASE("recover: the edge fold at rounded 48^3 two_grooves' groove floor is collapsed") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("two_grooves", 48, rounded);
  const Outcome off = run(sweep, 0.0);
  CHECK(off.edge_folds == 1);
  const Outcome on = run(sweep, RecoverOptions{}.fold_collapse_rel);
  CHECK(on.edge_folds == 0);
  CHECK(on.report.fold_collapse.folds_after == 0);
  CHECK(on.new_flipped < off.new_flipped);
  CHECK(on.f1 > off.f1 - 0.005);
}

TEST_CASE("collapse_edge_folds: option checks; nothing to do on a clean mesh") {
  PatchComplex c = PatchComplex::from_soup(test::harness_input("default"));
  CHECK(count_edge_folds(c) == 0);
  const std::size_t faces = static_cast<std::size_t>(c.num_faces());
  const FoldCollapseReport r = collapse_edge_folds(c, 0.05);
  CHECK(r.folds_before == 0);
  CHECK(r.collapsed == 0);
  CHECK(static_cast<std::size_t>(c.num_faces()) == faces);
  CHECK_THROWS_AS(collapse_edge_folds(c, 0.0), InvalidInput);
  FoldCollapseOptions bad;
  bad.fold_wedge_deg = 95.0;
  CHECK_THROWS_AS(collapse_edge_folds(c, 0.05, bad), InvalidInput);
  bad = {};
  bad.max_edge_rel = 0.0;
  CHECK_THROWS_AS(collapse_edge_folds(c, 0.05, bad), InvalidInput);
  RecoverOptions o;
  o.fold_collapse_rel = -1.0;
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
}
