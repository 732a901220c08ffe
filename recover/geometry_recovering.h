#pragma once
// Geometry recovering (Sec. 4.1 of the paper): the bilateral filter (Eq. 4-6) is iterated
// on the sharp vertices only while the non-sharp vertices stay where they are (the keel
// that prevents shrinkage); the deformed triangles are then encoded as Hermite data units
// (centre, area, unit normal; Sec. 4.2) and the sharp vertices are restored, so the
// complex comes back unchanged and the units describe the sharpened shape.
#include <span>
#include <string>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/hermite.h"

namespace whet {

/// Options of geometry recovering.
struct GeometryRecoveringOptions {
  int passes = 10;  ///< filter passes on the sharp vertices ("several passes", Sec. 4.1)
  /// Threads for the filter passes (0 = all cores); the result does not depend on it.
  int threads = 1;
  /// Side lock (ours, see docs/recover-notes.md): a filtered point whose input surface is
  /// nearly flat at the filter's scale may not be pushed off it by another face of the
  /// model: in each pass, the part of its step that faces turned by more than
  /// `side_lock_cone_deg` from its input normal n push along n is taken back (the faces
  /// of its own side still correct it along n). Flatness: the faces within sigma_c of the
  /// point whose normal is within `side_lock_cone_deg` of n turn away from n at a rate
  /// kappa (radians per model unit, least-squares slope of angle against distance); the
  /// lock is full for kappa <= side_lock_full / (2 sigma_c) (the surface turns by less
  /// than side_lock_full radians across the support radius), none for kappa >=
  /// side_lock_free / (2 sigma_c), linear between. Points shared by several patches are
  /// never locked. side_lock_free = 0 turns it off (the paper's filter).
  double side_lock_full = 0.0;
  double side_lock_free = 0.0;
  double side_lock_cone_deg = 30.0;
  /// Thin-wall lock (ours, docs/recover-notes.md "Thin-wall lock"): an inner point lying across a
  /// solid thinner than the support -- its support (2 sigma_c) holds two input faces
  /// perpendicular to its input normal n within `side_lock_cone_deg`, opposite each other
  /// within that cone and each behind the other (a slab's top and bottom seen from its
  /// wall; a slot's walls face each other and do not count) -- gets at least this side
  /// lock weight, whatever its flatness: such a wall has no keel of its own, and without
  /// it the blends or chamfers of its two edges push it outwards pass after pass. A
  /// weight in [0, 1]; 0 = off. Needs the side lock (side_lock_free > 0).
  double thin_wall_lock = 0.0;
  /// Other-face slide (ours, see docs/recover-notes.md): in each pass, a filtered inner point
  /// with own-side normal m (the area-weighted normal of its triangles at the pass's
  /// positions) takes the pull of every supporting plane turned by more than
  /// `slide_cone_deg` from m along its own tangent plane only, to the line where that
  /// plane meets the other one (FilterPassOptions::own_normal), so the faces of another
  /// side draw it towards the crease along its side, never off it. Common points keep the
  /// paper's step. 0 = off (the paper's step, the default: it costs rounded sampling's
  /// blends the runaway they need, docs/recover-notes.md Known limits).
  double slide_cone_deg = 0.0;
  /// The slide acts only where the point's input surface is parallel to the keel next to
  /// it: alpha = the smallest angle between the point's input normal and the normal of a
  /// keel triangle (no corner filtered) with its centre within 2 sigma_c; full slide for
  /// alpha <= slide_keel_full_deg, none for alpha >= slide_keel_free_deg (a blend between
  /// two keel faces must still run onto their extensions), linear between. No keel
  /// triangle in the support (a wall thinner than the support): no slide.
  double slide_keel_full_deg = 5.0;
  double slide_keel_free_deg = 10.0;

  // frf10 (freeform's obtuse creases): per-region hold of the filter passes.
  /// Region hold (ours, docs/recover-notes.md "Per-region decisions for freeform's obtuse
  /// creases"): the filtered points are split into connected sharp regions (sharp_region_profile, at the
  /// input positions, support sigma_c), and a region whose median turn t is obtuse takes
  /// part in fewer passes: h = 1 for t <= hold_turn_full_deg, 0 for t >= hold_turn_free_deg,
  /// linear between; the region's points move in the first round(passes * (1 - h)) passes
  /// only (h = 1: its units are the input's faces). At a crease turning by less than 90
  /// degrees the passes run the points of a curved side onto the other face's extension
  /// (docs/recover-notes.md, Known limits) and the sampler's chamfer there is shallow; but rounded
  /// sampling's blends need those passes, so this is for inputs sampled as creases
  /// (marching cubes, surface nets). hold_turn_full_deg = 0: off (the default).
  double hold_turn_full_deg = 0.0;
  double hold_turn_free_deg = 85.0;

  // frf11 (the region hold decided by its outcome, recover/geometry_hold_outcome.h).
  /// Per PointId, nonzero = held out of every pass (its faces' units are the input's), on
  /// top of the region hold above; empty = none. recover_sharp_edges sets it to the regions
  /// whose hold passed the outcome check. Must be empty or points_size() long.
  std::span<const char> hold_mask = {};

  // spr11 (session 11): the slide only where the support straddles a crease recognition
  // did not mark (docs/recover-notes.md "The straddle slide (session 11, spr11)").
  /// Straddle slide: with the other-face slide off (slide_cone_deg = 0), a filtered inner
  /// point still slides (cone straddle_slide_cone_deg, share from the keel gate
  /// slide_keel_full_deg / slide_keel_free_deg) when its support (2 sigma_c) holds a keel
  /// triangle (no corner filtered) whose normal turns from the point's input normal by
  /// straddle_slide_cone_deg to straddle_slide_max_deg, whose plane passes within
  /// straddle_slide_h_rel sigma_s of the point, and which has at least
  /// straddle_slide_mates keel triangles of the support (itself included) within
  /// straddle_slide_mate_deg of its normal: a flat face beside the point across a crease
  /// too shallow for recognition (straddle_slide_max_deg: recognition's theta). There the
  /// paper's step pulls the point off its own face along the other face's normal, pass
  /// after pass (the runaway at obtuse creases); rounded sampling's blends have no such flat
  /// keel face at that turn. 0 = off.
  double straddle_slide_cone_deg = 0.0;
  double straddle_slide_max_deg = 41.4;
  double straddle_slide_h_rel = 1.0;
  int straddle_slide_mates = 5;
  double straddle_slide_mate_deg = 2.0;

  // geo13 (session 13): the straddle slide's wide range at cut corners
  // (docs/recover-notes.md "Cut corners: the straddle slide's wide range by the own flat face").
  /// Wide straddle: a filtered inner point that does not straddle by the rule above still
  /// slides when it does with the keel face turned up to straddle_wide_max_deg (degrees,
  /// > straddle_slide_max_deg) and its plane within straddle_wide_h_rel sigma_s, provided
  /// its own flat face -- the keel unit of its support nearest its input normal n that has
  /// straddle_slide_mates units within straddle_slide_mate_deg -- turns from n by at most
  /// straddle_wide_own_deg (the point lies on a flat face: a box face running past a
  /// shallow cut face) or by at least straddle_wide_chamfer_deg (the point lies across a
  /// marked crease's chamfer, between two faces). A point 5-40 degrees from its nearest
  /// flat face lies on a blend's flank (rounded sampling): there the face 41-50 degrees
  /// from n is the blend's other side, 60-70 degrees from its own, and the slide folds the
  /// blend. Needs the straddle slide (straddle_slide_cone_deg > 0). 0 = off.
  double straddle_wide_max_deg = 0.0;
  double straddle_wide_h_rel = 2.0;
  double straddle_wide_own_deg = 5.0;
  double straddle_wide_chamfer_deg = 40.0;
};

/// What geometry recovering did.
struct GeometryRecoveringReport {
  int passes = 0;
  std::size_t filtered_points = 0;  ///< sharp points the filter was allowed to move
  double max_displacement = 0.0;    ///< largest distance a sharp point travelled (model units)
  double mean_displacement = 0.0;   ///< over the filtered points (model units)
  std::size_t locked_points = 0;    ///< filtered points with a side lock (any weight > 0)
  std::size_t sliding_points = 0;   ///< filtered points with an other-face slide (any weight > 0)
  std::size_t held_points = 0;      ///< filtered points the region hold kept out of some passes
};

/// Throws InvalidInput (the message starts with `owner`) unless the side lock's limits
/// satisfy 0 <= side_lock_full < side_lock_free (or side_lock_free = 0, no lock), with
/// a lock 0 < side_lock_cone_deg <= 90, 0 <= thin_wall_lock <= 1, 0 <= slide_cone_deg < 180 and, with a slide,
/// 0 <= slide_keel_full_deg < slide_keel_free_deg <= 180, and, with a region hold,
/// 0 < hold_turn_full_deg < hold_turn_free_deg <= 180, and, with a straddle slide,
/// 0 < straddle_slide_cone_deg < straddle_slide_max_deg < 180, straddle_slide_h_rel > 0,
/// straddle_slide_mates >= 1 and 0 < straddle_slide_mate_deg < 90, and, with a wide
/// straddle, straddle_slide_max_deg < straddle_wide_max_deg < 180, straddle_wide_h_rel > 0
/// and 0 <= straddle_wide_own_deg < straddle_wide_chamfer_deg <= 180.
void check_side_lock(const GeometryRecoveringOptions& options, const std::string& owner);

/// One-sided curvature at v (radians per model unit): the area- and distance-weighted
/// turn of the unit normals within `radius` of v (units of `patches`, sorted; empty = all)
/// whose normal is within the angle of cosine `cone_cos` of n (unit), relative to n,
/// i.e. sum area * angle(n, normal) * d / sum area * d^2 with d the distance from v to the
/// unit's centre. The side lock's and the edge-ring sharpening's measure of how much the
/// surface on the point's own side bends at the filter's scale. Returns a negative value
/// when no unit qualifies.
double one_sided_curvature(const HermiteCollection& units, const Vec3& v, const Vec3& n, double radius,
                           std::span<const PatchId> patches, double cone_cos);

/// Sec. 4.1: filters the sharp points (`sharp_point[p] != 0`, except points on an open
/// patch boundary, which never move) `options.passes` times, encodes every triangle as a
/// Hermite data unit of its patch, and restores every position: the complex's positions
/// are bit for bit the same on return. The collection's grid is built for queries of
/// radius 2 sigma_c. Throws InvalidInput when sharp_point has the wrong size, the
/// parameters are not positive or the side lock's limits are not 0 <= full < free (or
/// free = 0).
HermiteCollection recover_geometry(PatchComplex& complex, std::span<const char> sharp_point,
                                   const BilateralParams& params,
                                   const GeometryRecoveringOptions& options = {},
                                   GeometryRecoveringReport* report = nullptr);

/// The points the filter may move among the sharp ones: sharp, used, and not on an open
/// patch boundary (a boundary point keeps the patch's outline). Sized points_size().
std::vector<char> movable_sharp_points(const PatchComplex& complex,
                                       std::span<const char> sharp_point);

}  // namespace whet
