// Narrow slots held by their outcome (recover/slot_hold_outcome.h, RecoverOptions::
// slot_hold_share; session 15, sw15): two_grooves at surface nets 48^3, whose grooves are
// 1.5 ||e|| wide, is held (the trial moves the walls to the middle) and gets no new flipped
// triangle; at 64^3 (resolved grooves) nothing is held.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/multi_material.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
#include "kernel/surface_nets.h"
#include "recover/recover_sharp_edges.h"
#include "recover/slot_hold_outcome.h"
#include "tests/scene_sampling.h"

using namespace whet;

namespace {

MeshSoup two_grooves_surface_nets(int res) {
  const std::vector<BundledModel> models = bundled_models();
  return test::sample_scene_sn(test::model_named(models, "two_grooves").scene, res);
}

}  // namespace

TEST_CASE("recover: two_grooves at surface nets 48^3 is held by the slot outcome and gets no new flipped triangle") {
  const MeshSoup input = two_grooves_surface_nets(48);
  const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/two_grooves.obj");
  QualityOptions q;
  q.samples = 20000;
  RecoverOptions off;
  off.slot_hold_share = 0.0;
  PatchComplex a = PatchComplex::from_soup(input);
  const RecoverReport ra = recover_sharp_edges(a, off);
  CHECK(ra.slot_hold.held_slots == 0);
  const QualityReport qa = compare_quality(a.to_soup(), truth, q, &input);
  REQUIRE(qa.input.has_value());
  CHECK(qa.input->new_flipped > 0);  // the floors' V (docs/recover-notes.md, sw14)

  PatchComplex c = PatchComplex::from_soup(input);
  const RecoverReport rc = recover_sharp_edges(c, RecoverOptions{});
  CHECK(rc.topology_unchanged);
  CHECK(rc.slot_hold.candidate_slots >= 1);
  CHECK(rc.slot_hold.held_slots >= 1);
  CHECK(rc.slot_hold.held_points > 0);
  CHECK(rc.slot_hold.max_share >= RecoverOptions{}.slot_hold_share);
  // the per-candidate evidence agrees with the totals
  REQUIRE(rc.slot_hold.candidates.size() == rc.slot_hold.candidate_slots);
  std::size_t held = 0;
  for (const SlotCandidate& s : rc.slot_hold.candidates) {
    CHECK(s.collapsed <= s.wall_points);
    CHECK(s.wall_points <= s.points);
    CHECK(s.median_gap_rel > 0.0);
    CHECK(s.median_gap_rel <= SlotOutcomeOptions{}.max_gap_rel);
    CHECK(s.held == (s.share >= RecoverOptions{}.slot_hold_share));
    held += s.held ? 1u : 0u;
  }
  CHECK(held == rc.slot_hold.held_slots);
  const QualityReport qc = compare_quality(c.to_soup(), truth, q, &input);
  REQUIRE(qc.input.has_value());
  CHECK(qc.input->new_flipped == 0);
  CHECK(qc.input->new_self_intersections == 0);
  CHECK(qc.hausdorff < qa.hausdorff);
}

TEST_CASE("recover: two_grooves at surface nets 64^3 (resolved grooves) has candidates but no held slot") {
  const MeshSoup input = two_grooves_surface_nets(64);
  PatchComplex c = PatchComplex::from_soup(input);
  const RecoverReport r = recover_sharp_edges(c, RecoverOptions{});
  CHECK(r.slot_hold.candidate_slots >= 1);
  CHECK(r.slot_hold.held_slots == 0);
  CHECK(r.slot_hold.held_points == 0);
  CHECK(r.slot_hold.max_share < 0.2);
}

TEST_CASE("slot outcome: options are checked") {
  SlotOutcomeOptions o;
  CHECK_NOTHROW(check_slot_outcome_options(o));
  o.min_collapse_share = 1.5;
  CHECK_THROWS_AS(check_slot_outcome_options(o), InvalidInput);
  o = SlotOutcomeOptions{};
  o.cone_deg = 90.0;
  CHECK_THROWS_AS(check_slot_outcome_options(o), InvalidInput);
  o = SlotOutcomeOptions{};
  o.max_gap_rel = -1.0;
  CHECK_THROWS_AS(check_slot_outcome_options(o), InvalidInput);
  RecoverOptions r;
  r.slot_hold_share = 2.0;
  PatchComplex c = PatchComplex::from_soup(two_grooves_surface_nets(16));
  CHECK_THROWS_AS(recover_sharp_edges(c, r), InvalidInput);
}
