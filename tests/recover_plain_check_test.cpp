// Recovery keeps recognition's plain-mollification check on clean input and turns it off
// on noisy input (RecoverOptions::plain_check_on_noisy_input). On a marching-cubes
// cylinder the bilateral copy turns the curved side next to a rim into a crease; without
// the check recovery sharpens it and pulls the rim off its true place.
#include <doctest/doctest.h>

#include <cmath>

#include "kernel/measures.h"
#include "kernel/noise.h"
#include "kernel/quality_metrics.h"
#include "io/mesh_io.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recognition_sampled.h"

namespace {
using namespace whet;

/// The bundled cylinder at `cells`, with Gaussian noise of noise_rel ||e|| when > 0.
PatchComplex sampled_cylinder(int cells, double noise_rel) {
  MeshSoup soup = testmesh::sample_bundled_cylinder(cells);
  if (noise_rel > 0.0) add_gaussian_noise(soup, NoiseOptions{noise_rel, 5, false});
  return PatchComplex::from_soup(soup);
}

/// The recovered cylinder against the bundled ground truth (models/gt/cylinder.obj).
QualityReport against_truth(const PatchComplex& c, const MeshSoup& input) {
  static const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/cylinder.obj");
  QualityOptions q;
  q.samples = 20000;
  return compare_quality(c.to_soup(), truth, q, &input);
}

}  // namespace

TEST_CASE("recover: the plain check puts a clean cylinder's rims where they belong") {
  const PatchComplex input = sampled_cylinder(64, 0.0);
  const MeshSoup input_soup = input.to_soup();
  PatchComplex checked = input, unchecked = input;
  // The far-keel rim planes (rnd10, recover/rim_far_planes.h) put the rims back on their
  // planes with or without the check (f1 1.000 without, 0.997 with): off in both runs so
  // that this compares the check alone.
  RecoverOptions checked_options;
  checked_options.rim_far_planes_move_rel = 0.0;
  const RecoverReport with = recover_sharp_edges(checked, checked_options);
  RecoverOptions paper;
  paper.rim_far_planes_move_rel = 0.0;
  paper.recognition.plain_check_passes = 0;
  const RecoverReport without = recover_sharp_edges(unchecked, paper);
  CHECK_FALSE(with.noisy);
  CHECK(with.recognition.unmarked_by_plain_check > 0);
  CHECK(without.recognition.unmarked_by_plain_check == 0);
  const QualityReport q_with = against_truth(checked, input_soup), q_without = against_truth(unchecked, input_soup);
  CAPTURE(q_with.f1);
  CAPTURE(q_without.f1);
  CAPTURE(q_with.normal_err_deg);
  CAPTURE(q_without.normal_err_deg);
  // Without the check the side next to the rims gets sharp points, and sharpening them
  // pulls the rims off their true place (measured: f1 0.949, normal error 1.08 degrees
  // against the input's 1.62); with it the rims are single-wide where they belong.
  CHECK(q_with.f1 >= 0.99);
  CHECK(q_with.f1 > q_without.f1);
  CHECK(q_with.normal_err_deg < q_without.normal_err_deg);
  CHECK(q_with.input->new_flipped == 0);
  checked.validate();
}

TEST_CASE("recover: the plain check is off on noisy input unless asked for") {
  PatchComplex noisy = sampled_cylinder(40, 0.2), asked = noisy;
  const RecoverReport by_default = recover_sharp_edges(noisy);
  CHECK(by_default.noisy);
  CHECK(by_default.recognition.unmarked_by_plain_check == 0);
  RecoverOptions o;
  o.plain_check_on_noisy_input = true;
  const RecoverReport on = recover_sharp_edges(asked, o);
  CHECK(on.noisy);
  CHECK(on.recognition.unmarked_by_plain_check > 0);
}
