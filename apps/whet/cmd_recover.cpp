// `whet recover IN -o OUT [options] [--report R.json]`: bilateral recovering of sharp
// edges (the paper's whole method, recover/recover_sharp_edges.h) on a mesh file or a
// scene with mesh patches. Progress on stderr once the job has run for a second, a short
// summary on stdout, and optionally a JSON report (parameters, counts and seconds per
// step, sharp edges, topology check).
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/atomic_file.h"
#include "io/model_io.h"
#include "kernel/errors.h"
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
  j["parameters"] = {
      {"mean_edge", r.mean_edge},
      {"recognition",
       {{"sigma_c_rel", o.recognition.sigma_c_rel}, {"sigma_s_rel", o.recognition.sigma_s_rel},
        {"cos_theta", o.recognition.cos_theta},
        {"mollification_passes", o.recognition.mollification_passes},
        {"plain_check_passes", o.recognition.plain_check_passes},
        {"plain_check_on_noisy_input", o.plain_check_on_noisy_input}}},
      {"sigma_c_rel", o.sigma_c_rel}, {"sigma_s_rel", o.sigma_s_rel},
      {"sigma_c", r.params.sigma_c}, {"sigma_s", r.params.sigma_s},
      {"geometry_passes", o.geometry_passes}, {"relaxation_passes", o.relaxation_passes},
      {"side_lock_full", o.side_lock_full}, {"side_lock_free", o.side_lock_free},
      {"side_lock_cone_deg", o.side_lock_cone_deg}, {"thin_wall_lock", o.thin_wall_lock},
      {"geometry_slide_cone_deg", o.geometry_slide_cone_deg},
      {"geometry_slide_keel_full_deg", o.geometry_slide_keel_full_deg},
      {"geometry_slide_keel_free_deg", o.geometry_slide_keel_free_deg},
      {"geometry_straddle_slide_deg", o.geometry_straddle_slide_deg},
      {"geometry_straddle_wide_deg", o.geometry_straddle_wide_deg},
      {"geometry_hold_turn_full_deg", o.geometry_hold_turn_full_deg},
      {"geometry_hold_turn_free_deg", o.geometry_hold_turn_free_deg},
      {"geometry_hold_check_deg", o.geometry_hold_check_deg},
      {"geometry_hold_check_ratio", o.geometry_hold_check_ratio},
      {"geometry_hold_gate_deg", o.geometry_hold_gate_deg},
      {"geometry_hold_gate_share", o.geometry_hold_gate_share},
      {"rounds", o.rounds}, {"sharpen_passes", o.sharpen_passes},
      {"final_sharpen_passes", o.final_sharpen_passes}, {"alpha", o.alpha},
      {"cap_min_angle_deg", o.cap_min_angle_deg}, {"post_filter", args.post_filter},
      {"noise_threshold_deg", o.noise_threshold_deg},
      {"noisy_sliver_edge_rel", o.noisy_sliver_edge_rel}, {"min_normal_cos", o.min_normal_cos},
      {"keel_collapse_rel", whet::keel_collapse_rel(o)}, {"keel_collapse_bent_rel", o.keel_collapse_bent_rel},
      {"keel_collapse_fold_turn_deg", o.keel_collapse_fold_turn_deg},
      {"keel_collapse_fold_recorded_deg", o.keel_collapse_fold_recorded_deg},
      {"keel_collapse_side_flat_deg", o.keel_collapse_side_flat_deg},
      {"edge_ring_passes", whet::edge_ring_passes(o)}, {"edge_ring_rings", o.edge_ring_rings},
      {"edge_ring_curved_full", o.edge_ring_curved_full}, {"edge_ring_curved_free", o.edge_ring_curved_free},
      {"edge_ring_cone_deg", o.edge_ring_cone_deg},
      {"rim_far_planes_move_rel", o.rim_far_planes_move_rel},
      {"rim_far_planes_one_side", o.rim_far_planes_one_side},
      {"boundary_hold_rings", whet::boundary_hold_rings(o)}, {"scale_group_ratio", o.scale_group_ratio},
      {"tau_min_agreeing", o.recognition.tau_min_agreeing},
      {"collapse_keeps_corners", o.collapse_keeps_corners},
      {"collapse_pseudo_sharp_rel", o.collapse_pseudo_sharp_rel},
      {"collapse_corner_share", o.collapse_corner_share},
      {"collapse_needle_rel", o.collapse_needle_rel},
      {"sharpen_undo_junction_crossings", o.sharpen_undo_junction_crossings},
      {"edge_ring_held_guard", o.edge_ring_held_guard},
      {"geometry_hold_pool_min_points", o.geometry_hold_pool_min_points},
      {"sharpen_held_own_side_deg", o.sharpen_held_own_side_deg},
      {"sharpen_held_flat_deg", o.sharpen_held_flat_deg},
      {"keel_collapse_held_bent", o.keel_collapse_held_bent},
      {"keel_collapse_shared_point", o.keel_collapse_shared_point},
      {"slot_hold_share", o.slot_hold_share},
      {"untangle_shared_point", o.untangle_shared_point},  // sp15
      {"fold_collapse_rel", o.fold_collapse_rel},  // sf16
      {"fold_collapse_wedge_deg", o.fold_collapse_wedge_deg},
      {"edge_ring_held_inward", o.edge_ring_held_inward},  // ff16
      {"keel_collapse_held_rings", o.keel_collapse_held_rings},
      {"keel_collapse_near_flat_deg", o.keel_collapse_near_flat_deg},
      {"final_slivers_shared_point", o.final_slivers_shared_point},  // sp16
      {"final_collapse_shared_point", o.final_collapse_shared_point},
      {"final_slivers_retry", o.final_slivers_retry},  // kw17
      {"rim_cut_guard", o.rim_cut_guard},  // ca17
      {"final_slivers_apex_rel", o.final_slivers_apex_rel}};  // tg18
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
                         {"blocked", r.rim_far_planes.blocked}, {"mean_move_rel", r.rim_far_planes.mean_move},
                         {"one_sided", r.rim_far_planes.one_sided}};
  j["keel_collapse"] = {{"candidates", r.keel_collapse.candidates},
                        {"collapsed", r.keel_collapse.collapsed},
                        {"refused_topology", r.keel_collapse.refused_topology},
                        {"refused_flip", r.keel_collapse.refused_flip},
                        {"refused_intersection", r.keel_collapse.refused_intersection},
                        {"bent", r.keel_collapse.bent},
                        {"refused_fold", r.keel_collapse.refused_fold},
                        {"refused_side", r.keel_collapse.refused_side}};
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
  j["relaxation"] = {{"passes", r.relaxation.passes}, {"moves", r.relaxation.moves},
                     {"clamped", r.relaxation.clamped}};
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& rr : r.rounds)
    rounds.push_back({{"sharpen", {{"moves", rr.sharpen.moves}, {"clamped", rr.sharpen.clamped},
                                   {"blocked", rr.sharpen.blocked},
                                   {"own_side", rr.sharpen.own_side},
                                   {"last_max_step", rr.sharpen.last_max_step},
                                   {"junction_crossings_undone", rr.sharpen_crossings_undone}}},
                      {"slicing", {{"caps", rr.slicing.caps}, {"sliced", rr.slicing.sliced}}},
                      {"collapse", collapse_json(rr.collapse)}});
  j["rounds"] = rounds;
  // The MeshSlicing and EdgeCollapse after the final VertexSharpen.
  j["cleanup"] = {{"slicing", {{"caps", r.cleanup.slicing.caps}, {"sliced", r.cleanup.slicing.sliced}}},
                  {"collapse", collapse_json(r.cleanup.collapse)}};
  j["final_sharpen"] = {{"moves", r.final_sharpen.moves}, {"clamped", r.final_sharpen.clamped},
                        {"blocked", r.final_sharpen.blocked},
                        {"own_side", r.final_sharpen.own_side}};
  j["untangle"] = {{"pairs_before", r.untangle.pairs_before},
                   {"pairs_after", r.untangle.pairs_after}, {"moves", r.untangle.moves},
                   {"unfold", {{"folded_before", r.untangle.unfold.folded_before},
                               {"folded_after", r.untangle.unfold.folded_after},
                               {"moves", r.untangle.unfold.moves}}}};
  j["post_filter"] = {{"noise_deg", r.noise_deg}, {"noisy", r.noisy}, {"applied", r.post_filtered},
                      {"moved", r.post_filter.moved}};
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

const bool registered = whet::app::register_command("recover", [](CLI::App& root) {
  auto args = std::make_shared<RecoverArgs>();
  auto* sub = root.add_subcommand(
      "recover", "Recover single-wide sharp edges and corners (bilateral recovering, Sec. 3-4)");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl) or scene (.json)")->required();
  whet::app::add_output_option(sub, args->output);
  sub->add_option("--report", args->report, "Write a JSON report of the run to this file");
  whet::app::add_weld_option(sub, args->weld);
  auto& o = args->options;
  sub->add_option("--sigma-c", o.sigma_c_rel,
                  "sigma_c / mean edge of the recovering filter (Sec. 4, default 1.5)")
      ->check(whet::app::kPositive);
  sub->add_option("--sigma-s", o.sigma_s_rel,
                  "sigma_s / mean edge of the recovering filter (Sec. 4, default 0.5)")
      ->check(whet::app::kPositive);
  sub->add_option("--recognition-sigma-c", o.recognition.sigma_c_rel,
                  "sigma_c / mean edge of recognition: mollifier and tau support (Sec. 3, default 1.0)")
      ->check(whet::app::kPositive);
  sub->add_option("--recognition-sigma-s", o.recognition.sigma_s_rel,
                  "sigma_s / mean edge of recognition's mollifier (default 0.5)")
      ->check(whet::app::kPositive);
  sub->add_option("--cos-theta", o.recognition.cos_theta,
                  "Sharp vertex when tau(v) < this (Eq. 8, default 0.75)")
      ->check(CLI::Range(-1.0, 1.0));
  sub->add_option("--mollification-passes", o.recognition.mollification_passes,
                  "Bilateral passes before Eq. 8 (default 5)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--geometry-passes", o.geometry_passes,
                  "Filter passes of geometry recovering (default 10)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--relaxation-passes", o.relaxation_passes,
                  "Laplacian relaxation passes (default 3)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--rounds", o.rounds, "Rounds of {VertexSharpen, MeshSlicing, EdgeCollapse} (default 4)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--alpha", o.alpha, "EdgeCollapse length limit alpha * sigma_c (default 0.4)")
      ->check(whet::app::kPositive);
  sub->add_option("--post-filter", args->post_filter,
                  "Post-filter on the non-sharp vertices: auto (when noisy), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  sub->add_option("--noise-threshold", o.noise_threshold_deg,
                  "auto post-filter: noisy when the median smooth dihedral exceeds DEG (default 8)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--sliver-edge", o.slivers.max_edge_rel,
                  "Collapse sampler slivers: edges shorter than this x mean edge, before anything "
                  "else (default 0.05, 0 = off)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--noisy-sliver-edge", o.noisy_sliver_edge_rel,
                  "Sliver clean-up edge limit x mean edge when the input is noisy (default 0.6)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--keel-collapse", o.keel_collapse_rel,
                  "After the final VertexSharpen, collapse edges no longer than this x mean edge "
                  "from a recovered sharp edge to an inner point beside it into the edge point "
                  "(default: alpha x sigma_c = 0.6; 0 = off)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--keel-collapse-bent", o.keel_collapse_bent_rel,
                  "The keel-sliver collapse's limit x mean edge for points beside the edge whose input "
                  "surface bends at the filter's scale, into edge points on one patch (default 2; 0 = off)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--keel-collapse-fold", o.keel_collapse_fold_turn_deg,
                  "The keel-sliver collapse's fold guard: a collapse under the longer limit is refused when a "
                  "surviving triangle turns by more than this (degrees) and ends more than "
                  "--keel-collapse-fold-recorded from its recorded normal, farther than before (default 30; 0 = off)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--keel-collapse-fold-recorded", o.keel_collapse_fold_recorded_deg,
                  "The fold guard's angle (degrees) from the recorded normal (default 60)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--keel-collapse-side", o.keel_collapse_side_flat_deg,
                  "The keel-sliver collapse's side guard: at points the region hold kept, a collapse under the "
                  "longer limit is refused when the removed point's faces are flat within this (degrees) and it "
                  "moves the surface there towards the other side of the crease (default 5; 0 = off)")
      ->check(CLI::Range(0.0, 90.0));
  sub->add_option("--edge-ring-passes", o.edge_ring_passes,
                  "After the final VertexSharpen, passes of Eq. 4 (own side's units) on the keel points "
                  "beside a recovered edge whose input surface bends (default: the final VertexSharpen's "
                  "count, 2; 0 = off)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--edge-ring-rings", o.edge_ring_rings,
                  "Rings of keel points beside a recovered edge that the edge-ring sharpening may move "
                  "(default 2)")
      ->check(whet::app::kPositive);
  sub->add_option("--tau-agree", o.recognition.tau_min_agreeing,
                  "Robust Eq. 8: a normal counts when this many others agree with it (0 = the "
                  "paper's plain min)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--plain-check", o.recognition.plain_check_passes,
                  "Recognition keeps a sharp point only when one within 1.25 mean edges is also "
                  "sharp after this many plain smoothing passes (default 2, 0 = off; clean input "
                  "only unless --plain-check-noisy)")
      ->check(whet::app::kNonNegative);
  sub->add_flag("--plain-check-noisy", o.plain_check_on_noisy_input,
                "Apply --plain-check on noisy input too (default: off there)");
  sub->add_option("--side-lock-full", o.side_lock_full,
                  "Geometry recovering: a sharp point whose input surface turns by less than this "
                  "(radians across 2 sigma_c) is not pushed off it by another side's faces "
                  "(default 0.25)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--side-lock-free", o.side_lock_free,
                  "... and is free above this turn, linearly between (default 0.5; 0 = no side "
                  "lock, the paper's filter)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--thin-wall-lock", o.thin_wall_lock,
                  "Geometry recovering: the least side-lock weight of a sharp point lying across a "
                  "solid thinner than 2 sigma_c (two opposite faces, perpendicular to its normal, with "
                  "the solid between them) (default 0.25; 0 = off)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--rim-far-planes", o.rim_far_planes_move_rel,
                  "After the edge-ring sharpening: a point of a recovered edge moves to where the planes "
                  "of the keel 3-6 mean edges beside the edge meet, at most this far (x mean edge; "
                  "default 1; 0 = off; not on noisy input)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--rim-far-planes-one-side", o.rim_far_planes_one_side,
                  "--rim-far-planes also moves a rim point with one side's far plane when the other side "
                  "is narrower than 6 mean edges (but holds keel): the point slides along that "
                  "side's face onto the far plane (default true; false = both planes needed)");
  sub->add_option("--collapse-keeps-corners", o.collapse_keeps_corners,
                  "EdgeCollapse in the rounds keeps an end in place when it lies on the planes around "
                  "both ends (a rebuilt corner beside a point of its crease) instead of merging at the "
                  "midpoint, when that end is a corner (--collapse-corner-share) (default true; false = "
                  "the paper's midpoint)");
  sub->add_option("--collapse-corner-share", o.collapse_corner_share,
                  "--collapse-keeps-corners keeps only a corner: the smallest over the largest "
                  "eigenvalue of the area-weighted normal tensor of its triangles at least this "
                  "(default 0.1; 0 = any end that fits the planes)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--collapse-pseudo-sharp", o.collapse_pseudo_sharp_rel,
                  "The final clean-up's EdgeCollapse also takes edges between two sharp points that "
                  "recognition did not mark, up to this many mean edges (default 0.1; 0 = sharp-region "
                  "edges only, the paper)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--collapse-needle", o.collapse_needle_rel,
                  "The final clean-up's EdgeCollapse also takes the short edge of a needle between two "
                  "sharp points (a triangle on it with both other edges at least 10 times as long), up "
                  "to this many mean edges (default 0.2; 0 = off)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--sharpen-undo-junction-crossings", o.sharpen_undo_junction_crossings,
                  "After each round's VertexSharpen, moves that made triangles of two different patches "
                  "intersect go back (default true; false = not done)");
  sub->add_option("--edge-ring-held-guard", o.edge_ring_held_guard,
                  "Within --edge-ring-rings + 1 rings of a point the region hold kept, an edge-ring move "
                  "that makes an edge of the moved point's faces sharp goes back (default true; false = "
                  "not done)");
  sub->add_option("--sharpen-held-own-side", o.sharpen_held_own_side_deg,
                  "VertexSharpen: a sharp point the region hold kept whose input faces are flat within "
                  "--sharpen-held-flat uses only the units within this (degrees) of its input normal "
                  "(default 15; 0 = off)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--sharpen-held-flat", o.sharpen_held_flat_deg,
                  "With --sharpen-held-own-side: a held point is on one side when all its input faces lie "
                  "within this (degrees) of their mean normal (default 10; 0 = every held point)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--keel-collapse-held-bent", o.keel_collapse_held_bent,
                  "The keel-sliver collapse's longer limit (--keel-collapse-bent) also at points the region "
                  "hold kept (default false: not there)");
  sub->add_option("--keel-collapse-shared-point", o.keel_collapse_shared_point,
                  "The keel-sliver collapse's intersection guard also refuses a collapse that makes a triangle "
                  "cross one it shares a single point with: 1 = of another patch (default), 2 = of any patch, "
                  "0 = such pairs are not tested")
      ->check(CLI::Range(0, 2));
  sub->add_option("--slot-hold", o.slot_hold_share,
                  "Hold a narrow slot (walls within 2.5 mean edges) when a trial VertexSharpen moves at least this "
                  "share of its wall points half way to its middle: its sharp points are unmarked, its mouth's rims "
                  "excepted (default 0.45; 0 = off; not on noisy input)")
      ->check(CLI::Range(0.0, 1.0));  // sw15
  sub->add_option("--untangle-shared-point", o.untangle_shared_point,
                  "The untangling also repairs, and its fold repair also refuses to make, a crossing of two "
                  "triangles that share a single point; its crossing repair undoes a move that adds a pair "
                  "(default true)");  // sp15, sp15b
  sub->add_option("--fold-collapse", o.fold_collapse_rel,
                  "After the untangling, two triangles folded onto each other across their edge are removed by "
                  "collapsing one of their edges no longer than this x mean edge, when that removes folds and makes "
                  "none (default 1; 0 = off; not on noisy input)")
      ->check(whet::app::kNonNegative);  // sf16
  sub->add_option("--fold-collapse-wedge", o.fold_collapse_wedge_deg,
                  "--fold-collapse: the widest wedge (degrees) between two triangles' planes that is a fold "
                  "(default 10)")
      ->check(CLI::Range(0.001, 89.999));  // sf16
  sub->add_option("--edge-ring-held-inward", o.edge_ring_held_inward,
                  "Edge-ring sharpening within its rings + 1 of a point the region hold kept: 1 = a move "
                  "loses its outward component along the point's input normal (default), 2 = an outward "
                  "move is not made, 0 = off")
      ->check(CLI::Range(0, 2));  // ff16
  sub->add_option("--keel-collapse-held-rings", o.keel_collapse_held_rings,
                  "The keel-sliver collapse's longer limit (--keel-collapse-bent) within this many rings of a "
                  "point the region hold kept: only with the side guard of --keel-collapse-near-flat there "
                  "(default 1; 0 = no rule beside the held points)")
      ->check(CLI::Range(0, 16));
  sub->add_option("--keel-collapse-near-flat", o.keel_collapse_near_flat_deg,
                  "With --keel-collapse-held-rings: a longer collapse there is refused when the removed point's "
                  "fan is within this many degrees of flat and the collapse moves the surface towards the other "
                  "side of the crease (default 90 = any fan; 0 = no longer collapse there)")
      ->check(CLI::Range(0.0, 90.0));
  sub->add_option("--final-slivers-shared-point", o.final_slivers_shared_point,
                  "The sliver clean-ups after the mesh-recovering loop refuse a collapse that makes a triangle "
                  "cross one it shares a single point with: 1 = of another patch (default), 2 = of any patch, "
                  "0 = such pairs are not tested; not on noisy input")
      ->check(CLI::Range(0, 2));  // sp16
  sub->add_option("--final-collapse-shared-point", o.final_collapse_shared_point,
                  "The final EdgeCollapse (and the one after the sliver clean-up) refuses a collapse that makes a "
                  "triangle cross one it shares a single point with: 1 = of another patch (default), 2 = of any "
                  "patch, 0 = such pairs are not tested; not on noisy input")
      ->check(CLI::Range(0, 2));
  sub->add_option("--final-slivers-retry", o.final_slivers_retry,
                  "When the steps after the last operator leave two triangles sharing a single point that cross, "
                  "run them again with the sliver clean-ups' test on every such pair and keep that when it has "
                  "fewer such crossings and no more self-intersecting pairs (default true; not on noisy input)");  // kw17
  sub->add_option("--rim-cut-guard", o.rim_cut_guard,
                  "After --rim-far-planes: a rim point that stands 0.5 mean edges or more out of the plane of a "
                  "flat face within 4 mean edges (a shallow face cutting the edge short) moves no further out "
                  "of it (default true; false = the far planes' moves as they are)");  // ca17
  sub->add_option("--final-slivers-apex", o.final_slivers_apex_rel,
                  "The sliver clean-ups after the mesh-recovering loop: a point of three triangles over a "
                  "sliver base whose short edges the link condition refuses is collapsed into its nearest base "
                  "point within this x mean edge, then the base goes as a sliver (default 0.25; 0 = off)")
      ->check(whet::app::kNonNegative);  // tg18
  sub->add_option("--geometry-slide", o.geometry_slide_cone_deg,
                  "Geometry recovering: faces turned by more than this (degrees) from a sharp point's "
                  "normal pull it along its own tangent plane only, where its input normal is within "
                  "5-10 degrees of a keel triangle's (default 0 = off, the paper's step)")
      ->check(CLI::Range(0.0, 179.0));
  sub->add_option("--straddle-slide", o.geometry_straddle_slide_deg,
                  "Geometry recovering, with --geometry-slide 0: the slide only for sharp points beside a "
                  "flat keel face turned by this to 41.4 degrees from their own (a crease recognition "
                  "does not mark) whose plane passes within sigma_s of them (default 30; 0 = off)")
      ->check(CLI::Range(0.0, 41.0));
  sub->add_option("--straddle-wide", o.geometry_straddle_wide_deg,
                  "Geometry recovering, with --straddle-slide: also slide beside a flat keel face turned "
                  "up to this (degrees, above 41.4) whose plane passes within 2 sigma_s, for points within "
                  "5 degrees of their own flat face or 40 and more from it (default 50; 0 = off)")
      ->check(CLI::Range(0.0, 179.0));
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
  sub->add_option("--geometry-hold-ratio", o.geometry_hold_check_ratio,
                  "With --geometry-hold check: a candidate is held when its input faces form at least this "
                  "share of the sharp length the filtered units form, in the region and over all "
                  "candidates (default 0.35)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--geometry-hold-pool-min", o.geometry_hold_pool_min_points,
                  "With --geometry-hold check: candidate regions of fewer points than this do not enter the "
                  "pooled ratio and are held exactly when the pooled test passes (default 20; 0 = every region "
                  "is also judged on its own)");
  sub->add_option("--geometry-hold-gate", o.geometry_hold_gate_deg,
                  "With --geometry-hold check: a region is not held when its far keel (two flat sides "
                  "3-6 mean edges away) turns by at least this (degrees) at --geometry-hold-gate-share of "
                  "its points or of all candidates' points (default 75; 0 = no gate)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_option("--geometry-hold-gate-share", o.geometry_hold_gate_share,
                  "With --geometry-hold check: the share of points for --geometry-hold-gate (default 0.25)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--min-normal-cos", o.min_normal_cos,
                  "Flip prevention: a moved triangle stays within acos(this) of its recorded "
                  "normal (default 0.4; 0 = only true flips refused)")
      ->check(CLI::Range(0.0, 0.999));
  sub->add_option("--boundary-hold", o.boundary_hold_rings,
                  "Hold sharp points within N edge rings of an open boundary (hole, crack, rim; "
                  "default: the rings the filter support spans, ceil(2 sigma_c) = 3; 0 = only "
                  "boundary points)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--scale-groups", o.scale_group_ratio,
                  "Recover connected components whose mean edges differ by more than this factor "
                  "separately, each with its own parameters (default 4, 0 = off)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--threads", o.threads,
                  "Worker threads (default 0 = all cores); the output does not depend on it")
      ->check(whet::app::kNonNegative);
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
