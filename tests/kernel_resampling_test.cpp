// kernel/resampling.h: a model sampled again as the harness (resample_scene) and the
// other-samplers sweep (resample_labelled_mesh) make their inputs.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/feature_edges.h"
#include "kernel/grid.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/resampling.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

GridSpec grid_around(const MeshSoup& m, int cells) {
  const BoundingBox bb = bounding_box(m);
  return grid_for_bounds(bb.min, bb.max, cells, 3);
}

/// One closed patch (no boundary loop) and a valid complex.
void check_closed(const MeshSoup& soup) {
  REQUIRE(!soup.triangles.empty());
  const PatchComplex c = PatchComplex::from_soup(soup);
  CHECK_NOTHROW(c.validate());
  for (PatchId p = 0; p < c.num_patches(); ++p) CHECK(patch_topology(c, p).boundary_loops == 0);
}

}  // namespace

TEST_CASE("resampling: a one-material mesh by marching cubes, surface nets and rounded sampling") {
  const MeshSoup truth = test::bundled_truth("cylinder");
  const GridSpec grid = grid_around(truth, 32);
  const double v_true = enclosed_volume(truth);
  ResamplingOptions mc, sn, rounded;
  sn.extractor = GridExtractor::SurfaceNets;
  rounded.rounded = true;
  const MeshSoup a = resample_labelled_mesh(truth, grid, mc);
  const MeshSoup b = resample_labelled_mesh(truth, grid, sn);
  const MeshSoup r = resample_labelled_mesh(truth, grid, rounded);
  for (const MeshSoup* s : {&a, &b, &r}) {
    check_closed(*s);
    REQUIRE(s->labelled());
    REQUIRE(s->patches.size() == 1);
    CHECK(s->patches[0].front_material == "outside");
  }
  // Measured at 32 cells: marching cubes 0.993 of the true volume, surface nets 0.989,
  // rounded sampling 0.944 (the fillets and the bent band beside them).
  CHECK(std::abs(enclosed_volume(a) / v_true - 1.0) < 0.015);
  CHECK(std::abs(enclosed_volume(b) / v_true - 1.0) < 0.015);
  // The dual mesh has about as many points as the primal one has triangles' halves, and
  // rounded sampling shrinks the model (the fillets cut the rims off).
  CHECK(b.triangles.size() != a.triangles.size());
  CHECK(enclosed_volume(r) < enclosed_volume(a));
}

TEST_CASE("resampling: several materials keep their interfaces, and bad input is refused") {
  const MeshSoup truth = test::bundled_truth("mm_l_bracket");
  const MeshSoup s = resample_labelled_mesh(truth, grid_around(truth, 24));
  REQUIRE(s.labelled());
  CHECK(s.patches.size() >= 3);  // two materials against outside and their interface
  CHECK_NOTHROW(PatchComplex::from_soup(s).validate());
  MeshSoup unlabelled = truth;
  unlabelled.patches.clear();
  unlabelled.triangle_patch.clear();
  CHECK_THROWS_AS(resample_labelled_mesh(unlabelled, grid_around(truth, 24)), InvalidInput);
}

TEST_CASE("resampling: a scene is sampled as the quality harness samples it") {
  // The harness's mc64 input of the default model: 5 patches (docs/models.md).
  const MeshSoup mc = test::harness_input("default", {}, 32);
  CHECK(mc.patches.size() == 5);
  CHECK_NOTHROW(PatchComplex::from_soup(mc).validate());
  CHECK(std::abs(enclosed_volume(mc) / enclosed_volume(test::bundled_truth("default")) - 1.0) < 0.02);
  ResamplingOptions sn;
  sn.extractor = GridExtractor::SurfaceNets;
  const MeshSoup nets = test::harness_input("default", sn, 32);
  CHECK(nets.patches.size() == 5);
  CHECK_NOTHROW(PatchComplex::from_soup(nets).validate());
  ImplicitScene unbounded;
  CHECK_THROWS_AS(resample_scene(unbounded, 32), InvalidInput);
}
