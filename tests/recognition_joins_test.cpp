// Sharp-region edges between the two rims of a thin slab on noisy input (issue 6). The
// paper's area test compares the mollified area with the input area; noise inflates every
// input triangle and the mollification takes that away, so a triangle stretched between
// the two rims still "shrinks" and its edges stay. RecognitionOptions::area_reference_passes
// (compare with the area after the first passes), edge_stretch_tolerance and the
// feature-side test (split_feature_sides) remove most of those joins; on this slab (3.3
// mean edges thick, noise 0.2 ||e||) not all of them: where the mollified strip is a
// rounded arc both ends of an edge see the same two extreme normals.
#include <doctest/doctest.h>

#include <cmath>

#include "kernel/measures.h"
#include "kernel/noise.h"
#include "recover/recognition.h"
#include "tests/recognition_sampled.h"

namespace {
using namespace whet;

/// Sharp-region edges whose ends lie on opposite sides of the slab's mid-plane (local z),
/// each by more than a quarter edge, leaving out edges whose midpoint lies within one
/// edge (the coverage radius) of the four box edges that run from rim to rim: those are
/// on a real feature.
std::size_t slab_joins(const PatchComplex& c, const SharpRegions& r, const Transform& t, double e) {
  std::size_t n = 0;
  for (const auto& ed : r.sharp_region_edges) {
    const Vec3 a = t.to_local(c.position(ed[0])), b = t.to_local(c.position(ed[1]));
    const Vec3 mid = 0.5 * (a + b);
    if (std::hypot(1.0 - std::abs(mid.x()), 1.0 - std::abs(mid.y())) < e) continue;
    if ((a.z() > 0.25 * e && b.z() < -0.25 * e) || (a.z() < -0.25 * e && b.z() > 0.25 * e)) ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("recognition: on a noisy thin slab the area reference, the stretch and the side tests cut the joins") {
  const Vec3 lo(-1, -1, -0.1), hi(1, 1, 0.1);
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  const MeshSoup clean =
      testmesh::sample_solid(transformed(make_box(lo, hi), t), Vec3::Constant(-1.8), Vec3::Constant(1.8), 64);
  RecognitionOptions paper;  // the paper's area test: input area, no stretch or side test
  paper.area_reference_passes = 0;
  paper.edge_stretch_tolerance = -1.0;
  paper.split_feature_sides = false;
  std::size_t total_paper = 0, total_ours = 0;
  for (const unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    MeshSoup soup = clean;
    add_gaussian_noise(soup, NoiseOptions{0.2, seed, false});
    const PatchComplex c = PatchComplex::from_soup(soup);
    const double e = mean_edge_length(c);
    const SharpRegions ours = recognize_sharp_features(c);
    const SharpRegions theirs = recognize_sharp_features(c, paper);
    CHECK(ours.sharp_point == theirs.sharp_point);  // the region rules leave the vertices alone
    const std::size_t jp = slab_joins(c, theirs, t, e), jo = slab_joins(c, ours, t, e);
    CHECK(jp > 0);   // the paper's test leaves joins on noisy input ...
    CHECK(jo <= 1);  // ... ours at most one per slab (measured 1, 0, 0)
    total_paper += jp;
    total_ours += jo;
  }
  CHECK(4 * total_ours <= total_paper);  // measured 19 -> 1
}

TEST_CASE("recognition: the paper's area test alone isolates the rims of a clean slab") {
  // On a clean slab the default region rules agree with the paper's on the rim isolation.
  const Vec3 lo(-1, -1, -0.1), hi(1, 1, 0.1);
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  const PatchComplex c = PatchComplex::from_soup(
      testmesh::sample_solid(transformed(make_box(lo, hi), t), Vec3::Constant(-1.8), Vec3::Constant(1.8), 64));
  RecognitionOptions paper;
  paper.area_reference_passes = 0;
  paper.edge_stretch_tolerance = -1.0;
  paper.split_feature_sides = false;
  const double e = mean_edge_length(c);
  CHECK(slab_joins(c, recognize_sharp_features(c, paper), t, e) == 0);
  CHECK(slab_joins(c, recognize_sharp_features(c), t, e) == 0);
}
