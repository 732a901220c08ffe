// The edge-ring guard beside held regions (recover/held_ring_guard.h,
// RecoverOptions::edge_ring_held_guard; docs/recover-notes.md "The edge-ring sharpening
// beside held regions (session 13, hold13)"): beside a region the hold kept, an edge-ring
// move that makes an edge of the moved keel point's faces sharp goes back. On freeform
// rotated as the sweep's mc64r the edge ring otherwise turns marching cubes' 0.1 ||e||
// slivers on the held side into sharp edges 2-3 ||e|| from the crease (f1 0.931).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "recover/held_ring_guard.h"
#include "recover/recover_sharp_edges.h"
#include "cli_test_support.h"
#include "cut_sphere.h"
#include "tests/recovery_case.h"

namespace {
using namespace whet;

/// A flat n x n grid of unit squares in z = 0, two triangles each.
PatchComplex flat_grid(int n) {
  MeshSoup s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.push_back(Vec3(i, j, 0.0));
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return PatchComplex::from_soup(s);
}

}  // namespace

TEST_CASE("recover: the edge-ring guard keeps held freeform's side free of sliver edges (sweep mc64r)") {
  // bench/other_samplers.sh's mc64r: rotated 17 degrees about (1, 2, 3), marching cubes at 64^3
  const test::SweepInput in = test::sweep_input("freeform", 64, ResamplingOptions{}, Vec3(1.0, 2.0, 3.0), 17.0);
  // The guard alone: fe13's keel-collapse side guard (also at held points, later in the
  // pipeline) is off in both runs. With both on (the defaults) the result is f1 0.990,
  // e_mean 1.07e-4, hausdorff 0.00181 against 0.927 / 1.05e-4 / 0.00177 with this guard
  // off (session 13 merge, docs/decisions.md).
  RecoverOptions on;
  on.keel_collapse_side_flat_deg = 0.0;
  // ff14's own-side VertexSharpen at held points and its bent rule skipped there (session
  // 14) remove most of the same edges before the edge ring: off in both runs too. With
  // every default on: off precision 0.930, f1 0.964; on f1 0.997.
  on.sharpen_held_own_side_deg = 0.0;
  on.keel_collapse_held_bent = true;
  // ff16's inward-only edge ring and side-guarded bent rule beside held points (session 16)
  // change the same edge ring's moves and the keel collapse after it: off in both runs too.
  on.edge_ring_held_inward = 0;
  on.keel_collapse_held_rings = 0;
  // kh23's keel collapse slide along the edge's curve (session 23) moves the same keel
  // collapse's kept points: off in both runs too (with it the guarded run's hausdorff is
  // 0.001668 against 0.001647 unguarded; kf22's fold limit of 55 did the same).
  on.keel_collapse_slide_rel = 0.0;
  // Session 24's second sweep of the final sliver clean-ups, at 0.08 ||e||, changes the
  // same places after the keel collapse (guarded hausdorff 0.001668 against 0.001647
  // unguarded): off in both runs too.
  on.final_slivers_edge_rel = 0.0;
  RecoverOptions off = on;
  off.edge_ring_held_guard = false;
  const test::Recovered a = test::recover_and_compare(in.input, in.truth, on);
  const test::Recovered b = test::recover_and_compare(in.input, in.truth, off);
  REQUIRE(a.report.hold_check.held_regions >= 2);  // the two creases are held either way
  REQUIRE(b.report.hold_check.held_regions == a.report.hold_check.held_regions);
  CHECK(a.report.edge_ring_held_undone > 0);  // measured 70
  CHECK(b.report.edge_ring_held_undone == 0);
  // without the guard: precision 0.874, f1 0.931; with it 0.994 / 0.994 (20000 samples)
  CHECK(b.quality.precision_10 < 0.9);
  CHECK(a.quality.precision_10 > 0.98);
  CHECK(a.quality.f1 > b.quality.f1 + 0.04);
  CHECK(a.quality.recall_strict > 0.98);
  CHECK(a.report.output_sharp_edges < b.report.output_sharp_edges);
  // the guard costs no accuracy: e_mean within 1 % of the unguarded result's, hausdorff no worse
  CHECK(a.quality.e_mean < 1.01 * b.quality.e_mean);
  CHECK(a.quality.hausdorff <= b.quality.hausdorff * (1.0 + 1e-9));
  CHECK(a.quality.input->new_flipped == 0);
  CHECK(a.quality.input->new_self_intersections == 0);
  CHECK(a.quality.input->topology_kept);
  CHECK(a.report.valid);
}

TEST_CASE("recover: the edge-ring guard does nothing where nothing is held") {
  // rounded freeform is rejected by the outcome check: the guard must not touch it
  ResamplingOptions rounded;
  rounded.rounded = true;
  const PatchComplex input = PatchComplex::from_soup(test::harness_input("freeform", rounded));
  RecoverOptions off;
  off.edge_ring_held_guard = false;
  PatchComplex a = input, b = input;
  const RecoverReport ra = recover_sharp_edges(a, RecoverOptions{});
  recover_sharp_edges(b, off);
  CHECK(ra.hold_check.held_regions == 0);
  CHECK(ra.edge_ring_held_undone == 0);
  CHECK(a.positions() == b.positions());
}

TEST_CASE("undo_new_sharp_edges: a move that makes a sharp edge goes back, others stay") {
  PatchComplex c = flat_grid(4);
  const std::vector<Vec3> before = c.positions();
  const PointId up = 12, flat = 4, outside = 18;  // lattice (2, 2), (4, 0) (no face shared with up), (3, 3)
  c.set_position(up, before[static_cast<std::size_t>(up)] + Vec3(0.0, 0.0, 1.0));           // 45+ degrees
  c.set_position(flat, before[static_cast<std::size_t>(flat)] + Vec3(-0.1, 0.05, 0.0));      // stays flat
  c.set_position(outside, before[static_cast<std::size_t>(outside)] + Vec3(0.0, 0.0, 1.0));  // not in `only`
  std::vector<char> only(static_cast<std::size_t>(c.points_size()), 1);
  only[static_cast<std::size_t>(outside)] = 0;
  const std::size_t n = undo_new_sharp_edges(c, before, 0.75, only);
  CHECK(n == 1);
  CHECK(c.position(up) == before[static_cast<std::size_t>(up)]);
  CHECK(c.position(flat) != before[static_cast<std::size_t>(flat)]);
  CHECK(c.position(outside) != before[static_cast<std::size_t>(outside)]);
  // an edge that was already sharp before does not count
  PatchComplex d = flat_grid(4);
  d.set_position(up, d.position(up) + Vec3(0.0, 0.0, 1.0));
  const std::vector<Vec3> bent = d.positions();
  d.set_position(up, bent[static_cast<std::size_t>(up)] + Vec3(0.0, 0.0, 0.5));
  CHECK(undo_new_sharp_edges(d, bent, 0.75, only) == 0);
  // bad input
  std::vector<Vec3> short_before = before;
  short_before.pop_back();
  CHECK_THROWS_AS(undo_new_sharp_edges(c, short_before, 0.75, only), InvalidInput);
  CHECK_THROWS_AS(undo_new_sharp_edges(c, before, 0.75, only, 0), InvalidInput);
}

TEST_CASE("points_within_rings and forced_hold_points") {
  const PatchComplex c = flat_grid(4);
  std::vector<char> seed(static_cast<std::size_t>(c.points_size()), 0);
  seed[0] = 1;  // lattice (0, 0)
  const std::vector<char> r0 = points_within_rings(c, seed, 0);
  const std::vector<char> r1 = points_within_rings(c, seed, 1);
  CHECK(std::count(r0.begin(), r0.end(), 1) == 1);
  CHECK(std::count(r1.begin(), r1.end(), 1) == 4);  // (0,0) and its 3 neighbours (one diagonal)
  CHECK(points_within_rings(c, {}, 3) == std::vector<char>(r0.size(), 0));
  CHECK_THROWS_AS(points_within_rings(c, seed, -1), InvalidInput);
  // the forced hold's points: the cut sphere's 57-degree crease region under --geometry-hold 70
  double z0 = 0.0;
  const PatchComplex sphere = test::cut_sphere(z0);
  std::vector<char> sharp(static_cast<std::size_t>(sphere.points_size()), 0);
  for (PointId p = 0; p < sphere.points_size(); ++p)
    sharp[static_cast<std::size_t>(p)] = test::crease_distance(sphere.position(p), z0) < 0.1;
  const std::vector<char> held = forced_hold_points(sphere, sharp, 0.1, 10, 70.0, 85.0);
  const std::vector<char> none = forced_hold_points(sphere, sharp, 0.1, 10, 0.0, 85.0);
  CHECK(std::count(held.begin(), held.end(), 1) > 0);
  CHECK(std::count(none.begin(), none.end(), 1) == 0);
  for (std::size_t p = 0; p < held.size(); ++p)
    if (held[p]) CHECK(sharp[p]);
}

TEST_CASE("whet recover --edge-ring-held-guard: the option, its report and its batch key") {
  double z0 = 0.0;
  const PatchComplex sphere = test::cut_sphere(z0);
  const test::Scratch scratch("whet_edge_ring_held_guard");
  const auto in = scratch.dir / "cut_sphere.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, sphere.to_soup());
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) == 0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("edge_ring_held_guard").get<bool>());
  CHECK(j.at("edge_ring").contains("held_guard_undone"));
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --edge-ring-held-guard false --report " +
                             report.string(),
                         log) == 0);
  const auto k = nlohmann::json::parse(test::slurp(report));
  CHECK(!k.at("parameters").at("edge_ring_held_guard").get<bool>());
  CHECK(k.at("edge_ring").at("held_guard_undone").get<std::size_t>() == 0);
  const nlohmann::json good = {{"recover", {{"edge_ring_held_guard", false}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad = {{"recover", {{"edge_ring_held_guard", 2.0}}}};
  CHECK(!check_batch_options(bad, "/defaults").empty());
}
