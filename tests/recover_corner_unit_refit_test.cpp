// The corner units refitted from the far ring (recover/corner_unit_refit.h, RecoverOptions::
// corner_refit_deg; session 20, kd20): at corners of three faces, a face's units within
// 2 sigma_c that fit a plane turned more than 6 degrees from the same face's units 2-4 sigma_c
// out take the far fit's normal before the mesh-recovering loop. Random seed 2 rand_poly_0 at
// rounded 64^3 (the quality harness's rounded64 of `whet make-models --set random --count 12
// --seed 2`): 6 new flipped triangles without it (kc19's traced corner), 3 with it
// (docs/recover-notes.md "..., class C: the corner units refitted from the far ring").
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "kernel/mesh_soup.h"
#include "kernel/patch_complex.h"
#include "kernel/shape_generators_random.h"
#include "recover/corner_unit_refit.h"
#include "recover/hermite.h"
#include "recover/recover_option_table.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

// Random model `name` of seed `seed` (`whet make-models --set random --count 12 --seed S`)
// at rounded 64^3, recovered with `off` and with the defaults.
// `off` and the defaults, both without the corner far planes (session 28,
// RecoverOptions::rim_far_planes_corners): they move the corners after the final clean-ups
// and take these rows' corner flips by themselves, so the refit is measured in the
// pipeline it was built in. The defaults' own figures are checked in
// tests/recover_corner_far_planes_test.cpp.
std::pair<test::Recovered, test::Recovered> rounded64_off_and_default(unsigned seed, const std::string& name,
                                                                      RecoverOptions off) {
  const BundledModel m = test::random_model(seed, name);
  const MeshSoup input = test::rounded_input(m);
  off.rim_far_planes_corners = false;
  RecoverOptions on;
  on.rim_far_planes_corners = false;
  return {test::recover_and_compare(input, m.ground_truth, off), test::recover_and_compare(input, m.ground_truth, on)};
}

std::pair<test::Recovered, test::Recovered> seed2_poly0_off_and_default(const RecoverOptions& off) {
  return rounded64_off_and_default(2, "rand_poly_0", off);
}

// Three faces of the octant x, y, z >= 0 seen from outside (normals -x, -y, -z), n x n unit
// cells each, meeting at the origin (an inner point of the surface: its fan is closed).
MeshSoup octant_corner(int n) {
  MeshSoup s;
  std::map<std::tuple<int, int, int>, std::int32_t> id;
  auto point = [&](int x, int y, int z) {
    const auto key = std::make_tuple(x, y, z);
    const auto it = id.find(key);
    if (it != id.end()) return it->second;
    const auto i = static_cast<std::int32_t>(s.positions.size());
    s.positions.push_back(Vec3(x, y, z));
    id.emplace(key, i);
    return i;
  };
  auto add = [&](std::int32_t a, std::int32_t b, std::int32_t c, const Vec3& want) {
    const Vec3 cr = (s.positions[b] - s.positions[a]).cross(s.positions[c] - s.positions[a]);
    if (cr.dot(want) > 0) s.triangles.push_back({a, b, c});
    else s.triangles.push_back({a, c, b});
  };
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 want = Vec3::Zero();
    want[axis] = -1.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        auto at = [&](int u, int v) {
          int c[3];
          c[axis] = 0;
          c[(axis + 1) % 3] = u;
          c[(axis + 2) % 3] = v;
          return point(c[0], c[1], c[2]);
        };
        add(at(i, j), at(i + 1, j), at(i + 1, j + 1), want);
        add(at(i, j), at(i + 1, j + 1), at(i, j + 1), want);
      }
  }
  s.triangle_patch.assign(s.triangles.size(), 0);
  s.patches.push_back(PatchInfo{"corner"});
  return s;
}

struct Corner {
  PatchComplex complex;
  std::vector<char> sharp;
  std::vector<HermiteUnit> units;  // the z = 0 face's near units tilted by `tilt_deg`
};

// sigma_c 1.5 (2 sigma_c = 3 cells); the z = 0 face's units within 3 of the origin turned
// `tilt_deg` about the x axis, their centres left where they are.
Corner tilted_corner(double tilt_deg) {
  Corner c{PatchComplex::from_soup(octant_corner(8)), {}, {}};
  c.sharp.assign(static_cast<std::size_t>(c.complex.points_size()), 0);
  for (PointId p = 0; p < c.complex.points_size(); ++p)
    if (c.complex.position(p).isZero(0.0)) c.sharp[static_cast<std::size_t>(p)] = 1;
  c.units = encode_hermite_units(c.complex);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(tilt_deg * std::numbers::pi / 180.0, Vec3::UnitX()).toRotationMatrix();
  for (HermiteUnit& u : c.units)
    if (u.normal.z() < -0.99 && u.center.norm() < 3.0) u.normal = R * u.normal;
  return c;
}

// A three-sided pyramid's tip at the origin: three planar faces meeting in rays
// (cos phi_k, sin phi_k, -slope), phi_k = 0, 120, 240 degrees, each sector cut into a
// triangle grid of n levels to length about `length`, normals outwards (up). A steep
// pyramid's face normals lie near the horizontal plane: |n1 . (n2 x n3)| is small.
MeshSoup pyramid_tip(double slope, int n, double length) {
  MeshSoup s;
  const double pi = std::numbers::pi;
  Vec3 ray[3];
  for (int k = 0; k < 3; ++k) ray[k] = Vec3(std::cos(2 * pi * k / 3), std::sin(2 * pi * k / 3), -slope).normalized();
  std::map<std::tuple<int, int, int>, std::int32_t> id;
  // Point j of level i of sector k; its end points lie on the rays the sectors share.
  auto point = [&](int k, int i, int j) {
    std::tuple<int, int, int> key = i == 0 ? std::make_tuple(0, 0, 0) : j == i ? std::make_tuple((k + 1) % 3, i, 0) : std::make_tuple(k, i, j);
    const auto it = id.find(key);
    if (it != id.end()) return it->second;
    const auto [kk, ii, jj] = key;
    const double t = ii == 0 ? 0.0 : static_cast<double>(jj) / ii;
    const Vec3 p = (length * ii / n) * ((1 - t) * ray[kk] + t * ray[(kk + 1) % 3]);
    const auto idx = static_cast<std::int32_t>(s.positions.size());
    s.positions.push_back(p);
    id.emplace(key, idx);
    return idx;
  };
  for (int k = 0; k < 3; ++k) {
    Vec3 want = ray[k].cross(ray[(k + 1) % 3]);
    if (want.z() < 0) want = -want;
    auto add = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
      const Vec3 cr = (s.positions[b] - s.positions[a]).cross(s.positions[c] - s.positions[a]);
      if (cr.dot(want) > 0) s.triangles.push_back({a, b, c});
      else s.triangles.push_back({a, c, b});
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) {
        add(point(k, i, j), point(k, i + 1, j), point(k, i + 1, j + 1));
        if (j < i) add(point(k, i, j), point(k, i + 1, j + 1), point(k, i, j + 1));
      }
  }
  s.triangle_patch.assign(s.triangles.size(), 0);
  s.patches.push_back(PatchInfo{"pyramid"});
  return s;
}

}  // namespace

TEST_CASE("corner_unit_refit: a face's near units tilted against its far ring take the far normal, nothing else moves") {
  const Corner c = tilted_corner(8.0);
  REQUIRE(std::count(c.sharp.begin(), c.sharp.end(), 1) == 1);
  const HermiteCollection field(c.units, 3.0);
  CornerUnitRefitOptions o;
  o.sigma_c = 1.5;
  CornerUnitRefitReport rep;
  const HermiteCollection out = corner_unit_refit(c.complex, c.sharp, field, o, &rep);
  CHECK(rep.corners == 1);
  CHECK(rep.faces == 1);
  REQUIRE(out.units().size() == c.units.size());
  int refitted = 0;
  for (std::size_t i = 0; i < c.units.size(); ++i) {
    const HermiteUnit& before = c.units[i];
    const HermiteUnit& after = out.units()[i];
    CHECK(after.center == before.center);
    CHECK(after.area == before.area);
    const bool tilted_near = before.normal.z() < -0.9 && before.normal.z() > -0.999 && before.center.norm() < 3.0;
    if (tilted_near) {
      CHECK((after.normal - Vec3(0, 0, -1)).norm() < 1e-9);  // the far ring's (untilted) normal
      ++refitted;
    } else {
      CHECK(after.normal == before.normal);  // the other faces and the far ring as they were
    }
  }
  CHECK(refitted > 0);
  CHECK(rep.units == refitted);
}

TEST_CASE("corner_unit_refit: a refitted face's sunk near units move onto a flat far ring's plane, by at most offset_rel sigma_c") {
  // Rounded sampling leaves a face's last units before a corner sunk inside its plane (kf22:
  // 0.2-0.45 ||e||); here the z = 0 face's tilted near units sit 0.3 (0.2 sigma_c) inside the
  // solid (z > 0), the far ring on z = 0.
  Corner c = tilted_corner(8.0);
  std::vector<std::size_t> sunk;
  for (std::size_t i = 0; i < c.units.size(); ++i)
    if (c.units[i].normal.z() < -0.9 && c.units[i].normal.z() > -0.999 && c.units[i].center.norm() < 3.0) {
      c.units[i].center.z() = 0.3;
      sunk.push_back(i);
    }
  REQUIRE(!sunk.empty());
  CornerUnitRefitOptions o;
  o.sigma_c = 1.5;
  CHECK(o.offset_rel == 0.3);
  CHECK(o.offset_flat_deg == 4.5);
  auto run = [&](const CornerUnitRefitOptions& opt, const std::vector<HermiteUnit>& units, CornerUnitRefitReport& rep) {
    return corner_unit_refit(c.complex, c.sharp, HermiteCollection(units, 3.0), opt, &rep);
  };
  SUBCASE("on the far plane (the cap, 0.45, is not reached)") {
    CornerUnitRefitReport rep;
    const HermiteCollection out = run(o, c.units, rep);
    CHECK(rep.faces == 1);
    CHECK(rep.offset_faces == 1);
    CHECK(rep.offset_units == static_cast<int>(sunk.size()));
    for (const std::size_t i : sunk) {
      CHECK(std::abs(out.units()[i].center.z()) < 1e-12);
      CHECK(out.units()[i].center.x() == c.units[i].center.x());  // only along the far normal
      CHECK((out.units()[i].normal - Vec3(0, 0, -1)).norm() < 1e-9);
    }
    for (std::size_t i = 0; i < c.units.size(); ++i)
      if (!std::binary_search(sunk.begin(), sunk.end(), i)) CHECK(out.units()[i].center == c.units[i].center);
  }
  SUBCASE("a cap of 0.1 sigma_c moves each by 0.15") {
    CornerUnitRefitOptions capped = o;
    capped.offset_rel = 0.1;
    CornerUnitRefitReport rep;
    const HermiteCollection out = run(capped, c.units, rep);
    for (const std::size_t i : sunk) CHECK(std::abs(out.units()[i].center.z() - 0.15) < 1e-12);
  }
  // The face refitted (its normal) but no centre moved.
  auto normals_only = [&](const CornerUnitRefitOptions& opt, const std::vector<HermiteUnit>& units) {
    CornerUnitRefitReport rep;
    const HermiteCollection out = run(opt, units, rep);
    CHECK(rep.faces == 1);
    CHECK(rep.offset_faces == 0);
    CHECK(rep.offset_units == 0);
    for (const std::size_t i : sunk) CHECK(out.units()[i].center == c.units[i].center);
  };
  SUBCASE("offset_rel 0: normals only") {
    CornerUnitRefitOptions off = o;
    off.offset_rel = 0.0;
    normals_only(off, c.units);
  }
  SUBCASE("a far ring of fewer than offset_min_far_units units (a narrow face): normals only") {
    CornerUnitRefitOptions narrow = o;
    CHECK(narrow.offset_min_far_units == 20);
    narrow.offset_min_far_units = 1000;
    normals_only(narrow, c.units);
  }
  SUBCASE("a far ring that is not flat (one far unit 6 degrees off), with the whole-ring rule (share 1): normals only") {
    std::vector<HermiteUnit> units = c.units;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(6.0 * std::numbers::pi / 180.0, Vec3::UnitY()).toRotationMatrix();
    bool turned = false;
    for (HermiteUnit& u : units)
      if (!turned && u.normal.z() < -0.999 && u.center.norm() > 3.5 && u.center.norm() < 5.5) {
        u.normal = R * u.normal;
        turned = true;
      }
    REQUIRE(turned);
    CornerUnitRefitOptions whole = o;
    whole.offset_flat_share = 1.0;
    normals_only(whole, units);
  }
  // Session 24: another face's blend at the ring's outer edge (here the far units beyond 5
  // with x > y, turned 7 degrees about y) pulls the whole ring's fit off the face; the flat
  // part (the rest) still holds the face's plane.
  std::vector<HermiteUnit> blended = c.units;
  const Eigen::Matrix3d R7 = Eigen::AngleAxisd(7.0 * std::numbers::pi / 180.0, Vec3::UnitY()).toRotationMatrix();
  double ring_area = 0.0, blend_area = 0.0;
  for (HermiteUnit& u : blended) {
    if (!(u.normal.z() < -0.999) || u.center.norm() < 3.0 || u.center.norm() > 6.0) continue;
    ring_area += u.area;
    if (u.center.norm() > 5.0 && u.center.x() > u.center.y()) {
      u.normal = R7 * u.normal;
      blend_area += u.area;
    }
  }
  REQUIRE(blend_area > 0.1 * ring_area);
  REQUIRE(blend_area < 0.25 * ring_area);
  SUBCASE("a far ring whose flat part holds 75 % or more of its area: onto the flat part's plane") {
    CHECK(o.offset_flat_share == 0.75);
    CornerUnitRefitReport rep;
    const HermiteCollection out = run(o, blended, rep);
    CHECK(rep.offset_faces == 1);
    CHECK(rep.offset_partial == 1);
    CHECK(rep.offset_units == static_cast<int>(sunk.size()));
    for (const std::size_t i : sunk) {
      CHECK(std::abs(out.units()[i].center.z()) < 1e-12);  // the flat part's plane, z = 0
      CHECK(out.units()[i].center.x() == c.units[i].center.x());
    }
  }
  SUBCASE("the same ring with the whole-ring rule (share 1), or a larger share asked than it holds: normals only") {
    CornerUnitRefitOptions whole = o;
    whole.offset_flat_share = 1.0;
    normals_only(whole, blended);
    whole.offset_flat_share = 0.95;
    normals_only(whole, blended);
  }
}

TEST_CASE("corner_unit_refit: near and far fits within the tilt, a point off the sharp region, or the option off: the field as it was") {
  CornerUnitRefitOptions o;
  o.sigma_c = 1.5;
  auto unchanged = [](const std::vector<HermiteUnit>& a, const HermiteCollection& b) {
    REQUIRE(b.units().size() == a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!(b.units()[i].normal == a[i].normal) || !(b.units()[i].center == a[i].center)) return false;
    return true;
  };
  {
    const Corner c = tilted_corner(4.0);  // under the 6-degree default
    CornerUnitRefitReport rep;
    CHECK(unchanged(c.units, corner_unit_refit(c.complex, c.sharp, HermiteCollection(c.units, 3.0), o, &rep)));
    CHECK(rep.corners == 1);
    CHECK(rep.faces == 0);
  }
  {
    Corner c = tilted_corner(8.0);
    std::fill(c.sharp.begin(), c.sharp.end(), 0);  // no sharp point: no corner looked at
    CornerUnitRefitReport rep;
    CHECK(unchanged(c.units, corner_unit_refit(c.complex, c.sharp, HermiteCollection(c.units, 3.0), o, &rep)));
    CHECK(rep.corners == 0);
  }
  {
    const Corner c = tilted_corner(8.0);
    CornerUnitRefitOptions off = o;
    off.tilt_deg = 0.0;
    CHECK(unchanged(c.units, corner_unit_refit(c.complex, c.sharp, HermiteCollection(c.units, 3.0), off)));
  }
}

TEST_CASE("corner_unit_refit: a shallow corner (three faces whose normals lie 8.6-12.8 degrees off one plane) is still a corner") {
  // The refit skips the clustering where the support's normals keep so near one plane that
  // no three faces can reach corner_det (an edge). The bound must not hide a real corner:
  // here |n1 . (n2 x n3)| is 0.38-0.55, just above corner_det 0.35, while the normals lie
  // only 8.6-12.8 degrees off the horizontal plane.
  for (const double slope : {2.2, 2.6, 3.3}) {
    CAPTURE(slope);
    const MeshSoup soup = pyramid_tip(slope, 10, 10.0);
    const PatchComplex complex = PatchComplex::from_soup(soup);
    std::vector<char> sharp(static_cast<std::size_t>(complex.points_size()), 0);
    for (PointId p = 0; p < complex.points_size(); ++p)
      if (complex.position(p).isZero(0.0)) sharp[static_cast<std::size_t>(p)] = 1;
    REQUIRE(std::count(sharp.begin(), sharp.end(), 1) == 1);
    const std::vector<HermiteUnit> units = encode_hermite_units(complex);
    std::vector<Vec3> face_normals;
    for (const HermiteUnit& u : units)
      if (std::none_of(face_normals.begin(), face_normals.end(), [&](const Vec3& n) { return n.dot(u.normal) > 0.999; }))
        face_normals.push_back(u.normal);
    REQUIRE(face_normals.size() == 3);
    const double det = std::abs(face_normals[0].dot(face_normals[1].cross(face_normals[2])));
    CHECK(det > 0.35);
    CHECK(det < 0.6);
    CornerUnitRefitOptions o;
    o.sigma_c = 1.5;
    CornerUnitRefitReport rep;
    const HermiteCollection out = corner_unit_refit(complex, sharp, HermiteCollection(units, 3.0), o, &rep);
    CHECK(rep.corners == 1);
    CHECK(rep.faces == 0);  // planar faces: near and far fits agree
    o.corner_det = det + 0.01;  // the same corner under a stricter test is not one
    corner_unit_refit(complex, sharp, HermiteCollection(units, 3.0), o, &rep);
    CHECK(rep.corners == 0);
  }
}

TEST_CASE("recover: the corner units refitted from the far ring halve kc19's corner flips (random seed 2 rand_poly_0, rounded64)") {
  RecoverOptions off;
  off.corner_refit_deg = 0.0;
  const auto [a, b] = seed2_poly0_off_and_default(off);
  MESSAGE("new flipped off / on: " << a.quality.input->new_flipped << " / " << b.quality.input->new_flipped
          << ", f1 " << a.quality.f1 << " / " << b.quality.f1 << ", normal error " << a.quality.normal_err_deg
          << " / " << b.quality.normal_err_deg << ", refitted units " << b.report.corner_refit.units);
  CHECK(RecoverOptions{}.corner_refit_deg == 6.0);  // on by default (5.5 in kd20's candidate; 6 with the keel turn guard, session 21)
  CHECK(a.quality.input->new_flipped >= 5);          // 6 measured (kc19's cluster)
  CHECK(b.quality.input->new_flipped <= 3);          // 3 measured at tilt 6 and at 5.5 (0 at tilt 6, far cone 10, band 0.7)
  CHECK(a.report.corner_refit.units == 0);
  CHECK(b.report.corner_refit.corners > 0);
  CHECK(b.report.corner_refit.units > 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.f1 >= a.quality.f1);                            // 0.9342 -> 0.94
  CHECK(b.quality.normal_err_deg <= a.quality.normal_err_deg);   // 1.266 -> 1.22
}

TEST_CASE("recover: the corner refit's offsets take the corner flips left on random seed 2 rand_poly_0 (rounded64)") {
  RecoverOptions off;
  off.corner_refit_offset_rel = 0.0;
  const auto [a, b] = seed2_poly0_off_and_default(off);
  MESSAGE("new flipped without / with the offsets: " << a.quality.input->new_flipped << " / "
          << b.quality.input->new_flipped << ", f1 " << a.quality.f1 << " / " << b.quality.f1
          << ", normal error " << a.quality.normal_err_deg << " / " << b.quality.normal_err_deg
          << ", units moved " << b.report.corner_refit.offset_units);
  CHECK(a.report.corner_refit.offset_units == 0);
  CHECK(b.report.corner_refit.offset_units > 0);
  CHECK(a.quality.input->new_flipped == 2);  // with kh23's keel slide (3 in session 22)
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.normal_err_deg < a.quality.normal_err_deg);  // 1.201 -> 1.18
}

TEST_CASE("recover: the offsets from a far ring's flat part take the corner flip left on random seed 1 rand_poly_0 (rounded64)") {
  // Session 24: its far rings at the corner of f32909 hold 64-89 % flat units; another
  // face's blend lies at their edge, so session 23's whole-ring rule gave no offsets there.
  RecoverOptions whole;
  whole.corner_refit_flat_share = 1.0;
  const auto [a, b] = rounded64_off_and_default(1, "rand_poly_0", whole);
  MESSAGE("new flipped with the whole-ring rule / the flat part: " << a.quality.input->new_flipped << " / "
          << b.quality.input->new_flipped << ", f1 " << a.quality.f1 << " / " << b.quality.f1 << ", offset faces "
          << a.report.corner_refit.offset_faces << " / " << b.report.corner_refit.offset_faces << " (partial "
          << b.report.corner_refit.offset_partial << ")");
  CHECK(a.report.corner_refit.offset_partial == 0);
  CHECK(b.report.corner_refit.offset_partial > 0);
  CHECK(b.report.corner_refit.offset_faces > a.report.corner_refit.offset_faces);
  CHECK(a.quality.input->new_flipped == 1);
  CHECK(b.quality.input->new_flipped == 0);
  CHECK(b.quality.input->new_self_intersections == 0);
  CHECK(b.report.topology_unchanged);
  CHECK(b.quality.f1 > a.quality.f1);  // 0.916 -> 0.924
}

TEST_CASE("recover option table: corner_refit_deg is range-checked (0 = off .. 90)") {
  RecoverOptions o;
  o.corner_refit_deg = -1.0;
  CHECK_THROWS_WITH(check_option_ranges(o), doctest::Contains("corner_refit_deg must be >= 0 and <= 90"));
  o.corner_refit_deg = 0.0;
  CHECK_NOTHROW(check_option_ranges(o));
}
