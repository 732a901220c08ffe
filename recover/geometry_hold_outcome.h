#pragma once
// The region hold's outcome check (ours, session 11, frf11; docs/recover-notes.md "The region
// hold decided by its outcome"): geometry recovering's region hold (GeometryRecoveringOptions::
// hold_turn_full_deg) keeps the input faces of an obtuse sharp region as its Hermite units.
// On a crease-sampled input (marching cubes, surface nets) those faces are already the two
// planes and the mesh recovering turns the region into one crease; on a rounded input they
// are the bent blend's faces and the region stays round. Which of the two happens is told
// from the outcome: the mesh-recovering rounds (VertexSharpen, MeshSlicing, EdgeCollapse)
// are run on a copy of the complex, on the candidate regions' points only, once against
// the held units and once against the filtered ones, and the length of sharp edge each
// forms in a region is compared.
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/hermite.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// The mesh-recovering settings the check runs with (the pipeline's own), and its limits.
struct HoldOutcomeOptions {
  double candidate_turn_deg = 70.0;  ///< regions whose median turn (sigma_c) is at most this are candidates
  /// A candidate region is held when the held units form at least this share of the sharp
  /// length the filtered ones form, in the region and over all candidate regions together
  /// (the sampler rounds a whole model or none of it; a small region alone is noisy).
  double min_ratio = 0.5;
  BilateralParams params{};     ///< recovering filter (model units)
  int rounds = 2;               ///< rounds of VertexSharpen + MeshSlicing + EdgeCollapse
  int sharpen_passes = 10;      ///< VertexSharpen runs per round
  int relaxation_passes = 3;    ///< Laplacian relaxation before the rounds
  double relaxation_lambda = 0.5;
  double alpha = 0.4;           ///< EdgeCollapse limit alpha sigma_c
  double cap_min_angle_deg = 150.0;
  int bisection_steps = 12;
  double min_area = 0.0;        ///< model units^2
  double min_normal_cos = 0.4;
  double cos_theta = 0.75;      ///< an edge is sharp when its dihedral's cosine is below this
  // ---- task kgt12 (session 12): the far-keel gate (recover/far_keel_gate.h) ----
  /// A region that passes the length test is held only when its far keel does not show a
  /// right angle: fewer than gate_max_share of its points, and of the candidates' points
  /// pooled, have flat far sides turning by at least gate_right_deg (degrees; 0 = no gate).
  double gate_right_deg = 0.0;
  double gate_max_share = 0.25;
  double mean_edge = 0.0;  ///< ||e|| (model units); needed when the gate is on
  // ---- task hold13 (session 13): small regions follow the pooled decision ----
  /// Candidate regions of fewer points than this do not enter the pooled ratio and are held
  /// exactly when the pooled test passes (the far-keel gate permitting), whatever their own
  /// ratio: a few points alone form too little sharp length to judge (sn48 freeform: 48
  /// regions of 1-14 points, held length 0 in most, next to its two 379-point creases).
  /// When no candidate has this many points, all are pooled and all follow the pooled
  /// decision. 0 = every region pools and is judged on its own too (frf11, kgt12).
  std::size_t pool_min_points = 0;
};

/// Per candidate region: the sharp-edge length the rounds form (model units) against the
/// held and against the filtered units, over edges with an end in the region.
struct HoldOutcomeRegion {
  double held_length = 0.0;
  double filtered_length = 0.0;
  double held_turn = 0.0;      ///< sum of length x dihedral (radians) of those edges
  double filtered_turn = 0.0;
};

/// What the check decided.
struct HoldCheckReport {
  std::size_t candidate_regions = 0;  ///< regions with median turn <= candidate_turn_deg
  std::size_t held_regions = 0;       ///< candidates that passed (their units are the input's)
  std::size_t rejected_regions = 0;   ///< candidates that did not (the filtered units stay)
  std::size_t held_points = 0;        ///< points of the held regions
  double pooled_ratio = 0.0;          ///< held / filtered sharp length over the pooled candidates (pool_min_points)
  /// Candidates refused by the far-keel gate (kgt12): those that passed the length test but
  /// not the gate; every candidate when the pooled share refuses them all, in which case the
  /// probe is not run and pooled_ratio stays 0. Gated regions count as rejected too.
  std::size_t gated_regions = 0;
  double right_share = 0.0;           ///< share of the candidates' points whose far keel shows a right angle (kgt12)
};

/// Runs the rounds of the check (below) for given regions. `region_of` (per PointId, -1 = not a candidate) numbers the candidate
/// regions 0..num_regions-1; `state` is the recognition's (sharp points, sharp-region
/// edges), at the complex's current (input) positions; `held` and `filtered` are the two
/// unit fields. The complex and the state are not changed (the rounds run on copies).
std::vector<HoldOutcomeRegion> hold_outcome(const PatchComplex& complex, const MeshRecoveringState& state,
                                            std::span<const std::int32_t> region_of, std::size_t num_regions,
                                            const HermiteCollection& held, const HermiteCollection& filtered,
                                            const HoldOutcomeOptions& options);

/// The region hold decided by its outcome (the default of recover_sharp_edges): splits the
/// movable sharp points (`state.sharp_point`) into regions (sharp_region_profile, support
/// sigma_c, at the complex's current input positions), takes the regions whose median turn
/// is at most options.candidate_turn_deg, runs hold_outcome() with their input faces as the
/// held units and `filtered` (geometry recovering's units without a hold, in face order)
/// as the other, and returns per PointId 1 for the points of the regions to hold
/// (GeometryRecoveringOptions::hold_mask): held length > 0, at least min_ratio of the
/// filtered length in the region (not asked of regions under options.pool_min_points) and
/// pooled over the candidates (those of at least pool_min_points points), and, with the far-keel
/// gate on (options.gate_right_deg > 0), a right-angle share (far_keel_right_share) below
/// options.gate_max_share in the region and pooled over the candidates' points. Empty when
/// there is no candidate. The complex is not changed.
std::vector<char> hold_check_mask(const PatchComplex& complex, const MeshRecoveringState& state,
                                  const HermiteCollection& filtered, const HoldOutcomeOptions& options,
                                  HoldCheckReport* report = nullptr);

}  // namespace whet
