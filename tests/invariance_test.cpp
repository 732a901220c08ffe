// Scale and placement invariance of recover_sharp_edges (issue 11): a sampled model and
// the same model translated, rotated, scaled by 1e-3 and by 1e3 recover to the same
// result up to that transform: the same counts and every output point at the
// transformed position of its counterpart, within 1e-6 of the mean edge length.
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/recover_sharp_edges.h"
#include "tests/hostile_mesh_generators.h"

using namespace whet;

namespace {

struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 offset = Vec3::Zero();
  Vec3 apply(const Vec3& p) const { return scale * (rotation * p) + offset; }
};

struct Recovered {
  RecoverReport report;
  MeshSoup soup;
};

Recovered recover_soup(const MeshSoup& soup) {
  PatchComplex c = PatchComplex::from_soup(soup);
  RecoverOptions options;
  options.rounds = 2;
  Recovered r;
  r.report = recover_sharp_edges(c, options);
  r.soup = c.to_soup();
  return r;
}

void check_invariant(const Similarity& t) {
  const MeshSoup base = hostile::sampled_box(10);
  MeshSoup moved = base;
  for (auto& p : moved.positions) p = t.apply(p);
  const Recovered a = recover_soup(base), b = recover_soup(moved);
  CHECK(b.report.mean_edge == doctest::Approx(a.report.mean_edge * t.scale).epsilon(1e-9));
  CHECK(b.report.sharp_points == a.report.sharp_points);
  CHECK(b.report.output_faces == a.report.output_faces);
  CHECK(b.report.output_points == a.report.output_points);
  CHECK(b.report.post_filtered == a.report.post_filtered);
  REQUIRE(a.soup.positions.size() == b.soup.positions.size());
  REQUIRE(a.soup.triangles == b.soup.triangles);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.soup.positions.size(); ++i)
    worst = std::max(worst, (t.apply(a.soup.positions[i]) - b.soup.positions[i]).norm());
  const double rel = worst / b.report.mean_edge;
  MESSAGE("largest deviation / mean edge: " << rel);
  CHECK(rel < 1e-6);
}

}  // namespace

TEST_CASE("invariance: recover commutes with translation") {
  Similarity t;
  t.offset = Vec3(12.345, -678.9, 0.5);
  check_invariant(t);
}

TEST_CASE("invariance: recover commutes with rotation") {
  Similarity t;
  t.rotation = Eigen::AngleAxisd(1.1, Vec3(-2, 1, 0.5).normalized()).toRotationMatrix();
  check_invariant(t);
}

TEST_CASE("invariance: recover commutes with scaling by 1e-3 and 1e3") {
  for (const double s : {1e-3, 1e3}) {
    CAPTURE(s);
    Similarity t;
    t.scale = s;
    check_invariant(t);
  }
}

TEST_CASE("invariance: recover commutes with a rigid motion at scale 1e-3") {
  Similarity t;
  t.scale = 1e-3;
  t.rotation = Eigen::AngleAxisd(-0.7, Vec3(1, 1, 1).normalized()).toRotationMatrix();
  t.offset = Vec3(0.25, 0.5, -0.125);
  check_invariant(t);
}
