// Keel-sliver collapse (recover/edge_collapse_keel.h, issue 7): the short edges between a
// recovered sharp edge and the point beside it go, so that no small triangle hugs the
// edge. On rounded input such triangles (edges of 0.2-0.5 ||e||, areas near 0.05 ||e||^2,
// two corners on the edge) have their centroid within a tenth of an edge of the other
// side's face, and a tilt of a fraction of a degree counts as a flip against it: 89 new
// flipped triangles on mm_l_bracket at rounded 64^3 before (docs/recover-notes.md).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/quality_metrics.h"
#include "recover/edge_collapse_keel.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

namespace {
using namespace whet;

/// A strip folded by 90 degrees along x = 3 (points (i, j), i = 0..6, j = 0..4, unit
/// spacing; i > 3 goes down the vertical face), with the point (4, 2) moved to `depth`
/// below the fold line, i.e. that close to the edge point (3, 2).
MeshSoup folded_strip(double depth) {
  MeshSoup s;
  auto at = [](int i, int j) { return i * 5 + j; };
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; j <= 4; ++j)
      s.positions.push_back(i <= 3 ? Vec3(i, j, 0.0) : Vec3(3.0, j, -(i - 3.0)));
  s.positions[static_cast<std::size_t>(at(4, 2))] = Vec3(3.0, 2.0, -depth);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j) {
      s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return s;
}

/// The recovery's state for the strip: the points of columns 2-4 (around the fold) sharp.
MeshRecoveringState strip_state() {
  MeshRecoveringState state;
  state.sharp_point.assign(35, 0);
  for (int i = 2; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) state.sharp_point[static_cast<std::size_t>(i * 5 + j)] = 1;
  return state;
}

std::vector<Vec3> face_normals(const PatchComplex& c) {
  std::vector<Vec3> n;
  const MeshSoup s = c.to_soup();
  for (const Tri& t : s.triangles)
    n.push_back(triangle_normal(s.positions[static_cast<std::size_t>(t[0])], s.positions[static_cast<std::size_t>(t[1])],
                                s.positions[static_cast<std::size_t>(t[2])]));
  return n;
}

}  // namespace

TEST_CASE("recover: the keel-sliver collapse removes a point hugging a recovered edge") {
  PatchComplex c = PatchComplex::from_soup(folded_strip(0.2));
  const Vec3 edge_point = c.position(3 * 5 + 2);
  MeshRecoveringState state = strip_state();
  KeelCollapseOptions o;
  o.max_length = 0.6;
  o.cell = 1.0;
  CHECK(is_recovered_sharp_edge(c, 3 * 5 + 1, 3 * 5 + 2, o.cos_theta));
  CHECK_FALSE(is_recovered_sharp_edge(c, 1 * 5 + 1, 1 * 5 + 2, o.cos_theta));
  const KeelCollapseReport r = collapse_keel_slivers(c, state, o);
  CHECK(r.candidates == 1);
  CHECK(r.collapsed == 1);
  CHECK(c.kind(4 * 5 + 2) == PointKind::Unused);
  CHECK(c.position(3 * 5 + 2) == edge_point);  // the edge point keeps its position
  c.garbage_collection();
  c.validate();
  CHECK(c.num_faces() == 48 - 2);
  // Every remaining triangle lies on one of the two faces, the right way round.
  for (const Vec3& n : face_normals(c)) CHECK((n.dot(Vec3(0, 0, 1)) > 0.999 || n.dot(Vec3(1, 0, 0)) > 0.999));
}

TEST_CASE("recover: the keel-sliver collapse leaves edges the recovery did not make alone") {
  // The same fold with no sharp points (a part the recovery held, e.g. next to an open
  // boundary): its edge is the input's, and the point beside it stays.
  PatchComplex c = PatchComplex::from_soup(folded_strip(0.2));
  MeshRecoveringState state;
  state.sharp_point.assign(35, 0);
  KeelCollapseOptions o;
  o.max_length = 0.6;
  o.cell = 1.0;
  const KeelCollapseReport r = collapse_keel_slivers(c, state, o);
  CHECK(r.candidates == 0);
  CHECK(c.num_faces() == 48);
}

TEST_CASE("recover: the keel-sliver collapse leaves points farther than its limit alone") {
  PatchComplex c = PatchComplex::from_soup(folded_strip(0.8));
  MeshRecoveringState state = strip_state();
  KeelCollapseOptions o;
  o.max_length = 0.6;
  o.cell = 1.0;
  const KeelCollapseReport r = collapse_keel_slivers(c, state, o);
  CHECK(r.candidates == 0);
  CHECK(r.collapsed == 0);
  CHECK(c.num_faces() == 48);
  o.cell = 0.0;
  CHECK_THROWS_AS(collapse_keel_slivers(c, state, o), InvalidInput);
}

namespace {

/// A bundled model as the quality harness's rounded64 variant samples it, recovered with
/// the keel-sliver collapse's limit `keel_rel` (or, with `bent_rel` >= 0, its longer limit
/// on bent input) and compared with its ground truth.
test::Recovered rounded_recovered(const std::string& name, double keel_rel, double bent_rel = -1.0) {
  ResamplingOptions rounded;
  rounded.rounded = true;
  RecoverOptions o;
  o.keel_collapse_rel = keel_rel;
  if (bent_rel >= 0.0) o.keel_collapse_bent_rel = bent_rel;
  return test::recover_and_compare(test::harness_input(name, rounded), test::bundled_truth(name), o);
}

}  // namespace

TEST_CASE("recover: no new flipped triangle on mm_l_bracket at rounded 64^3 (keel-sliver collapse)") {
  const test::Recovered with_run = rounded_recovered("mm_l_bracket", -1.0);
  const test::Recovered without_run = rounded_recovered("mm_l_bracket", 0.0);
  const QualityReport &with = with_run.quality, &without = without_run.quality;
  const RecoverReport &with_rep = with_run.report, &without_rep = without_run.report;
  CHECK(with_rep.keel_collapse.collapsed > 0);
  CHECK(without_rep.keel_collapse.candidates == 0);
  CHECK(without.input->new_flipped > 20);  // the miss of issue 7 (89 measured)
  CHECK(with.input->new_flipped == 0);
  CHECK(with.input->new_self_intersections == 0);
  CHECK(with_rep.topology_unchanged);
  CHECK(with.f1 >= without.f1 - 0.005);
}

TEST_CASE("recover: the keel-sliver collapse makes no cap it cannot slice (freeform, rounded 64^3)") {
  // Collapsing a point beside freeform's crease into it once made a 153-degree cap with a
  // corner off the sharp region, which MeshSlicing does not split: 2 new flipped triangles.
  const test::Recovered run = rounded_recovered("freeform", -1.0);
  const QualityReport& r = run.quality;
  const RecoverReport& rep = run.report;
  CHECK(rep.keel_collapse.collapsed > 0);
  CHECK(r.input->new_flipped == 0);
  CHECK(r.input->new_self_intersections == 0);
}

TEST_CASE("recover: the keel-sliver collapse's longer limit takes only points whose input bends") {
  // The point beside the edge is 0.8 from it, beyond max_length 0.6: only the longer
  // limit (0.9; every other point is at least 1 from an edge point) for a point `bent`
  // accepts takes it.
  for (const bool bent : {false, true}) {
    PatchComplex c = PatchComplex::from_soup(folded_strip(0.8));
    MeshRecoveringState state = strip_state();
    KeelCollapseOptions o;
    o.max_length = 0.6;
    o.bent_max_length = 0.9;
    o.cell = 1.0;
    int asked = 0;
    o.bent = [&](PointId p) {
      ++asked;
      CHECK(p == 4 * 5 + 2);  // the only point within the longer limit of an edge point
      return bent;
    };
    const KeelCollapseReport r = collapse_keel_slivers(c, state, o);
    CHECK(asked == 1);  // judged once per point
    CHECK(r.candidates == (bent ? 1u : 0u));
    CHECK(r.collapsed == (bent ? 1u : 0u));
    CHECK(r.bent == (bent ? 1u : 0u));
    CHECK((c.kind(4 * 5 + 2) == PointKind::Unused) == bent);
    c.garbage_collection();
    c.validate();
  }
  KeelCollapseOptions o;
  o.cell = 1.0;
  o.bent_max_length = -1.0;
  PatchComplex c = PatchComplex::from_soup(folded_strip(0.8));
  MeshRecoveringState state = strip_state();
  CHECK_THROWS_AS(collapse_keel_slivers(c, state, o), InvalidInput);
}

TEST_CASE("recover: a collapse over the keel-sliver collapse's longer limit must pass the flip guard") {
  // Recorded normals all (0, 0, 1): the vertical face's triangles (normal (1, 0, 0)) fail
  // the sharpening's guard (min_normal_cos 0.4). A collapse within max_length is judged
  // against the triangles themselves only and goes; the same collapse under the longer
  // limit is refused.
  for (const bool longer : {false, true}) {
    PatchComplex c = PatchComplex::from_soup(folded_strip(0.8));
    MeshRecoveringState state = strip_state();
    state.min_normal_cos = 0.4;
    state.recorded_normal.assign(1, std::vector<Vec3>(static_cast<std::size_t>(c.num_faces()), Vec3(0, 0, 1)));
    KeelCollapseOptions o;
    o.max_length = longer ? 0.6 : 0.9;
    o.bent_max_length = longer ? 0.9 : 0.0;
    o.bent = [](PointId) { return true; };
    o.cell = 1.0;
    const KeelCollapseReport r = collapse_keel_slivers(c, state, o);
    CHECK(r.candidates == 1);
    CHECK(r.collapsed == (longer ? 0u : 1u));
    CHECK(r.refused_flip == (longer ? 1u : 0u));
  }
}

TEST_CASE("recover: the longer keel-sliver limit on bent input lowers mm_stepped_shaft's normal error (rounded 64^3)") {
  // Issue 7's nearest normal-error miss: rounded mm_stepped_shaft at 0.649x the input's
  // with the keel-sliver collapse at alpha sigma_c only (docs/recover-notes.md, Decisions).
  const double automatic = RecoverOptions{}.keel_collapse_rel;
  const test::Recovered with_run = rounded_recovered("mm_stepped_shaft", automatic, 2.0);
  const test::Recovered without_run = rounded_recovered("mm_stepped_shaft", automatic, 0.0);
  const QualityReport &with = with_run.quality, &without = without_run.quality;
  const RecoverReport &with_rep = with_run.report, &without_rep = without_run.report;
  CHECK(with_rep.keel_collapse.bent > 0);
  CHECK(without_rep.keel_collapse.bent == 0);
  CHECK(with.normal_err_deg < without.normal_err_deg - 0.05);
  CHECK(with.input->new_flipped == 0);
  CHECK(with.input->new_self_intersections == 0);
  CHECK(with_rep.topology_unchanged);
  CHECK(with.f1 >= without.f1);
}
