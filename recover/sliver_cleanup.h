#pragma once
// Sliver clean-up (ours, before Sec. 3): collapses the very short edges that samplers leave
// where the surface passes through or near a grid vertex. Marching cubes implementations
// either put several vertices at one grid vertex (zero-area triangles) or clamp them a
// fraction of a cell apart, as ours does; either way the tiny triangles have arbitrary
// normals, so they read as spurious sharp edges that no later step would touch (the
// method leaves the non-sharp region alone). An edge shorter than a small fraction of
// the mean edge is collapsed into its more constrained end, which keeps its position,
// so no surviving point moves and the surface changes by at most that length.
#include <span>
#include <cstddef>

#include <vector>

#include "kernel/patch_complex.h"
#include "recover/mesh_slicing.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of collapse_slivers(). Lengths relative to the mean edge length ||e||.
struct SliverCleanupOptions {
  double max_edge_rel = 0.05;  ///< edges shorter than this x ||e|| are collapsed (>= 0)
  /// A triangle that survives a collapse must keep an area of at least this x ||e||^2.
  double min_area_rel = 1e-6;
  /// Caps (one angle above this, degrees) whose apex lies closer than max_edge_rel x ||e||
  /// to the opposite edge are first split at the apex's foot, so that the short edge
  /// apex-foot can be collapsed like any other. 180 = caps are left alone.
  double cap_min_angle_deg = 160.0;
  // ---- task sp16 (session 16): crossings beyond a shared point ----
  /// Which pairs of triangles sharing exactly one point the collapse's intersection guard
  /// also tests (CollapseIntersectionGuard::set_shared_point_crossings): 0 = none (as
  /// count_self_intersections), 1 = of two patches, 2 = any. A collapse among the tiny
  /// triangles of a tangle can leave two of them crossing beyond the point they now
  /// share. recover_sharp_edges sets it in the clean-ups after the mesh-recovering loop
  /// only (RecoverOptions::final_slivers_shared_point).
  int shared_point_crossings = 0;
  // ---- task tg18 (session 18): the needle cone's apex ----
  /// A short edge the link condition refuses because its ends and a third point form the
  /// link of a point of three triangles (a needle cone over a sliver base: the three base
  /// edges all shorter than the limit) is freed by collapsing that apex into a base point
  /// first, when the apex is no farther than this x ||e|| from it; the base triangle
  /// left is then a sliver like any other. 0 = off (the first clean-up);
  /// recover_sharp_edges sets it in the clean-ups after the mesh-recovering loop
  /// (RecoverOptions::final_slivers_apex_rel).
  double apex_max_rel = 0.0;
  // ---- session 30: the local surface normal on noisy input ----
  /// Every surviving triangle, not only a former sliver, must also keep its new normal
  /// within acos(local_normal_min_cos) of the local surface normal (the area-weighted mean
  /// normal of the non-sliver triangles of its patch around the collapsed edge's two ends);
  /// a former sliver is held to that cone too. recover_sharp_edges sets it on noisy input
  /// (RecoverOptions::noisy_sliver_local_cone_deg), where the clean-ups collapse edges of up
  /// to 0.6 ||e|| and a triangle the noise already tilted could otherwise turn past the
  /// surface: a fold, which the post-filter then lays flat upside down.
  bool hold_to_local_normal = false;
  /// The cone of hold_to_local_normal, as its cosine in [0, 1) (0: within 90 degrees).
  double local_normal_min_cos = 0.0;
};

/// What collapse_slivers() did.
struct SliverCleanupReport {
  std::size_t caps_split = 0;        ///< flat caps split at their apex's foot
  std::size_t candidates = 0;        ///< edges shorter than the limit (after the splits)
  std::size_t collapsed = 0;
  std::size_t refused_topology = 0;  ///< link condition / patch rule failed both ways
  std::size_t refused_flip = 0;      ///< the collapse would flip or squash a triangle
  /// the collapse would push a triangle through another (CollapseIntersectionGuard)
  std::size_t refused_intersection = 0;
  std::size_t apexes_collapsed = 0;  ///< needle-cone apexes removed (apex_max_rel; task tg18)
  /// Every cap split in the order made (as MeshSlicingReport::splits: the new point on
  /// the old edge (a, b) at parameter t), so that a caller can carry per-point data, such
  /// as the untangling's reference positions, to the new points. The new point's
  /// position after the collapses is where it was made or that of a point it absorbed.
  std::vector<MeshSlicingSplit> splits;
};

/// Adds `more`'s counts to `into` and appends its splits (a second clean-up after a first).
void add_sliver_counts(SliverCleanupReport& into, const SliverCleanupReport& more);

/// Splits the flat caps (see SliverCleanupOptions::cap_min_angle_deg; not isolated
/// triangles, which could not lose the split half), then collapses every edge shorter
/// than options.max_edge_rel x the mean edge, shortest first, each into the end that is
/// more constrained (protected > common > boundary > inner; the other end is removed)
/// when PatchComplex::is_collapse_ok allows it and no surviving triangle flips: a
/// triangle's new normal must agree with its old one when the old triangle was not
/// itself a sliver, and otherwise with the local surface normal (area-weighted mean of the
/// non-sliver triangles over the two one-rings; with options.hold_to_local_normal, every
/// triangle, within acos(options.local_normal_min_cos)), and no surviving triangle passes through a triangle it did not
/// pass through before (recover/collapse_intersection_guard.h). The mean edge is that of the connected component where it is
/// shorter than `mean_edge` (a small shell beside a big one is not collapsed whole).
/// Collapses the heap refused are tried again (up to 4 sweeps) once their neighbours
/// have changed. A collapse can make a new flat cap (a surviving point next to the
/// opposite edge of a triangle around it), which no collapse of its own edges removes:
/// the caps are split and swept again, up to 3 rounds, while a round splits a cap and
/// its sweeps collapse something. With options.apex_max_rel > 0 (task tg18), an edge that
/// the link condition refuses both ways because its ends and a third point are the whole
/// link of a point inside one patch with three triangles (a needle cone over a base whose
/// three edges are all under the limit) first has that apex collapsed into its nearest base
/// point within apex_max_rel x ||e|| (is_collapse_ok, the orientation rule above and the
/// intersection guard; the apex is removed even when protected, the base point keeps its
/// position, so the surface loses the spike, at most that far), and is tried again.
/// Surviving points keep their positions. `protected_points` (indexed by
/// PointId; may be empty or shorter) marks points that are never removed into an
/// unprotected one, e.g. the points of recovered sharp edges. Leaves deleted elements:
/// call garbage_collection() afterwards. `mean_edge` in model units, > 0.
/// With `state` (the mesh-recovering state of a later clean-up), every triangle a cap
/// split makes gets the recorded and input normals of the triangle it was cut from, as
/// MeshSlicing does: the flip guard of the later steps (the untangling) then holds the
/// halves to the orientation of their origin instead of only "not over from where it
/// is", which small moves could add up past. Split points are not marked sharp.
SliverCleanupReport collapse_slivers(PatchComplex& complex, double mean_edge,
                                     const SliverCleanupOptions& options = {},
                                     std::span<const char> protected_points = {},
                                     MeshRecoveringState* state = nullptr);

}  // namespace whet
