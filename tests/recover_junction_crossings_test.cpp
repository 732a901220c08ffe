// VertexSharpen's junction crossings undone in the rounds (RecoverOptions::
// sharpen_undo_junction_crossings, undo_crossing_moves with between_patches_only;
// session 11, task flpb11, issue 7's no-new-self-intersection guarantee in the
// other-samplers sweep).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "io/model_io.h"
#include "kernel/grid.h"
#include "kernel/material_fields.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"

using namespace whet;

TEST_CASE("recover: no new self-intersection at mm_l_bracket's junctions, rotated 17 degrees at 64^3 (the sweep's mc64r)") {
  // The input of bench/other_samplers.sh's mc64r variant (bench/sampler_variants --res 64
  // --rotate 1,2,3,17): the ground truth rotated about its box centre, per-material
  // distance fields on a 64-cell grid with a 3-cell margin, multi-material marching
  // cubes; written and read back as the sweep does.
  const std::string gt_path = std::string(WHET_SOURCE_DIR) + "/models/gt/mm_l_bracket.obj";
  const LoadedModel model = load_model(gt_path);
  MeshSoup gt = model.complex.to_soup();
  REQUIRE(gt.labelled());
  const BoundingBox bb0 = bounding_box(gt);
  const Vec3 centre = 0.5 * (bb0.min + bb0.max);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(17.0 * std::numbers::pi / 180.0, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (Vec3& p : gt.positions) p = centre + R * (p - centre);
  const BoundingBox bb = bounding_box(gt);
  const GridSpec spec = grid_for_bounds(bb.min, bb.max, 64, 3);
  const MaterialFields f = material_distance_fields(gt, material_priority(gt), spec);
  const MeshSoup sampled = extract_multi_material(f.labels, f.fields, MultiMaterialOptions{});
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "whet_recover_junction_crossings_mm_l_bracket_mc64r.obj";
  SaveOptions save;
  save.materials = model.materials;
  save_model(file, PatchComplex::from_soup(sampled), save);
  const MeshSoup input = weld_exact(load_model(file).complex.to_soup());
  std::filesystem::remove(file);

  auto new_pairs = [&](bool undo, RecoverReport* rep_out) {
    PatchComplex c = PatchComplex::from_soup(input);
    RecoverOptions o;
    o.sharpen_undo_junction_crossings = undo;
    const RecoverReport rep = recover_sharp_edges(c, o);
    CHECK(rep.topology_unchanged);
    if (rep_out) *rep_out = rep;
    QualityOptions q;
    q.samples = 20000;
    const QualityReport r = compare_quality(c.to_soup(), gt, q, &input);
    REQUIRE(r.input.has_value());
    CHECK(r.input->new_flipped == 0);
    CHECK(r.f1 > 0.99);
    return r.input->new_self_intersections;
  };
  // Without: patch 0's sheet and patch 3's, one plane on either side of a junction, slid
  // over each other by round 1's VertexSharpen (7 pairs); the untangling leaves one.
  CHECK(new_pairs(false, nullptr) == 1);
  RecoverReport rep;
  CHECK(new_pairs(true, &rep) == 0);
  REQUIRE(!rep.rounds.empty());
  CHECK(rep.rounds.front().sharpen_crossings_undone > 0);
}
