// The bundled models: every scene loads, its implicit description parses, its ground
// truth is a valid closed complex whose per-material volumes match the implicit
// description, the checked-in files match the generators, and the multi-material
// models have triple curves when sampled.
#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "io/implicit_scene.h"
#include "io/mesh_io.h"
#include "io/scene.h"
#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/shape_generators.h"

using namespace whet;
namespace fs = std::filesystem;

namespace {
const fs::path kModels = fs::path(WHET_SOURCE_DIR) / "models";

std::map<std::string, double> volumes(const MeshSoup& soup) {
  const MaterialClosure c = material_closure(soup);
  std::map<std::string, double> v;
  for (std::size_t i = 0; i < c.materials.size(); ++i) v[c.materials[i]] = c.signed_volumes[i];
  return v;
}
}  // namespace

TEST_CASE("models: every bundled scene loads and its ground truth is closed with the implicit's volumes") {
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(kModels))
    if (e.path().extension() == ".json") scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  CHECK(scenes.size() >= 11);
  std::size_t multi = 0;
  for (const auto& path : scenes) {
    CAPTURE(path.filename().string());
    const whet::Scene scene = load_scene(path);
    REQUIRE(scene.ground_truth.mesh.has_value());
    REQUIRE(!scene.ground_truth.implicit.is_null());
    const whet::Scene* s = &scene;
    const auto implicit = parse_implicit_scene(s->ground_truth.implicit, "/ground_truth/implicit");
    CHECK_NOTHROW(implicit.check());
    for (const auto& m : implicit.materials) CHECK(scene.material(m.name) != nullptr);
    const MeshSoup gt = read_mesh(*scene.ground_truth.mesh);
    CHECK(fs::file_size(*scene.ground_truth.mesh) < 1500000);
    BuildReport br;
    const PatchComplex pc = PatchComplex::from_soup(gt, &br);
    CHECK_NOTHROW(pc.validate());
    CHECK(pc.num_patches() == static_cast<std::int32_t>(gt.patches.size()));
    CHECK(br.nonmanifold_vertices == 0);
    const MaterialClosure closure = material_closure(gt);
    CHECK(closure.closed());
    if (implicit.materials.size() >= 3) ++multi;
    // Per-material volume of the ground truth against a Monte Carlo estimate from the
    // implicit description (4000 samples in the bounding box: ~3 sigma tolerance).
    const Bounds b = scene_bounds(implicit);
    const double box = (b.max - b.min).prod();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<int> hits(implicit.materials.size() + 1, 0);
    const int n = 4000;
    for (int i = 0; i < n; ++i)
      ++hits[std::size_t(implicit.label_at(b.min + (b.max - b.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)))))];
    const auto vol = volumes(gt);
    for (std::size_t m = 0; m < implicit.materials.size(); ++m) {
      CAPTURE(implicit.materials[m].name);
      const double p = double(hits[m + 1]) / n;
      const double sigma = box * std::sqrt(p * (1 - p) / n);
      CHECK(std::abs(vol.at(implicit.materials[m].name) - p * box) < 3.5 * sigma + 1e-3 * box);
    }
  }
  CHECK(multi >= 3);
}

TEST_CASE("models: checked-in files match the generators and sampling gives triple curves") {
  for (const BundledModel& m : bundled_models()) {
    CAPTURE(m.name);
    const MeshSoup gt = read_mesh(kModels / "gt" / (m.name + ".obj"));
    CHECK(gt.triangles.size() == m.ground_truth.triangles.size());
    const auto a = volumes(gt), b = volumes(m.ground_truth);
    for (const auto& [name, v] : b) CHECK(a.at(name) == doctest::Approx(v).epsilon(1e-5));
    // The implicit scene of the file evaluates like the generator's.
    const whet::Scene scene = load_scene(kModels / (m.name + ".json"));
    const auto implicit = parse_implicit_scene(scene.ground_truth.implicit, "/ground_truth/implicit");
    const Bounds bb = scene_bounds(m.scene);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
      const Vec3 p = bb.min + (bb.max - bb.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
      CHECK(implicit.label_at(p) == m.scene.label_at(p));
    }
    // Sampled coarsely: closed regions, one patch per pair, and where three or more
    // materials (outside included) meet in the ground truth, the sample has common
    // vertices of three patches too.
    const GridSpec spec = grid_for_bounds(bb.min, bb.max, 24);
    MultiMaterialOptions opt;
    opt.label_function = [&](const Vec3& p) { return m.scene.label_at(p); };
    MultiMaterialReport rep;
    const MeshSoup s = extract_multi_material(sample_scene_labels(m.scene, spec), opt, &rep);
    CHECK(material_closure(s).closed());
    if (m.scene.materials.size() >= 2) {
      std::vector<std::set<std::int32_t>> at(s.positions.size());
      for (std::size_t t = 0; t < s.triangles.size(); ++t)
        for (auto v : s.triangles[t]) at[std::size_t(v)].insert(s.triangle_patch[t]);
      std::size_t triple = 0;
      for (const auto& p : at) triple += p.size() >= 3 ? 1 : 0;
      CHECK(triple > 10);
      CHECK(rep.junction_faces > 0);
    }
  }
}

TEST_CASE("models: the default input mesh is a closed multi-material sample") {
  const MeshSoup in = read_mesh(kModels / "inputs" / "default_64.obj");
  CHECK(in.patches.size() == 5);
  CHECK(in.triangles.size() > 5000);
  CHECK(in.triangles.size() < 35000);
  CHECK(material_closure(in).closed());
  const PatchComplex pc = PatchComplex::from_soup(in);
  CHECK_NOTHROW(pc.validate());
  CHECK(pc.num_patches() == 5);
}
