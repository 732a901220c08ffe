// material_boundary() and material_distance_fields(): the per-material signed-distance
// sampling behind `whet sample MESH` for labelled multi-material meshes.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/material_fields.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/shape_generators.h"

using namespace whet;

namespace {

// Two unit cubes side by side along x: steel on [0,1], aluminium on [1,2].
MeshSoup two_cubes() {
  BoxAssembly a;
  a.materials = {{"steel", {{Vec3(0, 0, 0), Vec3(1, 1, 1)}}}, {"aluminium", {{Vec3(1, 0, 0), Vec3(2, 1, 1)}}}};
  return box_assembly_mesh(a);
}

}  // namespace

TEST_CASE("material_boundary: each material's closed, outward surface, the shared face in both") {
  const MeshSoup soup = two_cubes();
  for (const char* m : {"steel", "aluminium"}) {
    const MeshSoup part = material_boundary(soup, m);
    CHECK(signed_volume(part) == doctest::Approx(1.0).epsilon(1e-12));
    double area = 0.0;
    for (const Tri& t : part.triangles)
      area += 0.5 * (part.positions[t[1]] - part.positions[t[0]]).cross(part.positions[t[2]] - part.positions[t[0]]).norm();
    CHECK(area == doctest::Approx(6.0).epsilon(1e-12));
  }
  CHECK_THROWS_AS(material_boundary(soup, "copper"), InvalidInput);
}

TEST_CASE("material_distance_fields: labels, signs and the outside field on a two-material block") {
  const MeshSoup soup = two_cubes();
  const GridSpec spec = grid_for_bounds(Vec3(0, 0, 0), Vec3(2, 1, 1), 8, 2);  // spacing 0.25
  const MaterialFields f = material_distance_fields(soup, {"steel", "aluminium"}, spec);
  REQUIRE(f.fields.size() == 3);
  REQUIRE(f.labels.material_names == std::vector<std::string>{"outside", "steel", "aluminium"});
  std::size_t counts[3] = {0, 0, 0};
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) {
        const Vec3 p = spec.node(i, j, k);
        const bool inside = p.minCoeff() > 1e-9 && p.x() < 2 - 1e-9 && p.y() < 1 - 1e-9 && p.z() < 1 - 1e-9;
        if (!inside && (p.x() < -1e-9 || p.x() > 2 + 1e-9 || p.y() < -1e-9 || p.y() > 1 + 1e-9 ||
                        p.z() < -1e-9 || p.z() > 1 + 1e-9)) {
          CHECK(f.labels.at(i, j, k) == 0);
          CHECK(f.fields[0].at(i, j, k) < 0.0);
        }
        if (inside && std::abs(p.x() - 1.0) > 1e-9) {
          const int want = p.x() < 1.0 ? 1 : 2;
          CHECK(f.labels.at(i, j, k) == want);
          CHECK(f.fields[std::size_t(want)].at(i, j, k) < 0.0);
          CHECK(f.fields[std::size_t(3 - want)].at(i, j, k) > 0.0);
          CHECK(f.fields[0].at(i, j, k) > 0.0);
        }
        ++counts[f.labels.at(i, j, k)];
      }
  CHECK(counts[1] > 0);
  CHECK(counts[2] > 0);
  // The extractor takes the fields as they are: a closed two-material surface with the interface.
  const MeshSoup out = extract_multi_material(f.labels, f.fields);
  CHECK(out.patches.size() == 3);
}

TEST_CASE("material_distance_fields: the earlier material wins where two overlap") {
  BoxAssembly a;  // a unit cube and a second cube overlapping half of it, written as two soups
  a.materials = {{"steel", {{Vec3(0, 0, 0), Vec3(1, 1, 1)}}}};
  MeshSoup soup = box_assembly_mesh(a);
  BoxAssembly b;
  b.materials = {{"aluminium", {{Vec3(0.5, 0, 0), Vec3(1.5, 1, 1)}}}};
  const MeshSoup other = box_assembly_mesh(b);
  const auto base = std::int32_t(soup.positions.size());
  soup.positions.insert(soup.positions.end(), other.positions.begin(), other.positions.end());
  const auto patch0 = std::int32_t(soup.patches.size());
  soup.patches.insert(soup.patches.end(), other.patches.begin(), other.patches.end());
  for (std::size_t t = 0; t < other.triangles.size(); ++t) {
    const Tri& tri = other.triangles[t];
    soup.triangles.push_back(Tri{tri[0] + base, tri[1] + base, tri[2] + base});
    soup.triangle_patch.push_back(patch0 + other.triangle_patch[t]);
  }
  const GridSpec spec = grid_for_bounds(Vec3(0, 0, 0), Vec3(1.5, 1, 1), 12, 1);
  for (const auto& order : {std::vector<std::string>{"steel", "aluminium"}, std::vector<std::string>{"aluminium", "steel"}}) {
    const MaterialFields f = material_distance_fields(soup, order, spec);
    std::size_t in_overlap = 0;
    for (std::size_t n = 0; n < spec.num_nodes(); ++n) {
      const int i = int(n % std::size_t(spec.dims[0]));
      const int j = int((n / std::size_t(spec.dims[0])) % std::size_t(spec.dims[1]));
      const int k = int(n / (std::size_t(spec.dims[0]) * std::size_t(spec.dims[1])));
      const Vec3 p = spec.node(i, j, k);
      if (!(p.x() > 0.55 && p.x() < 0.95 && p.y() > 0.05 && p.y() < 0.95 && p.z() > 0.05 && p.z() < 0.95)) continue;
      ++in_overlap;
      CHECK(f.labels.labels[n] == 1);      // the first in priority order
      CHECK(f.fields[1].values[n] < 0.0);
      CHECK(f.fields[2].values[n] > 0.0);  // pushed out of the earlier material
    }
    CHECK(in_overlap > 0);
  }
}

TEST_CASE("material_priority: interfaces keep their orientation (front material first)") {
  MeshSoup soup;
  soup.patches = {PatchInfo{"outside|steel", "outside", "steel"}, PatchInfo{"outside|aluminium", "outside", "aluminium"},
                  PatchInfo{"aluminium|steel", "aluminium", "steel"}, PatchInfo{"outside|copper", "outside", "copper"},
                  PatchInfo{"steel|copper", "steel", "copper"}};
  // first use: steel, aluminium, copper; the interfaces want aluminium before steel before copper
  CHECK(material_priority(soup) == std::vector<std::string>{"aluminium", "steel", "copper"});
  soup.patches[2] = PatchInfo{"steel|aluminium", "steel", "aluminium"};
  CHECK(material_priority(soup) == std::vector<std::string>{"steel", "aluminium", "copper"});
  CHECK(material_priority(MeshSoup{}).empty());
}
