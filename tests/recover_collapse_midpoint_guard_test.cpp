// EdgeCollapse's intersection guard (EdgeCollapseOptions::guard_cell): a midpoint merge
// moves the faces around both ends, so it can push a sheet through a triangle of another
// patch lying a fraction of an edge away (a multi-material junction) while every face
// keeps its orientation; the guard must refuse exactly that collapse.
#include <doctest/doctest.h>

#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/edge_collapse.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

// Patch 0: the square [-3,3]^2 at z = 0 in unit quads, with the point (1,0) raised to
// z = 0.5. Patch 1: a lone horizontal triangle at height `lift` over x in [-0.9, -0.05],
// connected to nothing. Merging (0,0) and (1,0) at their midpoint (0.5, 0, 0.25) lifts
// the faces left of (0,0) to heights 0.15 at x = -0.1 and 0.03 at x = -0.8 (on y = 0).
MeshSoup raised_grid_with_floating_triangle(double lift) {
  MeshSoup s;
  s.patches = {PatchInfo{"sheet", "outside", "a"}, PatchInfo{"float", "outside", "b"}};
  test::LatticePoints P(s, 1.0);
  for (int i = -3; i < 3; ++i)
    for (int j = -3; j < 3; ++j) {
      const auto a = P(i, j, 0), b = P(i + 1, j, 0), c = P(i + 1, j + 1, 0), d = P(i, j + 1, 0);
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
      s.triangle_patch.push_back(0);
      s.triangle_patch.push_back(0);
    }
  s.positions[static_cast<std::size_t>(P(1, 0, 0))].z() = 0.5;
  const auto n = static_cast<std::int32_t>(s.positions.size());
  s.positions.emplace_back(-0.9, -0.4, lift);
  s.positions.emplace_back(-0.05, -0.4, lift);
  s.positions.emplace_back(-0.05, 0.4, lift);
  s.triangles.push_back({n, n + 1, n + 2});
  s.triangle_patch.push_back(1);
  return s;
}

PointId point_at(const PatchComplex& c, double x, double y) {
  for (PointId p = 0; p < c.points_size(); ++p)
    if (c.position(p).x() == x && c.position(p).y() == y && c.position(p).z() <= 0.5) return p;
  FAIL("no point at the given position");
  return kInvalid;
}

struct MidpointRun {
  EdgeCollapseReport report;
  std::size_t crossings = 0;
  std::size_t crossings_before = 0;
};

// EdgeCollapse on the one sharp-region edge (0,0)-(1,0) (both ends sharp, equally
// constrained: they merge at the midpoint).
MidpointRun collapse_raised_edge(double lift, double guard_cell) {
  PatchComplex c = PatchComplex::from_soup(raised_grid_with_floating_triangle(lift));
  MidpointRun run;
  run.crossings_before = count_self_intersections(c.to_soup());
  const PointId a = point_at(c, 0.0, 0.0), b = point_at(c, 1.0, 0.0);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 0);
  state.sharp_point[static_cast<std::size_t>(a)] = 1;
  state.sharp_point[static_cast<std::size_t>(b)] = 1;
  state.add_sharp_edge(a, b);
  state.record_normals(c);
  EdgeCollapseOptions o;
  o.max_length = 2.0;
  o.guard_cell = guard_cell;
  run.report = collapse_short_edges(c, state, o);
  c.garbage_collection();
  CHECK_NOTHROW(c.validate());
  run.crossings = count_self_intersections(c.to_soup());
  return run;
}

}  // namespace

TEST_CASE("recover: EdgeCollapse refuses a midpoint merge that pushes a sheet through another patch") {
  // Without the guard the merge happens (it flips nothing) and the sheet crosses the
  // floating triangle: the case the guard exists for.
  const MidpointRun unguarded = collapse_raised_edge(0.1, 0.0);
  CHECK(unguarded.crossings_before == 0);
  CHECK(unguarded.report.collapsed == 1);
  CHECK(unguarded.crossings > 0);
  // With it the collapse is refused and nothing crosses.
  const MidpointRun guarded = collapse_raised_edge(0.1, 1.0);
  CHECK(guarded.report.collapsed == 0);
  CHECK(guarded.report.refused_intersection == 1);
  CHECK(guarded.crossings == 0);
}

TEST_CASE("recover: EdgeCollapse's intersection guard lets a merge that crosses nothing through") {
  // The triangle above the merged point's height (0.25): the same merge crosses nothing.
  const MidpointRun run = collapse_raised_edge(0.3, 1.0);
  CHECK(run.report.collapsed == 1);
  CHECK(run.report.refused_intersection == 0);
  CHECK(run.crossings == 0);
}
