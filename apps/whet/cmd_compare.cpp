// `whet compare RESULT GROUND_TRUTH [--json] [--samples N] [--seed K] [--input ORIGINAL]
// [--threads T] [-o REPORT]`: the quality figures of ../shared/metrics.md (docs/quality.md).
// It measures and does not judge: exit 0 whatever the figures are.
#include <iostream>
#include <memory>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/quality_metrics.h"

namespace {

struct CompareArgs {
  std::string result, ground_truth, input, output;
  bool json = false;
  bool no_self_intersections = false;
  std::size_t samples = whet::QualityOptions{}.samples;
  std::uint64_t seed = whet::QualityOptions{}.seed;
  unsigned threads = 0;
};

const bool registered = whet::app::register_command("compare", [](CLI::App& root) {
  auto args = std::make_shared<CompareArgs>();
  auto* sub = root.add_subcommand("compare", "Measure a mesh against its ground truth (docs/quality.md)");
  sub->add_option("result", args->result, "Mesh to measure (.obj .off .ply .stl)")->required();
  sub->add_option("ground_truth", args->ground_truth, "Ground-truth mesh")->required();
  sub->add_flag("--json", args->json, "Print the figures as one JSON object");
  sub->add_option("--samples", args->samples, "Area samples on each mesh (default 100000)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  sub->add_option("--seed", args->seed, "Seed of the area sampling");
  sub->add_option("--input", args->input,
                  "The original input of the method: report kept topology, new flips and new "
                  "self-intersections");
  sub->add_option("--threads", args->threads, "Worker threads (0 = all cores; figures do not depend on it)");
  sub->add_flag("--no-self-intersections", args->no_self_intersections,
                "Skip the exact self-intersection count (reported as 0)");
  whet::app::add_output_option(sub, args->output, false)
      ->description("Also write the report (table, or JSON with --json) to this file");
  sub->callback([args] {
    whet::app::Progress progress;
    progress.status("reading " + args->result);
    const whet::MeshSoup result = whet::read_mesh(args->result);
    progress.status("reading " + args->ground_truth);
    const whet::MeshSoup gt = whet::read_mesh(args->ground_truth);
    std::optional<whet::MeshSoup> original;
    if (!args->input.empty()) {
      progress.status("reading " + args->input);
      original = whet::read_mesh(args->input);
    }
    whet::QualityOptions opts;
    opts.samples = args->samples;
    opts.seed = args->seed;
    opts.threads = args->threads;
    opts.count_self_intersections = !args->no_self_intersections;
    progress.status("measuring");
    whet::QualityReport report;
    try {
      report = whet::compare_quality(result, gt, opts, original ? &*original : nullptr);
    } catch (const whet::InvalidInput& e) {
      throw whet::InvalidInput(args->result + " vs " + args->ground_truth + ": " + e.what());
    }
    progress.clear();
    const std::string text =
        args->json ? whet::quality_report_json(report) + "\n" : whet::quality_report_table(report);
    std::cout << text;
    if (!args->output.empty()) whet::write_file_atomically(args->output, text);
  });
});

}  // namespace
