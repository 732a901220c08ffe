// The far-keel gate of the outcome-checked region hold (recover/far_keel_gate.h,
// RecoverOptions::geometry_hold_gate_deg; docs/recover-notes.md "The far-keel gate (session 12,
// kgt12)"): rounded sampling's 90-degree blends pass the check's length test, but their far
// keel is two flat faces at a right angle, so they are not held and the result is the one
// with the check off, bit for bit; crease-sampled freeform (a curved side) is still held.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/batch_format.h"
#include "kernel/errors.h"
#include "recover/far_keel_gate.h"
#include "recover/recover_sharp_edges.h"
#include "cut_sphere.h"
#include "tests/recovery_case.h"

namespace {
using namespace whet;

/// A bundled model as the harness samples it at 64^3 (marching cubes, or rounded sampling).
PatchComplex sampled64(const std::string& name, bool rounded) {
  ResamplingOptions sampling;
  sampling.rounded = rounded;
  return PatchComplex::from_soup(test::harness_input(name, sampling));
}

}  // namespace

TEST_CASE("recover: the far-keel gate rejects rounded 90-degree blends that pass the length test") {
  const PatchComplex input = sampled64("rotated_cube", true);
  RecoverOptions off;
  off.geometry_hold_check_deg = 0.0;
  RecoverOptions no_gate;  // the check of session 11 alone
  no_gate.geometry_hold_gate_deg = 0.0;
  PatchComplex a = input, b = input, c = input;
  const RecoverReport ra = recover_sharp_edges(a, RecoverOptions{});
  const RecoverReport rb = recover_sharp_edges(b, no_gate);
  recover_sharp_edges(c, off);
  // without the gate the blends are held (measured: f1 0.975 -> 0.528, 3 new flipped)
  CHECK(rb.hold_check.candidate_regions >= 1);
  CHECK(rb.hold_check.held_regions >= 1);
  CHECK(rb.hold_check.gated_regions == 0);
  // the default: the same candidates pass the length test, the gate rejects them
  CHECK(ra.hold_check.candidate_regions == rb.hold_check.candidate_regions);
  CHECK(ra.hold_check.held_regions == 0);
  CHECK(ra.hold_check.gated_regions == rb.hold_check.held_regions);
  CHECK(ra.hold_check.right_share > 0.5);  // its points with flat far sides (any turn): 0.98, at 86.6 degrees
  CHECK(ra.geometry.held_points == 0);
  CHECK(a.positions() == c.positions());
}

TEST_CASE("recover: the far-keel gate keeps crease-sampled freeform held") {
  const PatchComplex input = sampled64("freeform", false);
  RecoverOptions forced;
  forced.geometry_hold_turn_full_deg = 70.0;
  PatchComplex a = input, f = input;
  const RecoverReport ra = recover_sharp_edges(a, RecoverOptions{});
  recover_sharp_edges(f, forced);
  CHECK(ra.hold_check.held_regions >= 2);  // the two creases
  CHECK(ra.hold_check.gated_regions == 0);
  CHECK(ra.hold_check.right_share < 0.1);  // measured 0 (its curved side bends the far keel)
  CHECK(a.positions() == f.positions());
}

TEST_CASE("far_keel_right_share: an obtuse crease shows no right angle; bad options throw") {
  double z0 = 0.0;
  const PatchComplex sphere = test::cut_sphere(z0);  // its crease turns by less than 75 degrees
  std::vector<char> sharp(static_cast<std::size_t>(sphere.points_size()), 0);
  std::vector<std::int32_t> region(sharp.size(), -1);
  for (PointId p = 0; p < sphere.points_size(); ++p)
    if (test::crease_distance(sphere.position(p), z0) < 0.1) {
      sharp[static_cast<std::size_t>(p)] = 1;
      region[static_cast<std::size_t>(p)] = 0;
    }
  FarKeelGateOptions g;
  g.mean_edge = 0.05;
  g.near_radius = 0.15;
  const std::vector<FarKeelRegion> r = far_keel_right_share(sphere, sharp, region, 1, g);
  REQUIRE(r.size() == 1);
  CHECK(r[0].points > 0);
  CHECK(r[0].share() < 0.1);
  g.mean_edge = 0.0;
  CHECK_THROWS_AS(far_keel_right_share(sphere, sharp, region, 1, g), InvalidInput);
}

TEST_CASE("recover: the far-keel gate's options are checked and have batch keys") {
  double z0 = 0.0;
  PatchComplex c = test::cut_sphere(z0);
  RecoverOptions o;
  o.geometry_hold_gate_deg = -1.0;
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
  o.geometry_hold_gate_deg = 75.0;
  o.geometry_hold_gate_share = 1.5;
  CHECK_THROWS_AS(recover_sharp_edges(c, o), InvalidInput);
  const nlohmann::json good = {{"recover", {{"geometry_hold_gate_deg", 75.0}, {"geometry_hold_gate_share", 0.25}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad = {{"recover", {{"geometry_hold_gate_share", 2.0}}}};
  CHECK(!check_batch_options(bad, "/defaults").empty());
}
