#pragma once
// Narrow slots held when the trial makes them a V (ours, session 15, task sw15;
// docs/recover-notes.md "Slots held by their outcome (session 15, sw15)"). A groove whose
// walls are closer than VertexSharpen's support (2 sigma_c) puts the far wall's units into
// the support of the near wall's points and of the floor's corners: Eq. 4 averages both
// walls' planes and moves those points to the groove's middle, the floors' two concave
// corners meet in a V (sweep two_grooves surface nets 48^3: 11 new flipped triangles,
// hausdorff 2.07x the input's). Whether that happens is not told by the measured gap
// across samplers (sw14): it is told from the outcome, as frf11's region hold is. The
// candidate slots (GT-free, on the input positions: two faces of the point's patch facing
// each other across a gap, the point between their planes) get a trial on a copy -- the
// relaxation and one VertexSharpen run of the pipeline against the recovered units -- and
// a slot is held (its points unmarked, the input's surface stays) when enough of its wall
// points went at least half way to the slot's middle plane.
#include <cstddef>
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/hermite.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Settings of slot_hold_outcome_mask(). Lengths relative to the mean edge ||e||.
struct SlotOutcomeOptions {
  /// A candidate slot is held when at least this share of its wall points (|s| >= 0.5, s
  /// the signed offset from the slot's middle plane over half the gap) end the trial at
  /// most half as far from the middle plane as they started. 0 = off.
  double min_collapse_share = 0.45;
  /// A point has a slot when, within radius_rel of it, two faces of its patch have normals
  /// within cone_deg of opposite, face each other across a gap (the mean of the two
  /// distances) between min_gap_rel and max_gap_rel, lie across each other (lateral offset
  /// within lateral_rel) and the point lies between their planes (up to between_tol_rel).
  /// Connected sets of such points of at least min_points points are candidate slots.
  double max_gap_rel = 2.5;
  double min_gap_rel = 0.25;  ///< below: coincident sheets, no slot
  double radius_rel = 3.0;    ///< 2 sigma_c, VertexSharpen's support
  double cone_deg = 30.0;
  double lateral_rel = 1.0;
  double between_tol_rel = 0.5;
  int min_points = 10;
  /// A slot point with a face across the walls outside the slab between their planes by
  /// more than mouth_outside_frac * gap + between_tol_rel within mouth_radius_rel is at the
  /// slot's mouth: it stays sharp (its convex rim is recovered) ...
  double mouth_radius_rel = 1.5;
  double mouth_outside_frac = 0.25;
  /// ... unless it lies across a solid thinner than this (the rib between two slots). 0 = off.
  double thin_solid_rel = 1.8;
  /// A held slot also holds the sharp points (not at a mouth) within this many edge rings.
  int grow_rings = 2;
  // the trial: the pipeline's own settings
  BilateralParams params{};  ///< sigma_c, sigma_s (model units)
  int sharpen_passes = 10;
  int relaxation_passes = 3;
  double relaxation_lambda = 0.5;
  int bisection_steps = 12;
  double min_area = 0.0;  ///< model units^2
  double min_normal_cos = 0.4;
};

/// One candidate slot's trial outcome (the held decision's evidence).
struct SlotCandidate {
  std::size_t points = 0;       ///< sharp points of the candidate
  std::size_t wall_points = 0;  ///< of them on a wall (|s| >= 0.5 at the input)
  std::size_t collapsed = 0;    ///< wall points the trial moved half way to the middle plane
  double share = 0.0;           ///< collapsed / wall_points
  double median_gap_rel = 0.0;  ///< the points' median gap over ||e||
  bool held = false;
};

/// What slot_hold_outcome_mask() found.
struct SlotOutcomeReport {
  std::size_t candidate_slots = 0;
  std::size_t held_slots = 0;
  std::size_t candidate_points = 0;
  std::size_t held_points = 0;   ///< points in the mask (the held slots and their rings)
  double max_share = 0.0;        ///< the largest collapse share over the candidates
  std::vector<SlotCandidate> candidates;  ///< one per candidate slot, in point order
};

/// Per PointId 1 for the sharp points to unmark: the held slots' points (see
/// SlotOutcomeOptions), not at a mouth, and the sharp points within grow_rings rings of
/// them. `state` is the recognition's, at the complex's input positions; `field` the
/// recovered units (geometry recovering, Sec. 4.1) the trial's VertexSharpen (Eq. 4) uses;
/// `mean_edge` ||e|| (model units). The complex and the state are not changed. Empty when
/// there is no candidate or the rule is off (min_collapse_share 0, mean_edge <= 0). Throws
/// InvalidInput on options out of range. O(S k^2) for S sharp points and k faces within
/// radius_rel, plus one trial (relaxation + VertexSharpen) when there is a candidate.
std::vector<char> slot_hold_outcome_mask(const PatchComplex& complex, const MeshRecoveringState& state,
                                         const HermiteCollection& field, double mean_edge,
                                         const SlotOutcomeOptions& options, SlotOutcomeReport* report = nullptr);

/// Throws InvalidInput when `options` is out of range (as slot_hold_outcome_mask does).
void check_slot_outcome_options(const SlotOutcomeOptions& options);

}  // namespace whet
