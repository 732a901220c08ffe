// Surface nets (kernel/surface_nets.h): closed, oriented two-manifold output with the
// expected Euler characteristic, every vertex inside a crossed cell and within half a cell
// of the analytic surface, the enclosed volume of the analytic solid; the multi-label
// version closes every material, names its patches like multi-material marching cubes
// and keeps the curve where three materials meet.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/surface_nets.h"
#include "tests/sampled_fields.h"
#include "tests/soup_surface_check.h"

using namespace whet;

namespace {

using test::Field;
using test::sample_field;
using test::sd_box;
using test::sd_sphere;
using test::sd_torus;

// The cell (lower node) that contains p, and whether its eight corners change sign.
bool in_crossed_cell(const ScalarGrid& g, const Vec3& p) {
  const Vec3 q = (p - g.spec.origin) / g.spec.spacing;
  const int i = int(std::floor(q.x())), j = int(std::floor(q.y())), k = int(std::floor(q.z()));
  if (!g.spec.contains(i, j, k) || !g.spec.contains(i + 1, j + 1, k + 1)) return false;
  int inside = 0;
  for (int c = 0; c < 8; ++c) inside += g.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)) < 0.0 ? 1 : 0;
  return inside > 0 && inside < 8;
}

struct Shape {
  const char* name;
  Field f;
  Vec3 lo, hi;
  int euler;
  double volume;
};

ImplicitScene pin_block(double r) {
  ImplicitScene s;
  s.materials.push_back({"pin", make_cylinder(Vec3(0.05, 0.02, -0.03), Vec3::UnitX(), r, 2.6)});
  s.materials.push_back({"left", make_box(Vec3(-1.0, -0.7, -0.6), Vec3(0.0, 0.7, 0.6))});
  s.materials.push_back({"right", make_box(Vec3(0.0, -0.7, -0.6), Vec3(1.0, 0.7, 0.6))});
  return s;
}

}  // namespace

TEST_CASE("sampling: surface nets of a sphere, a box and a torus are closed outward two-manifolds") {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.6, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 c(0.1, -0.2, 0.3);
  const Vec3 half(0.8, 0.6, 0.5);
  const std::vector<Shape> shapes{
      {"sphere", [&](const Vec3& p) { return sd_sphere(p, c, 1.0); }, c - Vec3::Constant(1.0),
       c + Vec3::Constant(1.0), 2, 4.0 / 3.0 * std::numbers::pi},
      {"box", [&](const Vec3& p) { return sd_box(p, c, R, half); }, c - Vec3::Constant(1.2), c + Vec3::Constant(1.2),
       2, 8.0 * half.prod()},
      {"torus", [&](const Vec3& p) { return sd_torus(p, c, R, 0.9, 0.35); }, c - Vec3::Constant(1.3),
       c + Vec3::Constant(1.3), 0, 2.0 * std::numbers::pi * std::numbers::pi * 0.9 * 0.35 * 0.35}};
  for (const Shape& s : shapes) {
    for (int res : {24, 41}) {
      const std::string name = s.name;
      CAPTURE(name);
      CAPTURE(res);
      const GridSpec spec = grid_for_bounds(s.lo, s.hi, res);
      const ScalarGrid g = sample_field(spec, s.f);
      SurfaceNetsReport rep;
      const MeshSoup m = surface_nets(g, 0.0, {}, &rep);
      const test::SurfaceCheck chk = test::check_surface(m);
      CHECK_MESSAGE(chk.closed_manifold, chk.problem);
      CHECK(chk.euler == s.euler);
      CHECK(chk.components == 1);
      CHECK(rep.doubled_links == 0);
      CHECK(rep.triangles == m.triangles.size());
      CHECK(rep.triangles == 2 * rep.crossed_edges);  // one quad per crossed edge
      CHECK(rep.vertices == m.positions.size());
      REQUIRE(m.patches.size() == 1);
      CHECK(m.patches[0].front_material == "outside");
      CHECK(m.triangle_patch.size() == m.triangles.size());
      const double vol = signed_volume(m);
      CHECK(vol > 0.0);  // outward orientation
      // Mean displacement under a tenth of a cell (the nets cut edges and corners by about
      // half a cell, which is most of the loss on the box).
      double area = 0.0;
      for (const Tri& t : m.triangles)
        area += 0.5 * (m.positions[std::size_t(t[1])] - m.positions[std::size_t(t[0])])
                          .cross(m.positions[std::size_t(t[2])] - m.positions[std::size_t(t[0])])
                          .norm();
      CHECK(std::abs(vol - s.volume) < 0.1 * spec.spacing * area);
      std::size_t outside_cell = 0;
      double worst = 0.0;
      for (const Vec3& p : m.positions) {
        if (!in_crossed_cell(g, p)) ++outside_cell;
        worst = std::max(worst, std::abs(s.f(p)));
      }
      CHECK(outside_cell == 0);
      CHECK(worst < 0.5 * spec.spacing);
      // The lead's complex accepts it as one closed patch of the right genus.
      PatchComplex pc = PatchComplex::from_soup(m);
      CHECK_NOTHROW(pc.validate());
      REQUIRE(pc.num_patches() == 1);
      const PatchTopology topo = patch_topology(pc, 0);
      CHECK(topo.closed());
      CHECK(topo.boundary_loops == 0);
      CHECK(topo.euler_characteristic == s.euler);
    }
  }
}

TEST_CASE("sampling: surface nets puts two sheets in one cell on two vertices") {
  // Two boxes one node layer apart: two closed components.
  GridSpec spec;
  spec.dims = {8, 8, 6};
  spec.spacing = 1.0;
  ScalarGrid g;
  g.spec = spec;
  g.values.resize(spec.num_nodes());
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        // inside: two boxes separated along x by one layer of outside nodes (i == 3)
        const bool in = (i >= 1 && i <= 2 && j >= 1 && j <= 6 && k >= 1 && k <= 4) ||
                        (i >= 4 && i <= 5 && j >= 1 && j <= 6 && k >= 1 && k <= 4);
        g.at(i, j, k) = in ? -0.5 : 0.5;
      }
  SurfaceNetsReport rep;
  const MeshSoup m = surface_nets(g, 0.0, {}, &rep);
  const test::SurfaceCheck chk = test::check_surface(m);
  CHECK_MESSAGE(chk.closed_manifold, chk.problem);
  CHECK(chk.components == 2);
  CHECK(chk.euler == 4);
  // A diagonal pair of inside nodes on a face, separated by the decider: two sheets
  // through the same two cells; a naive net (one vertex per cell) would glue them.
  GridSpec s2;
  s2.dims = {4, 4, 4};
  s2.spacing = 1.0;
  ScalarGrid d;
  d.spec = s2;
  d.values.assign(s2.num_nodes(), 1.0);
  d.at(1, 1, 1) = -0.2;
  d.at(2, 2, 1) = -0.2;  // same face z = 1 of cell (1,1,0) and (1,1,1), on its diagonal
  SurfaceNetsReport r2;
  const MeshSoup m2 = surface_nets(d, 0.0, {}, &r2);
  const test::SurfaceCheck c2 = test::check_surface(m2);
  CHECK_MESSAGE(c2.closed_manifold, c2.problem);
  CHECK(c2.components == 2);
  CHECK(r2.split_cells > 0);
  CHECK(r2.ambiguous_faces > 0);
  // Connected by the decider (inside product larger): a tube thinner than a cell, whose
  // two cells are joined twice through the shared face (a doubled link): each face
  // segment gets a vertex of its own, and the tube stays a closed two-manifold.
  d.at(1, 1, 1) = -0.9;
  d.at(2, 2, 1) = -0.9;
  d.at(2, 1, 1) = 0.1;
  d.at(1, 2, 1) = 0.1;
  const MeshSoup m3 = surface_nets(d, 0.0, {}, &r2);
  const test::SurfaceCheck c3 = test::check_surface(m3);
  CHECK(r2.doubled_links == 1);
  CHECK_MESSAGE(c3.closed_manifold, c3.problem);
  CHECK(c3.components == 1);
  CHECK(c3.euler == 2);
  CHECK(m3.positions.size() == r2.vertices);
}

TEST_CASE("sampling: surface nets on random fields are closed two-manifolds, doubled links included") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t with_doubled = 0, without = 0;
  for (int trial = 0; trial < 60; ++trial) {
    CAPTURE(trial);
    GridSpec spec;
    spec.dims = {4 + trial % 4, 5, 3 + trial % 3};
    if (trial >= 40) spec.dims = {12, 11, 10};  // many tubes and sheets meeting
    spec.spacing = 0.5;
    ScalarGrid g;
    g.spec = spec;
    g.values.resize(spec.num_nodes());
    for (auto& v : g.values) v = trial % 5 == 0 ? std::round(u(rng)) : u(rng);  // exact iso values too
    SurfaceNetsReport rep;
    const MeshSoup m = surface_nets(g, 0.0, {}, &rep);
    const test::SurfaceCheck chk = test::check_surface(m);
    CHECK(chk.balanced);
    CHECK_MESSAGE(chk.closed_manifold, chk.problem);
    ++(rep.doubled_links == 0 ? without : with_doubled);
    const PatchComplex pc = PatchComplex::from_soup(m);
    CHECK_NOTHROW(pc.validate());
  }
  CHECK(with_doubled > 0);  // random fields have tubes thinner than a cell
  MESSAGE("random fields with doubled links: " << with_doubled << ", without: " << without);
}

TEST_CASE("sampling: surface nets with an exact inside function puts crossings on the surface") {
  const Vec3 c(0.05, 0.0, -0.1);
  const GridSpec spec = grid_for_bounds(c - Vec3::Constant(1.0), c + Vec3::Constant(1.0), 20);
  // A deliberately poor field (a scaled cube of the distance): linear interpolation is off,
  // bisection on the exact test is not.
  const ScalarGrid g = sample_field(spec, [&](const Vec3& p) { return std::pow(sd_sphere(p, c, 0.9), 3.0); });
  SurfaceNetsOptions opt;
  opt.inside_function = [&](const Vec3& p) { return sd_sphere(p, c, 0.9) < 0.0; };
  opt.patch = PatchInfo{"outside|ball", "outside", "ball"};
  const MeshSoup m = surface_nets(g, 0.0, opt);
  CHECK(test::check_surface(m).closed_manifold);
  CHECK(m.patches[0].name == "outside|ball");
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.9 * 0.9 * 0.9;
  CHECK(std::abs(signed_volume(m) - exact) < 0.03 * exact);
}

TEST_CASE("sampling: surface nets multi-label keeps the three-material junction and the marching-cubes patch names") {
  const double r = 0.31;
  const ImplicitScene s = pin_block(r);
  const Bounds b = scene_bounds(s);
  const GridSpec spec = grid_for_bounds(b.min, b.max, 40);
  const LabelGrid labels = sample_scene_labels(s, spec);
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return s.label_at(p); };
  const MeshSoup mc = extract_multi_material(labels, opt);
  for (int variant = 0; variant < 3; ++variant) {
    CAPTURE(variant);
    SurfaceNetsReport rep;
    MeshSoup m;
    if (variant == 0) m = surface_nets_multi_label(labels, MultiMaterialOptions{}, &rep);  // midpoints
    else if (variant == 1) m = surface_nets_multi_label(labels, sample_scene_fields(s, spec), {}, &rep);
    else m = surface_nets_multi_label(labels, opt, &rep);
    CHECK(rep.junction_cells > 0);
    CHECK(rep.doubled_links == 0);
    // Every material closed and outward.
    const MaterialClosure c = material_closure(m);
    std::map<std::string, double> vol;
    for (std::size_t i = 0; i < c.materials.size(); ++i) {
      INFO("material " << c.materials[i]);
      CHECK(c.bad_edges[i] == 0);
      vol[c.materials[i]] = c.signed_volumes[i];
    }
    // The same patches, names, materials and order as multi-material marching cubes.
    REQUIRE(m.patches.size() == mc.patches.size());
    for (std::size_t p = 0; p < m.patches.size(); ++p) CHECK(m.patches[p] == mc.patches[p]);
    BuildReport br;
    const PatchComplex pc = PatchComplex::from_soup(m, &br);
    CHECK_NOTHROW(pc.validate());
    CHECK(pc.num_patches() == static_cast<std::int32_t>(m.patches.size()));
    CHECK(br.nonmanifold_vertices == 0);
    CHECK(br.dropped_degenerate == 0);
    // The pin|left / pin|right / left|right triple curve: the circle x = 0, radius r.
    std::vector<std::set<std::int32_t>> at(m.positions.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      for (auto v : m.triangles[t]) at[std::size_t(v)].insert(m.triangle_patch[t]);
    auto id = [&](const std::string& name) {
      for (std::size_t i = 0; i < m.patches.size(); ++i)
        if (m.patches[i].name == name) return static_cast<std::int32_t>(i);
      return kInvalid;
    };
    const std::int32_t pl = id("pin|left"), pr = id("pin|right"), lr = id("left|right");
    std::set<int> sectors;
    std::size_t triple = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      if (!(at[v].count(pl) && at[v].count(pr) && at[v].count(lr))) continue;
      ++triple;
      const Vec3 q = m.positions[v] - Vec3(0.0, 0.02, -0.03);
      const double rho = std::hypot(q.y(), q.z());
      CHECK(std::hypot(q.x(), rho - r) < spec.spacing);
      sectors.insert(static_cast<int>(std::floor((std::atan2(q.z(), q.y()) + M_PI) / (2 * M_PI) * 16)) % 16);
    }
    CHECK(triple > 20);
    CHECK(sectors.size() == 16);
    const double pin_in_block = M_PI * r * r * 2.0;
    const double tol = variant == 0 ? 0.06 : 0.02;
    CHECK(vol["left"] == doctest::Approx(1.4 * 1.2 - pin_in_block / 2).epsilon(tol));
    CHECK(vol["pin"] == doctest::Approx(M_PI * r * r * 2.6).epsilon(tol * 2));
  }
}

TEST_CASE("sampling: surface nets multi-label on random label grids closes every material") {
  std::mt19937 rng(11);
  int with_doubled = 0;
  for (int trial = 0; trial < 30; ++trial) {
    CAPTURE(trial);
    LabelGrid g;
    const int n = 3 + trial % 5;
    g.spec.dims = {n, n + 1, n - 1 + trial % 3};
    g.spec.spacing = 0.1;
    const int nl = 2 + trial % 4;
    for (int l = 0; l < nl; ++l) g.material_names.push_back(l == 0 ? "outside" : "m" + std::to_string(l));
    std::uniform_int_distribution<int> pick(0, nl - 1);
    g.labels.resize(g.spec.num_nodes());
    for (auto& l : g.labels) l = pick(rng);
    SurfaceNetsReport rep;
    const MeshSoup m = surface_nets_multi_label(g, {}, &rep);
    const MaterialClosure c = material_closure(m);
    with_doubled += rep.doubled_links > 0 ? 1 : 0;
    for (std::size_t i = 0; i < c.materials.size(); ++i) {
      INFO("material " << c.materials[i]);
      CHECK(c.bad_edges[i] == 0);
    }
    const PatchComplex pc = PatchComplex::from_soup(m);
    CHECK_NOTHROW(pc.validate());
  }
  CHECK(with_doubled > 0);
}

TEST_CASE("sampling: surface nets rejects bad input with a clear message") {
  ScalarGrid g;
  g.spec.dims = {3, 3, 3};
  g.values.assign(26, 0.0);
  CHECK_THROWS_AS(surface_nets(g, 0.0), InvalidInput);
  g.values.assign(27, 1.0);
  CHECK_THROWS_WITH_AS(surface_nets(g, std::nan("")), doctest::Contains("iso-value"), InvalidInput);
  SurfaceNetsOptions bad;
  bad.min_edge_fraction = 0.0;
  CHECK_THROWS_WITH_AS(surface_nets(g, 0.0, bad), doctest::Contains("min_edge_fraction"), InvalidInput);
  LabelGrid l;
  l.spec.dims = {3, 3, 3};
  l.material_names = {"outside", "a"};
  l.labels.assign(27, 0);
  l.labels[13] = 4;
  CHECK_THROWS_WITH_AS(surface_nets_multi_label(l), doctest::Contains("(1, 1, 1) has label 4"), InvalidInput);
  l.labels[13] = 1;
  CHECK_THROWS_WITH_AS(surface_nets_multi_label(l, std::vector<ScalarGrid>(3)), doctest::Contains("3 fields for 2"),
                       InvalidInput);
  // A valid one-node solid gives a closed octahedron-like cell net: 6 quads.
  const MeshSoup m = surface_nets_multi_label(l);
  CHECK(m.triangles.size() == 12);
  CHECK(material_closure(m).closed());
}
