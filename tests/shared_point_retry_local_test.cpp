// The final steps' retry counted only where the tail changed the mesh (task rt18, session
// 18; recover/shared_point_retry.h triangles_outside_common, count_crossings_near): the
// shared-point crossings and self-intersecting pairs of two results, counted at the
// triangles outside their common part, differ exactly as the whole-mesh counts differ, so
// the keep rule decides as before. docs/recover-notes.md "The final steps' retry counted
// where the tail changed the mesh (session 18, rt18)".
#include <doctest/doctest.h>

#include <algorithm>

#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"
#include "kernel/shared_point_crossings.h"
#include "recover/recover_sharp_edges.h"
#include "recover/shared_point_retry.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

CrossingCounts whole(const MeshSoup& soup) {
  const MeshSoup w = weld_exact(soup);
  CrossingCounts c;
  c.shared_point = find_shared_contacts(w, 10.0).point_crossings.size();
  c.self_intersections = count_self_intersections(w);
  return c;
}

long diff(std::size_t a, std::size_t b) { return static_cast<long>(a) - static_cast<long>(b); }

// A square of two triangles in z = 0, unwelded (each triangle its own corners).
MeshSoup square() {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.triangles = {{0, 1, 2}, {3, 4, 5}};
  return s;
}

void add(MeshSoup& s, const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto i = static_cast<std::int32_t>(s.positions.size());
  s.positions.insert(s.positions.end(), {a, b, c});
  s.triangles.push_back({i, i + 1, i + 2});
}

}  // namespace

TEST_CASE("triangles_outside_common: the multiset difference by exact coordinates") {
  MeshSoup a = square(), b = square();
  add(a, {5, 5, 5}, {6, 5, 5}, {5, 6, 5});
  add(a, {5, 5, 5}, {6, 5, 5}, {5, 6, 5});  // a second copy: only one is in b
  add(b, {5, 5, 5}, {6, 5, 5}, {5, 6, 5});
  add(b, {-0.0, 1, 0}, {1, 1, 0}, {1, 2, 0});  // -0 reads as +0
  add(a, {0.0, 1, 0}, {1, 1, 0}, {1, 2, 0});
  add(b, {7, 7, 7}, {8, 7, 7}, {7, 8, 7});  // only in b
  const auto [oa, ob] = triangles_outside_common(a, b);
  REQUIRE(oa.size() == 5);
  REQUIRE(ob.size() == 5);
  CHECK(std::count(oa.begin(), oa.end(), 1) == 1);
  CHECK((oa[2] + oa[3]) == 1);  // one of the two copies
  CHECK(std::count(ob.begin(), ob.end(), 1) == 1);
  CHECK(ob[4] == 1);
}

TEST_CASE("count_crossings_near: the pairs with a marked member, as the whole count counts them") {
  MeshSoup s = square();
  // Shares the corner (0, 0, 0) with the square and passes through it beyond that point.
  add(s, {0, 0, 0}, {0.6, 0.3, 0.5}, {0.6, 0.3, -0.5});
  // Crosses the square without sharing a point.
  add(s, {0.2, 0.8, -0.5}, {0.3, 0.7, 0.5}, {0.25, 0.9, 0.5});
  // Far away, touching nothing.
  add(s, {5, 5, 5}, {6, 5, 5}, {5, 6, 5});
  const CrossingCounts w = whole(s);
  CHECK(w.shared_point == 1);
  CHECK(w.self_intersections == 1);
  const CrossingCounts all = count_crossings_near(s, std::vector<char>(5, 1), true);
  CHECK(all.shared_point == w.shared_point);
  CHECK(all.self_intersections == w.self_intersections);
  const CrossingCounts first = count_crossings_near(s, {0, 0, 1, 0, 0}, true);
  CHECK(first.shared_point == 1);
  CHECK(first.self_intersections == 0);
  const CrossingCounts far = count_crossings_near(s, {0, 0, 0, 0, 1}, true);
  CHECK(far.shared_point == 0);
  CHECK(far.self_intersections == 0);
  const CrossingCounts none = count_crossings_near(s, std::vector<char>(5, 0), true);
  CHECK(none.shared_point == 0);
  CHECK(count_crossings_near(s, {0, 1, 0, 1, 0}, false).self_intersections == 0);  // not asked
  CHECK_THROWS(count_crossings_near(s, {1}, true));
}

TEST_CASE("the retry's local counts differ as the whole-mesh counts (unseen knife_wedge rounded64)") {
  ResamplingOptions rounded;
  rounded.rounded = true;
  const MeshSoup input = test::harness_input("knife_wedge", rounded, 64, true);
  // The first pass (retry off) and the retry's result (the tail with the guard on every
  // shared-point pair: the option changes nothing before the tail).
  // Session 24's second sweep of the final clean-ups leaves no crossing here: off in all
  // three runs (tests/recover_shared_point_retry_test.cpp).
  RecoverOptions o1, o2, o3;
  o1.final_slivers_edge_rel = o2.final_slivers_edge_rel = o3.final_slivers_edge_rel = 0.0;
  o1.final_slivers_retry = false;
  o2.final_slivers_retry = false;
  o2.final_slivers_shared_point = 2;
  PatchComplex a = PatchComplex::from_soup(input), b = PatchComplex::from_soup(input);
  recover_sharp_edges(a, o1);
  recover_sharp_edges(b, o2);
  const MeshSoup sa = a.to_soup(), sb = b.to_soup();
  const CrossingCounts wa = whole(sa), wb = whole(sb);
  CHECK(wa.shared_point >= 1);  // 2 measured
  CHECK(wb.shared_point == 0);
  const auto [oa, ob] = triangles_outside_common(sa, sb);
  const auto changed = std::count(oa.begin(), oa.end(), 1) + std::count(ob.begin(), ob.end(), 1);
  CHECK(changed > 0);
  CHECK(changed < static_cast<long>(sa.triangles.size() / 10));  // local: a few hundred of 27k
  const CrossingCounts la = count_crossings_near(sa, oa, true), lb = count_crossings_near(sb, ob, true);
  CHECK(diff(la.shared_point, lb.shared_point) == diff(wa.shared_point, wb.shared_point));
  CHECK(diff(la.self_intersections, lb.self_intersections) == diff(wa.self_intersections, wb.self_intersections));
  // The retry (on by default) keeps that result, with the same local figures in its report.
  PatchComplex c = PatchComplex::from_soup(input);
  const RecoverReport rc = recover_sharp_edges(c, o3);
  CHECK(rc.shared_point_retry.retried);
  CHECK(rc.shared_point_retry.kept);
  CHECK(rc.shared_point_retry.crossings_first == la.shared_point);
  CHECK(rc.shared_point_retry.crossings_retry == lb.shared_point);
  CHECK(rc.shared_point_retry.self_intersections_first == la.self_intersections);
  CHECK(rc.shared_point_retry.self_intersections_retry == lb.self_intersections);
  const MeshSoup sc = c.to_soup();
  REQUIRE(sc.triangles.size() == sb.triangles.size());
  const auto [oc, ob2] = triangles_outside_common(sc, sb);
  CHECK(std::count(oc.begin(), oc.end(), 1) == 0);  // the retry's result, exactly
}
