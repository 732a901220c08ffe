// Recovery on the unseen models (bench/models_unseen/, kernel/shape_generators_unseen.h)
// where the bundled ones found nothing wrong: four materials meeting along a circle.
#include <doctest/doctest.h>

#include <algorithm>

#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators_unseen.h"
#include "recover/recover_sharp_edges.h"

using namespace whet;

TEST_CASE("recover: four materials along a circle: no face lost, no new self-intersection (mm_quad_ring 64^3)") {
  const auto models = unseen_models();
  const auto it = std::find_if(models.begin(), models.end(), [](const BundledModel& m) { return m.name == "mm_quad_ring"; });
  REQUIRE(it != models.end());
  const ImplicitScene& scene = it->scene;
  const Bounds b = scene_bounds(scene);
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return scene.label_at(p); };
  const MeshSoup input = extract_multi_material(sample_scene_labels(scene, grid_for_bounds(b.min, b.max, 64, 2)), opt);
  PatchComplex pc = PatchComplex::from_soup(input);
  const MeshSoup before = pc.to_soup();
  REQUIRE(count_self_intersections(before, 0) == 0);
  const RecoverReport rep = recover_sharp_edges(pc);
  CHECK(rep.valid);
  CHECK(rep.topology_unchanged);
  const MeshSoup after = pc.to_soup();
  // Read back, the result keeps every face: no two patches hold the same triangle
  // (a collapse landed one patch's face on another's before PatchComplex refused it).
  BuildReport br;
  const PatchComplex back = PatchComplex::from_soup(after, &br);
  CHECK(back.num_faces() == pc.num_faces());
  CHECK(back.num_patches() == pc.num_patches());
  // The fold repair made two sheets cross here before it undid such moves.
  CHECK(count_self_intersections(after, 0) == 0);
}
