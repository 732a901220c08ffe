#pragma once
// MeshSlicing (Sec. 4.2 of the paper, after Botsch & Kobbelt [6]): converts caps (a
// triangle with an angle close to pi) into needles by splitting the cap across its
// longest edge at the foot of its apex. Only sharp triangles are sliced (read as the
// pseudo-sharp triangles of Sec. 3, whose three corners VertexSharpen moves: the
// sharp-region triangles alone miss most caps, see docs/recover-notes.md); the
// recorded normal of each split triangle is copied to the triangles it becomes so that
// flip prevention keeps working.
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// Options of MeshSlicing.
struct MeshSlicingOptions {
  double cap_min_angle_deg = 150.0;  ///< a triangle whose largest angle exceeds this is a cap
};

/// One split MeshSlicing made: the new point lies on the old edge (a, b) at
/// (1 - t) x_a + t x_b (t in [0, 1], positions at the time of the split).
struct MeshSlicingSplit {
  PointId point = kInvalid;
  PointId a = kInvalid, b = kInvalid;
  double t = 0.5;
};

/// What MeshSlicing did.
struct MeshSlicingReport {
  std::size_t caps = 0;    ///< sharp-region caps found
  std::size_t sliced = 0;  ///< caps split
  /// Every split in the order made (so a point made by an earlier split may be an end
  /// of a later one): lets a caller carry per-point data to the new points.
  std::vector<MeshSlicingSplit> splits;
};

/// Splits every pseudo-sharp cap of the complex once (PatchComplex::split_triangle, in
/// every patch holding the split edge). The new point is sharp when both ends of the
/// split edge are; the two halves of the split edge inherit its sharp-region mark, and
/// the new edge to the apex of a pseudo-sharp triangle is a sharp-region edge, so the
/// needle the split makes can be collapsed by EdgeCollapse. Keeps validate() true
/// and every patch's topology.
MeshSlicingReport slice_caps(PatchComplex& complex, MeshRecoveringState& state,
                             const MeshSlicingOptions& options = {});

}  // namespace whet
