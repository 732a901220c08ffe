// `whet batch JOBS.json [--jobs N] [--shard K/N] [--resume] [--report R.json]` and
// `whet batch --merge-reports A.json B.json ... -o ALL.json`: JSON-described batch jobs
// (docs/batch-format.md). The scheduler, format and steps live in io/batch_*.h; this
// file parses arguments, adds the `recover` step (whet::recover) to the io steps, shows
// progress and maps the outcome to the exit code (0 all ok, 1 a job failed, 130 stopped).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/batch_runner.h"
#include "kernel/errors.h"
#include "recover/recover_sharp_edges.h"
#include "recover/recover_timings.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct BatchArgs {
  std::string batch, report, shard = "1/1";
  int jobs = 0, threads_per_job = 0;
  bool resume = false, check = false;
  std::vector<std::string> merge;
};

template <class T>
void take(const json& o, const char* key, T& into) {
  if (o.contains(key)) into = o.at(key).get<T>();
}

// The `recover` section of a job (validated by io/batch_format) as RecoverOptions.
whet::RecoverOptions recover_options(const json& o, int threads) {
  whet::RecoverOptions r;
  take(o, "sigma_c_rel", r.sigma_c_rel);
  take(o, "sigma_s_rel", r.sigma_s_rel);
  take(o, "geometry_passes", r.geometry_passes);
  take(o, "relaxation_passes", r.relaxation_passes);
  take(o, "relaxation_lambda", r.relaxation_lambda);
  take(o, "rounds", r.rounds);
  take(o, "sharpen_passes", r.sharpen_passes);
  take(o, "final_sharpen_passes", r.final_sharpen_passes);
  take(o, "alpha", r.alpha);
  take(o, "cap_min_angle_deg", r.cap_min_angle_deg);
  take(o, "bisection_steps", r.bisection_steps);
  take(o, "min_area_rel", r.min_area_rel);
  take(o, "noise_threshold_deg", r.noise_threshold_deg);
  take(o, "validate_each_step", r.validate_each_step);
  take(o, "plain_check_on_noisy_input", r.plain_check_on_noisy_input);
  take(o, "side_lock_full", r.side_lock_full);
  take(o, "side_lock_free", r.side_lock_free);
  take(o, "side_lock_cone_deg", r.side_lock_cone_deg);
  take(o, "thin_wall_lock", r.thin_wall_lock);
  take(o, "geometry_slide_cone_deg", r.geometry_slide_cone_deg);
  take(o, "geometry_slide_keel_full_deg", r.geometry_slide_keel_full_deg);
  take(o, "geometry_slide_keel_free_deg", r.geometry_slide_keel_free_deg);
  take(o, "geometry_straddle_slide_deg", r.geometry_straddle_slide_deg);
  take(o, "geometry_straddle_wide_deg", r.geometry_straddle_wide_deg);
  take(o, "geometry_hold_turn_full_deg", r.geometry_hold_turn_full_deg);
  take(o, "geometry_hold_turn_free_deg", r.geometry_hold_turn_free_deg);
  take(o, "geometry_hold_check_deg", r.geometry_hold_check_deg);
  take(o, "geometry_hold_check_ratio", r.geometry_hold_check_ratio);
  take(o, "geometry_hold_gate_deg", r.geometry_hold_gate_deg);  // kgt12
  take(o, "geometry_hold_gate_share", r.geometry_hold_gate_share);
  take(o, "keel_collapse_rel", r.keel_collapse_rel);
  take(o, "keel_collapse_bent_rel", r.keel_collapse_bent_rel);
  take(o, "keel_collapse_fold_turn_deg", r.keel_collapse_fold_turn_deg);
  take(o, "keel_collapse_fold_recorded_deg", r.keel_collapse_fold_recorded_deg);
  take(o, "keel_collapse_side_flat_deg", r.keel_collapse_side_flat_deg);  // fe13
  take(o, "edge_ring_passes", r.edge_ring_passes);
  take(o, "edge_ring_rings", r.edge_ring_rings);
  take(o, "edge_ring_curved_full", r.edge_ring_curved_full);
  take(o, "edge_ring_curved_free", r.edge_ring_curved_free);
  take(o, "edge_ring_cone_deg", r.edge_ring_cone_deg);
  take(o, "rim_far_planes_move_rel", r.rim_far_planes_move_rel);
  take(o, "rim_far_planes_one_side", r.rim_far_planes_one_side);
  take(o, "collapse_keeps_corners", r.collapse_keeps_corners);
  take(o, "collapse_pseudo_sharp_rel", r.collapse_pseudo_sharp_rel);
  take(o, "collapse_corner_share", r.collapse_corner_share);
  take(o, "collapse_needle_rel", r.collapse_needle_rel);
  take(o, "sharpen_undo_junction_crossings", r.sharpen_undo_junction_crossings);
  take(o, "edge_ring_held_guard", r.edge_ring_held_guard);  // hold13
  take(o, "geometry_hold_pool_min_points", r.geometry_hold_pool_min_points);
  take(o, "sharpen_held_own_side_deg", r.sharpen_held_own_side_deg);  // ff14
  take(o, "sharpen_held_flat_deg", r.sharpen_held_flat_deg);
  take(o, "keel_collapse_held_bent", r.keel_collapse_held_bent);
  take(o, "keel_collapse_shared_point", r.keel_collapse_shared_point);  // si14
  take(o, "slot_hold_share", r.slot_hold_share);  // sw15
  take(o, "fold_collapse_rel", r.fold_collapse_rel);  // sf16
  take(o, "fold_collapse_wedge_deg", r.fold_collapse_wedge_deg);
  take(o, "untangle_shared_point", r.untangle_shared_point);  // sp15
  take(o, "edge_ring_held_inward", r.edge_ring_held_inward);  // ff16
  take(o, "keel_collapse_held_rings", r.keel_collapse_held_rings);
  take(o, "keel_collapse_near_flat_deg", r.keel_collapse_near_flat_deg);
  take(o, "final_slivers_shared_point", r.final_slivers_shared_point);  // sp16
  take(o, "final_collapse_shared_point", r.final_collapse_shared_point);
  take(o, "final_slivers_retry", r.final_slivers_retry);  // kw17
  take(o, "rim_cut_guard", r.rim_cut_guard);  // ca17
  take(o, "final_slivers_apex_rel", r.final_slivers_apex_rel);  // tg18
  const std::string pf = o.value("post_filter", std::string("automatic"));
  r.post_filter = pf == "always" ? whet::PostFilter::Always : pf == "never" ? whet::PostFilter::Never
                                                                           : whet::PostFilter::Automatic;
  if (o.contains("recognition")) {
    const json& g = o.at("recognition");
    take(g, "sigma_c_rel", r.recognition.sigma_c_rel);
    take(g, "sigma_s_rel", r.recognition.sigma_s_rel);
    take(g, "cos_theta", r.recognition.cos_theta);
    take(g, "mollification_passes", r.recognition.mollification_passes);
    take(g, "degenerate_min_angle_deg", r.recognition.degenerate_min_angle_deg);
    take(g, "degenerate_max_angle_deg", r.recognition.degenerate_max_angle_deg);
    take(g, "area_growth_tolerance", r.recognition.area_growth_tolerance);
    take(g, "plain_check_passes", r.recognition.plain_check_passes);
    take(g, "split_feature_sides", r.recognition.split_feature_sides);
    take(g, "feature_side_cos", r.recognition.feature_side_cos);
  }
  r.recognition.threads = threads;
  return r;
}

json recover_step(whet::JobState& state, const json& o) {
  if (!state.complex) throw whet::InvalidInput("\"recover\" needs a mesh");
  // Estimated working set: Hermite units, per-face flags, heaps, copies of positions.
  state.guard_memory(2048.0 * state.complex->num_faces(), "recovering " +
                                                               std::to_string(state.complex->num_faces()) + " triangles");
  whet::RecoverOptions opts = recover_options(o, state.context->threads);
  // A stop request abandons the job at the next step of the pipeline (the complex is the
  // job's own and is discarded).
  opts.progress = [&state](const std::string&, double) { state.check_cancelled(); };
  const whet::RecoverReport r = whet::recover_sharp_edges(*state.complex, opts);
  json j{{"mean_edge", r.mean_edge},
         {"sigma_c", r.params.sigma_c},
         {"sigma_s", r.params.sigma_s},
         {"sharp_points", r.sharp_points},
         {"sharp_region_edges", r.sharp_region_edges},
         {"sharp_region_faces", r.sharp_region_faces},
         {"rounds", r.rounds.size()},
         {"post_filtered", r.post_filtered},
         {"noise_deg", r.noise_deg},
         {"input_faces", r.input_faces},
         {"output_faces", r.output_faces},
         {"input_sharp_edges", r.input_sharp_edges},
         {"output_sharp_edges", r.output_sharp_edges},
         {"topology_unchanged", r.topology_unchanged},
         {"valid", r.valid}};
  // rt18: every step time of `whet recover --report`'s seconds (recover/recover_timings.h).
  j["seconds"] = json::object();
  for (const auto& [key, value] : whet::timing_entries(r.seconds)) j["seconds"][key] = value;
  return j;
}

std::string clock_text(double seconds) {
  if (seconds < 0) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

std::string summary_line(const whet::BatchReport& r) {
  using S = whet::JobStatus;
  std::string s = std::to_string(r.count(S::Succeeded)) + " succeeded, " + std::to_string(r.count(S::Failed)) +
                  " failed, " + std::to_string(r.count(S::Invalid)) + " invalid";
  if (r.count(S::UpToDate)) s += ", " + std::to_string(r.count(S::UpToDate)) + " up to date";
  if (r.count(S::Interrupted)) s += ", " + std::to_string(r.count(S::Interrupted)) + " interrupted";
  if (r.count(S::NotRun)) s += ", " + std::to_string(r.count(S::NotRun)) + " not run";
  if (!r.missing.empty()) s += ", " + std::to_string(r.missing.size()) + " missing";
  return s;
}

fs::path default_report_path(const fs::path& batch, const whet::Shard& shard) {
  const fs::path dir = batch.has_parent_path() ? batch.parent_path() : fs::path(".");
  std::string name = batch.stem().string();
  if (!shard.whole()) name += ".shard-" + std::to_string(shard.k) + "-of-" + std::to_string(shard.n);
  return dir / (name + ".report.json");
}

void run_merge(const BatchArgs& a) {
  if (a.report.empty()) throw whet::InvalidInput("--merge-reports needs -o ALL.json");
  if (!a.batch.empty()) throw whet::InvalidInput("--merge-reports takes no batch file");
  std::vector<whet::BatchReport> reports;
  for (const auto& p : a.merge) reports.push_back(whet::read_batch_report(p));
  const whet::BatchReport merged = whet::merge_batch_reports(reports);
  whet::write_batch_report(a.report, merged);
  std::cout << "whet batch: merged " << reports.size() << " reports, " << merged.jobs.size() << " of "
            << merged.total_jobs << " jobs: " << summary_line(merged) << "; report " << a.report << '\n';
  if (!merged.missing.empty()) {
    std::string list;
    for (auto i : merged.missing) list += (list.empty() ? "" : ", ") + std::to_string(i);
    std::cerr << "whet batch: jobs not in any report (indices): " << list << '\n';
  }
  if (!merged.all_ok()) throw whet::app::ExitCode{1};
}

void run(const BatchArgs& a) {
  if (!a.merge.empty()) return run_merge(a);
  if (a.batch.empty()) throw whet::InvalidInput("give a batch file (whet batch JOBS.json) or --merge-reports");
  const whet::Shard shard = whet::parse_shard(a.shard);
  const whet::BatchFile batch = whet::load_batch(a.batch);
  for (const auto& e : batch.errors()) std::cerr << "whet batch: " << a.batch << ": " << e << '\n';
  if (a.check) {
    std::cout << "whet batch: " << a.batch << ": " << batch.jobs.size() << " jobs, " << batch.num_invalid()
              << " invalid\n";
    if (batch.num_invalid() > 0) throw whet::app::ExitCode{1};
    return;
  }
  const fs::path report_path = a.report.empty() ? default_report_path(a.batch, shard) : fs::path(a.report);

  whet::StepTable steps = whet::standard_steps();
  steps["recover"] = recover_step;

  whet::StopOnSignals signals;
  whet::BatchRunOptions opts;
  opts.workers = a.jobs;
  opts.threads_per_job = a.threads_per_job;
  opts.shard = shard;
  opts.resume = a.resume;
  opts.stop = signals.flag();
  const bool tty = ::isatty(2) != 0;
  auto progress = std::make_shared<whet::app::Progress>();
  opts.on_event = [tty, progress](const whet::BatchEvent& e) {
    if (tty) {
      progress->status("batch: " + std::to_string(e.done) + "/" + std::to_string(e.total) + " done, " +
                       std::to_string(e.failed) + " failed, " + std::to_string(e.running) + " running, elapsed " +
                       clock_text(e.elapsed_seconds) + ", ETA " + clock_text(e.eta_seconds));
      if (e.kind == whet::BatchEvent::Kind::Finished && !e.result->error.empty()) {
        progress->clear();
        std::cerr << "whet batch: " << e.result->name << ": " << whet::job_status_name(e.result->status) << ": "
                  << e.result->error << '\n';
      }
      return;
    }
    if (e.kind == whet::BatchEvent::Kind::Started) {
      std::cerr << "whet batch: start " << e.job->name << " (" << e.running << " running)\n";
      return;
    }
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.2f s", e.result->seconds);
    std::cerr << "whet batch: [" << e.done << "/" << e.total << "] " << e.result->name << ": "
              << whet::job_status_name(e.result->status) << " (" << secs << ")"
              << (e.result->error.empty() ? "" : ": " + e.result->error) << "; " << e.failed << " failed, ETA "
              << clock_text(e.eta_seconds) << '\n';
  };
  const whet::BatchReport report = whet::run_batch(batch, steps, opts);
  progress->clear();
  whet::write_batch_report(report_path, report);
  std::cout << "whet batch: " << report.jobs.size() << " jobs: " << summary_line(report) << "; report "
            << report_path.string() << '\n';
  if (report.interrupted) {
    std::cerr << "whet batch: stopped by signal " << signals.signal_number()
              << "; run again with --resume to finish the rest\n";
    throw whet::app::ExitCode{130};
  }
  if (!report.all_ok()) throw whet::app::ExitCode{1};
}

const bool registered = whet::app::register_command("batch", [](CLI::App& root) {
  auto args = std::make_shared<BatchArgs>();
  auto* sub = root.add_subcommand("batch", "Run the jobs of a JSON batch file (docs/batch-format.md)");
  sub->add_option("batch", args->batch, "Batch file (JSON)");
  sub->add_option("-j,--jobs", args->jobs, "Jobs run at the same time (default: the number of cores)")
      ->check(whet::app::kPositive);
  sub->add_option("--threads-per-job", args->threads_per_job,
                  "Threads of each job's own parallel parts (default: cores / jobs, at least 1)")
      ->check(whet::app::kPositive);
  sub->add_option("--shard", args->shard, "Run only shard K of N: the jobs whose index i has i % N == K - 1");
  sub->add_flag("--resume", args->resume, "Skip jobs whose outputs and manifest match their inputs and options");
  sub->add_option("-o,--report", args->report,
                  "Report file (JSON: every job's steps with their figures, a recover step's seconds "
                  "per step as whet recover --report's; a CSV summary is written beside it). "
                  "Default: BATCH.report.json");
  sub->add_option("--merge-reports", args->merge, "Merge shard reports into one (-o ALL.json)");
  sub->add_flag("--check", args->check, "Only validate the batch file");
  sub->callback([args] { run(*args); });
});

}  // namespace
