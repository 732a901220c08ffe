// The option table of RecoverOptions (recover/recover_option_table.h). A new option is one
// entry here (key, member, range, places, flag and help); every place that lists options
// is derived from it, and tests/recover_option_table_test.cpp checks that they agree.
#include "recover/recover_option_table.h"

#include <cmath>
#include <cstdio>

#include "kernel/errors.h"

namespace whet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxCount = kOptionMaxCount;

constexpr OptionRange kAny{};  // any finite value (or a boolean: unused)
constexpr OptionRange above(double a) { return {a, kInf, true, false}; }
constexpr OptionRange at_least(double a) { return {a, kInf, false, false}; }
constexpr OptionRange within(double a, double b) { return {a, b, false, false}; }
constexpr OptionRange range(double a, double b, bool a_open, bool b_open) {
  return {a, b, a_open, b_open};
}
/// An integer in [a, b] (b: kMaxCount unless stated).
constexpr OptionRange count(double a, double b = kMaxCount) { return {a, b, false, false}; }

// In `whet recover --help`'s order for the entries with a flag; the others after them.
// Each entry: key, member, range, places (see the header); then flag, help and, where the
// CLI's check is not the range's, that check. One layout for every entry, so no clang-format.
// clang-format off
const RecoverOptionSpec kTable[] = {
    {"sigma_c_rel", &RecoverOptions::sigma_c_rel, above(0.0), kInBatch | kInReport | kValidated,
     "--sigma-c",
     "sigma_c / mean edge of the recovering filter (Sec. 4, default 1.5)"},
    {"sigma_s_rel", &RecoverOptions::sigma_s_rel, above(0.0), kInBatch | kInReport | kValidated,
     "--sigma-s",
     "sigma_s / mean edge of the recovering filter (Sec. 4, default 0.5)"},
    {"sigma_c_rel", &RecognitionOptions::sigma_c_rel, above(0.0), kInBatch | kInReport,
     "--recognition-sigma-c",
     "sigma_c / mean edge of recognition: mollifier and tau support (Sec. 3, default 1.0)"},
    {"sigma_s_rel", &RecognitionOptions::sigma_s_rel, above(0.0), kInBatch | kInReport,
     "--recognition-sigma-s",
     "sigma_s / mean edge of recognition's mollifier (default 0.5)"},
    {"cos_theta", &RecognitionOptions::cos_theta, range(-1.0, 1.0, true, true), kInBatch | kInReport,
     "--cos-theta",
     "Sharp vertex when tau(v) < this (Eq. 8, default 0.75)",
     CliCheck::range(-1.0, 1.0)},
    {"mollification_passes", &RecognitionOptions::mollification_passes, count(0), kInBatch | kInReport,
     "--mollification-passes",
     "Bilateral passes before Eq. 8 (default 5)"},
    {"geometry_passes", &RecoverOptions::geometry_passes, count(0), kInBatch | kInReport | kValidated,
     "--geometry-passes",
     "Filter passes of geometry recovering (default 10)"},
    {"relaxation_passes", &RecoverOptions::relaxation_passes, count(0), kInBatch | kInReport | kValidated,
     "--relaxation-passes",
     "Laplacian relaxation passes (default 3)"},
    {"rounds", &RecoverOptions::rounds, count(0), kInBatch | kInReport | kValidated,
     "--rounds",
     "Rounds of {VertexSharpen, MeshSlicing, EdgeCollapse} (default 4)"},
    {"alpha", &RecoverOptions::alpha, above(0.0), kInBatch | kInReport | kValidated,
     "--alpha",
     "EdgeCollapse length limit alpha * sigma_c (default 0.4)"},
    {"noise_threshold_deg", &RecoverOptions::noise_threshold_deg, at_least(0.0), kInBatch | kInReport,
     "--noise-threshold",
     "auto post-filter: noisy when the median smooth dihedral exceeds DEG (default 8)"},
    {"noisy_sliver_edge_rel", &RecoverOptions::noisy_sliver_edge_rel, at_least(0.0), kInReport | kValidated,
     "--noisy-sliver-edge",
     "Sliver clean-up edge limit x mean edge when the input is noisy (default 0.6)"},
    {"noisy_sliver_local_cone_deg", &RecoverOptions::noisy_sliver_local_cone_deg, range(0.0, 90.0, true, false),
     kInBatch | kInReport | kValidated,
     "--noisy-sliver-cone",
     "On noisy input the sliver clean-ups keep every triangle a collapse changes near the local surface "
     "normal: the first clean-up within DEG (default 80; 90 = only not past it), the later ones within 90",
     CliCheck::range(0.001, 90.0)},
    {"keel_collapse_rel", &RecoverOptions::keel_collapse_rel, kAny, kInBatch | kInReport | kValidated,
     "--keel-collapse",
     "After the final VertexSharpen, collapse edges no longer than this x mean edge from a recovered sharp "
     "edge to an inner point beside it into the edge point (default: alpha x sigma_c = 0.6; 0 = off)",
     CliCheck::non_negative()},
    {"keel_collapse_bent_rel", &RecoverOptions::keel_collapse_bent_rel, at_least(0.0),
     kInBatch | kInReport | kValidated,
     "--keel-collapse-bent",
     "The keel-sliver collapse's limit x mean edge for points beside the edge whose input surface bends at "
     "the filter's scale, into edge points on one patch (default 2; 0 = off)"},
    {"keel_collapse_fold_turn_deg", &RecoverOptions::keel_collapse_fold_turn_deg, within(0.0, 180.0),
     kInBatch | kInReport,
     "--keel-collapse-fold",
     "The keel-sliver collapse's fold guard: a collapse under the longer limit is refused when a surviving "
     "triangle turns by more than this (degrees) and ends more than --keel-collapse-fold-recorded from its "
     "recorded normal, farther than before (default 30; 0 = off)"},
    {"keel_collapse_fold_recorded_deg", &RecoverOptions::keel_collapse_fold_recorded_deg, within(0.0, 180.0),
     kInBatch | kInReport,
     "--keel-collapse-fold-recorded",
     "The fold guard's angle (degrees) from the recorded normal (default 60)"},
    {"keel_collapse_slide_rel", &RecoverOptions::keel_collapse_slide_rel, within(0.0, 1.0), kInBatch | kInReport,
     "--keel-collapse-slide",
     "The keel-sliver collapse's slide: a collapse under the longer limit that would leave a triangle of three "
     "sharp corners more than --keel-collapse-slide-deg from its recorded normal moves the kept point along "
     "its recovered edge's own curve (a quadratic fitted to the edge chain), by up to this times its distance to "
     "the nearer edge neighbour, to the place nearest those normals that passes the guards (default 0.7; 0 = off)"},
    {"keel_collapse_slide_deg", &RecoverOptions::keel_collapse_slide_deg, within(0.0, 180.0), kInBatch | kInReport,
     "--keel-collapse-slide-deg",
     "The slide's angle (degrees) from the recorded normal (default 20)"},
    {"keel_collapse_turn_guard", &RecoverOptions::keel_collapse_turn_guard, kAny, kInBatch | kInReport,
     "--keel-collapse-turn-guard",
     "The keel-sliver collapse's short collapses are refused when a surviving triangle ends turned over "
     "against both its recorded and its input normal, which it was not before, where the kept point is on "
     "one patch (default true; false = they judge a triangle only against itself)"},
    {"keel_collapse_side_flat_deg", &RecoverOptions::keel_collapse_side_flat_deg, within(0.0, 90.0),
     kInBatch | kInReport | kValidated,
     "--keel-collapse-side",
     "The keel-sliver collapse's side guard: at points the region hold kept, a collapse under the longer "
     "limit is refused when the removed point's faces are flat within this (degrees) and it moves the "
     "surface there towards the other side of the crease (default 5; 0 = off)"},
    {"edge_ring_passes", &RecoverOptions::edge_ring_passes, count(-kMaxCount), kInBatch | kInReport,
     "--edge-ring-passes",
     "After the final VertexSharpen, passes of Eq. 4 (own side's units) on the keel points beside a "
     "recovered edge whose input surface bends (default: the final VertexSharpen's count, 2; 0 = off)",
     CliCheck::non_negative()},
    {"edge_ring_rings", &RecoverOptions::edge_ring_rings, count(1), kInBatch | kInReport | kValidated,
     "--edge-ring-rings",
     "Rings of keel points beside a recovered edge that the edge-ring sharpening may move (default 2)"},
    {"tau_min_agreeing", &RecognitionOptions::tau_min_agreeing, count(0), kInReport | kReportAtTop,
     "--tau-agree",
     "Robust Eq. 8: a normal counts when this many others agree with it (0 = the paper's plain min)"},
    {"plain_check_passes", &RecognitionOptions::plain_check_passes, count(0), kInBatch | kInReport,
     "--plain-check",
     "Recognition keeps a sharp point only when one within 1.25 mean edges is also sharp after this many "
     "plain smoothing passes (default 2, 0 = off; clean input only unless --plain-check-noisy)"},
    {"plain_check_on_noisy_input", &RecoverOptions::plain_check_on_noisy_input, kAny,
     kInBatch | kInReport | kReportInRecognition,
     "--plain-check-noisy",
     "Apply --plain-check on noisy input too (default: off there)",
     CliCheck::flag()},
    {"side_lock_full", &RecoverOptions::side_lock_full, at_least(0.0), kInBatch | kInReport,
     "--side-lock-full",
     "Geometry recovering: a sharp point whose input surface turns by less than this (radians across 2 "
     "sigma_c) is not pushed off it by another side's faces (default 0.25)"},
    {"side_lock_free", &RecoverOptions::side_lock_free, at_least(0.0), kInBatch | kInReport,
     "--side-lock-free",
     "... and is free above this turn, linearly between (default 0.5; 0 = no side lock, the paper's "
     "filter)"},
    {"thin_wall_lock", &RecoverOptions::thin_wall_lock, within(0.0, 1.0), kInBatch | kInReport,
     "--thin-wall-lock",
     "Geometry recovering: the least side-lock weight of a sharp point lying across a solid thinner than 2 "
     "sigma_c (two opposite faces, perpendicular to its normal, with the solid between them) (default "
     "0.25; 0 = off)"},
    {"rim_far_planes_move_rel", &RecoverOptions::rim_far_planes_move_rel, at_least(0.0),
     kInBatch | kInReport | kValidated,
     "--rim-far-planes",
     "After the edge-ring sharpening: a point of a recovered edge moves to where the planes of the keel "
     "3-6 mean edges beside the edge meet, at most this far (x mean edge; default 1; 0 = off; not on noisy "
     "input)"},
    {"rim_far_planes_one_side", &RecoverOptions::rim_far_planes_one_side, kAny, kInBatch | kInReport,
     "--rim-far-planes-one-side",
     "--rim-far-planes also moves a rim point with one side's far plane when the other side is narrower "
     "than 6 mean edges (but holds keel): the point slides along that side's face onto the far plane "
     "(default true; false = both planes needed)"},
    {"rim_far_planes_fill_gaps", &RecoverOptions::rim_far_planes_fill_gaps, kAny, kInBatch | kInReport,
     "--rim-far-planes-fill-gaps",
     "--rim-far-planes also moves a rim point whose own far planes were not accepted when both its "
     "neighbours along the edge have targets: by the mean of their moves (default true; false = it stays)"},
    {"rim_far_planes_prune_spurs", &RecoverOptions::rim_far_planes_prune_spurs, kAny, kInBatch | kInReport,
     "--rim-far-planes-prune-spurs",
     "--rim-far-planes leaves out of the edge chains a point with one recovered edge to a point with three or "
     "more (a spur through a sliver), so that it holds no rim point near it (default true; false = such a "
     "spur ends the chain)"},
    {"rim_far_planes_corners", &RecoverOptions::rim_far_planes_corners, kAny, kInBatch | kInReport,
     "--rim-far-planes-corners",
     "After the final clean-ups, --rim-far-planes also moves a corner where three or more recovered edges "
     "meet to the point nearest, in least squares, the far planes of the rim points 5-8 mean edges along its "
     "edges, and the edge points nearer it onto their edge's two planes' line (default true; false = corners "
     "stay where the clean-ups left them)"},
    {"rim_far_planes_fill_turn_deg", &RecoverOptions::rim_far_planes_fill_turn_deg, range(0.0, 180.0, true, false),
     kInBatch | kInReport | kValidated,
     "--rim-far-planes-fill-turn",
     "--rim-far-planes-fill-gaps moves such a point only as far as no triangle around it turns by more than "
     "this (degrees; default 20)",
     CliCheck::range(0.001, 180.0)},
    {"collapse_keeps_corners", &RecoverOptions::collapse_keeps_corners, kAny, kInBatch | kInReport,
     "--collapse-keeps-corners",
     "EdgeCollapse in the rounds keeps an end in place when it lies on the planes around both ends (a "
     "rebuilt corner beside a point of its crease) instead of merging at the midpoint, when that end is a "
     "corner (--collapse-corner-share) (default true; false = the paper's midpoint)"},
    {"collapse_corner_share", &RecoverOptions::collapse_corner_share, within(0.0, 1.0),
     kInBatch | kInReport | kValidated,
     "--collapse-corner-share",
     "--collapse-keeps-corners keeps only a corner: the smallest over the largest eigenvalue of the "
     "area-weighted normal tensor of its triangles at least this (default 0.1; 0 = any end that fits the "
     "planes)"},
    {"collapse_pseudo_sharp_rel", &RecoverOptions::collapse_pseudo_sharp_rel, at_least(0.0),
     kInBatch | kInReport | kValidated,
     "--collapse-pseudo-sharp",
     "The final clean-up's EdgeCollapse also takes edges between two sharp points that recognition did not "
     "mark, up to this many mean edges (default 0.1; 0 = sharp-region edges only, the paper)"},
    {"collapse_needle_rel", &RecoverOptions::collapse_needle_rel, at_least(0.0),
     kInBatch | kInReport | kValidated,
     "--collapse-needle",
     "The final clean-up's EdgeCollapse also takes the short edge of a needle between two sharp points (a "
     "triangle on it with both other edges at least 10 times as long), up to this many mean edges (default "
     "0.2; 0 = off)"},
    {"round_keel_needle_ratio", &RecoverOptions::round_keel_needle_ratio, at_least(0.0),
     kInBatch | kInReport | kValidated,
     "--round-keel-needle-ratio",
     "Each round's EdgeCollapse also takes the short edge (up to --collapse-needle mean edges) between two "
     "sharp inner points of a needle whose third corner is not sharp, when its other two edges are at least "
     "this many times as long; not on noisy input (default 5; 0 = off)"},
    {"sharpen_undo_junction_crossings", &RecoverOptions::sharpen_undo_junction_crossings, kAny,
     kInBatch | kInReport,
     "--sharpen-undo-junction-crossings",
     "After each round's VertexSharpen, moves that made triangles of two different patches intersect go "
     "back (default true; false = not done)"},
    {"edge_ring_held_guard", &RecoverOptions::edge_ring_held_guard, kAny, kInBatch | kInReport,
     "--edge-ring-held-guard",
     "Within --edge-ring-rings + 1 rings of a point the region hold kept, an edge-ring move that makes an "
     "edge of the moved point's faces sharp goes back (default true; false = not done)"},
    {"sharpen_held_own_side_deg", &RecoverOptions::sharpen_held_own_side_deg, within(0.0, 180.0),
     kInBatch | kInReport | kValidated,
     "--sharpen-held-own-side",
     "VertexSharpen: a sharp point the region hold kept whose input faces are flat within "
     "--sharpen-held-flat uses only the units within this (degrees) of its input normal (default 15; 0 = "
     "off)"},
    {"sharpen_held_flat_deg", &RecoverOptions::sharpen_held_flat_deg, within(0.0, 180.0),
     kInBatch | kInReport | kValidated,
     "--sharpen-held-flat",
     "With --sharpen-held-own-side: a held point is on one side when all its input faces lie within this "
     "(degrees) of their mean normal (default 10; 0 = every held point)"},
    {"keel_collapse_held_bent", &RecoverOptions::keel_collapse_held_bent, kAny, kInBatch | kInReport,
     "--keel-collapse-held-bent",
     "The keel-sliver collapse's longer limit (--keel-collapse-bent) also at points the region hold kept "
     "(default false: not there)"},
    {"keel_collapse_shared_point", &RecoverOptions::keel_collapse_shared_point, count(0, 2),
     kInBatch | kInReport,
     "--keel-collapse-shared-point",
     "The keel-sliver collapse's intersection guard also refuses a collapse that makes a triangle cross "
     "one it shares a single point with: 1 = of another patch (default), 2 = of any patch, 0 = such pairs "
     "are not tested"},
    {"slot_hold_share", &RecoverOptions::slot_hold_share, within(0.0, 1.0), kInBatch | kInReport | kValidated,
     "--slot-hold",
     "Hold a narrow slot (walls within 2.5 mean edges) when a trial VertexSharpen moves at least this "
     "share of its wall points half way to its middle: its sharp points are unmarked, its mouth's rims "
     "excepted (default 0.45; 0 = off; not on noisy input)"},
    {"post_filter_undo_crossings", &RecoverOptions::post_filter_undo_crossings, kAny, kInBatch | kInReport,
     "--post-filter-undo-crossings",
     "After the post-filter, points of two triangles it made cross move back towards where it found them "
     "(default true)"},
    {"untangle_shared_point", &RecoverOptions::untangle_shared_point, kAny, kInBatch | kInReport,
     "--untangle-shared-point",
     "The untangling also repairs, and its fold repair also refuses to make, a crossing of two triangles "
     "that share a single point; its crossing repair undoes a move that adds a pair (default true)"},
    {"fold_collapse_rel", &RecoverOptions::fold_collapse_rel, at_least(0.0), kInBatch | kInReport | kValidated,
     "--fold-collapse",
     "After the untangling, two triangles folded onto each other across their edge are removed by "
     "collapsing one of their edges no longer than this x mean edge, when that removes folds and makes "
     "none (default 1; 0 = off; not on noisy input)"},
    {"fold_collapse_wedge_deg", &RecoverOptions::fold_collapse_wedge_deg, range(0.0, 90.0, true, true),
     kInBatch | kInReport | kValidated,
     "--fold-collapse-wedge",
     "--fold-collapse: the widest wedge (degrees) between two triangles' planes that is a fold (default "
     "10)",
     CliCheck::range(0.001, 89.999)},
    {"edge_ring_held_inward", &RecoverOptions::edge_ring_held_inward, count(0, 2),
     kInBatch | kInReport | kValidated,
     "--edge-ring-held-inward",
     "Edge-ring sharpening within its rings + 1 of a point the region hold kept: 1 = a move loses its "
     "outward component along the point's input normal (default), 2 = an outward move is not made, 0 = off"},
    {"keel_collapse_held_rings", &RecoverOptions::keel_collapse_held_rings, count(0, 16), kInBatch | kInReport,
     "--keel-collapse-held-rings",
     "The keel-sliver collapse's longer limit (--keel-collapse-bent) within this many rings of a point the "
     "region hold kept: only with the side guard of --keel-collapse-near-flat there (default 1; 0 = no "
     "rule beside the held points)"},
    {"keel_collapse_near_flat_deg", &RecoverOptions::keel_collapse_near_flat_deg, within(0.0, 90.0),
     kInBatch | kInReport | kValidated,
     "--keel-collapse-near-flat",
     "With --keel-collapse-held-rings: a longer collapse there is refused when the removed point's fan is "
     "within this many degrees of flat and the collapse moves the surface towards the other side of the "
     "crease (default 90 = any fan; 0 = no longer collapse there)"},
    {"final_slivers_shared_point", &RecoverOptions::final_slivers_shared_point, count(0, 2),
     kInBatch | kInReport | kValidated,
     "--final-slivers-shared-point",
     "The sliver clean-ups after the mesh-recovering loop refuse a collapse that makes a triangle cross "
     "one it shares a single point with: 1 = of another patch (default), 2 = of any patch, 0 = such pairs "
     "are not tested; not on noisy input"},
    {"final_collapse_shared_point", &RecoverOptions::final_collapse_shared_point, count(0, 2),
     kInBatch | kInReport | kValidated,
     "--final-collapse-shared-point",
     "The final EdgeCollapse (and the one after the sliver clean-up) refuses a collapse that makes a "
     "triangle cross one it shares a single point with: 1 = of another patch (default), 2 = of any patch, "
     "0 = such pairs are not tested; not on noisy input"},
    {"final_slivers_retry", &RecoverOptions::final_slivers_retry, kAny, kInBatch | kInReport,
     "--final-slivers-retry",
     "When the steps after the last operator leave two triangles sharing a single point that cross, run "
     "them again with the sliver clean-ups' test on every such pair and keep that when it has fewer such "
     "crossings and no more self-intersecting pairs (default true; not on noisy input)"},
    {"rim_cut_guard", &RecoverOptions::rim_cut_guard, kAny, kInBatch | kInReport,
     "--rim-cut-guard",
     "After --rim-far-planes: a rim point that stands 0.5 mean edges or more out of the plane of a flat "
     "face within 4 mean edges (a shallow face cutting the edge short) moves no further out of it (default "
     "true; false = the far planes' moves as they are)"},
    {"final_slivers_apex_rel", &RecoverOptions::final_slivers_apex_rel, at_least(0.0),
     kInBatch | kInReport | kValidated,
     "--final-slivers-apex",
     "The sliver clean-ups after the mesh-recovering loop: a point of three triangles over a sliver base "
     "whose short edges the link condition refuses is collapsed into its nearest base point within this x "
     "mean edge, then the base goes as a sliver (default 0.25; 0 = off)"},
    {"sharpen_convex_cap", &RecoverOptions::sharpen_convex_cap, kAny, kInBatch | kInReport,
     "--sharpen-convex-cap",
     "VertexSharpen's moves rise no more than 0.06 mean edges over the plane of a flat face that is the "
     "third face of a convex corner at the point, at the tip of a short cut face only; clears class A's "
     "cut corners but costs about 0.12 s on the 24k-triangle benchmark (default false; not on noisy input)"},
    {"corner_refit_deg", &RecoverOptions::corner_refit_deg, within(0.0, 90.0), kInBatch | kInReport | kValidated,
     "--corner-refit",
     "After geometry recovering, at corners of three faces: a face whose units within 2 sigma_c fit a plane "
     "turned more than this (degrees) from the same face's units 2-4 sigma_c out takes the far fit's normal "
     "on those units (default 6; 0 = off; not on noisy input)"},
    {"corner_refit_offset_rel", &RecoverOptions::corner_refit_offset_rel, within(0.0, 2.0),
     kInBatch | kInReport | kValidated, "--corner-refit-offset",
     "With the corner refit: a refitted face whose far ring is flat (its flat part holds 20 units or more and "
     "--corner-refit-flat-share of its area) also moves its near units' centres along that part's normal onto "
     "its plane, each by at most this x sigma_c (default 0.3; 0 = off)"},
    {"corner_refit_flat_deg", &RecoverOptions::corner_refit_flat_deg, within(0.0, 90.0),
     kInBatch | kInReport | kValidated, "--corner-refit-flat",
     "A far ring is flat for the corner refit's offsets when its units within this (degrees) of their "
     "own mean normal hold --corner-refit-flat-share of its area (default 4.5)"},
    {"corner_refit_flat_share", &RecoverOptions::corner_refit_flat_share, within(0.0, 1.0),
     kInBatch | kInReport | kValidated, "--corner-refit-flat-share",
     "The share of a far ring's area its flat part must hold for the corner refit's offsets, which then "
     "use that part's plane (default 0.75; 1 = the whole ring flat)"},
    {"final_slivers_edge_rel", &RecoverOptions::final_slivers_edge_rel, at_least(0.0),
     kInBatch | kInReport | kValidated, "--final-slivers-edge",
     "The sliver clean-ups after the mesh-recovering loop sweep once more after their sweep at the first "
     "clean-up's limit (0.05), collapsing edges shorter than this x mean edge and splitting flat caps whose "
     "apex is as near the opposite edge (default 0.08; at or under 0.05 = no second sweep; not on noisy input)"},
    {"geometry_slide_cone_deg", &RecoverOptions::geometry_slide_cone_deg, range(0.0, 180.0, false, true),
     kInBatch | kInReport,
     "--geometry-slide",
     "Geometry recovering: faces turned by more than this (degrees) from a sharp point's normal pull it "
     "along its own tangent plane only, where its input normal is within 5-10 degrees of a keel triangle's "
     "(default 0 = off, the paper's step)",
     CliCheck::range(0.0, 179.0)},
    {"geometry_straddle_slide_deg", &RecoverOptions::geometry_straddle_slide_deg, within(0.0, 41.0),
     kInBatch | kInReport,
     "--straddle-slide",
     "Geometry recovering, with --geometry-slide 0: the slide only for sharp points beside a flat keel "
     "face turned by this to 41.4 degrees from their own (a crease recognition does not mark) whose plane "
     "passes within sigma_s of them (default 30; 0 = off)"},
    {"geometry_straddle_wide_deg", &RecoverOptions::geometry_straddle_wide_deg, within(0.0, 179.0),
     kInBatch | kInReport,
     "--straddle-wide",
     "Geometry recovering, with --straddle-slide: also slide beside a flat keel face turned up to this "
     "(degrees, above 41.4) whose plane passes within 2 sigma_s, for points within 5 degrees of their own "
     "flat face or 40 and more from it (default 50; 0 = off)"},
    {"geometry_hold_check_ratio", &RecoverOptions::geometry_hold_check_ratio, at_least(0.0),
     kInBatch | kInReport | kValidated,
     "--geometry-hold-ratio",
     "With --geometry-hold check: a candidate is held when its input faces form at least this share of the "
     "sharp length the filtered units form, in the region and over all candidates (default 0.35)"},
    {"geometry_hold_pool_min_points", &RecoverOptions::geometry_hold_pool_min_points, count(0),
     kInBatch | kInReport,
     "--geometry-hold-pool-min",
     "With --geometry-hold check: candidate regions of fewer points than this do not enter the pooled "
     "ratio and are held exactly when the pooled test passes (default 20; 0 = every region is also judged "
     "on its own)",
     CliCheck::none()},
    {"geometry_hold_gate_deg", &RecoverOptions::geometry_hold_gate_deg, within(0.0, 180.0),
     kInBatch | kInReport | kValidated,
     "--geometry-hold-gate",
     "With --geometry-hold check: a region is not held when its far keel (two flat sides 3-6 mean edges "
     "away) turns by at least this (degrees) at --geometry-hold-gate-share of its points or of all "
     "candidates' points (default 75; 0 = no gate)"},
    {"geometry_hold_gate_share", &RecoverOptions::geometry_hold_gate_share, within(0.0, 1.0),
     kInBatch | kInReport | kValidated,
     "--geometry-hold-gate-share",
     "With --geometry-hold check: the share of points for --geometry-hold-gate (default 0.25)"},
    {"min_normal_cos", &RecoverOptions::min_normal_cos, range(0.0, 1.0, false, true), kInReport | kValidated,
     "--min-normal-cos",
     "Flip prevention: a moved triangle stays within acos(this) of its recorded normal (default 0.4; 0 = "
     "only true flips refused)",
     CliCheck::range(0.0, 0.999)},
    {"boundary_hold_rings", &RecoverOptions::boundary_hold_rings, count(-1), kInReport,
     "--boundary-hold",
     "Hold sharp points within N edge rings of an open boundary (hole, crack, rim; default: the rings the "
     "filter support spans, ceil(2 sigma_c) = 3; 0 = only boundary points)",
     CliCheck::non_negative()},
    {"scale_group_ratio", &RecoverOptions::scale_group_ratio, at_least(0.0), kInReport,
     "--scale-groups",
     "Recover connected components whose mean edges differ by more than this factor separately, each with "
     "its own parameters (default 4, 0 = off)"},
    {"threads", &RecoverOptions::threads, count(0), kValidated,
     "--threads",
     "Worker threads (default 0 = all cores); the output does not depend on it"},
    {"relaxation_lambda", &RecoverOptions::relaxation_lambda, range(0.0, 1.0, true, false),
     kInBatch | kValidated},
    {"sharpen_passes", &RecoverOptions::sharpen_passes, count(0), kInBatch | kInReport | kValidated},
    {"final_sharpen_passes", &RecoverOptions::final_sharpen_passes, count(0),
     kInBatch | kInReport | kValidated},
    {"cap_min_angle_deg", &RecoverOptions::cap_min_angle_deg, range(90.0, 180.0, true, true),
     kInBatch | kInReport | kValidated},
    {"bisection_steps", &RecoverOptions::bisection_steps, count(0, 64), kInBatch},
    {"min_area_rel", &RecoverOptions::min_area_rel, at_least(0.0), kInBatch | kValidated},
    {"validate_each_step", &RecoverOptions::validate_each_step, kAny, kInBatch},
    {"side_lock_cone_deg", &RecoverOptions::side_lock_cone_deg, range(0.0, 90.0, true, false),
     kInBatch | kInReport},
    {"geometry_slide_keel_full_deg", &RecoverOptions::geometry_slide_keel_full_deg, within(0.0, 180.0),
     kInBatch | kInReport},
    {"geometry_slide_keel_free_deg", &RecoverOptions::geometry_slide_keel_free_deg, within(0.0, 180.0),
     kInBatch | kInReport},
    {"geometry_hold_turn_full_deg", &RecoverOptions::geometry_hold_turn_full_deg, within(0.0, 180.0),
     kInBatch | kInReport},
    {"geometry_hold_turn_free_deg", &RecoverOptions::geometry_hold_turn_free_deg, within(0.0, 180.0),
     kInBatch | kInReport},
    {"geometry_hold_check_deg", &RecoverOptions::geometry_hold_check_deg, within(0.0, 180.0),
     kInBatch | kInReport | kValidated},
    {"edge_ring_curved_full", &RecoverOptions::edge_ring_curved_full, at_least(0.0), kInBatch | kInReport},
    {"edge_ring_curved_free", &RecoverOptions::edge_ring_curved_free, at_least(0.0), kInBatch | kInReport},
    {"edge_ring_cone_deg", &RecoverOptions::edge_ring_cone_deg, range(0.0, 180.0, true, false),
     kInBatch | kInReport | kValidated},
    {"degenerate_min_angle_deg", &RecognitionOptions::degenerate_min_angle_deg, within(0.0, 60.0), kInBatch},
    {"degenerate_max_angle_deg", &RecognitionOptions::degenerate_max_angle_deg, within(60.0, 180.0), kInBatch},
    {"area_growth_tolerance", &RecognitionOptions::area_growth_tolerance, at_least(0.0), kInBatch},
    {"split_feature_sides", &RecognitionOptions::split_feature_sides, kAny, kInBatch},
    {"feature_side_cos", &RecognitionOptions::feature_side_cos, range(-1.0, 1.0, true, true), kInBatch},
};
// clang-format on

}  // namespace

bool OptionRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool low = min_open ? !(x > min) : !(x >= min);
  const bool high = max_open ? !(x < max) : !(x <= max);
  return !low && !high;
}

std::string OptionRange::describe() const {
  auto bound = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  std::string out;
  if (std::isfinite(min)) out += (min_open ? "> " : ">= ") + bound(min);
  if (std::isfinite(max))
    out += (out.empty() ? "" : " and ") + std::string(max_open ? "< " : "<= ") + bound(max);
  return out.empty() ? "finite" : out;
}

std::span<const RecoverOptionSpec> recover_option_table() { return kTable; }

OptionKind option_kind(const RecoverOptionSpec& spec) {
  return std::visit(
      [](auto member) {
        using T = typename detail::member_owner<decltype(member)>::value;
        if constexpr (std::is_same_v<T, double>)
          return OptionKind::Number;
        else if constexpr (std::is_same_v<T, bool>)
          return OptionKind::Boolean;
        else
          return OptionKind::Integer;
      },
      spec.member);
}

CliCheck cli_check(const RecoverOptionSpec& spec) {
  if (spec.cli.kind != CliCheck::Kind::FromRange) return spec.cli;
  const OptionRange& r = spec.range;
  const bool integer = option_kind(spec) == OptionKind::Integer;
  if (option_kind(spec) == OptionKind::Boolean) return CliCheck::none();
  const bool no_max = !std::isfinite(r.max) || (integer && r.max >= kOptionMaxCount);
  if (!std::isfinite(r.min) && no_max) return CliCheck::none();
  if (no_max && r.min == 0.0 && !r.min_open) return CliCheck::non_negative();
  if (no_max && ((r.min == 0.0 && r.min_open) || (integer && r.min == 1.0 && !r.min_open)))
    return CliCheck::positive();
  if (!no_max && std::isfinite(r.min) && !r.min_open && !r.max_open)
    return CliCheck::range(r.min, r.max);
  return spec.cli;  // no CLI form
}

void check_option_ranges(const RecoverOptions& options) {
  for (const RecoverOptionSpec& spec : kTable) {
    if (!(spec.places & kValidated)) continue;
    const double v =
        visit_option(options, spec, [](const auto& field) { return static_cast<double>(field); });
    if (spec.range.contains(v)) continue;
    char got[64];
    std::snprintf(got, sizeof got, "%g", v);
    throw InvalidInput("RecoverOptions." + std::string(spec.key) + " must be " +
                       spec.range.describe() + ", got " + got);
  }
}

bool is_recognition_option(const RecoverOptionSpec& spec) {
  return std::visit(
      [](auto member) {
        return std::is_same_v<typename detail::member_owner<decltype(member)>::type,
                              RecognitionOptions>;
      },
      spec.member);
}

bool reported_in_recognition(const RecoverOptionSpec& spec) {
  if (spec.places & kReportAtTop) return false;
  return is_recognition_option(spec) || (spec.places & kReportInRecognition) != 0;
}

}  // namespace whet
