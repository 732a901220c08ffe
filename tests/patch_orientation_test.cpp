// Seam-consistent face signs (kernel/patch_orientation.h) and their use in Eq. 8: an
// inverted piece the builder cut into a patch of its own is part of a flat surface, not
// a 180-degree fold, so its corners are not sharp.
#include <doctest/doctest.h>

#include <algorithm>
#include <utility>

#include "kernel/patch_complex.h"
#include "kernel/patch_orientation.h"
#include "recover/recognition.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

/// The square [0,n]^2 at z = 0, unit quads, with the triangles in `inverted` turned over.
MeshSoup flat_grid_with_inverted(int n, std::initializer_list<std::size_t> inverted) {
  MeshSoup s;
  test::LatticePoints P(s, 1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      test::add_quad(s, P(i, j, 0), P(i + 1, j, 0), P(i + 1, j + 1, 0), P(i, j + 1, 0));
  for (const std::size_t t : inverted) std::swap(s.triangles[t][1], s.triangles[t][2]);
  return s;
}

std::size_t count_negative(const std::vector<std::vector<signed char>>& signs) {
  std::size_t n = 0;
  for (const auto& v : signs) n += static_cast<std::size_t>(std::count(v.begin(), v.end(), -1));
  return n;
}

}  // namespace

TEST_CASE("orientation: inverted triangles cut off by the builder get sign -1, the rest +1") {
  BuildReport build;
  const PatchComplex c = PatchComplex::from_soup(flat_grid_with_inverted(8, {40, 77}), &build);
  REQUIRE(build.orientation_cuts > 0);
  REQUIRE(c.num_patches() > 1);
  const auto signs = seam_consistent_face_signs(c);
  CHECK(count_negative(signs) == 2);
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) {
      // A face turned by its sign faces +z, like the rest of the plane.
      const Tri t = c.patch(i).face_points(f);
      const Vec3 n = (c.position(t[1]) - c.position(t[0])).cross(c.position(t[2]) - c.position(t[0]));
      CHECK(signs[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] * n.z() > 0.0);
    }
}

TEST_CASE("orientation: consistent models and junctions of three faces keep every sign +1") {
  CHECK(count_negative(seam_consistent_face_signs(PatchComplex::from_soup(test::cube_soup(3)))) == 0);
  CHECK(count_negative(seam_consistent_face_signs(PatchComplex::from_soup(test::two_material_cube_soup(3)))) == 0);
  CHECK(count_negative(seam_consistent_face_signs(PatchComplex::from_soup(test::book_soup()))) == 0);
}

TEST_CASE("recognition: the corners of an inverted triangle in a flat plane are not sharp (Eq. 8 across a seam)") {
  const PatchComplex c = PatchComplex::from_soup(flat_grid_with_inverted(8, {40, 77}));
  const std::vector<double> tau = compute_tau(c, 1.5, 25.0, 130.0);
  for (PointId p = 0; p < c.points_size(); ++p) CHECK(tau[static_cast<std::size_t>(p)] > 0.999);
  const SharpRegions r = recognize_sharp_features(c);
  CHECK(r.num_sharp_points() == 0);
}
