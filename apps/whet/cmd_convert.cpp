// `whet convert IN -o OUT [--weld TOL] [--encoding E]`: any mesh format (or a scene) to
// any mesh format, keeping patches and materials where the target can carry them.
#include <iostream>
#include <memory>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/model_io.h"
#include "kernel/errors.h"

namespace {

struct ConvertArgs {
  std::string input, output, encoding = "binary";
  std::optional<double> weld;
};

const bool registered = whet::app::register_command("convert", [](CLI::App& root) {
  auto args = std::make_shared<ConvertArgs>();
  auto* sub = root.add_subcommand("convert", "Convert between OBJ, OFF, PLY and STL (or a scene to a mesh)");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl) or scene (.json)")->required();
  whet::app::add_output_option(sub, args->output);
  whet::app::add_weld_option(sub, args->weld);
  whet::app::add_encoding_option(sub, args->encoding);
  sub->callback([args] {
    // Refuse an unknown output format before doing any work.
    if (!whet::mesh_format_from_extension(args->output))
      throw whet::IoError(args->output, 0, "unknown output extension '" +
                                               std::filesystem::path(args->output).extension().string() +
                                               "' (expected .obj, .off, .ply or .stl)");
    whet::app::Progress progress;
    progress.status("reading " + args->input);
    whet::LoadOptions opts;
    opts.weld_tolerance_rel = args->weld;
    const whet::LoadedModel model = whet::load_model(args->input, opts);
    if (model.empty())
      throw whet::InvalidInput(args->input + ": the scene has no mesh (implicit-only): sample it first");
    whet::app::print_warnings(model.warnings);
    whet::app::check_outputs(args->output, model.inputs);
    progress.status("writing " + args->output);
    whet::SaveOptions save;
    save.write.encoding = whet::app::parse_encoding(args->encoding);
    save.materials = model.materials;
    const auto warnings = whet::save_model(args->output, model.complex, save);
    progress.clear();
    whet::app::print_warnings(warnings);
  });
});

}  // namespace
