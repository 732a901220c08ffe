// The sharp-region profile (recover/sharp_region_profile.h): regions are the connected
// components of the marked points, and a region's turn concentration tells a crease cut
// by a narrow chamfer (the turn in one or two steps) from a blend spread over several
// rings.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kernel/errors.h"
#include "kernel/mesh_soup.h"
#include "kernel/patch_complex.h"
#include "recover/sharp_region_profile.h"
#include "test_shapes.h"

namespace {
using namespace whet;

/// A strip extruded along y (ny unit steps) over a polyline profile in the xz plane
/// that turns by `turn_deg` in total, in `steps` equal turns at consecutive profile
/// points, with `flat` unit segments on each side (unit segments between the turning
/// points too). Returns the soup; `turning` gets the profile indices of the turning points.
MeshSoup bent_strip(double turn_deg, int steps, int flat, int ny, std::vector<int>& turning) {
  std::vector<Vec3> profile;
  double angle = 0.0;
  Vec3 p(0.0, 0.0, 0.0);
  profile.push_back(p);
  turning.clear();
  const int segments = 2 * flat + steps - 1;
  for (int s = 0; s < segments; ++s) {
    if (s >= flat && s < flat + steps) {
      turning.push_back(static_cast<int>(profile.size()) - 1);
      angle += turn_deg / steps * std::numbers::pi / 180.0;
    }
    p += Vec3(std::cos(angle), 0.0, -std::sin(angle));
    profile.push_back(p);
  }
  MeshSoup s;
  const int nx = static_cast<int>(profile.size());
  for (int j = 0; j <= ny; ++j)
    for (const Vec3& q : profile) s.positions.emplace_back(q.x(), static_cast<double>(j), q.z());
  auto id = [&](int i, int j) { return static_cast<std::int32_t>(j * nx + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) test::add_quad(s, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return s;
}

/// Marks the points of the turning profile columns (and `extra` columns on each side),
/// rows 1 .. ny - 1 (inner points).
std::vector<char> mark_band(const PatchComplex& c, const std::vector<int>& turning, int extra, int nx, int ny) {
  std::vector<char> mark(static_cast<std::size_t>(c.points_size()), 0);
  for (int j = 1; j < ny; ++j)
    for (int i = turning.front() - extra; i <= turning.back() + extra; ++i)
      mark[static_cast<std::size_t>(j * nx + i)] = 1;
  return mark;
}

}  // namespace

TEST_CASE("sharp region profile: a chamfered crease has its turn concentrated, a blend spreads it") {
  const int flat = 6, ny = 12;
  std::vector<int> t_chamfer, t_blend;
  const PatchComplex chamfer = PatchComplex::from_soup(bent_strip(60.0, 2, flat, ny, t_chamfer));
  const PatchComplex blend = PatchComplex::from_soup(bent_strip(60.0, 6, flat, ny, t_blend));
  const int nx_c = 2 * flat + 2, nx_b = 2 * flat + 6;
  const double radius = 10.0;  // sees the whole turn of both from every marked point
  const SharpRegionProfile pc = sharp_region_profile(chamfer, mark_band(chamfer, t_chamfer, 1, nx_c, ny), radius);
  const SharpRegionProfile pb = sharp_region_profile(blend, mark_band(blend, t_blend, 1, nx_b, ny), radius);
  REQUIRE(pc.regions.size() == 1);
  REQUIRE(pb.regions.size() == 1);
  CHECK(pc.regions[0].points == static_cast<std::size_t>(4 * (ny - 1)));
  CHECK(pc.regions[0].turn_deg == doctest::Approx(60.0).epsilon(1e-9));
  CHECK(pb.regions[0].turn_deg == doctest::Approx(60.0).epsilon(1e-9));
  // every non-zero dihedral is one step: 30 degrees for the chamfer, 10 for the blend
  CHECK(pc.regions[0].step_deg == doctest::Approx(30.0).epsilon(1e-9));
  CHECK(pb.regions[0].step_deg == doctest::Approx(10.0).epsilon(1e-9));
  CHECK(pc.regions[0].concentration == doctest::Approx(0.5).epsilon(1e-9));
  CHECK(pb.regions[0].concentration == doctest::Approx(1.0 / 6.0).epsilon(1e-9));
  // per point: unmarked points have no region and no turn
  CHECK(pc.region_of[0] == -1);
  CHECK(pc.point_turn_deg[0] == 0.0);
}

TEST_CASE("sharp region profile: separate bands are separate regions, bad input is refused") {
  std::vector<int> t;
  const int flat = 6, ny = 10, nx = 2 * flat + 2;
  const PatchComplex c = PatchComplex::from_soup(bent_strip(60.0, 2, flat, ny, t));
  std::vector<char> mark = mark_band(c, t, 0, nx, ny);
  // cut the band in two along y: rows 1-3 and 6-9
  for (int j = 4; j <= 5; ++j)
    for (int i = 0; i < nx; ++i) mark[static_cast<std::size_t>(j * nx + i)] = 0;
  const SharpRegionProfile p = sharp_region_profile(c, mark, 4.0);
  REQUIRE(p.regions.size() == 2);
  CHECK(p.regions[0].points + p.regions[1].points == 2u * 7u);
  CHECK(p.region_of[static_cast<std::size_t>(1 * nx + t[0])] != p.region_of[static_cast<std::size_t>(7 * nx + t[0])]);
  CHECK_THROWS_AS(sharp_region_profile(c, std::vector<char>(3, 0), 4.0), InvalidInput);
  CHECK_THROWS_AS(sharp_region_profile(c, mark, 0.0), InvalidInput);
  const SharpRegionProfile none = sharp_region_profile(c, std::vector<char>(static_cast<std::size_t>(c.points_size()), 0), 4.0);
  CHECK(none.regions.empty());
}
