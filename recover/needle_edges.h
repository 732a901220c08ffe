#pragma once
// Needle edges for the final clean-up's EdgeCollapse (ours, issue 7; session 11, task
// flpb11). VertexSharpen can bring two sharp points of an input edge that recognition
// did not mark within a small fraction of an edge of each other, next to a crease: a
// needle (edges 0.11 / 1.90 / 1.86 ||e|| on concave_corner at rounded 48^3) whose normal
// is one face's while its centroid lies nearer the other, so it counts as flipped. The
// pseudo-sharp limit of the clean-up (RecoverOptions::collapse_pseudo_sharp_rel, 0.1
// ||e||) is a plain length; this takes the short edge of a needle by its shape instead,
// up to a longer length.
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
