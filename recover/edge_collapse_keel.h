#pragma once
// Keel-sliver collapse (ours, after the final sliver clean-up; issue 7): removes the short
// edges that join a point of a recovered sharp edge to a point beside it, by collapsing
// the point beside the edge into the edge's point, which keeps its position. Slicing and
// EdgeCollapse work on the sharp region only, so the last strip between a recovered edge
// and the keel keeps the small triangles they made there (edges of 0.2-0.5 ||e||, areas
// of 0.05 ||e||^2 on rounded input); such a triangle's centroid lies within a tenth of
// an edge of the recovered edge, i.e. of the other side's face, and a tilt of a fraction
// of a degree turns it past 90 degrees from that face (docs/recover-notes.md, "Known limits").
#include <cstddef>
#include <functional>
#include <span>

#include "kernel/patch_complex.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of collapse_keel_slivers(). Lengths in model units.
struct KeelCollapseOptions {
  double max_length = 0.0;  ///< edges no longer than this are collapsed (the recovery: alpha sigma_c)
  double min_area = 0.0;    ///< smallest area a remaining triangle may keep (model units^2)
  double cell = 0.0;        ///< intersection guard's grid cell (> 0; the mean edge)
  double cos_theta = 0.75;  ///< a recovered sharp edge: dihedral cosine below this
  /// A collapse may not make a triangle with an angle above this (degrees) unless its
  /// three corners are sharp points, which the final MeshSlicing splits (its cap limit).
  double cap_min_angle_deg = 150.0;
  /// A longer limit (0 = none; used only when above max_length) for an edge p -> q whose
  /// p `bent` accepts and whose q is an inner point (one patch): where the input surface
  /// beside the edge bends at the filter's scale, the strip between the edge and the
  /// keel is what is left of the blend the edge replaced (docs/recover-notes.md, Decisions).
  /// Not into a junction point: collapsing an outer sheet's point into a junction over
  /// that length can pass it through the interface sheet behind (mm_sandwich at 64^3: 4
  /// new self-intersecting pairs that the untangling could not undo). Such a longer
  /// collapse must also keep every surviving triangle within the sharpening's flip guard
  /// (MeshRecoveringState::keeps_orientation: recorded and input normals): a triangle
  /// reshaped over that length can otherwise turn by up to 90 degrees (rounded freeform:
  /// 16 flipped against the truth right after the collapse, 6 at the end).
  double bent_max_length = 0.0;
  std::function<bool(PointId)> bent;  ///< empty: no point takes the longer limit
  // ---- task rim12 (session 12): the fold guard of the longer collapses ----
  /// A collapse longer than max_length (the bent rule) is refused when a surviving
  /// triangle folds: its unit normal turns by more than fold_turn_deg (degrees) in the
  /// collapse, ends more than fold_recorded_deg from its recorded normal (the state's,
  /// copied by the slicing) and ends farther from it than it was before. Such a triangle
  /// is a keel triangle reshaped across the rim into a plane that is neither side's
  /// (random seed 3 rand_poly_1 rounded64: two triangles turned by 40 and 41 degrees, to
  /// 64-65 degrees off their recorded normals, 134 / 129 degrees from the bottom face:
  /// 2 new flipped triangles). Faces without a recorded normal are not checked.
  /// 0 = off. docs/recover-notes.md "Folds made by the keel-sliver collapse's bent rule
  /// (session 12, rim12)".
  double fold_turn_deg = 0.0;
  double fold_recorded_deg = 60.0;
  // ---- task fe13 (session 13): the side guard of the longer collapses ----
  /// A collapse longer than max_length (the bent rule) with p or q in `side_at` is refused
  /// when p's fan is flat (each face around p within side_flat_deg of their area-weighted
  /// normal) and removing p moves the surface there towards the other side of the crease
  /// at q: p lies outside the triangles that replace its fan (area-weighted signed
  /// distance > 0) on the side of p's plane away from the faces across the crease at q
  /// (the faces around q turning by more than acos(cos_theta) from p's fan), or inside
  /// them on theirs. The bent rule takes away a strip the sampler bent towards the blend,
  /// i.e. towards the other side, so its useful collapses move the surface away from it;
  /// beside a recovered crease that lies inside a flat side (freeform mc64's end faces:
  /// crease points 0.09 ||e|| inside their planes) it fans the low crease point over up
  /// to 2 ||e|| of the flat face instead. recover_sharp_edges() sets side_at to the points
  /// the region hold kept (crease-sampled obtuse regions; rounded blends are held almost
  /// nowhere, and their flat faces beside slightly low rims need these collapses).
  /// 0 = off. docs/recover-notes.md "Freeform's e_mean at mc64 (session 13, fe13)".
  double side_flat_deg = 0.0;
  std::function<bool(PointId)> side_at;  ///< empty: no point (the guard is off)
  // ---- task si14 (session 14): crossings beyond a shared point ----
  /// The intersection guard's shared-point test (CollapseIntersectionGuard::
  /// set_shared_point_crossings): 0 = pairs sharing a point are not tested (as before),
  /// 1 = a pair of two different patches sharing exactly one point is tested, 2 = every
  /// pair sharing exactly one point is tested.
  int shared_point_crossings = 0;
  // ---- task ff16 (session 16): the side guard beside held regions ----
  /// A second set for the side guard (side_flat_deg's test with its own flatness limit):
  /// a collapse longer than max_length with p in `near_side_at` is refused when p's
  /// fan is within near_side_flat_deg of flat and removing p moves the surface there
  /// towards the other side of the crease at q. 0 = off.
  double near_side_flat_deg = 0.0;
  std::function<bool(PointId)> near_side_at;  ///< empty: no point
  // ---- task ke21 (session 21): the short collapses' turn-over guard ----
  /// A collapse no longer than max_length is also refused when a surviving triangle ends
  /// turned over against its own history: a non-positive cosine with its recorded normal
  /// and with its input normal (each where recorded; a face with neither is not
  /// checked), which it did not have before the collapse; only where the kept point q is
  /// on one patch (into a junction, refusing such collapses left two folded pairs on random
  /// seed 1 rounded64 rand_mm_4). The short collapses otherwise
  /// judge a triangle only against itself, and a strip triangle already 60 degrees off
  /// both could turn by 75 degrees more and pass.
  bool short_turn_guard = false;
  // ---- tasks kg22 / kh23 (sessions 22-23): where a longer collapse puts the kept point ----
  /// A collapse longer than max_length that passes every guard, but would leave a
  /// triangle of three sharp corners more than slide_deg from its recorded normal, slides
  /// q along its recovered edge's own curve: the quadratic through q fitted (least
  /// squares, by arc length) to the edge chain's next six points on each side (at least
  /// three each, else no slide: a corner or an edge's end is near), by up to slide_rel
  /// times q's distance to the nearer edge neighbour (8 places), to the place that brings
  /// those triangles nearest their recorded normals and passes the longer collapses'
  /// triangle rules (area, orientation, flip guard, fold guard, caps) for every face
  /// around p and q, and the intersection guard; none better: q stays. A point that slid
  /// before stays within twice its first slide's reach of its place before it. A longer
  /// collapse reshapes a strip triangle into one of three sharp corners turned by 7-32
  /// degrees (kf22: four of the nine new flipped triangles by default); refusing it
  /// leaves the strip for the final slicing, which makes as many elsewhere; the line
  /// through q's two edge neighbours (kg22) is a chord on a round rim (sweep mc48
  /// cylinder, unseen sn64 shallow_prism: a new flipped triangle each).
  /// 0 = off. docs/recover-notes.md, "The keel-sliver collapse's slide along the edge's
  /// own curve (session 23, kh23)".
  double slide_rel = 0.0;
  double slide_deg = 20.0;
};

/// What collapse_keel_slivers() did.
struct KeelCollapseReport {
  std::size_t candidates = 0;            ///< edges edge-point -> point beside, short enough
  std::size_t collapsed = 0;
  std::size_t refused_topology = 0;      ///< link condition / patch rule
  std::size_t refused_flip = 0;          ///< a surviving triangle would flip or squash
  std::size_t refused_intersection = 0;  ///< a surviving triangle would pass through another
  std::size_t bent = 0;                  ///< collapses of edges longer than max_length (bent input)
  std::size_t refused_fold = 0;          ///< a longer collapse would fold a surviving triangle (fold_turn_deg)
  std::size_t refused_side = 0;          ///< a longer collapse would sink a flat side towards the other (side_flat_deg)
  std::size_t refused_turn = 0;          ///< a short collapse would turn a triangle over against its history (short_turn_guard)
  std::size_t slid = 0;                  ///< longer collapses whose kept point slid along its edge
};

/// Collapses, shortest first, every edge {p, q} with q on a recovered sharp edge (an edge
/// between two sharp points of `state` that is_recovered_sharp_edge with
/// options.cos_theta, judged live; the parts the recovery held keep their input edges)
/// and p an inner point (one patch, not on an open boundary) on none, |p - q| <= options.max_length
/// (or <= options.bent_max_length under the rules of that field): p is removed
/// into q, which keeps its position, when PatchComplex::is_collapse_ok(p, q) holds, no
/// surviving triangle turns over (against its own normal before the collapse: the
/// recorded normals of `state` belong to the sharpening and the last strip beside an
/// edge has long left them) or keeps an area below min_area, and no surviving triangle
/// passes through one it did not pass through (CollapseIntersectionGuard), with
/// options.short_turn_guard none of the short collapses turns a triangle over against both
/// its recorded and its input normal, and, for the
/// longer collapses, none folds (options.fold_turn_deg) and none sinks a flat side
/// towards the other side of the crease (options.side_flat_deg); a longer collapse may
/// then move q along its recovered edge (options.slide_rel), the only position change. p's
/// sharp-region edges in `state` move to q. It may leave caps (an angle above
/// cap_min_angle_deg) only among sharp points, e.g. along an edge (a point beside several
/// edge points collapsed into a middle one): the final MeshSlicing + EdgeCollapse of
/// recover_sharp_edges() remove those; other caps are refused. Leaves deleted elements:
/// garbage_collection() and state.compact() afterwards. Throws InvalidInput when
/// options.cell is not > 0 or max_length / min_area / fold_turn_deg / fold_recorded_deg /
/// side_flat_deg are negative or not finite, side_flat_deg is above 90, slide_rel is not
/// in [0, 1] or slide_deg not in [0, 180].
KeelCollapseReport collapse_keel_slivers(PatchComplex& complex, MeshRecoveringState& state,
                                         const KeelCollapseOptions& options);

/// True when {a, b} is a recovered sharp edge: held by several patches (a junction), or
/// its two triangles' unit normals have a dot product below cos_theta.
bool is_recovered_sharp_edge(const PatchComplex& complex, PointId a, PointId b, double cos_theta);

/// True when p is a sharp point of `state` on a recovered sharp edge: one of its edges to
/// another sharp point is_recovered_sharp_edge (judged on the current positions).
bool on_recovered_sharp_edge(const PatchComplex& complex, const MeshRecoveringState& state, PointId p,
                             double cos_theta);

}  // namespace whet
