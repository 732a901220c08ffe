// Models whose shells differ in scale are recovered group by group, each with the
// parameters of its own mean edge (recover/scale_groups.h).
#include <doctest/doctest.h>

#include <algorithm>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/recover_sharp_edges.h"
#include "recover/scale_groups.h"
#include "tests/hostile_mesh_generators.h"

using namespace whet;

namespace {

MeshSoup two_scales() {
  MeshSoup big = hostile::sampled_box(12);
  MeshSoup small = hostile::sampled_box(8, 1e-3, Vec3(3, 0, 0));
  for (auto& p : small.patches) p.name += "_small";
  return hostile::concatenated(big, small);
}

std::vector<Vec3> sorted_positions(const PatchComplex& c, double min_x, double max_x) {
  std::vector<Vec3> out;
  for (PointId p = 0; p < c.points_size(); ++p)
    if (c.kind(p) != PointKind::Unused && c.position(p).x() >= min_x && c.position(p).x() <= max_x)
      out.push_back(c.position(p));
  std::sort(out.begin(), out.end(), [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return out;
}

}  // namespace

TEST_CASE("scale groups: two shells 1000x apart make two groups, finest first; one shell one group") {
  const PatchComplex two = PatchComplex::from_soup(two_scales());
  const ScaleGroups g = scale_groups(two, 4.0);
  REQUIRE(g.count() == 2);
  CHECK(g.mean_edge[0] < 1e-2 * g.mean_edge[1]);
  for (PointId p = 0; p < two.points_size(); ++p)
    CHECK(g.group_of_point[static_cast<std::size_t>(p)] == (two.position(p).x() > 2.0 ? 0 : 1));
  CHECK(scale_groups(PatchComplex::from_soup(hostile::sampled_box()), 4.0).count() == 1);
  // The single triangles of an unwelded soup never start a group.
  CHECK(scale_groups(PatchComplex::from_soup(hostile::unwelded(hostile::sampled_box(8))), 4.0).count() == 1);
}

TEST_CASE("scale groups: cutting out the groups and joining them back gives the same complex") {
  const PatchComplex two = PatchComplex::from_soup(two_scales());
  const ScaleGroups g = scale_groups(two, 4.0);
  std::vector<ScaleGroupPart> parts;
  for (std::int32_t k = 0; k < g.count(); ++k) {
    parts.push_back(extract_scale_group(two, g, k));
    parts.back().complex.validate();
  }
  const PatchComplex joined = join_scale_groups(two, parts);
  joined.validate();
  REQUIRE(joined.num_patches() == two.num_patches());
  for (PatchId i = 0; i < two.num_patches(); ++i) {
    CHECK(joined.patch(i).name == two.patch(i).name);
    CHECK(joined.patch(i).num_faces() == two.patch(i).num_faces());
  }
  CHECK(sorted_positions(joined, -10, 10) == sorted_positions(two, -10, 10));
}

TEST_CASE("scale groups: a small shell beside a big one is recovered as if it were alone") {
  PatchComplex two = PatchComplex::from_soup(two_scales());
  RecoverOptions o;
  o.rounds = 2;
  const RecoverReport r = recover_sharp_edges(two, o);
  CHECK(r.valid);
  CHECK(r.topology_unchanged);
  CHECK(std::any_of(r.warnings.begin(), r.warnings.end(),
                    [](const std::string& w) { return w.find("recovered as 2 groups") != std::string::npos; }));
  PatchComplex small = PatchComplex::from_soup(hostile::sampled_box(8, 1e-3, Vec3(3, 0, 0)));
  PatchComplex big = PatchComplex::from_soup(hostile::sampled_box(12));
  const RecoverReport rs = recover_sharp_edges(small, o);
  const RecoverReport rb = recover_sharp_edges(big, o);
  CHECK(rs.output_sharp_edges > 0);
  // Bit for bit the same points as the shells recovered one at a time.
  CHECK(sorted_positions(two, 2.0, 4.0) == sorted_positions(small, 2.0, 4.0));
  CHECK(sorted_positions(two, -2.0, 2.0) == sorted_positions(big, -2.0, 2.0));
  CHECK(r.output_faces == rs.output_faces + rb.output_faces);
  CHECK(r.sharp_points == rs.sharp_points + rb.sharp_points);
  // One summary per group, finest first, each that group's own figures.
  REQUIRE(r.scale_groups.size() == 2);
  CHECK(r.scale_groups[0].mean_edge == rs.mean_edge);
  CHECK(r.scale_groups[1].mean_edge == rb.mean_edge);
  CHECK(r.scale_groups[0].output_faces == rs.output_faces);
  CHECK(r.scale_groups[1].output_sharp_edges == rb.output_sharp_edges);
  CHECK(r.scale_groups[0].slivers_collapsed == rs.slivers.collapsed + rs.final_slivers.collapsed);
  CHECK(rs.scale_groups.empty());
  // Without the groups, the big shell's parameters flatten the small one.
  PatchComplex global = PatchComplex::from_soup(two_scales());
  o.scale_group_ratio = 0.0;
  const RecoverReport rg = recover_sharp_edges(global, o);
  CHECK(std::any_of(rg.warnings.begin(), rg.warnings.end(),
                    [](const std::string& w) { return w.find("recover them separately") != std::string::npos; }));
}
