#pragma once
// EdgeCollapse (Sec. 4.2 of the paper): removes the needles among the sharp-region
// triangles by collapsing short sharp-region edges, shortest first (min-heap by length),
// while the edge at the top is no longer than alpha * sigma_c. A collapse happens only
// when it keeps the topology (link condition, all-or-nothing across patches: the kernel's
// PatchComplex::is_collapse_ok) and flips no adjacent triangle against its recorded
// normal.
#include "kernel/patch_complex.h"
#include "recover/collapse_intersection_guard.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of EdgeCollapse. Lengths in model units.
struct EdgeCollapseOptions {
  double max_length = 0.0;  ///< alpha * sigma_c (the paper: alpha = 0.4)
  double min_area = 0.0;    ///< smallest area a remaining triangle may keep (model units^2)
  /// > 0 (model units; the mean edge): refuse a collapse that makes a surviving triangle
  /// intersect one it did not intersect before (CollapseIntersectionGuard, exact
  /// predicates; the grid's cell width). The orientation test cannot see two sheets of
  /// different patches a fraction of an edge apart at a junction being pushed through
  /// each other by a midpoint merge. 0: no such test.
  double guard_cell = 0.0;
  // flp10 (session 10, issue 7: new flipped triangles outside the bundled models):
  /// Two equally constrained ends (both sharp, the same patches and boundary kind): when
  /// the position of one of them lies on the planes of the triangles around both ends
  /// (area-weighted squared distances, Garland and Heckbert's quadric, below 1/100 of
  /// the midpoint's and below the other end's), that end stays in place; otherwise the
  /// paper's midpoint. Keeps a rebuilt corner from moving half an edge along a crease
  /// onto a face (thin_rib at surface nets 64^3: the rib's end corner merged with a
  /// point of the end face's rim 0.44 ||e|| away, and a side triangle then reached past
  /// the end face). false: the paper's midpoint always. recover_sharp_edges sets it in
  /// the rounds only.
  bool quadric_placement = false;
  /// > 0 (model units): also every edge between two sharp points no longer than this
  /// (and than max_length), a pseudo-sharp edge as MeshSlicing's pseudo-sharp triangles;
  /// it then joins the sharp-region edges. The final clean-ups set it: VertexSharpen can
  /// bring the two sharp ends of an input edge that recognition did not mark within
  /// 0.05-0.07 ||e|| of each other, a needle no collapse would otherwise take
  /// (forming_plate at surface nets 48^3, two counted as new flipped). 0: sharp-region
  /// edges only (the paper).
  double pseudo_sharp_max_length = 0.0;
  // flpa11 (session 11, issue 7: the corner rule beside the far-keel rim planes):
  /// With quadric_placement: the end kept in place must be a corner, the smallest over the
  /// largest eigenvalue of the area-weighted normal tensor (sum a_f n_f n_f^T, the
  /// quadric's matrix) of its triangles at least this (dimensionless, 0..1; 0 on a face,
  /// about 0 on a crease, above 0.3 at a cube's corner); otherwise the paper's
  /// midpoint. 0: any end that fits the planes (session 10's rule, which also kept crease
  /// points beside band points: on the rounded cylinder 192 times, every one below 0.03).
  double corner_min_share = 0.0;
  // ---- task sp16 (session 16): crossings beyond a shared point ----
  /// With guard_cell > 0: which pairs of triangles sharing exactly one point the
  /// intersection guard also tests (CollapseIntersectionGuard::set_shared_point_crossings):
  /// 0 = none (as count_self_intersections), 1 = of two patches, 2 = any. A merge at a
  /// junction can leave a triangle of one patch crossing one of another beyond the point
  /// they now share, which no count sees. recover_sharp_edges sets it in the final
  /// clean-ups only (RecoverOptions::final_collapse_shared_point).
  int shared_point_crossings = 0;
};

/// What EdgeCollapse did.
struct EdgeCollapseReport {
  std::size_t candidates = 0;       ///< sharp-region edges no longer than max_length
  std::size_t collapsed = 0;
  std::size_t refused_topology = 0; ///< link condition / patch rule failed both ways
  std::size_t refused_flip = 0;     ///< the merged position would flip or squash a triangle
  std::size_t refused_intersection = 0;  ///< every allowed direction would make two triangles cross
};

/// Where a collapse of {a, b} puts the surviving point, and which point survives.
struct CollapsePlan {
  PointId from = kInvalid;  ///< removed
  PointId to = kInvalid;    ///< kept
  Vec3 position = Vec3::Zero();
};

/// Plans the collapse of the edge {a, b}: the more constrained end survives at its own
/// position (a non-sharp point is the keel; a point on an open boundary or shared by
/// more patches stays on its boundary/junction/corner); two equally constrained ends
/// merge at the midpoint (the paper's rule), or with `quadric_placement` at the end that
/// lies on the planes around both ends (EdgeCollapseOptions::quadric_placement, tried
/// first; the midpoint when that end is refused), and with `corner_min_share` > 0 only
/// when that end is a corner (EdgeCollapseOptions::corner_min_share). Returns false when no direction is
/// allowed by the topology (link condition, patches around `from` a subset of those around `to`)
/// or when every allowed one would flip a triangle, or (with a `guard`) make a surviving
/// triangle intersect one it did not intersect before (then `*intersection_refused`
/// is set when some direction passed the flip test).
bool plan_collapse(const PatchComplex& complex, const MeshRecoveringState& state, PointId a,
                   PointId b, double min_area, CollapsePlan& plan, bool* topology_refused = nullptr,
                   CollapseIntersectionGuard* guard = nullptr, bool* intersection_refused = nullptr,
                   bool quadric_placement = false, double corner_min_share = 0.0);

/// Runs EdgeCollapse on the sharp-region edges of `state` (updated: the removed point's
/// sharp-region edges move to the survivor, which keeps its own sharp/non-sharp mark). Leaves deleted elements in the complex: call garbage_collection() and
/// state.compact() afterwards.
EdgeCollapseReport collapse_short_edges(PatchComplex& complex, MeshRecoveringState& state,
                                        const EdgeCollapseOptions& options);

}  // namespace whet
