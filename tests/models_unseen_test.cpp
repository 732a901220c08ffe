// The unseen models (kernel/shape_generators_unseen.h, bench/models_unseen/): exact,
// closed ground truths that agree with their implicit scenes and with the checked-in
// files, and that have the feature angles their descriptions claim.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "io/implicit_scene.h"
#include "io/mesh_io.h"
#include "io/scene.h"
#include "kernel/errors.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/shape_generators_unseen.h"
#include "tests/model_checks.h"

using namespace whet;
namespace fs = std::filesystem;

namespace {
const fs::path kUnseen = fs::path(WHET_SOURCE_DIR) / "bench" / "models_unseen";

// Turns (degrees, rounded to 0.1) of the ground-truth edges that turn by more than 5 degrees.
std::set<double> edge_turns(const MeshSoup& s) {
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<Vec3>> normals;
  for (const Tri& t : s.triangles) {
    const Vec3& a = s.positions[std::size_t(t[0])];
    const Vec3 n = (s.positions[std::size_t(t[1])] - a).cross(s.positions[std::size_t(t[2])] - a).normalized();
    for (int e = 0; e < 3; ++e) {
      const std::int32_t u = t[std::size_t(e)], v = t[std::size_t((e + 1) % 3)];
      normals[{std::min(u, v), std::max(u, v)}].push_back(n);
    }
  }
  std::set<double> turns;
  for (const auto& [e, ns] : normals) {
    if (ns.size() != 2) continue;
    const double deg = std::acos(std::clamp(ns[0].dot(ns[1]), -1.0, 1.0)) * 180.0 / M_PI;
    if (deg > 5.0) turns.insert(std::round(deg * 10.0) / 10.0);
  }
  return turns;
}
}  // namespace

TEST_CASE("models: unseen ground truths are closed, match their implicit scenes and the checked-in files") {
  const auto models = unseen_models();
  CHECK(models.size() == 6);
  for (const BundledModel& m : models) {
    CAPTURE(m.name);
    test::check_model_agrees(m);
    const Bounds b = scene_bounds(m.scene);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // The checked-in files are the generator's.
    const MeshSoup file_gt = read_mesh(kUnseen / "gt" / (m.name + ".obj"));
    CHECK(file_gt.triangles.size() == m.ground_truth.triangles.size());
    const whet::Scene scene = load_scene(kUnseen / (m.name + ".json"));
    const auto implicit = parse_implicit_scene(scene.ground_truth.implicit, "/ground_truth/implicit");
    for (int i = 0; i < 200; ++i) {
      const Vec3 p = b.min + (b.max - b.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
      CHECK(implicit.label_at(p) == m.scene.label_at(p));
    }
  }
}

TEST_CASE("models: unseen ground truths have the edge turns their descriptions claim") {
  std::map<std::string, std::set<double>> turns;
  for (const BundledModel& m : unseen_models()) turns[m.name] = edge_turns(m.ground_truth);
  CHECK(turns["knife_wedge"] == std::set<double>{90.0, 100.0, 120.0, 140.0});
  CHECK(turns["shallow_prism"] == std::set<double>{30.0, 40.0, 55.0, 60.0, 85.0, 90.0});
  const std::set<double>& pyr = turns["pyramid"];
  REQUIRE(pyr.size() == 2);
  CHECK(*pyr.begin() == doctest::Approx(73.7).epsilon(0.002));  // side edges
  CHECK(*pyr.rbegin() == doctest::Approx(122.0).epsilon(0.002));  // base edges
  const std::set<double>& slant = turns["slant_cylinder"];
  CHECK(*slant.rbegin() == doctest::Approx(125.0).epsilon(0.001));  // acute end of the ellipse
  CHECK(slant.count(90.0) == 1);  // the bottom circle
  // The elliptic rim turns by 55 degrees at its shallow end, by nothing less above 5 degrees.
  CHECK(*slant.begin() == doctest::Approx(55.0).epsilon(0.001));
}

TEST_CASE("models: convex_polyhedron_mesh refuses an unbounded or empty set of planes") {
  // Three planes of a cube corner and a fourth parallel to one: unbounded.
  CHECK_THROWS_AS(convex_polyhedron_mesh({{Vec3(1, 0, 0), 1.0}, {Vec3(0, 1, 0), 1.0}, {Vec3(0, 0, 1), 1.0},
                                          {Vec3(1, 0, 0), 2.0}},
                                         "steel"),
                  InvalidInput);
  // Empty: x <= -1 and -x <= -1.
  std::vector<UnseenHalfSpace> empty{{Vec3(1, 0, 0), -1.0}, {Vec3(-1, 0, 0), -1.0}, {Vec3(0, 1, 0), 1.0},
                                     {Vec3(0, -1, 0), 1.0}, {Vec3(0, 0, 1), 1.0}, {Vec3(0, 0, -1), 1.0}};
  CHECK_THROWS_AS(convex_polyhedron_mesh(empty, "steel"), InvalidInput);
}
