// The contacts between triangles that share points (kernel/shared_point_crossings.h) and
// their figures in compare_quality (shared_point_crossings, edge_folds and the new_
// counts against the input; task si14, session 14; docs/quality.md).
#include <doctest/doctest.h>

#include <string>

#include "kernel/quality_metrics.h"
#include "kernel/shared_point_crossings.h"

using namespace whet;

namespace {

/// Triangle (0,0,0) (2,0,0) (0,2,0) and one more triangle sharing its point 0 whose edge
/// opposite that point runs from (x0, 1, -1) to (x0, 1, 1): through the first triangle's
/// interior for x0 = 0.5, wholly outside it (only the shared point in common) for x0 = -3.
MeshSoup shared_point_pair(double x0) {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {x0, 1, -1}, {x0, 1, 1}};
  s.triangles = {{0, 1, 2}, {0, 3, 4}};
  return s;
}

/// Triangles (0,0,0) (1,0,0) (0.5,1,0) and (1,0,0) (0,0,0) d sharing the edge along x.
MeshSoup edge_pair(const Vec3& d) {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, d};
  s.triangles = {{0, 1, 2}, {1, 0, 3}};
  return s;
}

}  // namespace

TEST_CASE("shared contacts: a crossing beyond a shared point counts, the shared point alone does not") {
  const MeshSoup crossing = shared_point_pair(0.5);
  CHECK(count_self_intersections(crossing, 1) == 0);  // the existing figure never sees it
  const SharedContacts c = find_shared_contacts(crossing, 10.0, 1);
  REQUIRE(c.point_crossings.size() == 1);
  CHECK(c.point_crossings[0] == std::pair<FaceId, FaceId>{0, 1});
  CHECK(c.edge_folds.empty());
  CHECK(find_shared_contacts(shared_point_pair(-3.0), 10.0, 1).point_crossings.empty());
  // Coplanar overlap beyond the shared point counts too.
  MeshSoup flat = shared_point_pair(0.5);
  flat.positions[3] = {1, 0.5, 0};
  flat.positions[4] = {0.5, 1, 0};
  CHECK(find_shared_contacts(flat, 10.0, 1).point_crossings.size() == 1);
}

TEST_CASE("shared contacts: an edge fold is a wedge under fold_wedge_deg or an exact overlap") {
  CHECK(edge_wedge_deg({0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}) == doctest::Approx(180.0));
  CHECK(find_shared_contacts(edge_pair({0.5, -1, 0}), 10.0, 1).edge_folds.empty());  // flat
  CHECK(find_shared_contacts(edge_pair({0.5, 0, 1}), 10.0, 1).edge_folds.empty());   // 90 degrees
  // Folded back onto the first to 5.7 degrees: a fold at 10, not at 5.
  CHECK(find_shared_contacts(edge_pair({0.3, 1, 0.1}), 10.0, 1).edge_folds.size() == 1);
  CHECK(find_shared_contacts(edge_pair({0.3, 1, 0.1}), 5.0, 1).edge_folds.empty());
  // Coplanar on the same side of the edge: an exact overlap, a fold whatever the angle.
  CHECK(find_shared_contacts(edge_pair({0.3, 0.5, 0}), 0.0, 1).edge_folds.size() == 1);
  CHECK(find_shared_contacts(edge_pair({0.3, 0.5, 0}), 0.0, 1).point_crossings.empty());
  // At an edge of three faces, only the folded pair counts (each pair once).
  MeshSoup three = edge_pair({0.5, -1, 0});
  three.positions.push_back({0.4, 1, 0.05});
  three.triangles.push_back({0, 1, 4});
  const SharedContacts t = find_shared_contacts(three, 10.0, 2);
  REQUIRE(t.edge_folds.size() == 1);
  CHECK(t.edge_folds[0] == std::pair<FaceId, FaceId>{0, 2});
  CHECK_THROWS(find_shared_contacts(three, 180.0, 1));
}

TEST_CASE("compare: shared-point crossings and edge folds are reported beside self_intersections") {
  const MeshSoup input = shared_point_pair(-3.0);   // touching at the shared point only
  const MeshSoup result = shared_point_pair(0.5);  // the same triangles, now crossing
  QualityOptions o;
  o.samples = 500;
  o.threads = 1;
  const QualityReport r = compare_quality(result, input, o, &input);
  CHECK(r.self_intersections == 0);
  CHECK(r.shared_point_crossings == 1);
  CHECK(r.edge_folds == 0);
  REQUIRE(r.input);
  CHECK(r.input->shared_point_crossings_input == 0);
  CHECK(r.input->new_shared_point_crossings == 1);
  CHECK(r.input->new_self_intersections == 0);
  CHECK(r.input->new_edge_folds == 0);
  const std::string j = quality_report_json(r);
  CHECK(j.find("\"shared_point_crossings\":1") != std::string::npos);
  CHECK(j.find("\"new_shared_point_crossings\":1") != std::string::npos);
  CHECK(j.find("\"edge_folds\":0") != std::string::npos);
  CHECK(quality_report_table(r).find("shared_pt_crossings") != std::string::npos);
  // Off with the self-intersection count.
  o.count_self_intersections = false;
  CHECK(compare_quality(result, input, o, &input).shared_point_crossings == 0);
}
