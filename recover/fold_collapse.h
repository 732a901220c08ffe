#pragma once
// Edge-fold collapse (ours, task sf16, session 16; after the untangling): removes the
// folds the operators leave, two triangles of one patch that share an edge and lie
// folded onto each other (the half-planes from their edge make a wedge narrower than a
// few degrees: their normals are nearly opposite). A fold has no consistent orientation
// by construction, so one of its two triangles faces away from the surface the other
// one follows; the flip guards, which compare a triangle with its own recorded normal,
// do not see a fold made of small moves. The repair collapses one edge of the two
// triangles (shortest first) into its other end, which keeps its position, so that no
// surviving point moves; a collapse is taken only when it removes folds around it and
// makes none (docs/recover-notes.md, "Edge folds at rounded 48^3").
#include <cstddef>
#include <span>

#include "kernel/patch_complex.h"

namespace whet {

/// Options of collapse_edge_folds(). Lengths relative to the mean edge length ||e||.
struct FoldCollapseOptions {
  /// Two triangles sharing an edge are a fold when the wedge between their half-planes
  /// is narrower than this (degrees, in (0, 90)): the harness's edge-fold rule
  /// (QualityOptions::fold_wedge_deg, kernel/quality_metrics.h).
  double fold_wedge_deg = 10.0;
  /// The longest edge a repair may collapse (x ||e||, > 0): the surface moves by at most
  /// this much where a fold is removed.
  double max_edge_rel = 1.0;
  /// A triangle that survives a collapse keeps an area of at least this x ||e||^2.
  double min_area_rel = 1e-6;
  int rounds = 3;  ///< passes over the folds left (a repair can expose another)
};

/// What collapse_edge_folds() did.
struct FoldCollapseReport {
  std::size_t folds_before = 0;  ///< fold pairs (same patch) before the repair
  std::size_t folds_after = 0;
  std::size_t collapsed = 0;     ///< edges collapsed
};

/// Counts the pairs of triangles of one patch that share an edge and lie folded onto
/// each other (wedge between their half-planes below `fold_wedge_deg` degrees; the
/// normals of the two, oriented as the patch is, then make more than 180 -
/// fold_wedge_deg degrees). Pairs of different patches are not counted. Degenerate
/// triangles (zero normal) are never in a fold.
std::size_t count_edge_folds(const PatchComplex& complex, double fold_wedge_deg = 10.0);

/// Removes edge folds (count_edge_folds) by edge collapses: for each fold, the five
/// edges of its two triangles are tried shortest first (both directions; none longer
/// than options.max_edge_rel x `mean_edge`, none whose removed end lies on an open
/// boundary or is protected), and the first collapse is taken that
/// PatchComplex::is_collapse_ok allows, that turns no surviving triangle over (a
/// triangle not itself in a fold keeps a normal within 90 degrees of its own and an
/// area of at least min_area_rel ||e||^2), that leaves fewer folds among the triangles
/// within two rings of the edge than before and no new one, and that makes no
/// surviving triangle intersect one it did not intersect before
/// (CollapseIntersectionGuard). The surviving end keeps its position. `mean_edge` in
/// model units, > 0; `protected_points` (indexed by PointId, may be empty or shorter)
/// marks points never removed. Leaves deleted elements: call garbage_collection()
/// afterwards. Throws InvalidInput for a mean edge or option out of range.
FoldCollapseReport collapse_edge_folds(PatchComplex& complex, double mean_edge,
                                       const FoldCollapseOptions& options = {},
                                       std::span<const char> protected_points = {});

}  // namespace whet
