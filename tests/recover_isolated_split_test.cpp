// Splits never cut an isolated triangle (kernel/faces_around.h, split_cuts_isolated_face):
// an inverted triangle the builder cut into a patch of its own cannot lose half of a
// split without vanishing, so a split of the edge it shares only makes one more inverted
// triangle (hostile "duplicated and inconsistently oriented faces": 44 flipped against
// the input's 36, then 37).
#include <doctest/doctest.h>

#include "kernel/faces_around.h"
#include "kernel/patch_complex.h"
#include "recover/mesh_slicing.h"
#include "recover/sliver_cleanup.h"
#include "recover/vertex_sharpen.h"

using namespace whet;

namespace {

// A flat strip with one cap (apex (0.5, 0.05) above the long edge (0,0)-(1,0)) and,
// below that edge, the triangle {0,3,1} turned over: the builder cuts it off.
PatchComplex strip_with_inverted_triangle_below_cap() {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.05, 0}, {0.5, -1, 0}, {0.5, 1, 0}, {2, 0, 0}};
  s.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 4}, {2, 1, 4}, {1, 3, 5}};
  return PatchComplex::from_soup(s);
}

FaceRef face_with(const PatchComplex& c, PointId a, PointId b, PointId d) {
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) {
      const Tri t = c.patch(i).face_points(f);
      int n = 0;
      for (const PointId p : t) n += p == a || p == b || p == d;
      if (n == 3) return FaceRef{i, f};
    }
  FAIL("no such face");
  return FaceRef{};
}

}  // namespace

TEST_CASE("recover: a split that would cut an isolated triangle of another patch is recognised") {
  const PatchComplex c = strip_with_inverted_triangle_below_cap();
  const FaceRef cap = face_with(c, 0, 1, 2), inverted = face_with(c, 0, 1, 3);
  REQUIRE(cap.patch != inverted.patch);
  CHECK(is_isolated_face(c.patch(inverted.patch), inverted.face));
  CHECK(c.triangle_split_edge(cap) == std::array<PointId, 2>{0, 1});
  CHECK(edge_has_isolated_face(c, 0, 1));
  CHECK(split_cuts_isolated_face(c, cap));
  CHECK(split_cuts_isolated_face(c, inverted));  // itself
  CHECK_FALSE(edge_has_isolated_face(c, 2, 4));
}

TEST_CASE("recover: MeshSlicing and the sliver clean-up leave a cap on an isolated triangle's edge unsplit") {
  SUBCASE("MeshSlicing") {
    PatchComplex c = strip_with_inverted_triangle_below_cap();
    MeshRecoveringState state;
    state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 1);
    state.record_normals(c);
    for_each_patch_edge(c, [&](PatchId, const PatchMesh&, EdgeId, PointId a, PointId b) {
      state.add_sharp_edge(a, b);
    });
    const MeshSlicingReport rep = slice_caps(c, state);
    CHECK(rep.sliced == 0);
    CHECK(c.num_faces() == 5);
    c.validate();
  }
  SUBCASE("sliver clean-up (cap splits)") {
    PatchComplex c = strip_with_inverted_triangle_below_cap();
    SliverCleanupOptions o;
    o.max_edge_rel = 0.2;  // the cap's height 0.05 is below 0.2 x the mean edge
    const SliverCleanupReport rep = collapse_slivers(c, 1.0, o);
    CHECK(rep.caps_split == 0);
    c.validate();
  }
}
