// The feature-side test of the sharp regions (RecognitionOptions::split_feature_sides,
// recover/recognition_sides.h): no sharp-region edge between two close parallel
// features whose sides differ (one rim is where faces A and B meet, the other where B
// and C meet), and no edge removed along a single feature.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/noise.h"
#include "recover/recognition.h"
#include "tests/recognition_sampled.h"
#include "tests/recognition_test_meshes.h"

namespace {
using namespace whet;

RecognitionOptions without_sides() {
  RecognitionOptions o;
  o.split_feature_sides = false;
  return o;
}

/// The block with two parallel grooves of models/two_grooves.json (0.07 wide, 0.15 deep,
/// 0.08 apart), rotated 9 degrees about z, sampled by single-material marching cubes.
struct Grooves {
  Transform t = Transform::rotation_deg(Vec3(0, 0, 1), 9.0);
  MeshSoup soup;
  explicit Grooves(int cells) {
    const Solid s = transformed(make_difference({make_box(Vec3(0, 0, 0), Vec3(2, 1, 0.5)),
                                                 make_box(Vec3(0.9, -0.1, 0.35), Vec3(0.97, 1.1, 0.6)),
                                                 make_box(Vec3(1.05, -0.1, 0.35), Vec3(1.12, 1.1, 0.6))}),
                                t);
    soup = testmesh::sample_solid(s, Vec3(-0.3, -0.3, -0.2), Vec3(2.3, 1.3, 0.7), cells);
  }
  /// Sharp-region edges near the ridge top (z > 0.3) with ends on both sides of the
  /// ridge's mid-plane x = 1.01, each by more than a quarter edge.
  std::size_t joins(const PatchComplex& c, const SharpRegions& r) const {
    const double e = mean_edge_length(c);
    std::size_t n = 0;
    for (const auto& ed : r.sharp_region_edges) {
      const Vec3 a = t.to_local(c.position(ed[0])), b = t.to_local(c.position(ed[1]));
      if (a.z() <= 0.3 || b.z() <= 0.3) continue;
      const double sa = a.x() - 1.01, sb = b.x() - 1.01;
      if ((sa > 0.25 * e && sb < -0.25 * e) || (sa < -0.25 * e && sb > 0.25 * e)) ++n;
    }
    return n;
  }
};

}  // namespace

TEST_CASE("recognition: the feature-side test cuts few edges along the single features of a noisy cube") {
  // A rotated marching-cubes cube, noise 0.2 mean edge: no two features are close, so
  // every cut is a loss; along an edge both ends see both sides.
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  MeshSoup soup = testmesh::sample_solid(transformed(make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), t),
                                         Vec3::Constant(-1.8), Vec3::Constant(1.8), 64);
  add_gaussian_noise(soup, NoiseOptions{0.2, 7, false});
  const PatchComplex c = PatchComplex::from_soup(soup);
  RecognitionReport rep;
  const SharpRegions with = recognize_sharp_features(c, {}, &rep);
  const SharpRegions plain = recognize_sharp_features(c, without_sides());
  CHECK(with.sharp_point == plain.sharp_point);  // only edges change
  CHECK(plain.sharp_region_edges.size() == with.sharp_region_edges.size() + rep.unmarked_by_sides);
  CHECK(std::includes(plain.sharp_region_edges.begin(), plain.sharp_region_edges.end(),
                      with.sharp_region_edges.begin(), with.sharp_region_edges.end()));
  CHECK(200 * rep.unmarked_by_sides <= with.sharp_region_edges.size());  // measured 3 of 2469
}

TEST_CASE("recognition: the feature-side test removes no edge of an explicit cube") {
  MeshSoup soup = testmesh::box(6, 6, 6, 1.0);
  testmesh::transform(soup, testmesh::test_rotation(), Vec3(0.1, 0.2, 0.3));
  const PatchComplex c = PatchComplex::from_soup(soup);
  RecognitionReport rep;
  const SharpRegions with = recognize_sharp_features(c, {}, &rep);
  const SharpRegions plain = recognize_sharp_features(c, without_sides());
  CHECK(rep.unmarked_by_sides == 0);
  CHECK(with.sharp_region_edges == plain.sharp_region_edges);
}

TEST_CASE("recognition: the feature-side test isolates the two rims of the ridge between two grooves") {
  // The ridge is 2 mean edges wide at 76 cells: every vertex on it is sharp.
  const Grooves g(76);
  {
    const PatchComplex c = PatchComplex::from_soup(g.soup);
    CHECK(g.joins(c, recognize_sharp_features(c, without_sides())) > 0);  // measured 1
    const SharpRegions one = recognize_sharp_features(c);
    CHECK(g.joins(c, one) == 0);
    RecognitionOptions two_threads;
    two_threads.threads = 2;
    CHECK(recognize_sharp_features(c, two_threads).sharp_region_edges == one.sharp_region_edges);
  }
  // Noisy (0.2 mean edge): fewer joins, not none (the ridge top is a rounded roof after
  // the mollification: each end of a remaining join sees both rims, docs/recognition.md).
  std::size_t off = 0, on = 0;
  for (const unsigned seed : {1u, 2u}) {
    MeshSoup soup = g.soup;
    add_gaussian_noise(soup, NoiseOptions{0.2, seed, false});
    const PatchComplex c = PatchComplex::from_soup(soup);
    off += g.joins(c, recognize_sharp_features(c, without_sides()));
    on += g.joins(c, recognize_sharp_features(c));
  }
  CHECK(on < off);  // measured 8 -> 4
}

TEST_CASE("recognition: feature_side_cos outside (-1, 1) throws") {
  const PatchComplex c = PatchComplex::from_soup(testmesh::box(3, 3, 3, 1.0));
  RecognitionOptions o;
  o.feature_side_cos = 1.0;
  CHECK_THROWS_AS(recognize_sharp_features(c, o), whet::InvalidInput);
  o.feature_side_cos = std::nan("");
  CHECK_THROWS_AS(recognize_sharp_features(c, o), whet::InvalidInput);
}
