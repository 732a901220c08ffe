// The isolated-face hold (recover/isolated_face_hold.h) is reported: RecoverReport::
// held_isolated_corners counts the sharp points it unmarked, so a run on a model with
// inverted triangles cut off into patches of their own says how many corners it kept.
#include <doctest/doctest.h>

#include <set>

#include "kernel/faces_around.h"
#include "kernel/patch_complex.h"
#include "recover/recognition.h"
#include "recover/recover_sharp_edges.h"
#include "tests/hostile_mesh_generators.h"

using namespace whet;

namespace {

// The distinct corners of the isolated faces of every patch.
std::set<PointId> isolated_corners(const PatchComplex& c) {
  std::set<PointId> out;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    const PatchMesh& m = c.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f) && is_isolated_face(m, f))
        for (const PointId p : m.face_points(f)) out.insert(p);
  }
  return out;
}

}  // namespace

TEST_CASE("recover: the corners held on isolated triangles are counted in the report") {
  // Every 23rd triangle of a sampled box turned over: the builder cuts each into a patch
  // of its own (an isolated face); the sliver clean-up is off so that the complex the
  // hold sees is the one built here.
  PatchComplex c = PatchComplex::from_soup(hostile::duplicated_and_flipped(hostile::sampled_box(), 1000000, 23));
  const std::set<PointId> corners = isolated_corners(c);
  REQUIRE(corners.size() > 30);
  RecoverOptions o;
  o.slivers.max_edge_rel = 0.0;
  // The sharp points among those corners, as recognition marks them (before any hold).
  PatchComplex probe = c;
  RecognitionOptions ro = o.recognition;
  const SharpRegions regions = recognize_sharp_features(probe, ro, nullptr);
  std::size_t sharp_corners = 0;
  for (const PointId p : corners) sharp_corners += regions.sharp_point[static_cast<std::size_t>(p)] != 0;
  REQUIRE(sharp_corners > 0);
  const RecoverReport rep = recover_sharp_edges(c, o);
  // The boundary hold runs first and can take some of them (an isolated face's edges
  // are open in its own patch), never more than there are.
  CHECK(rep.held_isolated_corners > 0);
  CHECK(rep.held_isolated_corners <= sharp_corners);
  CHECK(rep.held_isolated_corners + rep.held_near_boundary >= sharp_corners);
}

TEST_CASE("recover: a model without isolated triangles reports no corners held for them") {
  PatchComplex c = PatchComplex::from_soup(hostile::sampled_box());
  REQUIRE(isolated_corners(c).empty());
  const RecoverReport rep = recover_sharp_edges(c);
  CHECK(rep.sharp_points > 0);
  CHECK(rep.held_isolated_corners == 0);
}
