// Needle edges for the final clean-up's EdgeCollapse (recover/needle_edges.h,
// RecoverOptions::collapse_needle_rel; session 11, task flpb11, issue 7's no-new-flip
// guarantee in the other-samplers sweep): the short edge of a needle between two sharp
// points joins the sharp-region edges, so that EdgeCollapse takes it.
#include <doctest/doctest.h>

#include <string>

#include "kernel/errors.h"
#include "kernel/patch_complex.h"
#include "recover/needle_edges.h"
#include "recover/recover_sharp_edges.h"
#include "tests/point_lookup.h"
#include "tests/recovery_case.h"

using namespace whet;
using whet::test::point_at;

namespace {

// Two planar pieces, each an edge of length 0.1 with a triangle on either side: the first
// has a needle on one side (other edges about 2.0, 20 times as long) and a triangle with
// edges about 0.5 on the other; the second has the 0.5 triangles on both sides.
struct TwoPieces {
  PatchComplex complex;
  PointId a = kInvalid, b = kInvalid;  // the needle's short edge
  PointId e = kInvalid, f = kInvalid;  // the short edge without a needle
  MeshRecoveringState state;
};

TwoPieces two_pieces() {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {0.1, 0, 0}, {0.05, 2, 0}, {0.05, -0.5, 0},
                 {5, 0, 0}, {5.1, 0, 0}, {5.05, 0.5, 0}, {5.05, -0.5, 0}};
  s.triangles = {{0, 1, 2}, {1, 0, 3}, {4, 5, 6}, {5, 4, 7}};
  TwoPieces t{PatchComplex::from_soup(s), kInvalid, kInvalid, kInvalid, kInvalid, {}};
  t.a = point_at(t.complex, {0, 0, 0});
  t.b = point_at(t.complex, {0.1, 0, 0});
  t.e = point_at(t.complex, {5, 0, 0});
  t.f = point_at(t.complex, {5.1, 0, 0});
  REQUIRE(t.a != kInvalid);
  REQUIRE(t.f != kInvalid);
  t.state.sharp_point.assign(static_cast<std::size_t>(t.complex.points_size()), 1);
  return t;
}

}  // namespace

TEST_CASE("mark_needle_edges: the short edge of a needle between two sharp points, only that") {
  TwoPieces t = two_pieces();
  NeedleEdgeOptions o;
  o.max_length = 0.2;
  CHECK(mark_needle_edges(t.complex, t.state, o) == 1);
  CHECK(t.state.is_sharp_edge(t.a, t.b));
  CHECK(!t.state.is_sharp_edge(t.e, t.f));  // both triangles only 5 times as long
  CHECK(t.state.sharp_edges.size() == 1);
  t.complex.validate();
  // Marked once: a sharp-region edge already is not counted again.
  CHECK(mark_needle_edges(t.complex, t.state, o) == 0);
}

TEST_CASE("mark_needle_edges: not with a non-sharp end, beyond the length, at a lower ratio, or off") {
  SUBCASE("an end not sharp") {
    TwoPieces t = two_pieces();
    t.state.sharp_point[static_cast<std::size_t>(t.b)] = 0;
    NeedleEdgeOptions o;
    o.max_length = 0.2;
    CHECK(mark_needle_edges(t.complex, t.state, o) == 0);
  }
  SUBCASE("longer than max_length") {
    TwoPieces t = two_pieces();
    NeedleEdgeOptions o;
    o.max_length = 0.09;
    CHECK(mark_needle_edges(t.complex, t.state, o) == 0);
  }
  SUBCASE("a lower ratio takes the second piece too") {
    TwoPieces t = two_pieces();
    NeedleEdgeOptions o;
    o.max_length = 0.2;
    o.min_ratio = 4.0;
    CHECK(mark_needle_edges(t.complex, t.state, o) == 2);
    CHECK(t.state.is_sharp_edge(t.e, t.f));
  }
  SUBCASE("max_length 0 = off") {
    TwoPieces t = two_pieces();
    CHECK(mark_needle_edges(t.complex, t.state, NeedleEdgeOptions{}) == 0);
  }
}

TEST_CASE("recover: collapse_needle_rel must be finite and >= 0") {
  TwoPieces t = two_pieces();
  RecoverOptions o;
  o.collapse_needle_rel = -0.1;
  CHECK_THROWS_AS(recover_sharp_edges(t.complex, o), InvalidInput);
}

TEST_CASE("recover: no new flipped needle on concave_corner at rounded marching cubes 48^3 (the sweep's rd48)") {
  // The input of bench/other_samplers.sh's rd48 variant (bench/sampler_variants --res 48
  // --rounded).
  ResamplingOptions rounded;
  rounded.rounded = true;
  const test::SweepInput sweep = test::sweep_input("concave_corner", 48, rounded);
  auto new_flipped = [&](double needle_rel, RecoverReport* rep_out) {
    RecoverOptions o;
    o.collapse_needle_rel = needle_rel;
    o.corner_refit_deg = 0.0;  // the corner unit refit (session 20-21) removes the needle by itself
    // The rounds' keel needles (session 27) change that pipeline's outcome: with them and
    // without the corner refit a 90.7-degree triangle beside the corner remains (the edge
    // effect). The defaults' figure on this input is checked below.
    o.round_keel_needle_ratio = 0.0;
    o.rim_far_planes_corners = false;  // the corner far planes (session 28) remove the needle by themselves too
    const test::Recovered r = test::recover_and_compare(sweep.input, sweep.truth, o);
    CHECK(r.report.topology_unchanged);
    if (rep_out) *rep_out = r.report;
    CHECK(r.quality.input->new_self_intersections == 0);
    CHECK(r.quality.f1 > 0.97);
    return r.quality.input->new_flipped;
  };
  // Without: one needle (edges 0.11 / 1.90 / 1.86 ||e||) between the front face and the
  // slanted top, the front face's normal, its centroid nearer the top (98 degrees).
  CHECK(new_flipped(0.0, nullptr) == 1);
  RecoverReport rep;
  CHECK(new_flipped(RecoverOptions{}.collapse_needle_rel, &rep) == 0);
  CHECK(rep.cleanup.collapse.collapsed > 0);
  // The defaults on the same input (corner refit and keel needles on): nothing new flipped.
  const test::Recovered defaults = test::recover_and_compare(sweep.input, sweep.truth, RecoverOptions{});
  CHECK(defaults.quality.input->new_flipped == 0);
  CHECK(defaults.quality.input->new_self_intersections == 0);
  CHECK(defaults.report.topology_unchanged);
}
