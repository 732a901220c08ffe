// Edge-ring sharpening (recover/edge_ring_sharpen.h, issue 7): the keel points beside a
// recovered edge whose input surface bends at the filter's scale go onto their own
// side's Hermite units. On the rounded cylinder at 64^3 the first keel point above the
// bottom rim stayed 0.45 ||e|| inside the side, and the side triangles between it and the
// rim stood within a degree of vertical with their centroids nearer the bottom: 7 new
// flipped triangles (docs/recover-notes.md, Known limits).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
#include "recover/edge_ring_sharpen.h"
#include "recover/hermite.h"
#include "recover/recover_sharp_edges.h"

namespace {
using namespace whet;

int at(int i, int j) { return i * 5 + j; }

/// A strip folded by 90 degrees along x = 3 (points (i, j), i = 0..6, j = 0..4, unit
/// spacing; i > 3 goes down the vertical face x = 3, outward normal +x), with point (4, 2)
/// moved to `moved`.
MeshSoup folded_strip(const Vec3& moved) {
  MeshSoup s;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 4; ++j)
      s.positions.push_back(i <= 3 ? Vec3(i, j, 0.0) : Vec3(3.0, j, -(i - 3.0)));
  s.positions[static_cast<std::size_t>(at(4, 2))] = moved;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j) {
      s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return s;
}

/// Columns 2 and 3 sharp (the recovered edge is column 3), recorded and input normals of
/// the complex as it is.
MeshRecoveringState strip_state(const PatchComplex& c) {
  MeshRecoveringState state;
  state.sharp_point.assign(35, 0);
  for (int i = 2; i <= 3; ++i)
    for (int j = 0; j <= 4; ++j) state.sharp_point[static_cast<std::size_t>(at(i, j))] = 1;
  state.record_input_normals(c);
  state.record_normals(c);
  state.min_normal_cos = 0.4;
  return state;
}

EdgeRingSharpenOptions strip_options() {
  EdgeRingSharpenOptions o;
  o.params.sigma_c = 1.0;  // the strip's spacing is 1
  o.params.sigma_s = 0.5;
  return o;
}

struct StripRun {
  EdgeRingSharpenReport report;
  std::vector<Vec3> before, after;
};

// The Hermite units are those of the unperturbed fold (what geometry recovering leaves
// on a recovered edge: its two planes); the input units are the strip's own triangles.
StripRun run_strip(const Vec3& moved, const EdgeRingSharpenOptions& o = strip_options()) {
  PatchComplex c = PatchComplex::from_soup(folded_strip(moved));
  const PatchComplex fold = PatchComplex::from_soup(folded_strip(Vec3(3.0, 2.0, -1.0)));
  const HermiteCollection field(encode_hermite_units(fold), 2.0);
  const HermiteCollection input(encode_hermite_units(c), 1.0);
  const MeshRecoveringState state = strip_state(c);
  StripRun r;
  r.before = c.positions();
  r.report = sharpen_edge_ring(c, field, state, input, o);
  r.after = c.positions();
  c.validate();
  return r;
}

}  // namespace

TEST_CASE("recover: edge-ring sharpening puts a bent keel point beside a recovered edge onto its side") {
  // (4, 2) pushed 0.3 inside the vertical face: its input surface bends (a blend's top).
  const StripRun r = run_strip(Vec3(2.7, 2.0, -1.0));
  CHECK(r.report.candidates >= 1);
  CHECK(r.report.curved >= 1);  // (4, 1) and (4, 3) see the bent triangles too
  const Vec3& p = r.after[static_cast<std::size_t>(at(4, 2))];
  CHECK(std::abs(p.x() - 3.0) < 0.01);  // onto the plane x = 3 of its own side
  CHECK(std::abs(p.y() - 2.0) < 1e-9);  // along that side's normal only: not onto the top
  CHECK(std::abs(p.z() + 1.0) < 1e-9);
  for (std::size_t k = 0; k < r.before.size(); ++k)
    if (k != static_cast<std::size_t>(at(4, 2))) CHECK((r.after[k] - r.before[k]).norm() < 1e-9);  // on their planes
}

TEST_CASE("recover: edge-ring sharpening takes the rings of keel points beside the edge") {
  // Ring 1: the inner apexes (4, 1..3) of the triangles on the edge's column 3; ring 2
  // adds their inner keel neighbours (5, 1..3). Sharp and boundary points never count.
  EdgeRingSharpenOptions o = strip_options();
  o.rings = 1;
  CHECK(run_strip(Vec3(2.7, 2.0, -1.0), o).report.candidates == 3);
  o.rings = 2;
  CHECK(run_strip(Vec3(2.7, 2.0, -1.0), o).report.candidates == 6);
  o.rings = 0;
  CHECK_THROWS_AS(run_strip(Vec3(2.7, 2.0, -1.0), o), InvalidInput);
}

TEST_CASE("recover: edge-ring sharpening leaves a keel point on a flat side alone") {
  // (4, 2) moved within the vertical face: the input is flat there, the keel stays the input.
  const StripRun r = run_strip(Vec3(3.0, 2.3, -1.2));
  CHECK(r.report.candidates >= 1);
  CHECK(r.report.curved == 0);
  CHECK(r.after == r.before);
}

TEST_CASE("recover: edge-ring sharpening checks its options") {
  EdgeRingSharpenOptions o = strip_options();
  o.curved_free = o.curved_full;
  CHECK_THROWS_AS(run_strip(Vec3(2.7, 2.0, -1.0), o), InvalidInput);
  o = strip_options();
  o.cone_deg = 0.0;
  CHECK_THROWS_AS(run_strip(Vec3(2.7, 2.0, -1.0), o), InvalidInput);
  o = strip_options();
  o.passes = -1;
  CHECK_THROWS_AS(run_strip(Vec3(2.7, 2.0, -1.0), o), InvalidInput);
  RecoverOptions ro;
  ro.edge_ring_curved_full = -0.1;
  PatchComplex c = PatchComplex::from_soup(folded_strip(Vec3(3.0, 2.0, -1.0)));
  CHECK_THROWS_AS(recover_sharp_edges(c, ro), InvalidInput);
  CHECK(edge_ring_passes(RecoverOptions{}) == RecoverOptions{}.final_sharpen_passes);
}

TEST_CASE("recover: no new flipped triangle on the cylinder at rounded 64^3 (edge-ring sharpening)") {
  // Sampled as the quality harness's rounded64 variant does.
  const std::vector<BundledModel> models = bundled_models();
  const BundledModel* cyl = nullptr;
  for (const BundledModel& m : models)
    if (m.name == "cylinder") cyl = &m;
  REQUIRE(cyl != nullptr);
  const Bounds b = scene_bounds(cyl->scene);
  MultiMaterialOptions mo;
  mo.rounded = true;
  mo.label_function = [&](const Vec3& p) { return cyl->scene.label_at(p); };
  const MeshSoup input =
      extract_multi_material(sample_scene_labels(cyl->scene, grid_for_bounds(b.min, b.max, 64, 2)), mo);
  const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/cylinder.obj");
  QualityOptions q;
  q.samples = 20000;
  auto recovered = [&](int ring_passes, RecoverReport& rep) {
    PatchComplex c = PatchComplex::from_soup(input);
    RecoverOptions o;
    o.edge_ring_passes = ring_passes;
    // The keel-sliver collapse's longer limit on bent input removes these flips too
    // (recover_keel_collapse_test.cpp): off here, so that this checks the edge-ring rule.
    o.keel_collapse_bent_rel = 0.0;
    // The far-keel rim planes (rnd10) move the rims onto the side as well, so without the
    // edge ring the flips no longer appear: off here for the same reason.
    o.rim_far_planes_move_rel = 0.0;
    // The corner unit refit (session 20-21) changes which rim flips the rounds leave: off
    // for the same reason.
    o.corner_refit_deg = 0.0;
    rep = recover_sharp_edges(c, o);
    return compare_quality(c.to_soup(), truth, q, &input);
  };
  RecoverReport with_rep, without_rep;
  const QualityReport with = recovered(-1, with_rep);
  const QualityReport without = recovered(0, without_rep);
  REQUIRE(with.input.has_value());
  REQUIRE(without.input.has_value());
  CHECK(with_rep.edge_ring.curved > 0);
  CHECK(without_rep.edge_ring.candidates == 0);
  CHECK(without.input->new_flipped > 0);  // the miss of issue 7 (7 measured)
  CHECK(with.input->new_flipped == 0);
  CHECK(with.input->new_self_intersections == 0);
  CHECK(with.normal_err_deg < without.normal_err_deg);
  CHECK(with_rep.topology_unchanged);
  CHECK(with.f1 >= without.f1 - 0.005);
}
