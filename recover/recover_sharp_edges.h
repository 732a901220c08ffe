#pragma once
// recover_sharp_edges(): the whole bilateral sharp-edge recovering of the paper on a patch
// complex, in place. Sec. 3 (recognition) finds the sharp regions; Sec. 4.1 (geometry
// recovering) sharpens them with the bilateral filter and records the result as Hermite
// data units; Sec. 4.2/4.3 (mesh recovering) relaxes the sharp vertices, then repeats
// { VertexSharpen x10, MeshSlicing, EdgeCollapse } and finishes with VertexSharpen x2;
// a noisy input gets one post-filter pass on the non-sharp vertices. Non-sharp vertices
// never move except by that post-filter. See docs/recover.md.
#include <functional>
#include <string>
#include <vector>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/corner_unit_refit.h"
#include "recover/edge_collapse.h"
#include "recover/edge_collapse_keel.h"
#include "recover/edge_ring_sharpen.h"
#include "recover/fold_collapse.h"
#include "recover/geometry_hold_outcome.h"
#include "recover/geometry_recovering.h"
#include "recover/laplacian_relaxation.h"
#include "recover/mesh_slicing.h"
#include "recover/parameters.h"
#include "recover/post_filter.h"
#include "recover/recognition.h"
#include "recover/rim_cut_guard.h"
#include "recover/rim_far_planes.h"
#include "recover/shared_point_retry.h"
#include "recover/sliver_cleanup.h"
#include "recover/slot_hold_outcome.h"
#include "recover/untangle.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// When the final post-filter pass on the non-sharp vertices runs (Sec. 4.3).
enum class PostFilter {
  Automatic,  ///< when the input looks noisy (see RecoverOptions::noise_threshold_deg)
  Always,
  Never
};

/// Options of recover_sharp_edges(). Lengths are relative to the mean edge length ||e||.
struct RecoverOptions {
  /// Before everything (ours): collapse the sampler's sliver edges (see
  /// recover/sliver_cleanup.h); max_edge_rel = 0 turns it off.
  SliverCleanupOptions slivers{};
  /// Sec. 3 (its own sigma_c_rel / sigma_s_rel / cos_theta / mollification passes).
  RecognitionOptions recognition = recovery_recognition_options();
  /// The filter of Sec. 4 (geometry recovering, VertexSharpen, post-filter).
  double sigma_c_rel = kDefaultSigmaCRel;
  double sigma_s_rel = kDefaultSigmaSRel;
  int geometry_passes = 10;       ///< Sec. 4.1 filter passes on the sharp vertices
  /// Geometry recovering's side lock (ours; GeometryRecoveringOptions::side_lock_full):
  /// a filtered point whose input surface turns by less than `side_lock_full` radians
  /// across the support radius 2 sigma_c may not be pushed off it by the faces of another
  /// side (turned by more than `side_lock_cone_deg`); one turning by more than
  /// `side_lock_free` is free (a chamfer, blend, junction or noise), linearly between.
  /// Without it the passes pull the points beside a crease that turns by less than 90
  /// degrees onto the other face's plane (docs/recover-notes.md). side_lock_free = 0 gives the
  /// paper's filter.
  double side_lock_full = 0.25;
  double side_lock_free = 0.5;
  double side_lock_cone_deg = 30.0;  ///< faces beyond this from the point's normal belong to another side
  /// Geometry recovering's thin-wall lock (ours; GeometryRecoveringOptions::thin_wall_lock):
  /// the least side-lock weight of a point lying across a solid thinner than the support
  /// (two opposite input faces, each behind the other, both perpendicular to its normal
  /// within side_lock_cone_deg). In [0, 1]; 0 = off. 0.25: measured (docs/recover-notes.md).
  /// Not on noisy input (noise puts opposite faces everywhere).
  double thin_wall_lock = 0.25;
  /// Geometry recovering's other-face slide (ours; GeometryRecoveringOptions::slide_cone_deg):
  /// a plane turned by more than this (degrees) from a sharp point's current normal pulls
  /// it along its own tangent plane only, towards the line where the two meet, where its
  /// input normal is within geometry_slide_keel_full_deg (full) to _free_deg (none) of a
  /// keel triangle's normal within 2 sigma_c. 0 = off (the default: at 30 it takes
  /// freeform mc64 f1 0.951 -> 0.989 but rounded64's mean f1 down by 0.014,
  /// docs/recover-notes.md Known limits).
  double geometry_slide_cone_deg = 0.0;
  double geometry_slide_keel_full_deg = 5.0;   ///< GeometryRecoveringOptions::slide_keel_full_deg
  double geometry_slide_keel_free_deg = 10.0;  ///< GeometryRecoveringOptions::slide_keel_free_deg
  int relaxation_passes = 3;      ///< Laplacian relaxation passes before the loop
  double relaxation_lambda = 0.5; ///< umbrella step
  int rounds = 4;                 ///< loop rounds (the paper: 3 to 5)
  int sharpen_passes = 10;        ///< VertexSharpen runs per round
  int final_sharpen_passes = 2;   ///< VertexSharpen runs after the loop
  /// VertexSharpen stops a run early once no point moves further than this x ||e|| in a
  /// pass (0 = always the full count).
  double sharpen_converged_rel = 1e-3;
  /// MeshSlicing + EdgeCollapse once more after the final VertexSharpen (not in the
  /// paper: removes the caps the last sharpening made, which would stay as slivers);
  /// and, when the final sliver clean-up collapsed something, EdgeCollapse once more
  /// after it (then the sliver clean-up again if that collapsed something): a
  /// degenerate triangle beside a needle (a zero-length edge between two sharp points,
  /// which is not a sharp-region edge) has an arbitrary normal, so EdgeCollapse's flip
  /// guard or the link condition refuses the needle's short edge until the sliver
  /// clean-up has removed it (docs/recover-notes.md, Decisions).
  bool final_cleanup = true;
  double alpha = 0.4;             ///< EdgeCollapse length limit alpha * sigma_c
  double cap_min_angle_deg = 150.0;  ///< MeshSlicing: a cap has an angle above this
  int bisection_steps = 12;       ///< flip-preventing binary search halvings
  /// Flip prevention: a triangle may not turn further than acos(this) from its normal
  /// recorded after relaxation (0 = only true flips are refused). 0.4 (66 degrees) lets
  /// a chamfer triangle turn onto either side of an edge up to ~130 degrees of turn and
  /// refuses the folds that made self-intersections (measured: docs/decisions.md).
  double min_normal_cos = 0.4;
  /// Sharp points within this many edge rings of an open boundary (a hole, a crack, the
  /// rim of an open surface) are held like the keel: their filter support is cut off
  /// by the boundary, so the prediction is biased and sharpening folds the triangles
  /// between them and the held boundary points (measured on the hostile meshes with
  /// holes and cracks, docs/hardening.md). 0 = only the boundary points are held;
  /// kAutomaticBoundaryHold (the default) = the rings the filter support spans,
  /// ceil(2 * sigma_c_rel) (3 at the default sigma_c = 1.5 ||e||).
  int boundary_hold_rings = kAutomaticBoundaryHold;
  static constexpr int kAutomaticBoundaryHold = -1;
  /// Connected components whose mean edges differ by more than this factor are
  /// recovered separately, each with parameters from its own mean edge
  /// (recover/scale_groups.h); 0 = one set of parameters for the whole model.
  double scale_group_ratio = 4.0;
  /// Smallest area a moved triangle may keep, relative to ||e||^2.
  double min_area_rel = 1e-6;
  /// Move points back towards the input where the recovered surface intersects itself
  /// (recover/untangle.h), before the post-filter.
  bool untangle = true;
  PostFilter post_filter = PostFilter::Automatic;
  /// Plain bilateral passes on a copy that give the post-filter its mollified normals
  /// (see recover/post_filter.h; 0 = the triangles' own normals, the paper's plain pass).
  int post_filter_mollification_passes = 3;
  /// The post-filter moves every inner and common point (ours; the recovered edges hold
  /// because their points lie on the planes of both sides), not only the non-sharp ones
  /// as in the paper (false), which leaves the scattered points that recognition marks
  /// on noisy input as creases.
  bool post_filter_all_points = true;
  /// Passes of the post-filter (the paper: one).
  int post_filter_passes = 1;
  /// After the post-filter, points of a pair of triangles that the post-filter made cross
  /// (and that did not cross before it) move back towards where it found them
  /// (undo_crossing_moves, recover/untangle.h), as after the other steps that move points:
  /// the post-filter runs after the untangling, so nothing else would repair them
  /// (session 30; bundled two_grooves noise64: 6 such pairs -> 0; over the 65 noise64 rows
  /// of the harness sets 263 self-intersecting pairs -> 162).
  bool post_filter_undo_crossings = true;
  /// The input counts as noisy when the median angle between the normals of adjacent
  /// triangles exceeds this (degrees, measured on the input before anything changes).
  /// A noisy input gets the automatic post-filter and the coarser sliver clean-up below.
  double noise_threshold_deg = 8.0;
  /// Sliver clean-up edge limit for noisy input (x ||e||; replaces slivers.max_edge_rel):
  /// edges shorter than a few noise amplitudes carry no shape, only random normals.
  double noisy_sliver_edge_rel = 0.6;
  /// On noisy input every sliver clean-up holds each triangle a collapse changes to the
  /// local surface normal as well as to its old normal (SliverCleanupOptions::
  /// hold_to_local_normal): the first one, whose collapses reach noisy_sliver_edge_rel,
  /// within this many degrees ((0, 90]), the later ones within 90. Without it those
  /// collapses turned triangles the noise had already tilted past the surface, folds the
  /// post-filter then laid flat upside down (session 30: over the 65 noise64 rows of the
  /// harness sets, flipped triangles away from any input flip 35 -> 16; the same cone in
  /// the later clean-ups too gave 8 but left 80 % more self-intersecting pairs).
  double noisy_sliver_local_cone_deg = 80.0;
  /// Keel-sliver collapse after the final VertexSharpen, before the final MeshSlicing +
  /// EdgeCollapse (ours, issue 7; recover/edge_collapse_keel.h): edges from a point of a
  /// recovered sharp edge to an inner point beside it that are no longer than this x
  /// ||e|| are collapsed into the edge's point. Negative (the default) = EdgeCollapse's
  /// limit alpha * sigma_c_rel (0.6 ||e||): the strip beside an edge keeps no edge that
  /// EdgeCollapse would have removed inside the sharp region; 0 = off.
  double keel_collapse_rel = -1.0;
  /// The keel-sliver collapse's longer limit (x ||e||) for a point beside the edge whose
  /// input surface bends at the filter's scale (the edge-ring sharpening's curvature
  /// weight is above 0: what is left of a blend), collapsed into an edge point on one
  /// patch; such a collapse must also pass the sharpening's flip guard
  /// (recover/edge_collapse_keel.h). 2: the band that rounded sampling bends inwards
  /// beside the sharp region is about two edges wide (the reason for edge_ring_rings =
  /// 2; docs/recover-notes.md). 0 (or below keel_collapse_rel) = off. Not on noisy input (the
  /// noise bends every point's surface).
  double keel_collapse_bent_rel = 2.0;
  /// Edge-ring sharpening after the final VertexSharpen, before the keel-sliver collapse
  /// (ours, issue 7; recover/edge_ring_sharpen.h): the keel points beside a recovered
  /// edge whose input surface bends by more than edge_ring_curved_full radians across
  /// 2 sigma_c (a full step above edge_ring_curved_free; the side lock's limits) are
  /// moved by Eq. 4 against the units of their own side (within edge_ring_cone_deg of
  /// their input normal). Passes: negative (the default) = final_sharpen_passes; 0 = off.
  /// Skipped on noisy input (noise bends every surface beyond the limit; the non-sharp
  /// region there moves only by the post-filter).
  int edge_ring_passes = -1;
  int edge_ring_rings = 2;  ///< rings of keel points beside the edge (EdgeRingSharpenOptions::rings)
  double edge_ring_curved_full = 0.25;
  double edge_ring_curved_free = 0.5;
  double edge_ring_cone_deg = 30.0;
  /// Keep recognition's plain-mollification check (RecognitionOptions::plain_check_passes)
  /// on noisy input. Off by default: measured at 64^3 on the bundled models, the check
  /// lifts clean recovery (mean f1 0.976 -> 0.983; the cylinder 0.949 -> 1.000, its
  /// normal error 1.08 -> 0.87 degrees) because the bilateral copy sharpens the curved
  /// side next to a rim and the plain copy does not, but on noisy input it thins the band
  /// recovery needs (mean f1 0.868 -> 0.860).
  bool plain_check_on_noisy_input = false;
  /// Check validate() and every patch's topology after every operator (slow; tests).
  bool validate_each_step = false;
  /// Worker threads for the parallel loops (0 = all cores). The result does not depend
  /// on it, bit for bit (docs/performance.md). Used for every step, so it overrides
  /// recognition.threads.
  int threads = 0;
  /// Called after each step with its name and the fraction of the job done, for
  /// progress output. May be empty.
  std::function<void(const std::string& step, double fraction)> progress;

  // frf10 (freeform's obtuse creases): the region hold of geometry recovering.
  /// Geometry recovering's region hold (ours; GeometryRecoveringOptions::hold_turn_full_deg):
  /// a connected sharp region whose median turn (within sigma_c of its points) is at most
  /// geometry_hold_turn_full_deg keeps its input faces as units (no filter passes), none
  /// held from geometry_hold_turn_free_deg on, fewer passes between. 0 = off (the default:
  /// for inputs sampled as creases, marching cubes and surface nets; at 70 it takes freeform
  /// mc64 f1 0.955 -> 0.986 and sn64 0.608 -> 0.993, but rounded sampling's obtuse blends
  /// need the passes: rounded64 freeform 0.495 -> 0.094, docs/recover-notes.md "Per-region
  /// decisions for freeform's obtuse creases").
  double geometry_hold_turn_full_deg = 0.0;
  double geometry_hold_turn_free_deg = 85.0;

  // ---- task rnd10 (session 10): far-keel planes at recovered rims ----
  /// After the edge-ring sharpening, before the keel-sliver collapse (ours, issue 7;
  /// recover/rim_far_planes.h): a point of a recovered edge moves to the line where the
  /// planes of the keel 3-6 ||e|| beside the edge meet (rounded sampling's rims lie
  /// 0.26-0.36 ||e|| inside), at most this far (x ||e||); 0 = off. Skipped on noisy input
  /// (the keel planes there are the noise's; the post-filter moves the region anyway).
  double rim_far_planes_move_rel = 1.0;

  // flp10 (session 10, issue 7: new flipped triangles outside the bundled models):
  /// EdgeCollapse in the rounds keeps a rebuilt corner in place when it merges it with a
  /// point of one of its creases (EdgeCollapseOptions::quadric_placement: an end that
  /// lies on the planes of the triangles around both ends stays, instead of the paper's
  /// midpoint), when that end is a corner (collapse_corner_share). false: the paper's
  /// midpoint. On by default again since session 11 (flpa11): off in session 10, when
  /// together with the far-keel rim planes it left 2 new flipped triangles on the bundled
  /// rounded64 cylinder; the cause was the rule keeping crease points there (a rim point
  /// beside a band point), not corners, and collapse_corner_share restricts it to corners.
  /// Fixes unseen thin_rib at sn64 (docs/recover-notes.md, session 11).
  bool collapse_keeps_corners = true;
  /// The final clean-up's EdgeCollapse (and the one after the sliver clean-up) also
  /// takes every edge between two sharp points no longer than this many mean edges, not
  /// only the sharp-region edges (EdgeCollapseOptions::pseudo_sharp_max_length): a needle
  /// whose short edge recognition did not mark. 0: sharp-region edges only (the paper).
  /// 0.1: measured (docs/recover-notes.md, session 10; at alpha sigma_c = 0.6 mc64
  /// mm_stepped_shaft's e_mean went above the input's).
  double collapse_pseudo_sharp_rel = 0.1;

  // ---- task flpa11 (session 11): the corner rule only at corners ----
  /// With collapse_keeps_corners: the end kept in place must be a corner, the smallest
  /// over the largest eigenvalue of the area-weighted normal tensor of its triangles at
  /// least this (EdgeCollapseOptions::corner_min_share; dimensionless, in [0, 1]; crease
  /// points stay below 0.03, thin_rib's rebuilt corners 0.12-0.55). 0: session 10's rule
  /// (any end that fits the planes). 0.1 measured (docs/recover-notes.md, session 11: 0.05 took
  /// unseen sn64 pyramid's hausdorff above the input's; 0.1 and 0.2 clean).
  double collapse_corner_share = 0.1;
  // flpb11 (session 11, issue 7: new flipped triangles in the other-samplers sweep):
  /// The final clean-up's EdgeCollapse (and the one after the sliver clean-up) also takes
  /// the short edge of a needle between two sharp points, up to this many mean edges: an
  /// edge recognition did not mark whose triangle on one side has both other edges at
  /// least 10 times as long (recover/needle_edges.h). 0 = off (the pseudo-sharp length
  /// limit above only). A needle beside a rebuilt crease has one face's normal and its
  /// centroid nearer the other face (concave_corner at rounded 48^3: 0.11 / 1.90 / 1.86
  /// ||e||, counted as flipped).
  double collapse_needle_rel = 0.2;
  // ---- session 27 (issue 7: a flipped triangle away from the input's, random s1
  // rounded64 rand_mm_3) ----
  /// Each round's EdgeCollapse also takes the short edge of a keel needle: an edge between
  /// two sharp inner points of one patch that recognition did not mark, no longer than
  /// collapse_needle_rel mean edges, on a triangle whose third corner is not sharp and
  /// whose other two edges are both at least this many times as long (dimensionless; 0 =
  /// off, the paper's sharp-region edges only; 1 or less: every such edge up to the
  /// length). VertexSharpen can bring the two sharp ends of such an edge together
  /// (0.86 -> 0.13 ||e|| in round 1); MeshSlicing splits
  /// sharp-region caps only, so the keel needle stays, turns 101 degrees from the truth in
  /// round 2 and is never taken (its short edge had grown to 0.35 ||e|| by the final
  /// clean-up). 5: measured (docs/recover-notes.md, session 27); 10 missed that needle
  /// (1.22 / 0.13), taking needles of any apex gave new flipped triangles, and taking
  /// edges of junction curves too gave new folds (NeedleEdgeOptions::keel_needles_only).
  /// Not on noisy input.
  double round_keel_needle_ratio = 5.0;
  /// After each round's VertexSharpen, the moves that made two triangles of different
  /// patches intersect go back (half way, up to 4 times, then all the way;
  /// undo_crossing_moves with between_patches_only): at a junction where one patch's
  /// sheet continues another's in the same plane, the sharpened junction points slid one
  /// sheet over the other, which no flip guard sees (mc64r mm_l_bracket: 7 pairs after
  /// round 1, 1 left by the untangling). Pairs within one patch are left to the
  /// untangling (undoing those too made two_grooves at 48^3 worse: rd48 4 -> 23 new
  /// flipped). false: not done.
  bool sharpen_undo_junction_crossings = true;
  // ---- task frf11 (session 11): the region hold decided by its outcome ----
  /// When the hold is not forced (geometry_hold_turn_full_deg = 0): the sharp regions whose
  /// median turn is at most this (degrees) are candidates for geometry recovering's region
  /// hold, and the hold is kept where it forms the crease (recover/geometry_hold_outcome.h):
  /// the mesh-recovering rounds run on a copy of the candidates, against their input faces
  /// and against the filtered units; a region is held when the former form at least
  /// geometry_hold_check_ratio of the latter's sharp length, in the region and over all
  /// candidates. Crease-sampled obtuse creases pass (freeform mc64 / sn64), rounded
  /// freeform's and the rounded cylinder's blends do not; but rounded sampling's 90-degree
  /// blends whose median turn within sigma_c is at most 70 degrees pass too (their input
  /// faces form edges turning by more than theta), and lose: rounded64 concave_corner f1
  /// 0.984 -> 0.639. 0 = off; 70 (the measured candidate limit) is the default since
  /// session 12, with the far-keel gate below (geometry_hold_gate_deg) that rejects those
  /// blends. Not on noisy input. docs/recover-notes.md "The region hold decided
  /// by its outcome (session 11, frf11)".
  double geometry_hold_check_deg = 70.0;  // kgt12: on by default with the far-keel gate (was 0)
  double geometry_hold_check_ratio = 0.35;  // hold13: was 0.5 (with geometry_hold_pool_min_points below)
  int geometry_hold_check_rounds = 2;  ///< rounds of the check's mesh recovering
  // ---- task spr11 (session 11): the straddle slide ----
  /// Geometry recovering's straddle slide (GeometryRecoveringOptions::straddle_slide_cone_deg,
  /// degrees; 0 = off): with geometry_slide_cone_deg = 0, the other-face slide only for the
  /// points whose support holds a flat keel face turned from their input normal by this to
  /// 41.4 degrees (a crease recognition does not mark) whose plane passes within sigma_s of
  /// them. 30: removes unseen shallow_prism sn64's new flipped triangle (a cap corner put
  /// 0.37 ||e|| outside the side beside the prism's 40-degree edge); the full harness
  /// changes little elsewhere (docs/recover-notes.md "The straddle slide (session 11, spr11)").
  double geometry_straddle_slide_deg = 30.0;
  // ---- task kgt12 (session 12): the far-keel gate; the outcome-checked hold by default ----
  /// The outcome check (geometry_hold_check_deg, now 70 by default) holds a region only
  /// when its far keel does not show a right angle (recover/far_keel_gate.h): fewer than
  /// geometry_hold_gate_share of its points, and of all the candidates' points, have two
  /// flat keel sides 3-6 ||e|| away turning by at least geometry_hold_gate_deg (degrees;
  /// 0 = no gate, the check of frf11 alone). Measured: rounded sampling's 90-degree blends
  /// that pass the length test 0.37-1.00 of their points (flat sides 80-89 degrees apart),
  /// crease-sampled freeform at every sampler 0-0.07 (its curved side bends the far keel),
  /// truly obtuse flat creases (random polyhedra, 51-65 degrees) 0. docs/recover-notes.md "The
  /// far-keel gate (session 12, kgt12)".
  double geometry_hold_gate_deg = 75.0;
  double geometry_hold_gate_share = 0.25;
  // ---- task rim12 (session 12): folds made by the keel-sliver collapse's bent rule ----
  /// The keel-sliver collapse's fold guard (KeelCollapseOptions::fold_turn_deg, degrees;
  /// 0 = off): a collapse longer than keel_collapse_rel (the bent rule) is refused when a
  /// surviving triangle turns by more than this in it and ends more than
  /// keel_collapse_fold_recorded_deg from its recorded normal, farther than before.
  /// Removes random seed 3 rand_poly_1 rounded64's 2 new flipped triangles (folded about
  /// 40 degrees across a 90-degree rim); docs/recover-notes.md "Folds made by the
  /// keel-sliver collapse's bent rule (session 12, rim12)".
  double keel_collapse_fold_turn_deg = 30.0;
  double keel_collapse_fold_recorded_deg = 60.0;  ///< degrees; see keel_collapse_fold_turn_deg
  /// The keel-sliver collapse's turn-over guard for its short collapses
  /// (KeelCollapseOptions::short_turn_guard): a collapse no longer than keel_collapse_rel
  /// is refused when a surviving triangle ends with a non-positive cosine against both its
  /// recorded and its input normal, which it did not have before (where the kept point is on
  /// one patch). Sweep rd64r freeform with
  /// corner_refit_deg: a strip triangle already 63 degrees off its recorded normal turned
  /// 74 degrees more (to 130 / 124 degrees off its recorded / input normal) in a 0.37 ||e||
  /// collapse and stayed flipped. docs/recover-notes.md, session 21 (ke21).
  bool keel_collapse_turn_guard = true;
  // ---- tasks kg22 / kh23 (sessions 22-23): where the keel-sliver collapse's longer collapses go ----
  /// The slide of the keel-sliver collapse's longer collapses (KeelCollapseOptions::
  /// slide_rel, slide_deg): a collapse longer than keel_collapse_rel that would leave a
  /// triangle of three sharp corners more than keel_collapse_slide_deg from its recorded
  /// normal moves the kept point along its recovered edge's own curve (a quadratic fitted
  /// to the edge chain, six points each side), by up to keel_collapse_slide_rel times its
  /// distance to the nearer edge neighbour, to the place that brings those triangles
  /// nearest their recorded normals and passes every triangle guard. 0 = off. On kg22's 22
  /// probe rows new flipped 9 -> 6 (sweep rd64r cylinder 3 -> 1, random seed 2 rounded64
  /// rand_poly_0 3 -> 2); docs/recover-notes.md "The keel-sliver collapse's slide along the
  /// edge's own curve (session 23, kh23)". 0.5 until session 25; 0.7 since, with the rim
  /// gaps filled (rim_far_planes_fill_gaps): every value in 0.6-0.8 removes the rd64r
  /// cylinder's last flipped triangle and moves no other probe row's count.
  double keel_collapse_slide_rel = 0.7;
  double keel_collapse_slide_deg = 20.0;  ///< degrees; see keel_collapse_slide_rel
  // ---- task geo13 (session 13): cut corners, the straddle slide's wide range ----
  /// Geometry recovering's wide straddle (GeometryRecoveringOptions::straddle_wide_max_deg,
  /// degrees; 0 = off; needs geometry_straddle_slide_deg > 0): a point also slides beside a
  /// flat keel face turned up to this from its input normal whose plane passes within 2
  /// sigma_s, when its own nearest flat face is within 5 degrees of its normal or at least
  /// 40 degrees from it (not on a rounded blend's flank). Removes 9 of the 13 class-A
  /// hausdorff misses of random seeds 1-4 (a box's edge cut short by a shallow face,
  /// the box faces run on past the cut); docs/recover-notes.md "Cut corners: the straddle
  /// slide's wide range by the own flat face (session 13, geo13)".
  double geometry_straddle_wide_deg = 50.0;
  // ---- task vol13 (session 13): one-sided far-keel rim planes ----
  /// The far-keel rim planes (rim_far_planes_move_rel) also move a rim point when only one
  /// side's far plane is accepted and the other side is narrower than the 3-6 ||e|| strip
  /// but holds keel (e.g. a flange's edge face): the point slides along that side's face
  /// at the edge onto the accepted plane (RimFarPlaneOptions::one_side). Measured:
  /// rounded64 mm_l_bracket rim points moved 120 -> 436 of 577, volume 0.9752 -> 0.9781
  /// of the truth's, normal error 3.021 -> 2.800 deg;
  /// docs/recover-notes.md "One-sided far-keel rim planes (session 13, task vol13)".
  bool rim_far_planes_one_side = true;
  // ---- session 25: single gaps in the far-keel rim moves ----
  /// The far-keel rim planes also move a chain point whose own planes were not accepted
  /// when both its chain neighbours have targets: by the mean of their displacements
  /// (RimFarPlaneOptions::fill_gaps). Measured: random seed 2 rounded64 rand_poly_5 new
  /// flipped 1 -> 0 (3 points filled); docs/recover-notes.md "Gaps in the far-keel rim
  /// moves (session 25)".
  bool rim_far_planes_fill_gaps = true;
  /// A gap's point moves only as far as no triangle around it turns by more than this
  /// (degrees, in (0, 180]; RimFarPlaneOptions::fill_max_turn_deg): no fit of its own
  /// supports its move. 45 (the other rim moves' bound) left a strip sliver turned over on
  /// the sweep's rd48 cylinder.
  double rim_far_planes_fill_turn_deg = 20.0;
  // ---- session 26: single-edge spurs in the rim chains ----
  /// The far-keel rim planes leave single-edge spurs out of the edge chains
  /// (RimFarPlaneOptions::prune_spurs): a chain point with one recovered edge, to a point
  /// with three or more, is no chain end, so the rim beside it moves. Measured: the
  /// sweep's rd64r cylinder's last flipped triangle is gone (a cap triangle over a rim
  /// point the spur had held 0.19 ||e|| up the wall), and f1 and normal error improve on
  /// every probe row that changes; docs/recover-notes.md "Spurs in the rim chains (session 26)".
  bool rim_far_planes_prune_spurs = true;
  // ---- session 28: corners from the chains' far planes ----
  /// After the final clean-ups, the corners where three or more recovered edges meet (inner
  /// or common points) move to the point nearest, in least squares, the far planes of the
  /// rim points 5-8 ||e|| along their chains, and the chain points nearer them onto their
  /// chain's two planes' line (RimFarPlaneOptions::corners_only; needs the far-keel rim
  /// planes, not on noisy input); before, the chain ends and the 3 ||e|| beside them kept
  /// the units' position, 0.3-0.55 ||e|| inside on rounded input. docs/recover-notes.md
  /// "Corners from the chains' far planes (session 28)".
  bool rim_far_planes_corners = true;
  // ---- task hold13 (session 13): the edge-ring sharpening beside held regions ----
  /// Within edge_ring_rings + 1 edge rings of a point the region hold kept (the outcome
  /// check's or the forced hold's), an edge-ring move that makes an edge of the moved
  /// point's faces sharp (cos_theta) is taken back (recover/held_ring_guard.h): the held
  /// side keeps marching cubes' 0.1 ||e|| slivers, which such a move turns by 45-60
  /// degrees. Freeform mc64r f1 0.931 -> 0.994, mc64s 0.970 -> 0.998; docs/recover-notes.md
  /// "The edge-ring sharpening beside held regions (session 13, hold13)".
  bool edge_ring_held_guard = true;
  /// The outcome check's small regions (HoldOutcomeOptions::pool_min_points): candidates of
  /// fewer points than this neither enter the pooled ratio nor need their own, and are held
  /// exactly when the pooled test passes (far-keel gate permitting); with it the length test
  /// asks geometry_hold_check_ratio 0.35 (was 0.5). Surface nets at 48^3 cut freeform's
  /// creases into 2 regions of 379 points (ratio 0.44) and 48 of 1-14 (mostly 0; pooled
  /// 0.36, rejected): now held, f1 0.314 -> 0.879; rounded freeform pools 0.10-0.13 (rd48,
  /// rd64r), rejected as before. 0 = every region judged on its own too (as before).
  std::size_t geometry_hold_pool_min_points = 20;
  // ---- task fe13 (session 13): the keel-sliver collapse's side guard ----
  /// KeelCollapseOptions::side_flat_deg (degrees; 0 = off): at the points the region hold
  /// kept (geometry_hold_check_deg), a bent-rule collapse is refused when the removed
  /// point's fan is flat within this and the collapse moves the surface there towards the
  /// other side of the crease; with the hold forced (geometry_hold_turn_full_deg), at
  /// every point. Freeform mc64 e_mean 1.050x -> 1.009x the input's (f1 and
  /// hausdorff unchanged); docs/recover-notes.md "Freeform's e_mean at mc64 (session 13,
  /// fe13)".
  double keel_collapse_side_flat_deg = 5.0;
  // ---- task ff14 (session 14): the held band on its own side ----
  /// VertexSharpenOptions::own_side_cone_deg / own_side_flat_deg (degrees; 0 = off): a sharp
  /// point the region hold kept whose input faces all lie within sharpen_held_flat_deg of
  /// their mean normal (off the chamfer: on one side of the crease) is moved by Eq. 4
  /// against the units within sharpen_held_own_side_deg of that normal only, in every
  /// VertexSharpen of the rounds and the final one; the other side's planes no longer pull
  /// the held band's outer points onto their extension. Freeform mc48 (sweep) f1 0.831 ->
  /// 0.977 with keel_collapse_held_bent false; docs/recover-notes.md "The held band on its
  /// own side (session 14, ff14)".
  double sharpen_held_own_side_deg = 15.0;
  double sharpen_held_flat_deg = 10.0;  ///< degrees; see sharpen_held_own_side_deg
  /// The keel-sliver collapse's longer (bent) limit also at points the region hold kept
  /// (true, as before) or not there (false): a held region is crease-sampled, its keel was
  /// not bent towards a blend, and the bent collapses chord its curved side (freeform mc48
  /// e_mean 1.16x -> 1.05x the input's with the own-side VertexSharpen).
  bool keel_collapse_held_bent = false;
  // ---- task si14 (session 14): the keel-sliver collapse's crossings beyond a shared point ----
  /// KeelCollapseOptions::shared_point_crossings: 0 = off, 1 = the collapse's
  /// intersection guard also refuses a collapse that makes a triangle cross one of
  /// another patch it shares a single point with (a crossing no count sees, which the
  /// final MeshSlicing turns into a counted pair), 2 = of any patch. 1: random mc64 seed
  /// 3 rand_mm_4 and seed 4 rand_mm_1 1 -> 0 new self-intersecting pairs, seed 2
  /// rand_mm_4 2 -> 0 shared-point crossings; 2 adds new flips on single-patch models
  /// (si13: unseen sn64 pyramid 0 -> 3). docs/recover-notes.md "Shared-point crossings,
  /// counted and prevented (session 14, si14)".
  int keel_collapse_shared_point = 1;
  // ---- task sw15 (session 15): narrow slots held by their outcome ----
  /// SlotOutcomeOptions::min_collapse_share (0 = off): after geometry recovering, a
  /// candidate slot (two faces of a point's patch facing each other across at most 2.5
  /// ||e||) whose wall points a trial (relaxation + one VertexSharpen on a copy) moves half
  /// way to its middle is held (its sharp points unmarked, the slot's mouth excepted), and
  /// geometry recovering runs again. Not on noisy input. recover/slot_hold_outcome.h;
  /// docs/recover-notes.md "Slots held by their outcome (session 15, sw15)".
  double slot_hold_share = 0.45;
  // ---- task sp15 (session 15): the untangling's crossings beyond a shared point ----
  /// UntangleOptions::shared_point_pairs and UnfoldOptions::shared_point_pairs: the
  /// untangling also repairs, and its fold repair also refuses to make, a crossing of two
  /// triangles sharing exactly one point (kernel/shared_point_crossings.h); with it also
  /// UntangleOptions::undo_new_pairs (sp15b): a crossing-repair round's move that adds a
  /// pair is undone, so the repair never adds one. docs/recover-notes.md "Shared-point
  /// crossings in the untangling, second attempt (session 15, sp15b)".
  bool untangle_shared_point = true;
  // ---- task sf16 (session 16): edge folds left by the operators ----
  /// FoldCollapseOptions::max_edge_rel (x ||e||; 0 = off): after the untangling, two
  /// triangles of one patch folded onto each other across their shared edge (wedge under
  /// 10 degrees) are removed by collapsing one of their edges no longer than this into
  /// its other end, which stays in place, when that removes folds and makes none, turns
  /// no other triangle over and makes no new intersection. Not on noisy input.
  /// recover/fold_collapse.h; docs/recover-notes.md "Edge folds at rounded 48^3
  /// (session 16, sf16)".
  double fold_collapse_rel = 1.0;
  /// FoldCollapseOptions::fold_wedge_deg: the widest wedge (degrees, in (0, 90)) between
  /// two triangles' half-planes that counts as a fold for the collapse.
  double fold_collapse_wedge_deg = 10.0;
  // ---- task ff16 (session 16): the edge ring and the keel collapse beside held regions ----
  /// EdgeRingSharpenOptions::inward_points / inward_mode for the edge ring's movers within
  /// edge_ring_rings + 1 rings of a held point (the held-ring guard's reach): 0 = off,
  /// 1 = the move loses its component along the point's input normal when that points
  /// outwards, 2 = an outward move is not made. In [0, 2].
  int edge_ring_held_inward = 1;
  /// The keel-sliver collapse's bent rule (keel_collapse_bent_rel) for a removed point
  /// within this many rings of a held point (not held itself: keel_collapse_held_bent):
  /// only under the side guard of keel_collapse_near_flat_deg (0 = no rule here, as
  /// before). >= 0.
  int keel_collapse_held_rings = 1;
  /// KeelCollapseOptions::near_side_flat_deg at those points (degrees, [0, 90]): a bent
  /// collapse whose removed point's fan is within this of flat and which moves the surface
  /// towards the other side of the crease is refused; 90 = any fan. 0 = no bent collapse
  /// there at all (ff15's rule: sweep freeform mc48 hausdorff 0.57x -> 0.90x the input's,
  /// bundled mc64 0.59x -> 0.755x; with 90: 0.47x and 0.59x, mc48 e_mean 1.046x -> 0.935x,
  /// sn48 normal error 1.018x -> 0.961x). docs/recover-notes.md "The edge ring inwards and
  /// the side guard beside held regions (session 16, ff16)".
  double keel_collapse_near_flat_deg = 90.0;
  // ---- task sp16 (session 16): collapses after the loop and crossings beyond a shared point ----
  /// SliverCleanupOptions::shared_point_crossings of the final sliver clean-ups (after
  /// the mesh-recovering loop; the clean-up before recognition is unchanged): 0 = off,
  /// 1 = pairs of two patches (with final_collapse_shared_point 1: sweep mc64s
  /// mm_sandwich 2 -> 0 shared-point crossings), 2 = any pair (also unseen rounded64
  /// knife_wedge 2 -> 0, but 5 new flipped triangles on sweep sn48 forming_plate).
  /// docs/recover-notes.md "Shared-point crossings made by the final collapses (session
  /// 16, sp16)". Not on noisy input (there 0, as for final_collapse_shared_point).
  int final_slivers_shared_point = 1;
  /// EdgeCollapseOptions::shared_point_crossings of the final EdgeCollapse and the one
  /// after the sliver clean-up (the rounds are unchanged): 0 = off, 1 = pairs of two
  /// patches, 2 = any pair.
  int final_collapse_shared_point = 1;
  // ---- task kw17 (session 17): the final steps again where they left shared-point crossings ----
  /// When the steps after the last operator (the final sliver clean-up, EdgeCollapse and
  /// sliver clean-up after it, the untangling, the edge-fold collapse) leave two triangles
  /// sharing exactly one point that cross beyond it, they run again from the same mesh with
  /// the sliver clean-ups' guard on every such pair (final_slivers_shared_point 2), and
  /// that result is kept when it has fewer of them and no more self-intersecting pairs
  /// (recover/shared_point_retry.h). The crossings are only counted when the untangling's
  /// last search found a pair (UntangleReport::pairs_after), and only at the triangles the
  /// tail changed (rt18, recover/shared_point_retry.h), so a model without such a crossing
  /// keeps the first result exactly and pays one copy of the mesh. Not on noisy input, without
  /// the untangling, nor when final_slivers_shared_point is already 2.
  /// docs/recover-notes.md "knife_wedge's shared-point crossings (session 17, kw17)".
  bool final_slivers_retry = true;
  // ---- task ca17 (session 17): cut corners, the far-keel rim planes' moves guarded ----
  /// After the far-keel rim planes (rim_far_planes_move_rel): a rim point that already
  /// stands 0.5 ||e|| or more out of the plane of a flat face within 4 ||e|| (a shallow face
  /// cutting the recovered edge short, whose far planes' line runs on past it) moves no
  /// further out of it (recover/rim_cut_guard.h). Measured: random seed 2 sn64 rand_poly_2
  /// hausdorff 0.00775 -> 0.00690, seed 3 mc64 rand_poly_0 0.00641 -> 0.00511 (inputs
  /// 0.00708, 0.00568). docs/recover-notes.md "Cut corners whose hausdorff is above the
  /// input's (session 17, ca17)".
  bool rim_cut_guard = true;
  // ---- task tg18 (session 18): the needle cone's apex in the final sliver clean-ups ----
  /// SliverCleanupOptions::apex_max_rel of the clean-ups after the mesh-recovering loop
  /// (the one before recognition is unchanged): a point of three triangles over a sliver
  /// base whose edges the link condition refuses is collapsed into its nearest base point
  /// within this x ||e||. 0 = off. >= 0.
  double final_slivers_apex_rel = 0.25;
  // ---- task ca19 (session 19): cut corners, VertexSharpen capped at convex corners ----
  /// VertexSharpen's moves shortened so that a point rises no more than 0.06 ||e|| over the
  /// plane of a flat face that is the third face of a convex corner at it (two other flat
  /// faces, all three pairwise convex, the point on or below the other two and their line
  /// running into the third's plane at 10-45 degrees: the tip of a cut face tapering along
  /// the edge, ca19b; recover/sharpen_flat_cap.h). Not on noisy input. docs/recover-notes.md
  /// "Cut corners ..., third part" (ca19) and "..., fourth part" (session 19, ca19b).
  /// Off by default for its cost: it clears class A's last two rows and every measured set
  /// passes with it, but even after session 20 cut its cost from about 0.4 s to about
  /// 0.12 s on the 24k-triangle cost benchmark (flat units found once per field, corner faces
  /// kept per mover; docs/recover-notes.md "Cut corners ..., fifth part") the benchmark
  /// measured 0.93-1.03 s with it on this VM, against issue 7's 1 s (docs/decisions.md).
  bool sharpen_convex_cap = false;
  // ---- task kd20 (session 20): class C, the corner units refitted from the far ring ----
  /// CornerUnitRefitOptions::tilt_deg (degrees; 0 = off): after geometry recovering, at each
  /// sharp point whose support holds three faces spanning a corner, the near units (within
  /// 2 sigma_c) of a face whose fit differs by more than this from the same face's fit
  /// 2-4 sigma_c out take the far fit's normal (recover/corner_unit_refit.h). Not on noisy
  /// input; not within 4 sigma_c of a corner of an isolated face (CornerUnitRefitOptions::
  /// clear_of_isolated). 6 (kd20's candidate: 5.5) with keel_collapse_turn_guard (session 21).
  /// docs/recover-notes.md "..., class C: the corner units refitted from the far ring
  /// (session 20, kd20)" and its session 21 sequel (ke21).
  double corner_refit_deg = 6.0;
  /// CornerUnitRefitOptions::offset_rel, offset_flat_deg and offset_flat_share (sessions 23
  /// and 24): a refitted face whose far ring is flat (the units within corner_refit_flat_deg
  /// degrees of their own mean normal hold at least corner_refit_flat_share of the ring's
  /// area, and at least CornerUnitRefitOptions::offset_min_far_units, 20) also has its near
  /// units' centres moved along that flat part's normal onto its plane, by at most
  /// corner_refit_offset_rel sigma_c each (0 = normals only). Rounded sampling leaves a
  /// face's last units before a corner sunk 0.2-0.45 ||e|| inside its plane (kf22's place
  /// flips). docs/recover-notes.md "..., class C, fourth part" and "..., fifth part".
  double corner_refit_offset_rel = 0.3;
  double corner_refit_flat_deg = 4.5;
  double corner_refit_flat_share = 0.75;
  // ---- session 24: the final sliver clean-ups' second sweep ----
  /// Each sliver clean-up after the mesh-recovering loop, on input that is not noisy, sweeps
  /// once more with SliverCleanupOptions::max_edge_rel set to this (x ||e||) after its sweep
  /// at slivers.max_edge_rel (the first clean-up's limit, 0.05); at or under that limit,
  /// no second sweep. The 0.05 is measured on samplers' slivers; after the loop,
  /// MeshSlicing and EdgeCollapse leave flat caps whose apex stands a little higher over
  /// the opposite edge (random seed 3 rand_poly_1 rounded64: one at 0.054 ||e||, turned over
  /// against the truth when it stayed). The second sweep starts from the mesh the first
  /// cleaned: one sweep at 0.08 alone takes other collapses first and left a tangle of
  /// coincident points on unseen thin_rib mc64 (2 new flipped). Noisy input keeps its one
  /// sweep at noisy_sliver_edge_rel. docs/recover-notes.md "..., class C, fifth part".
  double final_slivers_edge_rel = 0.08;
};

/// Counts of one round of the mesh-recovering loop.
struct RecoverRoundReport {
  VertexSharpenReport sharpen;
  /// points VertexSharpen's junction crossings sent back (RecoverOptions::
  /// sharpen_undo_junction_crossings)
  std::size_t sharpen_crossings_undone = 0;
  MeshSlicingReport slicing;
  /// keel-needle edges marked for this round's EdgeCollapse (RecoverOptions::
  /// round_keel_needle_ratio)
  std::size_t keel_needles = 0;
  EdgeCollapseReport collapse;
};

/// Seconds spent per step (wall clock; `checks` holds the output checks, validate_each_step
/// and the counts of final_slivers_retry; `total` the whole run).
struct RecoverTimings {
  double slivers = 0, recognition = 0, geometry = 0, relaxation = 0, sharpen = 0, slicing = 0,
         collapse = 0, compaction = 0, untangle = 0, post_filter = 0, checks = 0, total = 0;
  double fold_collapse = 0;  ///< the edge-fold collapse after the untangling (sf16; kw17)
  // ---- task rt18 (session 18): the final steps' wall time ----
  /// The steps after the loop as one (final sliver clean-up .. edge-fold collapse, both
  /// passes of the retry with its copies and counts, recover/shared_point_retry.h). Not
  /// an extra step: the same seconds are also booked under the steps' own keys (slivers,
  /// collapse, untangle, fold_collapse, checks). recover/recover_timings.h lists every key.
  double final_steps = 0;
};

/// One scale group of a model recovered group by group (see RecoverOptions::
/// scale_group_ratio): its size, the mean edge its parameters came from, and its counts.
struct RecoverScaleGroupSummary {
  double mean_edge = 0.0;  ///< ||e|| of the group (model units)
  std::size_t input_faces = 0, output_faces = 0;
  std::size_t sharp_points = 0, output_sharp_edges = 0;
  std::size_t slivers_collapsed = 0;  ///< first and final sliver clean-ups
  bool noisy = false, post_filtered = false;
};

/// What recover_sharp_edges() did.
struct RecoverReport {
  double mean_edge = 0.0;  ///< ||e|| of the input (model units)
  BilateralParams params;  ///< absolute sigma_c, sigma_s of Sec. 4
  SliverCleanupReport slivers;        ///< before recognition
  SliverCleanupReport final_slivers;  ///< after the last operator
  EdgeRingSharpenReport edge_ring;    ///< after the final VertexSharpen
  KeelCollapseReport keel_collapse;   ///< after the edge-ring sharpening
  RimFarPlaneReport rim_far_planes;   ///< between the edge-ring sharpening and the keel collapse (rnd10)
  /// The corners, after the final clean-ups (rim_far_planes_corners); its rim counts
  /// (edge_points, fitted, planned) cover only the rim points near corners, the ones fitted there.
  RimFarPlaneReport corner_far_planes;
  UntangleReport untangle;
  RecognitionReport recognition;
  std::size_t sharp_points = 0, sharp_region_edges = 0, sharp_region_faces = 0;
  std::size_t held_near_boundary = 0;  ///< sharp points held by boundary_hold_rings
  /// Sharp points held because they are corners of an isolated triangle (no neighbour in
  /// its own patch, recover/isolated_face_hold.h); counted after the boundary hold.
  std::size_t held_isolated_corners = 0;
  GeometryRecoveringReport geometry;
  HoldCheckReport hold_check;  ///< the region hold's outcome check (frf11)
  SlotOutcomeReport slot_hold;  ///< narrow slots held by their outcome (sw15)
  CornerUnitRefitReport corner_refit;  ///< the corner units refitted from the far ring (kd20)
  LaplacianRelaxationReport relaxation;
  std::vector<RecoverRoundReport> rounds;
  VertexSharpenReport final_sharpen;
  RecoverRoundReport cleanup;  ///< the final MeshSlicing / EdgeCollapse (sharpen unused)
  /// EdgeCollapse after the final sliver clean-up (RecoverOptions::final_cleanup), and
  /// the sliver clean-up after that when it collapsed something.
  EdgeCollapseReport needle_collapse;
  SliverCleanupReport needle_slivers;
  double noise_deg = 0.0;       ///< the median dihedral angle of the input (degrees)
  bool noisy = false;           ///< noise_deg > RecoverOptions::noise_threshold_deg
  bool post_filtered = false;
  PostFilterReport post_filter;
  /// Points the post-filter's crossing guard moved back (RecoverOptions::post_filter_undo_crossings).
  std::size_t post_filter_crossings_undone = 0;
  std::size_t input_points = 0, input_faces = 0, output_points = 0, output_faces = 0;
  std::size_t input_sharp_edges = 0, output_sharp_edges = 0;  ///< by dihedral, cos_theta
  std::vector<PatchTopology> input_topology, output_topology;
  bool topology_unchanged = false;  ///< same_topology(input_topology, output_topology)
  bool valid = false;  ///< validate() passed at the end
  /// Per output PointId: the point was treated as sharp (moved by the recovering); the
  /// others moved only by the post-filter, if it ran.
  std::vector<char> sharp_point;
  /// Where the result cannot be trusted, in plain words (recover/recover_warnings.h:
  /// tiny, open, skinny, unwelded, multi-scale or far-off input; a changed topology).
  std::vector<std::string> warnings;
  RecoverTimings seconds;
  /// Recovered group by group (scale groups): one summary per group, smallest mean edge
  /// first; the per-step reports above (slivers ... post_filter) are then the largest
  /// group's. Empty when the model was recovered as one.
  std::vector<RecoverScaleGroupSummary> scale_groups;
  /// Edge-ring moves taken back beside held regions (RecoverOptions::edge_ring_held_guard,
  /// hold13; counted after the edge-ring sharpening's crossing check).
  std::size_t edge_ring_held_undone = 0;
  /// The edge-fold collapse after the untangling (RecoverOptions::fold_collapse_rel, sf16).
  FoldCollapseReport fold_collapse;
  /// The final steps run again where they left shared-point crossings
  /// (RecoverOptions::final_slivers_retry, kw17).
  SharedPointRetryReport shared_point_retry;
  /// The far-keel rim planes' moves taken back at cut faces (RecoverOptions::rim_cut_guard, ca17).
  RimCutGuardReport rim_cut_guard;
};

/// Recovers single-wide sharp edges and corners on `complex` in place (the paper's whole
/// method, see the file comment). The non-sharp region is untouched (unless the
/// post-filter runs), no triangle is flipped against its orientation after relaxation,
/// every patch keeps its topology, common vertices keep one position. The output is
/// garbage-collected (point ids renumbered). A model whose connected components differ
/// in scale by more than options.scale_group_ratio is recovered group by group (the
/// complex is rebuilt from the recovered groups; patch i stays patch i). Throws InvalidInput for bad options (the
/// message names the field) or a complex without edges; TopologyError if an invariant
/// breaks (a bug).
RecoverReport recover_sharp_edges(PatchComplex& complex, const RecoverOptions& options = {});

/// The rings RecoverOptions::boundary_hold_rings stands for: the value itself, or for
/// kAutomaticBoundaryHold ceil(2 * sigma_c_rel), the rings that VertexSharpen's support
/// of 2 sigma_c spans.
int boundary_hold_rings(const RecoverOptions& options);

/// The edge-ring sharpening passes recover_sharp_edges() makes: options.edge_ring_passes,
/// or final_sharpen_passes when that is negative (automatic).
int edge_ring_passes(const RecoverOptions& options);

/// The keel-sliver collapse limit x ||e|| that recover_sharp_edges() uses:
/// options.keel_collapse_rel, or alpha * sigma_c_rel when that is negative (automatic).
double keel_collapse_rel(const RecoverOptions& options);

/// True when two patch topologies have the same invariants (Euler characteristic,
/// boundary loops, components, genus); element counts may differ.
bool same_topology(const PatchTopology& a, const PatchTopology& b);
/// same_topology() for every patch, and the same number of patches.
bool same_topology(const std::vector<PatchTopology>& a, const std::vector<PatchTopology>& b);

/// Number of geometric edges whose triangles (over every patch holding the edge) include
/// two with <n_i, n_j> < cos_theta, or that have 3+ triangles (junctions); boundary edges
/// (one triangle) are not counted. The "sharp edge" of docs/metrics.
std::size_t count_sharp_edges(const PatchComplex& complex, double cos_theta = 0.75);

/// The median angle (degrees) between the normals of the two triangles of the interior
/// edges of each patch whose ends are both not sharp (sharp_point may be empty: every
/// edge). The noise measure of the automatic post-filter; 0 when there is no such edge.
double median_smooth_dihedral_deg(const PatchComplex& complex, std::span<const char> sharp_point);

}  // namespace whet
