// `whet info FILE|SCENE [--json] [--weld TOL]`: what a model is made of.
#include <iostream>
#include <memory>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/model_info.h"
#include "io/model_io.h"

namespace {

struct InfoArgs {
  std::string input;
  bool json = false;
  std::optional<double> weld;
};

const bool registered = whet::app::register_command("info", [](CLI::App& root) {
  auto args = std::make_shared<InfoArgs>();
  auto* sub = root.add_subcommand("info", "Describe a mesh or scene: patches, topology, non-manifold input, shells, volumes");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl) or scene (.json)")->required();
  sub->add_flag("--json", args->json, "Print the summary as JSON on stdout");
  whet::app::add_weld_option(sub, args->weld);
  sub->callback([args] {
    whet::app::Progress progress;
    progress.status("reading " + args->input);
    whet::LoadOptions opts;
    opts.weld_tolerance_rel = args->weld;
    const whet::LoadedModel model = whet::load_model(args->input, opts);
    progress.status("measuring");
    const whet::ModelInfo info = whet::describe_model(model, args->input);
    progress.clear();
    if (args->json)
      std::cout << whet::model_info_json(info).dump(2) << '\n';
    else
      std::cout << whet::model_info_text(info);
  });
});

}  // namespace
