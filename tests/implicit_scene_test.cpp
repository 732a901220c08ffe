// Implicit solids: exact distances of the primitives, booleans, transforms, scene
// priority, and the JSON format (errors name the JSON pointer, round trip).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "io/implicit_scene.h"
#include "kernel/errors.h"
#include "kernel/implicit.h"

using namespace whet;
using nlohmann::json;

TEST_CASE("implicit: primitives give exact signed distances") {
  const Solid box = make_box(Vec3(0, 0, 0), Vec3(2, 1, 1));
  CHECK(evaluate(box, Vec3(1, 0.5, 0.5)) == doctest::Approx(-0.5));
  CHECK(evaluate(box, Vec3(3, 0.5, 0.5)) == doctest::Approx(1.0));
  CHECK(evaluate(box, Vec3(3, 2, 0.5)) == doctest::Approx(std::sqrt(2.0)));  // to the edge
  const Solid rounded = make_box(Vec3(0, 0, 0), Vec3(2, 1, 1), 0.25);
  CHECK(evaluate(rounded, Vec3(3, 2, 0.5)) == doctest::Approx(std::hypot(1.25, 1.25) - 0.25));
  CHECK(evaluate(make_sphere(Vec3(1, 0, 0), 2), Vec3(1, 0, 3)) == doctest::Approx(1.0));
  const Solid cyl = make_cylinder(Vec3(0, 0, 0), Vec3(0, 0, 2), 1.0, 2.0);
  CHECK(evaluate(cyl, Vec3(2, 0, 0)) == doctest::Approx(1.0));
  CHECK(evaluate(cyl, Vec3(0, 0, 3)) == doctest::Approx(2.0));
  CHECK(evaluate(cyl, Vec3(0.5, 0, 0.9)) == doctest::Approx(-0.1));
  CHECK(evaluate(cyl, Vec3(4, 0, 5)) == doctest::Approx(5.0));  // to the rim circle
  const Solid torus = make_torus(Vec3(0, 0, 0), Vec3(0, 0, 1), 2.0, 0.5);
  CHECK(evaluate(torus, Vec3(2, 0, 0)) == doctest::Approx(-0.5));
  CHECK(evaluate(torus, Vec3(0, 0, 0)) == doctest::Approx(1.5));
  CHECK(evaluate(make_half_space(Vec3(0, 0, 2), 2.0), Vec3(5, 5, 3)) == doctest::Approx(2.0));
  const Solid ext = make_extrusion({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, 0.0, 1.0);
  CHECK(evaluate(ext, Vec3(0.2, 0.2, 0.5)) == doctest::Approx(-0.2));
  CHECK(evaluate(ext, Vec3(-1, 0.5, 0.5)) == doctest::Approx(1.0));
  // A revolved rectangle touching the axis is a cylinder, also on the axis itself.
  const Solid rev = make_revolution({Vec2(0, -1), Vec2(1, -1), Vec2(1, 1), Vec2(0, 1)});
  const Solid same = make_cylinder(Vec3::Zero(), Vec3::UnitZ(), 1.0, 2.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    CHECK(evaluate(rev, p) == doctest::Approx(evaluate(same, p)).epsilon(1e-9));
  }
  CHECK(evaluate(rev, Vec3(0, 0, 0.5)) == doctest::Approx(-0.5));
  CHECK(evaluate(rev, Vec3(0, 0, 0.0)) == doctest::Approx(-1.0));
}

TEST_CASE("implicit: booleans, transforms and scene priority") {
  const Solid a = make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Solid hole = make_cylinder(Vec3::Zero(), Vec3::UnitZ(), 0.5, 3.0);
  const Solid d = make_difference({a, hole});
  CHECK(evaluate(d, Vec3(0, 0, 0)) > 0.0);
  CHECK(evaluate(d, Vec3(0.75, 0, 0)) < 0.0);
  // Rigid + uniform scale: distance scales with the transform.
  const Transform t = Transform::uniform_scale(2.0).then(Transform::rotation_deg(Vec3(0, 0, 1), 90.0))
                          .then(Transform::translate(Vec3(10, 0, 0)));
  const Solid moved = transformed(make_box(Vec3(0, 0, 0), Vec3(1, 1, 1)), t);
  // local (0.5,0.5,0.5) -> scale (1,1,1) -> rotate (-1,1,1) -> (9,1,1)
  CHECK(evaluate(moved, Vec3(9, 1, 1)) == doctest::Approx(-1.0));
  CHECK(evaluate(moved, Vec3(9, 1, 4)) == doctest::Approx(2.0));
  const Bounds b = solid_bounds(moved);
  CHECK(b.min.x() == doctest::Approx(8.0));
  CHECK(b.max.y() == doctest::Approx(2.0));
  ImplicitScene s;
  s.materials.push_back({"core", make_sphere(Vec3::Zero(), 0.5)});
  s.materials.push_back({"shell", make_sphere(Vec3::Zero(), 1.0)});
  CHECK(s.label_at(Vec3(0, 0, 0)) == 1);
  CHECK(s.label_at(Vec3(0.75, 0, 0)) == 2);
  CHECK(s.label_at(Vec3(2, 0, 0)) == 0);
  CHECK(s.region_distance(2, Vec3(0.75, 0, 0)) == doctest::Approx(-0.25));
  CHECK(s.region_distance(2, Vec3(0.1, 0, 0)) == doctest::Approx(0.4));  // inside the core: not shell
  CHECK(s.region_distance(0, Vec3(2, 0, 0)) == doctest::Approx(-1.0));
  s.materials.push_back({"core", make_sphere(Vec3::Zero(), 2.0)});
  CHECK_THROWS_WITH_AS(s.check(), doctest::Contains("duplicate"), InvalidInput);
  CHECK_THROWS_AS(make_box(Vec3(0, 0, 0), Vec3(1, 0, 1)), InvalidInput);
  CHECK_THROWS_AS(make_torus(Vec3::Zero(), Vec3::UnitZ(), 0.5, 1.0), InvalidInput);
}

namespace {
std::string error_of(const json& j, const std::string& prefix = "/ground_truth/implicit") {
  try {
    parse_implicit_scene(j, prefix);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("implicit: JSON errors name the JSON pointer") {
  const json good = json::parse(R"({"materials": [
    {"material": "steel", "solid": {"type": "difference", "children": [
        {"type": "box", "min": [0, 0, 0], "max": [2, 1, 1]},
        {"type": "cylinder", "center": [1, 0.5, 0.5], "axis": [0, 0, 1], "radius": 0.2, "height": 3}],
      "transform": {"rotate": {"axis": [1, 1, 0], "angle_deg": 30}, "translate": [1, 2, 3]}}},
    {"material": "alu", "solid": {"type": "sphere", "center": [0, 0, 0], "radius": 0.5}}]})");
  CHECK(error_of(good).empty());
  json j = good;
  j["materials"][0]["solid"]["children"][1]["radius"] = "big";
  CHECK(error_of(j) == "/ground_truth/implicit/materials/0/solid/children/1/radius: expected a number, got string");
  j = good;
  j["materials"][0]["solid"]["children"][0]["colour"] = 1;
  CHECK(error_of(j).rfind("/ground_truth/implicit/materials/0/solid/children/0/colour: unknown key 'colour'", 0) == 0);
  j = good;
  j["materials"][1]["solid"]["type"] = "cone";
  CHECK(error_of(j).rfind("/ground_truth/implicit/materials/1/solid/type: unknown solid type 'cone'", 0) == 0);
  j = good;
  j["materials"][1]["solid"]["radius"] = -1;
  CHECK(error_of(j).rfind("/ground_truth/implicit/materials/1/solid/radius: expected a number > 0", 0) == 0);
  j = good;
  j["materials"][0]["solid"]["children"][0]["max"] = json::array({2, 0, 1});
  CHECK(error_of(j).rfind("/ground_truth/implicit/materials/0/solid/children/0/max/1:", 0) == 0);
  j = good;
  j["materials"][0]["solid"]["transform"]["rotate"]["axis"] = json::array({0, 0});
  CHECK(error_of(j).rfind("/ground_truth/implicit/materials/0/solid/transform/rotate/axis: expected an array of 3", 0) == 0);
  j = good;
  j["materials"][1]["material"] = "steel";
  CHECK(error_of(j).rfind("/ground_truth/implicit/materials/1/material: material 'steel' is listed twice", 0) == 0);
  j = good;
  j["materials"][1].erase("solid");
  CHECK(error_of(j) == "/ground_truth/implicit/materials/1: missing required key 'solid'");
  CHECK(error_of(json::parse(R"({"materials": []})"), "").rfind("/materials: expected at least one", 0) == 0);
  CHECK(error_of(json::parse(R"({"material": []})"), "").rfind("/material: unknown key", 0) == 0);
}

TEST_CASE("implicit: JSON round trip evaluates the same") {
  ImplicitScene s;
  s.materials.push_back({"a", transformed(make_union({make_box(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.1),
                                                      make_torus(Vec3(0, 0, 1), Vec3(1, 0, 1), 0.6, 0.2)}),
                                          Transform::uniform_scale(1.5).then(Transform::rotation_deg(Vec3(1, 2, 3), 40))
                                              .then(Transform::translate(Vec3(0.1, 0.2, 0.3))))});
  s.materials.push_back({"b", make_intersection({make_half_space(Vec3(1, 1, 0), 0.5),
                                                 make_extrusion({Vec2(0, 0), Vec2(2, 0), Vec2(1, 2)}, -1, 1),
                                                 make_revolution({Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1)})})});
  const ImplicitScene back = parse_implicit_scene(implicit_scene_to_json(s));
  REQUIRE(back.materials.size() == 2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 3.0);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    CHECK(back.label_at(p) == s.label_at(p));
    for (std::size_t m = 0; m < 2; ++m)
      CHECK(evaluate(back.materials[m].solid, p) == doctest::Approx(evaluate(s.materials[m].solid, p)).epsilon(1e-9));
  }
}
