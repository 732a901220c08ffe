// `whet recover IN -o OUT [options] [--report R.json]`: bilateral recovering of sharp
// edges (the paper's whole method, recover/recover_sharp_edges.h) on a mesh file or a
// scene with mesh patches. Progress on stderr once the job has run for a second, a short
// summary on stdout, and optionally a JSON report (parameters, counts and seconds per
// step, sharp edges, topology check).
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/atomic_file.h"
#include "io/model_io.h"
#include "io/recover_options_json.h"
#include "kernel/errors.h"
#include "recover/recover_option_table.h"
#include "recover/recover_sharp_edges.h"
#include "recover/recover_timings.h"

namespace {

struct RecoverArgs {
  std::string input, output, report;
  std::optional<double> weld;
  whet::RecoverOptions options;
  std::string post_filter = "auto";
  std::string geometry_hold = "check";  ///< off, check (outcome-checked, frf11; the default since kgt12) or DEG (forced)
  double geometry_hold_check_deg = 70.0;  ///< --geometry-hold-check
  bool quiet = false;
};

nlohmann::json topology_json(const std::vector<whet::PatchTopology>& t) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : t)
    a.push_back({{"vertices", p.vertices}, {"edges", p.edges}, {"faces", p.faces},
                 {"euler_characteristic", p.euler_characteristic},
                 {"boundary_loops", p.boundary_loops}, {"components", p.components},
                 {"genus", p.genus}});
  return a;
}

// One EdgeCollapse's counts (the rounds, the final clean-up and the needle collapse).
nlohmann::json collapse_json(const whet::EdgeCollapseReport& c) {
  return {{"candidates", c.candidates},
          {"collapsed", c.collapsed},
          {"refused_topology", c.refused_topology},
          {"refused_flip", c.refused_flip},
          {"refused_intersection", c.refused_intersection}};
}

nlohmann::json report_json(const RecoverArgs& args, const whet::RecoverReport& r,
                           const whet::LoadedModel& model) {
  const auto& o = args.options;
  nlohmann::json j;
  j["input"] = args.input;
  j["output"] = args.output;
  j["warnings"] = r.warnings;
  // The option table's entries (io/recover_options_json.h); the automatic ones as what
  // they stand for, and what is not in the table.
  nlohmann::json& p = j["parameters"] = whet::recover_options_json(o);
  p["keel_collapse_rel"] = whet::keel_collapse_rel(o);
  p["edge_ring_passes"] = whet::edge_ring_passes(o);
  p["boundary_hold_rings"] = whet::boundary_hold_rings(o);
  p["post_filter"] = args.post_filter;
  p["mean_edge"] = r.mean_edge;
  p["sigma_c"] = r.params.sigma_c;
  p["sigma_s"] = r.params.sigma_s;
  j["slivers"] = {{"max_edge_rel", o.slivers.max_edge_rel},
                  {"candidates", r.slivers.candidates}, {"collapsed", r.slivers.collapsed},
                  {"refused_topology", r.slivers.refused_topology},
                  {"refused_flip", r.slivers.refused_flip},
                  {"refused_intersection", r.slivers.refused_intersection},
                  {"caps_split", r.slivers.caps_split},
                  {"final", {{"caps_split", r.final_slivers.caps_split},
                             {"candidates", r.final_slivers.candidates},
                             {"collapsed", r.final_slivers.collapsed},
                             {"refused_topology", r.final_slivers.refused_topology},
                             {"refused_flip", r.final_slivers.refused_flip},
                             {"refused_intersection", r.final_slivers.refused_intersection},
                             {"apexes_collapsed", r.final_slivers.apexes_collapsed}}}};  // tg18
  j["edge_ring"] = {{"candidates", r.edge_ring.candidates}, {"curved", r.edge_ring.curved},
                    {"moves", r.edge_ring.moves}, {"clamped", r.edge_ring.clamped},
                    {"blocked", r.edge_ring.blocked},
                    {"crossings_undone", r.edge_ring.crossings_undone},
                    {"held_guard_undone", r.edge_ring_held_undone},
                    {"inward_held", r.edge_ring.inward_held}};  // ff16
  // EdgeCollapse after the final sliver clean-up, and the clean-up of what it left.
  j["needle_collapse"] = collapse_json(r.needle_collapse);
  j["needle_collapse"]["slivers_collapsed"] = r.needle_slivers.collapsed;
  j["rim_far_planes"] = {{"edge_points", r.rim_far_planes.edge_points}, {"fitted", r.rim_far_planes.fitted},
                         {"moves", r.rim_far_planes.moves}, {"clamped", r.rim_far_planes.clamped},
                         {"blocked", r.rim_far_planes.blocked}, {"planned", r.rim_far_planes.planned},
                         {"mean_move_rel", r.rim_far_planes.mean_move},
                         {"one_sided", r.rim_far_planes.one_sided},
                         {"gap_filled", r.rim_far_planes.gap_filled},
                         {"spurs_pruned", r.rim_far_planes.spurs_pruned}};
  j["corner_far_planes"] = {{"corners", r.corner_far_planes.corners},
                            {"planned", r.corner_far_planes.corners_planned},
                            {"chain_points", r.corner_far_planes.corner_chain_points},
                            {"moves", r.corner_far_planes.moves}, {"clamped", r.corner_far_planes.clamped},
                            {"blocked", r.corner_far_planes.blocked}};
  j["keel_collapse"] = {{"candidates", r.keel_collapse.candidates},
                        {"collapsed", r.keel_collapse.collapsed},
                        {"refused_topology", r.keel_collapse.refused_topology},
                        {"refused_flip", r.keel_collapse.refused_flip},
                        {"refused_intersection", r.keel_collapse.refused_intersection},
                        {"bent", r.keel_collapse.bent},
                        {"refused_fold", r.keel_collapse.refused_fold},
                        {"refused_side", r.keel_collapse.refused_side},
                        {"refused_turn", r.keel_collapse.refused_turn},
                        {"slid", r.keel_collapse.slid}};
  j["recognition"] = {{"sharp_points", r.sharp_points},
                      {"sharp_region_edges", r.sharp_region_edges},
                      {"sharp_region_faces", r.sharp_region_faces},
                      {"held_near_boundary", r.held_near_boundary},
                      {"held_isolated_corners", r.held_isolated_corners},
                      {"unmarked_by_area", r.recognition.unmarked_by_area},
                      {"unmarked_by_plain_check", r.recognition.unmarked_by_plain_check},
                      {"degenerate_faces", r.recognition.degenerate_faces}};
  j["geometry_recovering"] = {{"passes", r.geometry.passes},
                              {"filtered_points", r.geometry.filtered_points},
                              {"locked_points", r.geometry.locked_points},
                              {"sliding_points", r.geometry.sliding_points},
                              {"held_points", r.geometry.held_points},
                              {"max_displacement", r.geometry.max_displacement},
                              {"mean_displacement", r.geometry.mean_displacement}};
  j["hold_check"] = {{"candidate_regions", r.hold_check.candidate_regions},
                     {"held_regions", r.hold_check.held_regions},
                     {"rejected_regions", r.hold_check.rejected_regions},
                     {"held_points", r.hold_check.held_points},
                     {"pooled_ratio", r.hold_check.pooled_ratio},
                     {"gated_regions", r.hold_check.gated_regions},
                     {"right_share", r.hold_check.right_share}};
  j["rim_cut_guard"] = {{"moved", r.rim_cut_guard.moved},  // ca17
                        {"clamped", r.rim_cut_guard.clamped},
                        {"kept", r.rim_cut_guard.kept}};
  j["fold_collapse"] = {{"folds_before", r.fold_collapse.folds_before},  // sf16
                        {"folds_after", r.fold_collapse.folds_after},
                        {"collapsed", r.fold_collapse.collapsed}};
  j["shared_point_retry"] = {{"crossings_first", r.shared_point_retry.crossings_first},  // kw17
                             {"retried", r.shared_point_retry.retried},
                             {"crossings_retry", r.shared_point_retry.crossings_retry},
                             {"self_intersections_first", r.shared_point_retry.self_intersections_first},
                             {"self_intersections_retry", r.shared_point_retry.self_intersections_retry},
                             {"kept", r.shared_point_retry.kept},
                             {"seconds_counts", r.shared_point_retry.seconds_counts},  // rt18
                             {"seconds_retry", r.shared_point_retry.seconds_retry}};
  j["slot_hold"] = {{"candidate_slots", r.slot_hold.candidate_slots},  // sw15
                    {"held_slots", r.slot_hold.held_slots},
                    {"candidate_points", r.slot_hold.candidate_points},
                    {"held_points", r.slot_hold.held_points},
                    {"max_share", r.slot_hold.max_share},
                    {"candidates", nlohmann::json::array()}};
  for (const whet::SlotCandidate& c : r.slot_hold.candidates)
    j["slot_hold"]["candidates"].push_back({{"points", c.points},
                                            {"wall_points", c.wall_points},
                                            {"collapsed", c.collapsed},
                                            {"share", c.share},
                                            {"median_gap_rel", c.median_gap_rel},
                                            {"held", c.held}});
  j["corner_refit"] = {{"corners", r.corner_refit.corners},  // kd20
                       {"faces", r.corner_refit.faces},
                       {"units", r.corner_refit.units},
                       {"offset_faces", r.corner_refit.offset_faces},  // session 23
                       {"offset_partial", r.corner_refit.offset_partial},  // session 24
                       {"offset_units", r.corner_refit.offset_units}};
  j["relaxation"] = {{"passes", r.relaxation.passes}, {"moves", r.relaxation.moves},
                     {"clamped", r.relaxation.clamped}};
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& rr : r.rounds)
    rounds.push_back({{"sharpen", {{"moves", rr.sharpen.moves}, {"clamped", rr.sharpen.clamped},
                                   {"blocked", rr.sharpen.blocked},
                                   {"own_side", rr.sharpen.own_side},
                                   {"flat_capped", rr.sharpen.flat_capped},
                                   {"last_max_step", rr.sharpen.last_max_step},
                                   {"junction_crossings_undone", rr.sharpen_crossings_undone}}},
                      {"slicing", {{"caps", rr.slicing.caps}, {"sliced", rr.slicing.sliced}}},
                      {"keel_needles", rr.keel_needles},
                      {"collapse", collapse_json(rr.collapse)}});
  j["rounds"] = rounds;
  // The MeshSlicing and EdgeCollapse after the final VertexSharpen.
  j["cleanup"] = {{"slicing", {{"caps", r.cleanup.slicing.caps}, {"sliced", r.cleanup.slicing.sliced}}},
                  {"collapse", collapse_json(r.cleanup.collapse)}};
  j["final_sharpen"] = {{"moves", r.final_sharpen.moves}, {"clamped", r.final_sharpen.clamped},
                        {"blocked", r.final_sharpen.blocked},
                        {"own_side", r.final_sharpen.own_side},
                        {"flat_capped", r.final_sharpen.flat_capped}};
  j["untangle"] = {{"pairs_before", r.untangle.pairs_before},
                   {"pairs_after", r.untangle.pairs_after}, {"moves", r.untangle.moves},
                   {"unfold", {{"folded_before", r.untangle.unfold.folded_before},
                               {"folded_after", r.untangle.unfold.folded_after},
                               {"moves", r.untangle.unfold.moves}}}};
  j["post_filter"] = {{"noise_deg", r.noise_deg}, {"noisy", r.noisy}, {"applied", r.post_filtered},
                      {"moved", r.post_filter.moved}, {"crossings_undone", r.post_filter_crossings_undone}};
  j["counts"] = {{"input_points", r.input_points}, {"input_faces", r.input_faces},
                 {"output_points", r.output_points}, {"output_faces", r.output_faces},
                 {"patches", model.complex.num_patches()}};
  j["sharp_edges"] = {{"input", r.input_sharp_edges}, {"output", r.output_sharp_edges}};
  j["topology"] = {{"unchanged", r.topology_unchanged}, {"valid", r.valid},
                   {"input", topology_json(r.input_topology)},
                   {"output", topology_json(r.output_topology)}};
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& g : r.scale_groups)
    groups.push_back({{"mean_edge", g.mean_edge}, {"input_faces", g.input_faces},
                      {"output_faces", g.output_faces}, {"sharp_points", g.sharp_points},
                      {"output_sharp_edges", g.output_sharp_edges},
                      {"slivers_collapsed", g.slivers_collapsed}, {"noisy", g.noisy},
                      {"post_filtered", g.post_filtered}});
  j["scale_groups"] = groups;
  j["seconds"] = nlohmann::json::object();  // rt18: every step time, one list with whet batch's
  for (const auto& [key, value] : whet::timing_entries(r.seconds)) j["seconds"][key] = value;
  return j;
}

// One flag of the option table: its help and its check (whet::cli_check: from the range
// unless the entry states the CLI's own); a boolean takes a value unless it is a bare flag.
template <class T>
void add_table_option(CLI::App* sub, const whet::RecoverOptionSpec& spec, T& field) {
  using Kind = whet::CliCheck::Kind;
  const std::string flag(spec.flag), help(spec.help);
  const whet::CliCheck check = whet::cli_check(spec);
  if constexpr (std::is_same_v<T, bool>) {
    if (check.kind == Kind::Flag) sub->add_flag(flag, field, help);
    else sub->add_option(flag, field, help);
  } else {
    CLI::Option* opt = sub->add_option(flag, field, help);
    switch (check.kind) {
      case Kind::Positive: opt->check(whet::app::kPositive); break;
      case Kind::NonNegative: opt->check(whet::app::kNonNegative); break;
      case Kind::Range:  // typed like the member, so --help shows INT or FLOAT as before
        if constexpr (std::is_integral_v<T>) opt->check(CLI::Range(static_cast<T>(check.min), static_cast<T>(check.max)));
        else opt->check(CLI::Range(check.min, check.max));
        break;
      default: break;
    }
  }
}

// Every flag of the option table in its order; after[flag] runs right after that flag.
void add_table_options(CLI::App* sub, whet::RecoverOptions& o,
                       const std::map<std::string_view, std::function<void()>>& after) {
  for (const whet::RecoverOptionSpec& spec : whet::recover_option_table()) {
    if (spec.flag.empty()) continue;
    whet::visit_option(o, spec, [&](auto& field) { add_table_option(sub, spec, field); });
    if (const auto it = after.find(spec.flag); it != after.end()) it->second();
  }
}

const bool registered = whet::app::register_command("recover", [](CLI::App& root) {
  auto args = std::make_shared<RecoverArgs>();
  auto* sub = root.add_subcommand(
      "recover", "Recover single-wide sharp edges and corners (bilateral recovering, Sec. 3-4)");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl) or scene (.json)")->required();
  whet::app::add_output_option(sub, args->output);
  sub->add_option("--report", args->report, "Write a JSON report of the run to this file");
  whet::app::add_weld_option(sub, args->weld);
  auto& o = args->options;
  // The option table's flags in its order (recover/recover_option_table.h), and at their
  // places the flags it does not hold (an enum's strings, two members set by one choice,
  // the nested sliver clean-up's limit).
  const std::map<std::string_view, std::function<void()>> after = {
      {"--alpha", [&] {
        sub->add_option("--post-filter", args->post_filter,
                        "Post-filter on the non-sharp vertices: auto (when noisy), on, off")
            ->check(CLI::IsMember({"auto", "on", "off"}));
        }},
      {"--noise-threshold", [&] {
        sub->add_option("--sliver-edge", o.slivers.max_edge_rel,
                        "Collapse sampler slivers: edges shorter than this x mean edge, before anything "
                        "else (default 0.05, 0 = off)")
            ->check(whet::app::kNonNegative);
        }},
      {"--straddle-wide", [&] {
        sub->add_option("--geometry-hold", args->geometry_hold,
                        "Geometry recovering's region hold: check (default: a sharp region turning by at "
                        "most --geometry-hold-check degrees keeps its input faces as units where an outcome check "
                        "shows they form its crease and its far keel shows no right angle), off, or DEG (forced: every region turning by at most DEG is "
                        "held, fewer passes up to 85 degrees; for inputs sampled as creases; 0 = off)")
            ->check([](const std::string& v) -> std::string {
              if (v == "check" || v == "off") return "";
              try {
                std::size_t used = 0;
                const double d = std::stod(v, &used);
                if (used == v.size() && d >= 0.0 && d <= 84.0) return "";
              } catch (const std::exception&) {
              }
              return "must be off, check or a number in [0, 84], got " + v;
            });
        sub->add_option("--geometry-hold-check", args->geometry_hold_check_deg,
                        "With --geometry-hold check: the largest median turn (degrees) of a candidate region "
                        "(default 70)")
            ->check(CLI::Range(0.0, 180.0));
        }}};
  add_table_options(sub, o, after);
  sub->add_flag("-q,--quiet", args->quiet, "No summary on stdout");
  sub->callback([args] {
    const auto t0 = std::chrono::steady_clock::now();
    auto& opt = args->options;
    if (args->geometry_hold == "check") {
      opt.geometry_hold_check_deg = args->geometry_hold_check_deg;  // outcome-checked (frf11)
      opt.geometry_hold_turn_full_deg = 0.0;
    } else if (args->geometry_hold == "off") {
      opt.geometry_hold_check_deg = 0.0;  // the paper's passes everywhere
    } else {
      opt.geometry_hold_turn_full_deg = std::stod(args->geometry_hold);  // forced; 0 = off
    }
    opt.post_filter = args->post_filter == "on"    ? whet::PostFilter::Always
                      : args->post_filter == "off" ? whet::PostFilter::Never
                                                   : whet::PostFilter::Automatic;
    whet::LoadOptions load;
    load.weld_tolerance_rel = args->weld;
    whet::LoadedModel model = whet::load_model(args->input, load);
    whet::app::print_warnings(model.warnings);
    if (model.empty())
      throw whet::InvalidInput(args->input +
                               ": the scene has no mesh patches (sample its implicit solids first)");
    whet::app::check_outputs(args->output, model.inputs);
    if (!args->report.empty()) whet::app::check_outputs(args->report, model.inputs);

    whet::app::Progress progress;
    opt.progress = [&](const std::string& step, double fraction) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (elapsed < 1.0) return;
      std::ostringstream s;
      s << "recover: " << static_cast<int>(std::lround(100.0 * fraction)) << "% " << step;
      progress.status(s.str());
    };
    const whet::RecoverReport report = whet::recover_sharp_edges(model.complex, opt);
    progress.clear();
    whet::app::print_warnings(report.warnings);

    whet::SaveOptions save;
    save.materials = model.materials;
    whet::app::print_warnings(whet::save_model(args->output, model.complex, save));
    if (!args->report.empty())
      whet::write_file_atomically(args->report, report_json(*args, report, model).dump(2) + "\n");
    if (!args->quiet) {
      std::cout << "recovered " << args->input << " -> " << args->output << ": "
                << report.sharp_points << " sharp vertices, sharp edges " << report.input_sharp_edges
                << " -> " << report.output_sharp_edges << ", faces " << report.input_faces << " -> "
                << report.output_faces << ", " << model.complex.num_patches() << " patch"
                << (model.complex.num_patches() == 1 ? "" : "es") << ", topology "
                << (report.topology_unchanged ? "unchanged" : "CHANGED")
                << (report.post_filtered ? ", post-filtered (noisy input)" : "");
      if (report.held_near_boundary + report.held_isolated_corners > 0)
        std::cout << ", sharp vertices held: " << report.held_near_boundary << " next to a boundary, "
                  << report.held_isolated_corners << " on isolated triangles";
      std::cout << ", "
                << report.seconds.total << " s\n";
    }
    if (!report.topology_unchanged) throw whet::app::ExitCode{1};
  });
});

}  // namespace
