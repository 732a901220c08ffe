// Multi-material extraction: closed regions, one patch per pair, junction curves.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"

using namespace whet;

namespace {

// Block of two materials (a: x < 0, b: x > 0) with a cylinder "pin" along x through the
// interface, of radius r, protruding from both ends.
ImplicitScene pin_block(double r) {
  ImplicitScene s;
  s.materials.push_back({"pin", make_cylinder(Vec3(0.05, 0.02, -0.03), Vec3::UnitX(), r, 2.6)});
  s.materials.push_back({"left", make_box(Vec3(-1.0, -0.7, -0.6), Vec3(0.0, 0.7, 0.6))});
  s.materials.push_back({"right", make_box(Vec3(0.0, -0.7, -0.6), Vec3(1.0, 0.7, 0.6))});
  return s;
}

// For every point: the set of patches whose triangles use it.
std::vector<std::set<std::int32_t>> patches_at_points(const MeshSoup& m) {
  std::vector<std::set<std::int32_t>> at(m.positions.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (auto v : m.triangles[t]) at[std::size_t(v)].insert(m.triangle_patch[t]);
  return at;
}

std::int32_t patch_named(const MeshSoup& m, const std::string& name) {
  for (std::size_t i = 0; i < m.patches.size(); ++i)
    if (m.patches[i].name == name) return static_cast<std::int32_t>(i);
  return kInvalid;
}

void check_extraction(const MeshSoup& m) {
  const MaterialClosure closure = material_closure(m);
  for (std::size_t i = 0; i < closure.materials.size(); ++i) {
    INFO("material " << closure.materials[i]);
    CHECK(closure.bad_edges[i] == 0);
  }
  // One patch per pair, and each builds as exactly one two-manifold patch.
  std::set<std::string> names;
  for (const auto& p : m.patches) CHECK(names.insert(p.name).second);
  BuildReport br;
  const PatchComplex pc = PatchComplex::from_soup(m, &br);
  CHECK_NOTHROW(pc.validate());
  CHECK(pc.num_patches() == static_cast<std::int32_t>(m.patches.size()));
  CHECK(br.dropped_degenerate == 0);
  CHECK(br.orientation_cuts == 0);
  CHECK(br.nonmanifold_vertices == 0);
}

}  // namespace

TEST_CASE("multi_material: two labels on a box give one closed outward patch") {
  ImplicitScene s;
  s.materials.push_back({"steel", transformed(make_box(Vec3(-0.5, -0.4, -0.3), Vec3(0.5, 0.4, 0.3)),
                                              Transform::rotation_deg(Vec3(1, 2, 3), 27.0))});
  const Bounds b = scene_bounds(s);
  const GridSpec spec = grid_for_bounds(b.min, b.max, 24);
  const LabelGrid labels = sample_scene_labels(s, spec);
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return s.label_at(p); };
  MultiMaterialReport rep;
  const MeshSoup m = extract_multi_material(labels, opt, &rep);
  REQUIRE(m.patches.size() == 1);
  CHECK(m.patches[0].name == "outside|steel");
  CHECK(m.patches[0].front_material == "outside");
  CHECK(m.patches[0].back_material == "steel");
  CHECK(rep.nonsimple_cells == 0);
  check_extraction(m);
  const MaterialClosure c = material_closure(m);
  for (std::size_t i = 0; i < c.materials.size(); ++i)
    if (c.materials[i] == "steel") CHECK(c.signed_volumes[i] == doctest::Approx(0.48).epsilon(0.03));
  // Every vertex on the surface to within a small fraction of a cell (bisection).
  for (const auto& p : m.positions) CHECK(std::abs(evaluate(s.materials[0].solid, p)) < 0.5 * spec.spacing);
  PatchComplex pc = PatchComplex::from_soup(m);
  const PatchTopology topo = patch_topology(pc, 0);
  CHECK(topo.closed());
  CHECK(topo.euler_characteristic == 2);
}

TEST_CASE("multi_material: three materials meet on the pin circle and close") {
  const double r = 0.31;
  const ImplicitScene s = pin_block(r);
  const Bounds b = scene_bounds(s);
  const GridSpec spec = grid_for_bounds(b.min, b.max, 40);
  const LabelGrid labels = sample_scene_labels(s, spec);
  for (int variant = 0; variant < 3; ++variant) {
    CAPTURE(variant);
    MultiMaterialOptions opt;
    MultiMaterialReport rep;
    MeshSoup m;
    if (variant == 0) {
      m = extract_multi_material(labels, opt, &rep);  // midpoints
    } else if (variant == 1) {
      m = extract_multi_material(labels, sample_scene_fields(s, spec), opt, &rep);
    } else {
      opt.label_function = [&](const Vec3& p) { return s.label_at(p); };
      m = extract_multi_material(labels, opt, &rep);
    }
    CHECK(rep.nonsimple_cells == 0);
    CHECK(rep.junction_faces > 0);
    check_extraction(m);
    // Patches: every pair that touches, and no other.
    std::set<std::string> expected{"outside|pin", "outside|left", "outside|right", "pin|left", "pin|right",
                                   "left|right"};
    std::set<std::string> got;
    for (const auto& p : m.patches) got.insert(p.name);
    CHECK(got == expected);
    // The pin|left / pin|right / left|right triple curve: the circle x = 0, radius r
    // around the pin's axis. Its points must lie within one cell of it, and cover it.
    const auto at = patches_at_points(m);
    const std::int32_t pl = patch_named(m, "pin|left"), pr = patch_named(m, "pin|right"),
                       lr = patch_named(m, "left|right");
    std::set<int> sectors;
    std::size_t triple = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      if (!(at[v].count(pl) && at[v].count(pr) && at[v].count(lr))) continue;
      ++triple;
      const Vec3 q = m.positions[v] - Vec3(0.0, 0.02, -0.03);
      const double rho = std::hypot(q.y(), q.z());
      const double dist = std::hypot(q.x(), rho - r);
      CHECK(dist < spec.spacing);
      sectors.insert(static_cast<int>(std::floor((std::atan2(q.z(), q.y()) + M_PI) / (2 * M_PI) * 16)) % 16);
    }
    CHECK(triple > 20);
    CHECK(sectors.size() == 16);
    // Volumes of the regions close to the analytic ones (the pin takes priority).
    const MaterialClosure c = material_closure(m);
    const double pin_in_block = M_PI * r * r * 2.0;
    std::map<std::string, double> vol;
    for (std::size_t i = 0; i < c.materials.size(); ++i) vol[c.materials[i]] = c.signed_volumes[i];
    const double tol = variant == 0 ? 0.06 : 0.02;
    CHECK(vol["left"] == doctest::Approx(1.4 * 1.2 - pin_in_block / 2).epsilon(tol));
    CHECK(vol["right"] == doctest::Approx(1.4 * 1.2 - pin_in_block / 2).epsilon(tol));
    CHECK(vol["pin"] == doctest::Approx(M_PI * r * r * 2.6).epsilon(tol * 2));
  }
}

TEST_CASE("multi_material: random label grids always give closed regions") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    CAPTURE(trial);
    LabelGrid g;
    const int n = 3 + trial % 5;
    g.spec.dims = {n, n + 1, n - 1 + trial % 3};
    g.spec.spacing = 0.1;
    const int labels = 2 + trial % 4;
    for (int l = 0; l < labels; ++l) g.material_names.push_back(l == 0 ? "outside" : "m" + std::to_string(l));
    std::uniform_int_distribution<int> pick(0, labels - 1);
    g.labels.resize(g.spec.num_nodes());
    for (auto& l : g.labels) l = pick(rng);
    MultiMaterialReport rep;
    const MeshSoup m = extract_multi_material(g, {}, &rep);
    const MaterialClosure c = material_closure(m);
    for (std::size_t i = 0; i < c.materials.size(); ++i) {
      INFO("material " << c.materials[i]);
      CHECK(c.bad_edges[i] == 0);
    }
    // Builds into a valid complex (non-manifold labels may be split, never broken).
    const PatchComplex pc = PatchComplex::from_soup(m);
    CHECK_NOTHROW(pc.validate());
    if (rep.nonsimple_cells == 0) CHECK(pc.num_patches() == static_cast<std::int32_t>(m.patches.size()));
  }
}

TEST_CASE("multi_material: a material touching the grid border is closed beyond it") {
  LabelGrid g;
  g.spec.dims = {5, 5, 5};
  g.spec.spacing = 1.0;
  g.material_names = {"outside", "a", "b"};
  g.labels.assign(g.spec.num_nodes(), 1);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 3; i < 5; ++i) g.labels[g.spec.index(i, j, k)] = 2;
  const MeshSoup m = extract_multi_material(g);
  check_extraction(m);
  for (const auto& p : m.positions) CHECK((p.array() > -0.01).all());
  for (const auto& p : m.positions) CHECK((p.array() < 4.01).all());
  MultiMaterialOptions open;
  open.close_at_border = false;
  const MeshSoup o = extract_multi_material(g, open);
  CHECK(o.patches.size() == 1);  // only a|b inside the grid
}

TEST_CASE("multi_material: bad input is rejected with a clear message") {
  LabelGrid g;
  g.spec.dims = {3, 3, 3};
  g.material_names = {"outside", "a"};
  g.labels.assign(27, 0);
  g.labels[13] = 5;
  CHECK_THROWS_WITH_AS(extract_multi_material(g), doctest::Contains("(1, 1, 1) has label 5"), InvalidInput);
  g.labels[13] = 1;
  g.labels.pop_back();
  CHECK_THROWS_AS(extract_multi_material(g), InvalidInput);
  g.labels.push_back(0);
  CHECK_THROWS_WITH_AS(extract_multi_material(g, std::vector<ScalarGrid>(1)), doctest::Contains("1 fields for 2"),
                       InvalidInput);
  MultiMaterialOptions bad;
  bad.min_edge_fraction = 0.7;
  CHECK_THROWS_AS(extract_multi_material(g, bad), InvalidInput);
}
