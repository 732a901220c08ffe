// Marching cubes: watertight, consistently oriented, two-manifold output with the
// expected Euler characteristic on random analytic scenes and random resolutions,
// vertices within a cell of the analytic surface, random fields for the ambiguous cases.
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
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "tests/sampled_fields.h"
#include "tests/soup_surface_check.h"

using namespace whet;

namespace {

using test::Field;
using test::sd_box;
using test::sd_sphere;
using test::sd_torus;
using test::sample_field;

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  return q.toRotationMatrix();
}

}  // namespace

TEST_CASE("sampling: marching cubes of a sphere is a closed oriented sphere near the surface") {
  const Vec3 c(0.1, -0.2, 0.3);
  const double r = 1.0;
  const GridSpec spec = grid_for_bounds(c - Vec3::Constant(r), c + Vec3::Constant(r), 24);
  const ScalarGrid g = sample_field(spec, [&](const Vec3& p) { return sd_sphere(p, c, r); });
  MarchingCubesReport rep;
  const MeshSoup m = marching_cubes(g, 0.0, {}, &rep);
  const test::SurfaceCheck chk = test::check_surface(m);
  CHECK_MESSAGE(chk.closed_manifold, chk.problem);
  CHECK(chk.euler == 2);
  CHECK(chk.components == 1);
  CHECK(rep.triangles == m.triangles.size());
  CHECK(m.labelled());
  CHECK(m.patches.size() == 1);
  CHECK(m.patches[0].front_material == "outside");
  const double vol = signed_volume(m);
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(vol > 0.0);  // outward orientation
  CHECK(std::abs(vol - exact) < 0.03 * exact);
  for (const Vec3& p : m.positions) CHECK(std::abs(sd_sphere(p, c, r)) < 0.5 * spec.spacing);
  // The lead's complex accepts it as one closed patch.
  const PatchComplex pc = PatchComplex::from_soup(m);
  CHECK_NOTHROW(pc.validate());
}

TEST_CASE("sampling: marching cubes on random scenes of spheres, boxes and tori") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int scene = 0; scene < 12; ++scene) {
    // Shapes on a 2 x 2 x 1 lattice of slots, so they never touch; each slot has a
    // sphere (chi 2), a rotated box (chi 2), a rotated torus (chi 0) or nothing.
    std::vector<Field> shapes;
    std::string kinds;
    int expected_chi = 0, expected_components = 0;
    const int res = 28 + int(u01(rng) * 30);  // cells along the longest side
    const double slot = 2.5;
    const double h = 2.0 * slot / res;
    for (int sx = 0; sx < 2; ++sx)
      for (int sy = 0; sy < 2; ++sy) {
        const Vec3 c(slot * (sx + 0.5) + 0.2 * (u01(rng) - 0.5), slot * (sy + 0.5) + 0.2 * (u01(rng) - 0.5),
                     slot * 0.5);
        const int kind = int(u01(rng) * 4.0);
        kinds += std::to_string(kind);
        const Eigen::Matrix3d R = random_rotation(rng);
        if (kind == 0) {
          const double r = 0.5 + 0.5 * u01(rng);
          shapes.push_back([=](const Vec3& p) { return sd_sphere(p, c, r); });
          expected_chi += 2;
        } else if (kind == 1) {
          const Vec3 half(0.3 + 0.3 * u01(rng), 0.3 + 0.3 * u01(rng), 0.3 + 0.3 * u01(rng));
          shapes.push_back([=](const Vec3& p) { return sd_box(p, c, R, half); });
          expected_chi += 2;
        } else if (kind == 2) {
          // Bounding radius 2 small + 0.4 <= 1.12 < half the closest slot distance 2.3.
          const double small = std::max(0.2, 2.0 * h), big = small + 0.3 + 0.1 * u01(rng);
          shapes.push_back([=](const Vec3& p) { return sd_torus(p, c, R, big, small); });
          expected_chi += 0;
        } else {
          continue;
        }
        ++expected_components;
      }
    if (shapes.empty()) continue;
    auto scene_field = [&](const Vec3& p) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& s : shapes) d = std::min(d, s(p));
      return d;
    };
    const GridSpec spec = grid_for_bounds(Vec3::Zero(), Vec3(2 * slot, 2 * slot, slot), res);
    const ScalarGrid g = sample_field(spec, scene_field);
    const MeshSoup m = marching_cubes(g, 0.0);
    const test::SurfaceCheck chk = test::check_surface(m);
    INFO("scene " << scene << " res " << res << " h " << h << " kinds " << kinds);
    CHECK_MESSAGE(chk.closed_manifold, chk.problem);
    CHECK(chk.euler == expected_chi);
    CHECK(chk.components == expected_components);
    CHECK(signed_volume(m) > 0.0);
    double worst = 0.0;
    for (const Vec3& p : m.positions) worst = std::max(worst, std::abs(scene_field(p)));
    CHECK(worst < spec.spacing);
    const PatchComplex pc = PatchComplex::from_soup(m);
    CHECK_NOTHROW(pc.validate());
  }
}

TEST_CASE("sampling: marching cubes of random noise fields stays closed and two-manifold") {
  // Random values make ambiguous faces and cubes common: the asymptotic decider and the
  // loop triangulation must keep every edge shared by exactly two triangles.
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t ambiguous = 0;
  for (int trial = 0; trial < 20; ++trial) {
    GridSpec spec;
    spec.spacing = 0.5;
    spec.dims = {3 + int(rng() % 8), 3 + int(rng() % 8), 3 + int(rng() % 8)};
    ScalarGrid g;
    g.spec = spec;
    g.values.resize(spec.num_nodes());
    for (double& v : g.values) v = u(rng);
    // Some values exactly on the iso-value (counted outside, kept off the vertices).
    for (std::size_t n = 0; n < g.values.size(); n += 7) g.values[n] = 0.0;
    MarchingCubesReport rep;
    const MeshSoup m = marching_cubes(g, 0.0, {}, &rep);
    ambiguous += rep.ambiguous_faces;
    const test::SurfaceCheck chk = test::check_surface(m);
    INFO("trial " << trial);
    CHECK_MESSAGE(chk.closed_manifold, chk.problem);
    CHECK(chk.euler % 2 == 0);
    // No two vertices coincide (values equal to iso are nudged off the nodes).
    std::vector<Vec3> sorted = m.positions;
    std::sort(sorted.begin(), sorted.end(), [](const Vec3& a, const Vec3& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    // Inside volume is positive when the surface is oriented outwards.
    if (!m.triangles.empty()) CHECK(signed_volume(m) > 0.0);
  }
  CHECK(ambiguous > 100);
}

TEST_CASE("sampling: marching cubes closes fields that are inside at the grid border") {
  GridSpec spec;
  spec.spacing = 0.1;
  spec.dims = {12, 9, 7};
  ScalarGrid g;
  g.spec = spec;
  g.values.assign(spec.num_nodes(), -1.0);  // everything inside
  const MeshSoup closed = marching_cubes(g, 0.0);
  const test::SurfaceCheck chk = test::check_surface(closed);
  CHECK_MESSAGE(chk.closed_manifold, chk.problem);
  CHECK(chk.euler == 2);
  const Vec3 size = spec.max_corner() - spec.origin;
  CHECK(signed_volume(closed) == doctest::Approx(size.prod()).epsilon(0.01));
  MarchingCubesOptions open;
  open.close_at_border = false;
  CHECK(marching_cubes(g, 0.0, open).triangles.empty());
}

TEST_CASE("sampling: marching cubes follows the iso-value and the unwelded option") {
  const GridSpec spec = grid_for_bounds(Vec3::Constant(-1), Vec3::Constant(1), 16);
  const ScalarGrid g = sample_field(spec, [](const Vec3& p) { return p.norm(); });
  const MeshSoup m = marching_cubes(g, 0.7);
  for (const Vec3& p : m.positions) CHECK(std::abs(p.norm() - 0.7) < spec.spacing);
  MarchingCubesOptions raw;
  raw.weld = false;
  const MeshSoup r = marching_cubes(g, 0.7, raw);
  CHECK(r.triangles.size() == m.triangles.size());
  CHECK(r.positions.size() == 3 * r.triangles.size());
  CHECK(signed_volume(r) == doctest::Approx(signed_volume(m)));
}

TEST_CASE("sampling: marching cubes rejects bad fields") {
  ScalarGrid g;
  g.spec.dims = {3, 3, 3};
  g.values.assign(26, 0.0);
  CHECK_THROWS_AS(marching_cubes(g, 0.0), InvalidInput);
  g.values.assign(27, 0.0);
  g.values[13] = std::nan("");
  CHECK_THROWS_AS(marching_cubes(g, 0.0), InvalidInput);
  g.values[13] = 0.0;
  CHECK_THROWS_AS(marching_cubes(g, std::nan("")), InvalidInput);
  g.spec.dims = {1, 3, 9};
  CHECK_THROWS_AS(marching_cubes(g, 0.0), InvalidInput);
}
