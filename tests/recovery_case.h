#pragma once
// The set-up most recovery tests share: a bundled or unseen model sampled exactly as the
// quality harness (or the other-samplers sweep) samples it, recovered with some options,
// and measured against its ground truth as the harness measures it. A test that pins a
// harness or sweep figure ("1 new flipped triangle without the rule, 0 with it") then
// reproduces that figure, not a look-alike.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "io/mesh_io.h"
#include "io/model_io.h"
#include "kernel/grid.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"
#include "kernel/shape_generators.h"
#include "kernel/shape_generators_random.h"
#include "kernel/shape_generators_unseen.h"
#include "recover/recover_sharp_edges.h"

namespace whet::test {

/// The ground truth of a bundled model (models/gt/NAME.obj).
inline MeshSoup bundled_truth(const std::string& name) {
  return read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/" + name + ".obj");
}

/// The ground truth of an unseen model (bench/models_unseen/gt/NAME.obj).
inline MeshSoup unseen_truth(const std::string& name) {
  return read_mesh(std::string(WHET_SOURCE_DIR) + "/bench/models_unseen/gt/" + name + ".obj");
}

/// The scene of the bundled (or, with `unseen`, the unseen) model called `name`.
inline ImplicitScene model_scene(const std::string& name, bool unseen = false) {
  const std::vector<BundledModel> models = unseen ? unseen_models() : bundled_models();
  const auto it = std::find_if(models.begin(), models.end(), [&](const BundledModel& m) { return m.name == name; });
  REQUIRE_MESSAGE(it != models.end(), "no " << (unseen ? "unseen" : "bundled") << " model " << name);
  return it->scene;
}

/// Random model `name` of `whet make-models --set random --count 12 --seed SEED` (the
/// quality harness's random sets).
inline BundledModel random_model(unsigned seed, const std::string& name) {
  const std::vector<BundledModel> models = random_models(RandomModelOptions{12, seed});
  const auto it = std::find_if(models.begin(), models.end(), [&](const BundledModel& m) { return m.name == name; });
  REQUIRE_MESSAGE(it != models.end(), "no random model " << name << " of seed " << seed);
  return *it;
}

/// A random model as the quality harness's rounded64 variant samples it (rounded marching
/// cubes at `cells`).
inline MeshSoup rounded_input(const BundledModel& m, int cells = 64) {
  ResamplingOptions rounded;
  rounded.rounded = true;
  return resample_scene(m.scene, cells, rounded);
}

/// The quality harness's input of a model: `cells` 64 with marching cubes is its mc64,
/// `rounded` its rounded64, SurfaceNets its sn64 (noise64 adds add_gaussian_noise, seed 1).
inline MeshSoup harness_input(const std::string& name, const ResamplingOptions& sampling = {}, int cells = 64,
                              bool unseen = false) {
  return resample_scene(model_scene(name, unseen), cells, sampling);
}

/// One of bench/other_samplers.sh's inputs, made as bench/sampler_variants makes it: the
/// bundled ground truth rotated by `angle_deg` about `axis` through its box centre, its
/// signed distance (per material) on `cells` cells with a 3-cell margin, extracted, then
/// written as OBJ and read back with exact welding as `whet recover` reads it.
struct SweepInput {
  MeshSoup truth;  ///< the (rotated) ground truth the result is compared with
  MeshSoup input;
};
inline SweepInput sweep_input(const std::string& name, int cells, const ResamplingOptions& sampling,
                              const Vec3& axis = Vec3::UnitZ(), double angle_deg = 0.0,
                              const Vec3& shift_cells = Vec3::Zero()) {
  const LoadedModel model = load_model(std::string(WHET_SOURCE_DIR) + "/models/gt/" + name + ".obj");
  SweepInput out;
  out.truth = model.complex.to_soup();
  REQUIRE(out.truth.labelled());
  const BoundingBox bb0 = bounding_box(out.truth);
  const Vec3 centre = 0.5 * (bb0.min + bb0.max);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle_deg * std::numbers::pi / 180.0, axis.normalized()).toRotationMatrix();
  for (Vec3& p : out.truth.positions) p = centre + R * (p - centre);
  const BoundingBox bb = bounding_box(out.truth);
  GridSpec grid = grid_for_bounds(bb.min, bb.max, cells, 3);
  grid.origin += shift_cells * grid.spacing;  // the sweep's shifted grids (mc64s: 0.37, 0.21, 0.5)
  const MeshSoup sampled = resample_labelled_mesh(out.truth, grid, sampling);
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("whet_sweep_input_" + name + "_" + std::to_string(::getpid()) + ".obj");
  SaveOptions save;
  save.materials = model.materials;
  save_model(file, PatchComplex::from_soup(sampled), save);
  out.input = weld_exact(load_model(file).complex.to_soup());
  std::filesystem::remove(file);
  std::filesystem::remove(std::filesystem::path(file).replace_extension(".mtl"));
  return out;
}

/// A recovered input and its figures against the truth, as the harness measures them.
struct Recovered {
  PatchComplex complex;
  RecoverReport report;
  QualityReport quality;  ///< quality.input holds the new flipped / self-intersecting counts
};

/// `input` against `truth` as the harness measures it (`samples` area samples, no
/// self-intersection count): the reference a recovered result's figures are divided by.
inline QualityReport input_quality(const MeshSoup& input, const MeshSoup& truth, int samples = 20000) {
  QualityOptions q;
  q.samples = samples;
  q.count_self_intersections = false;
  return compare_quality(input, truth, q);
}

/// `input` recovered with `options` and compared with `truth` (`samples` area samples:
/// the harness's 20000 by default; the input is passed so new flips are counted).
inline Recovered recover_and_compare(const MeshSoup& input, const MeshSoup& truth, const RecoverOptions& options = {},
                                     int samples = 20000) {
  Recovered r;
  r.complex = PatchComplex::from_soup(input);
  r.report = recover_sharp_edges(r.complex, options);
  QualityOptions q;
  q.samples = samples;
  r.quality = compare_quality(r.complex.to_soup(), truth, q, &input);
  REQUIRE(r.quality.input.has_value());
  return r;
}

/// The unit right triangle as a one-patch complex: an input for option checks.
inline PatchComplex one_triangle_complex() {
  MeshSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  soup.triangles = {{0, 1, 2}};
  return PatchComplex::from_soup(soup);
}

}  // namespace whet::test
