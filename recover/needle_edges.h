#pragma once
// Needle edges for the final clean-up's EdgeCollapse (ours, issue 7; session 11, task
// flpb11). VertexSharpen can bring two sharp points of an input edge that recognition
// did not mark within a small fraction of an edge of each other, next to a crease: a
// needle (edges 0.11 / 1.90 / 1.86 ||e|| on concave_corner at rounded 48^3) whose normal
// is one face's while its centroid lies nearer the other, so it counts as flipped. The
// pseudo-sharp limit of the clean-up (RecoverOptions::collapse_pseudo_sharp_rel, 0.1
// ||e||) is a plain length; this takes the short edge of a needle by its shape instead,
// up to a longer length. In the rounds it takes the keel needles only
// (NeedleEdgeOptions::keel_needles_only).
#include <cstddef>

#include "kernel/patch_complex.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of mark_needle_edges().
struct NeedleEdgeOptions {
  double max_length = 0.0;  ///< model units; an edge longer than this is never marked (> 0)
  /// The edge is marked when a triangle on it has both other edges at least this many
  /// times as long as it (a needle: its angle opposite the edge is below about
  /// 1 / min_ratio radians). > 1.
  double min_ratio = 10.0;
  /// Only a keel needle inside one patch: its apex (the corner opposite the short edge) is
  /// not a sharp point, and both ends of the short edge are inner points of one patch
  /// (PointKind::Inner). MeshSlicing never splits a keel triangle (its caps are the
  /// sharp-region triangles only), so nothing else in the rounds takes that edge. A short
  /// edge of a junction curve or an open boundary is left to the operators that keep
  /// those curves (on random seed 1 rand_mm_4 at rounded 64^3 marking one between two
  /// points of a three-patch junction left two triangles of two patches folded onto each
  /// other). Used in the rounds (RecoverOptions::round_keel_needle_ratio, session 27).
  bool keel_needles_only = false;
};

/// Adds to `state`'s sharp-region edges every edge (of any patch) between two sharp
/// points of `state` that is not a sharp-region edge, is no longer than
/// options.max_length and is the short edge of a needle (NeedleEdgeOptions::min_ratio), so
/// that the next collapse_short_edges() takes it (it still has to pass that operator's
/// length limit, topology, flip and intersection guards). Positions and connectivity are
/// not changed. Returns the number of edges marked. Pre-condition: `state` indexed as
/// `complex`'s points (sharp_point sized to points_size() or shorter: points beyond are
/// not sharp).
std::size_t mark_needle_edges(const PatchComplex& complex, MeshRecoveringState& state,
                              const NeedleEdgeOptions& options);

}  // namespace whet
