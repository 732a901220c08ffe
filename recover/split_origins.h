#pragma once
// What a triangle split must carry over to the triangles it makes (MeshSlicing, Sec. 4.2,
// and the sliver clean-up's cap splits): the recorded and input normals of the triangles
// on both sides of the cap's edges (the flip guard of every later move and collapse) and
// where on the split edge the new point lies (its reference position for the untangling).
#include <optional>
#include <span>
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/mesh_slicing.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// A triangle on a side of an edge of a cap, remembered before the cap is split.
struct SplitFaceOrigin {
  PatchId patch;
  PointId a, b, apex;         ///< the edge {a, b} and the triangle's third point
  Vec3 normal, input_normal;  ///< its recorded and input normals (MeshRecoveringState)
  bool sharp_face;            ///< a sharp-region triangle (MeshRecoveringState::is_pseudo_sharp_face)
};

/// Appends to `out` every triangle, in every patch, on either side of the three edges of
/// the cap `t` (its points, before complex.split_triangle()).
void remember_split_origins(const PatchComplex& complex, const MeshRecoveringState& state, const Tri& t,
                            std::vector<SplitFaceOrigin>& out);

/// The split of cap `t` (its points before the split) that made point m: the edge of t
/// that no longer exists and m's parameter along it (foot of m on a -> b, clamped to
/// [0, 1]; 0.5 when the edge has zero length). Empty when every edge of t still exists.
std::optional<MeshSlicingSplit> find_split_edge(const PatchComplex& complex, const Tri& t, PointId m);

/// Gives every triangle around the new point m (split of edge {a, b}) the recorded and
/// input normals of the origin with the same patch, edge and apex: the triangle it was
/// cut from (Sec. 4.2: "the recorded normals are copied to the new triangles"). Grows
/// state's per-patch normal arrays to the complex's face counts (new faces: zero).
void inherit_split_normals(const PatchComplex& complex, MeshRecoveringState& state, PointId m, PointId a,
                           PointId b, std::span<const SplitFaceOrigin> origins);

}  // namespace whet
