// Geometry recovering's thin-wall lock (GeometryRecoveringOptions::thin_wall_lock): a slab
// thinner than the 2 sigma_c support has no keel on its walls, and the passes let the
// chamfers of its two edges push the walls outwards; the rims rebuilt there put triangles
// of the top beside a wall that has moved out (new flipped triangles on forming_plate's
// slab at surface nets and rounded 64^3, docs/recover.md).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/multi_material.h"
#include "kernel/quality_metrics.h"
#include "kernel/shape_generators.h"
#include "kernel/surface_nets.h"
#include "recover/geometry_recovering.h"
#include "recover/recover_sharp_edges.h"

namespace {
using namespace whet;

/// A bundled model sampled as the quality harness's sn64 (surface nets) or rounded64
/// variant does.
MeshSoup sampled_bundled(const std::string& name, bool surface_nets_sampling) {
  for (const BundledModel& m : bundled_models()) {
    if (m.name != name) continue;
    const Bounds b = scene_bounds(m.scene);
    MultiMaterialOptions opt;
    opt.rounded = !surface_nets_sampling;
    opt.label_function = [&](const Vec3& p) { return m.scene.label_at(p); };
    const LabelGrid labels = sample_scene_labels(m.scene, grid_for_bounds(b.min, b.max, 64, 2));
    return surface_nets_sampling ? surface_nets_multi_label(labels, opt) : extract_multi_material(labels, opt);
  }
  FAIL("no bundled model " << name);
  return {};
}

QualityReport recovered(const MeshSoup& input, double thin_wall_lock, RecoverReport& rep) {
  const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/forming_plate.obj");
  PatchComplex c = PatchComplex::from_soup(input);
  RecoverOptions o;
  o.thin_wall_lock = thin_wall_lock;
  rep = recover_sharp_edges(c, o);
  QualityOptions q;
  q.samples = 20000;
  return compare_quality(c.to_soup(), truth, q, &input);
}

void check_slab(bool surface_nets_sampling) {
  const MeshSoup input = sampled_bundled("forming_plate", surface_nets_sampling);
  RecoverReport with_rep, without_rep;
  const QualityReport with = recovered(input, 0.25, with_rep);
  const QualityReport without = recovered(input, 0.0, without_rep);
  REQUIRE(with.input.has_value());
  REQUIRE(without.input.has_value());
  MESSAGE("new flipped without / with: " << without.input->new_flipped << " / " << with.input->new_flipped
          << ", f1 " << without.f1 << " / " << with.f1 << ", normal error " << without.normal_err_deg << " / "
          << with.normal_err_deg);
  CHECK(with_rep.geometry.locked_points > without_rep.geometry.locked_points);
  CHECK(without.input->new_flipped > 0);  // the miss of issue 7 (5 at sn64, 8 at rounded64)
  CHECK(with.input->new_flipped == 0);
  CHECK(with.input->new_self_intersections == 0);
  CHECK(with_rep.topology_unchanged);
  CHECK(with.f1 >= without.f1 - 0.005);
  CHECK(with.normal_err_deg <= without.normal_err_deg);
}

}  // namespace

TEST_CASE("recover: forming_plate's thin slab gets no new flipped triangle at surface nets 64^3 (thin-wall lock)") {
  check_slab(true);
}

TEST_CASE("recover: forming_plate's thin slab gets no new flipped triangle at rounded 64^3 (thin-wall lock)") {
  check_slab(false);
}

TEST_CASE("recover: thin_wall_lock outside [0, 1] is refused") {
  GeometryRecoveringOptions g;
  g.side_lock_full = 0.25;
  g.side_lock_free = 0.5;
  g.thin_wall_lock = 1.5;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.thin_wall_lock = -0.1;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.thin_wall_lock = 0.25;
  CHECK_NOTHROW(check_side_lock(g, "test"));
}
