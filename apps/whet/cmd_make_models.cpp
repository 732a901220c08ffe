// `whet make-models -o DIR [--set bundled|unseen|random] [--count N --seed S] [--only NAME] [--stats RES ...]`
// (maintenance, hidden from the help list): regenerates the bundled models (or, with
// --set unseen, the models the bundled set lacks, for bench/models_unseen/; with --set
// random, N random polyhedra and assemblies for robustness sweeps): DIR/NAME.json (scene with the implicit
// description), DIR/gt/NAME.obj (exact ground truth) and DIR/inputs/default_64.obj (the
// default model sampled at 64^3). --stats samples every model at the given resolutions
// and prints triangle counts and times (the table of docs/models.md).
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/atomic_file.h"
#include "io/implicit_scene.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/multi_material.h"
#include "kernel/shape_generators.h"
#include "kernel/shape_generators_random.h"
#include "kernel/shape_generators_unseen.h"

namespace {

struct MakeModelsArgs {
  std::string output;
  std::string only;
  std::string set = "bundled";
  std::vector<int> stats;
  int count = 12;          // --set random
  std::uint64_t seed = 1;  // --set random
};

const std::array<std::array<double, 3>, 6> kPalette{{{0.62, 0.64, 0.68}, {0.85, 0.55, 0.25}, {0.30, 0.55, 0.85},
                                                     {0.45, 0.75, 0.40}, {0.80, 0.35, 0.40}, {0.75, 0.70, 0.35}}};

whet::MeshSoup sample(const whet::ImplicitScene& scene, int res, double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  const whet::Bounds b = whet::scene_bounds(scene);
  const whet::GridSpec spec = whet::grid_for_bounds(b.min, b.max, res);
  whet::MultiMaterialOptions opt;
  opt.label_function = [&](const whet::Vec3& p) { return scene.label_at(p); };
  whet::MeshSoup soup = whet::extract_multi_material(whet::sample_scene_labels(scene, spec), opt);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return soup;
}

const bool registered = whet::app::register_command("make-models", [](CLI::App& root) {
  auto args = std::make_shared<MakeModelsArgs>();
  auto* sub = root.add_subcommand("make-models", "Regenerate the bundled models (maintenance)");
  sub->group("");  // hidden
  whet::app::add_output_option(sub, args->output);
  sub->add_option("--only", args->only, "Only this model");
  sub->add_option("--set", args->set,
                  "Which models: bundled (models/), unseen (bench/models_unseen/) or random (--count, --seed)")
      ->check(CLI::IsMember({"bundled", "unseen", "random"}));
  sub->add_option("--count", args->count, "--set random: how many models")->check(CLI::Range(1, 1000));
  sub->add_option("--seed", args->seed, "--set random: the seed (the same seed gives the same models)");
  sub->add_option("--stats", args->stats, "Also sample every model at these resolutions and print counts/times");
  sub->callback([args] {
    namespace fs = std::filesystem;
    const fs::path dir = args->output;
    fs::create_directories(dir / "gt");
    const bool bundled = args->set == "bundled";
    if (bundled) fs::create_directories(dir / "inputs");
    std::vector<whet::BundledModel> models;
    if (bundled) models = whet::bundled_models();
    else if (args->set == "unseen") models = whet::unseen_models();
    else models = whet::random_models(whet::RandomModelOptions{args->count, args->seed});
    bool found = false;
    for (const whet::BundledModel& m : models) {
      if (!args->only.empty() && m.name != args->only) continue;
      found = true;
      nlohmann::json mats = nlohmann::json::array();
      for (std::size_t i = 0; i < m.scene.materials.size(); ++i) {
        const auto& c = kPalette[i % kPalette.size()];
        mats.push_back({{"name", m.scene.materials[i].name}, {"color", {c[0], c[1], c[2]}}});
      }
      nlohmann::json scene = {{"version", 1},
                              {"description", m.description},
                              {"materials", mats},
                              {"ground_truth",
                               {{"mesh", "gt/" + m.name + ".obj"}, {"implicit", whet::implicit_scene_to_json(m.scene)}}}};
      whet::write_file_atomically(dir / (m.name + ".json"), scene.dump(2) + "\n");
      whet::write_mesh(dir / "gt" / (m.name + ".obj"), m.ground_truth);
      std::cout << m.name << ": ground truth " << m.ground_truth.triangles.size() << " triangles";
      if (bundled && m.name == "default") {
        const whet::MeshSoup in = sample(m.scene, 64, nullptr);
        whet::write_mesh(dir / "inputs" / "default_64.obj", in);
        std::cout << ", inputs/default_64.obj " << in.triangles.size() << " triangles";
      }
      for (int res : args->stats) {
        double seconds = 0.0;
        whet::MultiMaterialReport rep;
        const whet::MeshSoup s = sample(m.scene, res, &seconds);
        std::cout << ", " << res << "^3: " << s.triangles.size() << " triangles " << std::fixed
                  << std::setprecision(2) << seconds << " s" << std::defaultfloat;
      }
      std::cout << '\n';
    }
    if (!found) throw whet::InvalidInput("make-models: no model named '" + args->only + "'");
  });
});

}  // namespace
