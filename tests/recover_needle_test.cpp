// EdgeCollapse after the final sliver clean-up (recover/recover_sharp_edges.h,
// RecoverOptions::final_cleanup): a needle whose short edge was refused while a
// degenerate triangle sat beside it is collapsed once the clean-up has removed that one.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/multi_material.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
#include "kernel/surface_nets.h"
#include "recover/recover_sharp_edges.h"
#include "tests/scene_sampling.h"

using namespace whet;

TEST_CASE("recover: no new flipped needle on two_grooves at surface nets 64^3 (EdgeCollapse after the sliver clean-up)") {
  // Sampled as the quality harness's sn64 variant does.
  const std::vector<BundledModel> models = bundled_models();
  const MeshSoup input = test::sample_scene_sn(test::model_named(models, "two_grooves").scene, 64);
  const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/two_grooves.obj");
  PatchComplex c = PatchComplex::from_soup(input);
  // The thin-wall lock (on by default since session 9) keeps the rib's top from drifting,
  // and the needle does not arise; the case is kept for the mechanism without it.
  // The same for EdgeCollapse keeping corners in the rounds and taking short edges
  // between two sharp points in the final clean-up (session 10): with either the needle
  // does not arise or goes earlier; and for the needle edges of the final clean-up
  // (session 11, collapse_needle_rel), which take it in the final EdgeCollapse already.
  RecoverOptions o;
  o.thin_wall_lock = 0.0;
  o.collapse_keeps_corners = false;
  o.collapse_pseudo_sharp_rel = 0.0;
  o.collapse_needle_rel = 0.0;
  const RecoverReport rep = recover_sharp_edges(c, o);
  CHECK(rep.topology_unchanged);
  // Before the extra EdgeCollapse: one needle (edges 1.62 / 0.13 / 1.62 ||e||) between
  // the rib wall and the top, counted as new flipped; its short edge was refused by the
  // flip guard on a degenerate neighbour (a zero-length edge) that the final sliver
  // clean-up removed only afterwards.
  CHECK(rep.final_slivers.collapsed > 0);
  CHECK(rep.needle_collapse.collapsed > 0);
  QualityOptions q;
  q.samples = 20000;
  const QualityReport r = compare_quality(c.to_soup(), truth, q, &input);
  REQUIRE(r.input.has_value());
  CHECK(r.input->new_flipped == 0);
  CHECK(r.input->new_self_intersections == 0);
  CHECK(r.f1 > 0.99);
}

TEST_CASE("recover: no EdgeCollapse after the sliver clean-up without the final cleanup") {
  const std::vector<BundledModel> models = bundled_models();
  REQUIRE(!models.empty());
  const BundledModel& m = models.front();
  const Bounds b = scene_bounds(m.scene);
  MultiMaterialOptions mo;
  mo.label_function = [&](const Vec3& p) { return m.scene.label_at(p); };
  PatchComplex c = PatchComplex::from_soup(
      extract_multi_material(sample_scene_labels(m.scene, grid_for_bounds(b.min, b.max, 24, 2)), mo));
  RecoverOptions o;
  o.final_cleanup = false;
  const RecoverReport rep = recover_sharp_edges(c, o);
  CHECK(rep.needle_collapse.candidates == 0);
  CHECK(rep.needle_collapse.collapsed == 0);
  CHECK(rep.needle_slivers.collapsed == 0);
  CHECK(rep.topology_unchanged);
}
