// Geometry recovering's side lock (RecoverOptions::side_lock_full / side_lock_free): a
// filtered point on a face that is flat at the filter's scale may not be pushed off it by
// the faces of another side. On the
// bundled freeform model at 64^3 (57-degree creases where a curved side meets flat ends)
// the paper's passes pull the side points next to each crease onto the end face's plane,
// so the recovered crease lands 0.4 mean edges outside its true line and the side
// triangles beside it tilt by 15 degrees (docs/recover-notes.md, Known limits).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/noise.h"
#include "kernel/quality_metrics.h"
#include "recover/geometry_recovering.h"
#include "recover/recognition.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recovery_case.h"

namespace {
using namespace whet;

/// A bundled model sampled as the quality harness's mc variants do, at `cells`.
PatchComplex sampled_bundled(const std::string& name, int cells) {
  return PatchComplex::from_soup(test::harness_input(name, {}, cells));
}

}  // namespace

TEST_CASE("recover: the side lock keeps freeform's shallow creases on their true line") {
  const PatchComplex input = sampled_bundled("freeform", 64);
  const MeshSoup input_soup = input.to_soup();
  PatchComplex locked = input, paper = input;
  // the side lock acts in geometry recovering's passes: both runs without the region hold
  // (since session 12 the outcome-checked hold, on by default, keeps freeform's creases out
  // of those passes)
  RecoverOptions lock;
  lock.geometry_hold_check_deg = 0.0;
  const RecoverReport with = recover_sharp_edges(locked, lock);
  RecoverOptions off = lock;
  off.side_lock_free = 0.0;
  const RecoverReport without = recover_sharp_edges(paper, off);
  CHECK(with.geometry.locked_points > 0);
  CHECK(without.geometry.locked_points == 0);
  const MeshSoup truth = test::bundled_truth("freeform");
  QualityOptions q;
  q.samples = 20000;
  const QualityReport q_with = compare_quality(locked.to_soup(), truth, q, &input_soup);
  const QualityReport q_without = compare_quality(paper.to_soup(), truth, q, &input_soup);
  CAPTURE(q_with.f1);
  CAPTURE(q_without.f1);
  CAPTURE(q_with.normal_err_deg);
  CAPTURE(q_without.normal_err_deg);
  CAPTURE(q_with.hausdorff);
  CAPTURE(q_without.hausdorff);
  // Measured at 64^3: f1 0.819 -> 0.942, normal error 2.52 -> 2.31 degrees, hausdorff
  // 0.0059 -> 0.0054 (the input's: 2.17 degrees, 0.0034).
  CHECK(q_without.f1 < 0.9);
  CHECK(q_with.f1 >= 0.92);
  CHECK(q_with.normal_err_deg < q_without.normal_err_deg - 0.1);
  CHECK(q_with.hausdorff < q_without.hausdorff);
  CHECK(q_with.e_mean < q_without.e_mean);
  CHECK(q_with.input->new_flipped == 0);
  CHECK(q_with.input->new_self_intersections == 0);
  CHECK(q_with.input->topology_kept);
  locked.validate();
}

namespace {

/// A folded strip: the plane z = 0 for x <= 0 and a plane turned by `turn_deg` about the
/// y axis for x >= 0, the crease exactly on the grid line x = 0 (no chamfer), spacing h.
PatchComplex folded_strip(double turn_deg, double h, int half_width, int length) {
  const double t = turn_deg * 3.14159265358979323846 / 180.0;
  MeshSoup s;
  const int nx = 2 * half_width + 1;
  for (int j = 0; j <= length; ++j)
    for (int i = -half_width; i <= half_width; ++i) {
      const double u = i * h;
      s.positions.push_back(u <= 0.0 ? Vec3(u, j * h, 0.0) : Vec3(u * std::cos(t), j * h, u * std::sin(t)));
    }
  for (int j = 0; j < length; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      s.triangles.push_back({a, b, d});
      s.triangles.push_back({a, d, c});
    }
  return PatchComplex::from_soup(s);
}

/// Units whose normal is more than `deg` from both faces' normals.
int tilted_units(const HermiteCollection& field, double turn_deg, double deg) {
  const double t = turn_deg * 3.14159265358979323846 / 180.0;
  const Vec3 n0(0.0, 0.0, 1.0), n1(-std::sin(t), 0.0, std::cos(t));
  const double c = std::cos(deg * 3.14159265358979323846 / 180.0);
  int count = 0;
  for (const HermiteUnit& u : field.units())
    if (u.area > 0.0 && std::abs(u.normal.dot(n0)) < c && std::abs(u.normal.dot(n1)) < c) ++count;
  return count;
}

}  // namespace

TEST_CASE("recover: the side lock keeps the points beside a shallow exact crease on their faces") {
  // A 60-degree turn: a point one spacing beside the crease is 0.87 h from the other
  // face's plane, inside the range weight, and the paper's passes pull it off its face.
  const double h = 0.01, turn = 60.0;
  PatchComplex strip = folded_strip(turn, h, 8, 16);
  std::vector<char> sharp(static_cast<std::size_t>(strip.points_size()), 0);
  for (PointId p = 0; p < strip.points_size(); ++p)
    if (std::abs(strip.position(p).x()) <= 2.5 * h) sharp[static_cast<std::size_t>(p)] = 1;
  const BilateralParams params{1.5 * h, 0.5 * h};
  const std::vector<Vec3> before = strip.positions();
  GeometryRecoveringOptions paper, locked;
  locked.side_lock_full = 0.25;
  locked.side_lock_free = 0.5;
  GeometryRecoveringReport rp, rl;
  const HermiteCollection f_paper = recover_geometry(strip, sharp, params, paper, &rp);
  const HermiteCollection f_locked = recover_geometry(strip, sharp, params, locked, &rl);
  CHECK(strip.positions() == before);  // restored bit for bit in both cases
  CHECK(rp.locked_points == 0);
  CHECK(rl.locked_points > 0);
  CAPTURE(tilted_units(f_paper, turn, 1.0));
  CAPTURE(tilted_units(f_locked, turn, 1.0));
  CHECK(tilted_units(f_paper, turn, 1.0) > 0);
  CHECK(tilted_units(f_locked, turn, 0.1) == 0);
}

TEST_CASE("recover: the side lock frees noisy points and checks its limits") {
  MeshSoup soup = sampled_bundled("cylinder", 32).to_soup();
  add_gaussian_noise(soup, NoiseOptions{0.2, 3, false});
  PatchComplex noisy = PatchComplex::from_soup(soup);
  const RecoverReport with = recover_sharp_edges(noisy);
  CHECK(with.noisy);
  CAPTURE(with.geometry.locked_points);
  CAPTURE(with.geometry.filtered_points);
  // Noise makes every surface turn fast at the filter's scale: (almost) nothing is locked.
  CHECK(with.geometry.locked_points * 20 <= with.geometry.filtered_points);

  PatchComplex c = sampled_bundled("cylinder", 24);
  RecoverOptions bad;
  bad.side_lock_full = 0.5;
  bad.side_lock_free = 0.25;
  CHECK_THROWS_AS(recover_sharp_edges(c, bad), InvalidInput);
  bad.side_lock_full = 0.25;
  bad.side_lock_free = 0.5;
  bad.side_lock_cone_deg = 0.0;
  CHECK_THROWS_AS(recover_sharp_edges(c, bad), InvalidInput);
}
