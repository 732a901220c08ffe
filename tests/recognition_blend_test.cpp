// Recognition next to a small-radius blend (issue 6): the bilateral mollification turns
// a blend of radius ~3.5 mean edges into a crease, so Eq. 8 alone marks vertices on the
// blend far from any real feature; the plain-mollification check
// (RecognitionOptions::plain_check_passes) must remove them without losing the crease.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kernel/measures.h"
#include "kernel/noise.h"
#include "recover/recognition.h"
#include "tests/recognition_sampled.h"

namespace {
using namespace whet;

/// An extruded profile (z in [-0.6, 0.6], h = grid cell): a flat bottom (y = 0) meeting
/// at O = (0, 0) a side rising at 57 degrees (a 57-degree crease), which after 2 h bends
/// by a further 60 degrees over a blend of radius 5 h, then runs straight to the top.
/// The other corners turn by 63 and 90 degrees. Corner points returned in `creases`.
std::vector<Vec2> blend_profile(double h, double radius_h, double straight_h, std::vector<Vec2>& creases) {
  const double deg = std::numbers::pi / 180.0, radius = radius_h * h, top = 0.9;
  std::vector<Vec2> poly{Vec2(-0.8, 0.0), Vec2(0.0, 0.0)};
  Vec2 p(0.0, 0.0);
  const double a0 = 57.0 * deg;
  p += straight_h * h * Vec2(std::cos(a0), std::sin(a0));
  poly.push_back(p);
  // The arc: centre to the left of the direction of travel.
  const Vec2 centre = p + radius * Vec2(-std::sin(a0), std::cos(a0));
  const int steps = 24;
  for (int k = 1; k <= steps; ++k) {
    const double a = a0 + 60.0 * deg * k / steps;
    poly.push_back(centre + radius * Vec2(std::sin(a), -std::cos(a)));
  }
  const double a1 = a0 + 60.0 * deg;
  const Vec2 q = poly.back();
  const double t = (top - q.y()) / std::sin(a1);
  poly.push_back(q + t * Vec2(std::cos(a1), std::sin(a1)));
  poly.push_back(Vec2(-0.8, top));
  creases = {Vec2(0.0, 0.0), poly[poly.size() - 2], Vec2(-0.8, top), Vec2(-0.8, 0.0)};
  return poly;
}

struct BlendCounts {
  std::size_t sharp = 0, far = 0;  ///< sharp vertices in the middle slice; those > 2 ||e|| from every crease
  double crease_coverage = 0.0;    ///< of the 57-degree crease line in the middle slice
};

BlendCounts measure(const PatchComplex& c, const SharpRegions& r, const Transform& t,
                    const std::vector<Vec2>& creases, double zlim) {
  const double e = mean_edge_length(c);
  BlendCounts out;
  std::vector<Vec3> sharp_local;
  for (PointId p = 0; p < c.points_size(); ++p) {
    if (!r.sharp_point[static_cast<std::size_t>(p)]) continue;
    const Vec3 l = t.to_local(c.position(p));
    if (std::abs(l.z()) > zlim) continue;
    sharp_local.push_back(l);
    ++out.sharp;
    double d = 1e300;
    for (const Vec2& k : creases) d = std::min(d, (Vec2(l.x(), l.y()) - k).norm());
    if (d > 2.0 * e) ++out.far;
  }
  std::size_t samples = 0, covered = 0;
  for (double z = -zlim; z <= zlim; z += 0.1 * e) {
    ++samples;
    for (const Vec3& l : sharp_local)
      if ((l - Vec3(0, 0, z)).norm() <= e) {
        ++covered;
        break;
      }
  }
  out.crease_coverage = static_cast<double>(covered) / static_cast<double>(samples);
  return out;
}

}  // namespace

TEST_CASE("recognition: no sharp vertex on a small-radius blend beside a 57-degree crease") {
  // Blend radius 3.5 cells (about 3.7 mean edges: e / h = 0.95 on this sampling), as on
  // the freeform model; the blend starts 0 to 3 cells after the crease.
  const double h = 2.2 / 55.0;  // the cell of sample_solid below
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  for (const double straight : {0.0, 1.0, 2.0, 3.0}) {
    CAPTURE(straight);
    std::vector<Vec2> creases;
    const Solid solid = transformed(make_extrusion(blend_profile(h, 3.5, straight, creases), -0.6, 0.6), t);
    const MeshSoup soup = testmesh::sample_solid(solid, Vec3::Constant(-1.1), Vec3::Constant(1.1), 55);
    const PatchComplex c = PatchComplex::from_soup(soup);
    const double e = mean_edge_length(c);
    const double zlim = 0.6 - 4.0 * e;  // away from the end caps
    RecognitionOptions paper;
    paper.plain_check_passes = 0;
    const BlendCounts before = measure(c, recognize_sharp_features(c, paper), t, creases, zlim);
    RecognitionReport rep;
    const BlendCounts after = measure(c, recognize_sharp_features(c, {}, &rep), t, creases, zlim);
    // Eq. 8 alone marks vertices on the blend more than 2 ||e|| from every crease ...
    CHECK(before.far > 0);
    CHECK(after.far <= before.far);
    if (straight >= 2.0) {
      // ... the plain-mollification check removes all of them once the blend starts two
      // cells after the crease (closer, the blend's first vertices lie within
      // plain_check_radius_rel of the crease's plain-sharp band and are kept) ...
      CHECK(after.far == 0);
      CHECK(rep.unmarked_by_plain_check > 0);
    }
    // ... and never uncovers the crease.
    CHECK(after.crease_coverage >= before.crease_coverage);
  }
}

TEST_CASE("recognition: the plain-mollification check keeps a noisy crease covered") {
  const double h = 2.2 / 55.0;
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  std::vector<Vec2> creases;
  const Solid solid = transformed(make_extrusion(blend_profile(h, 3.5, 1.0, creases), -0.6, 0.6), t);
  MeshSoup soup = testmesh::sample_solid(solid, Vec3::Constant(-1.1), Vec3::Constant(1.1), 55);
  add_gaussian_noise(soup, NoiseOptions{0.2, 3, false});
  const PatchComplex c = PatchComplex::from_soup(soup);
  const double zlim = 0.6 - 4.0 * mean_edge_length(c);
  RecognitionOptions paper;
  paper.plain_check_passes = 0;
  const BlendCounts before = measure(c, recognize_sharp_features(c, paper), t, creases, zlim);
  const BlendCounts after = measure(c, recognize_sharp_features(c), t, creases, zlim);
  CHECK(after.crease_coverage >= before.crease_coverage);
  CHECK(after.far <= before.far);
  CHECK(after.crease_coverage >= 0.97);
}
