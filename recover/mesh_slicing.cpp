#include "recover/mesh_slicing.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "recover/split_origins.h"

namespace whet {

MeshSlicingReport slice_caps(PatchComplex& complex, MeshRecoveringState& state,
                             const MeshSlicingOptions& options) {
  MeshSlicingReport rep;
  const double cap_angle = options.cap_min_angle_deg * std::numbers::pi / 180.0;
  const auto& x = complex.positions();
  auto is_cap = [&](FaceRef f) {
    const Tri t = complex.face_points(f);
    return triangle_max_angle(x[static_cast<std::size_t>(t[0])], x[static_cast<std::size_t>(t[1])],
                              x[static_cast<std::size_t>(t[2])]) > cap_angle;
  };
  std::vector<FaceRef> candidates;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const FaceRef fr{i, f};
      // An isolated triangle (a sliver glued onto a non-manifold edge, an inverted
      // triangle cut off by the builder), this one or one across the split edge, cannot
      // collapse the needles a split makes without vanishing: slicing would only add slivers.
      if (split_cuts_isolated_face(complex, fr)) continue;
      if (state.is_pseudo_sharp_face(complex, fr) && is_cap(fr)) candidates.push_back(fr);
    }
  }
  rep.caps = candidates.size();
  std::vector<SplitFaceOrigin> origins;
  for (const FaceRef& f : candidates) {
    if (complex.patch(f.patch).is_deleted_face(f.face)) continue;
    if (!state.is_pseudo_sharp_face(complex, f) || !is_cap(f) || !complex.is_triangle_split_ok(f) ||
        split_cuts_isolated_face(complex, f))
      continue;
    const Tri t = complex.face_points(f);
    origins.clear();
    remember_split_origins(complex, state, t, origins);
    const PointId m = complex.split_triangle(f);
    ++rep.sliced;
    // Which edge of the cap was split: the one that no longer exists.
    const std::optional<MeshSlicingSplit> split = find_split_edge(complex, t, m);
    const PointId a = split ? split->a : kInvalid, b = split ? split->b : kInvalid;
    if (split) rep.splits.push_back(*split);
    if (state.sharp_point.size() < static_cast<std::size_t>(complex.points_size()))
      state.sharp_point.resize(static_cast<std::size_t>(complex.points_size()), 0);
    state.sharp_point[static_cast<std::size_t>(m)] =
        a != kInvalid && state.is_sharp_point(a) && state.is_sharp_point(b);
    if (a != kInvalid && state.is_sharp_edge(a, b)) {
      state.remove_sharp_edge(a, b);
      state.add_sharp_edge(a, m);
      state.add_sharp_edge(m, b);
    }
    for (const SplitFaceOrigin& o : origins) {
      if (a == kInvalid || !((o.a == a && o.b == b) || (o.a == b && o.b == a))) continue;
      if (o.sharp_face) state.add_sharp_edge(m, o.apex);
    }
    // Copy the recorded and input normals to every triangle around the new point.
    inherit_split_normals(complex, state, m, a, b, origins);
  }
  return rep;
}

}  // namespace whet
