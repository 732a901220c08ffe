#include "recover/mesh_slicing.h"

#include <algorithm>

#include <cmath>
#include <numbers>

#include "kernel/faces_around.h"
#include "kernel/measures.h"

namespace whet {

namespace {

// A triangle next to one of the edges of a cap, remembered before the split.
struct Origin {
  PatchId patch;
  PointId a, b, apex;  // the edge {a, b} and the third point
  Vec3 normal, input_normal;  // recorded and input normals of the triangle
  bool sharp_face;
};

void remember_edge(const PatchComplex& complex, const MeshRecoveringState& state, PointId a,
                   PointId b, std::vector<Origin>& out) {
  for (const HalfedgeRef& h : complex.edge_copies(a, b)) {
    const PatchMesh& m = complex.patch(h.patch);
    for (const HalfedgeId g : {h.halfedge, PatchMesh::opposite(h.halfedge)}) {
      const FaceId f = m.face(g);
      if (f == kInvalid) continue;
      const Tri t = m.face_points(f);
      PointId apex = kInvalid;
      for (const PointId q : t)
        if (q != a && q != b) apex = q;
      const FaceRef fr{h.patch, f};
      out.push_back({h.patch, a, b, apex, state.normal(fr), state.input_normal_of(fr),
                     state.is_pseudo_sharp_face(complex, fr)});
    }
  }
}

}  // namespace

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
  std::vector<Origin> origins;
  for (const FaceRef& f : candidates) {
    if (complex.patch(f.patch).is_deleted_face(f.face)) continue;
    if (!state.is_pseudo_sharp_face(complex, f) || !is_cap(f) || !complex.is_triangle_split_ok(f) ||
        split_cuts_isolated_face(complex, f))
      continue;
    const Tri t = complex.face_points(f);
    origins.clear();
    for (int k = 0; k < 3; ++k) remember_edge(complex, state, t[k], t[(k + 1) % 3], origins);
    const PointId m = complex.split_triangle(f);
    ++rep.sliced;
    // Which edge of the cap was split: the one that no longer exists.
    PointId a = kInvalid, b = kInvalid;
    for (int k = 0; k < 3; ++k)
      if (complex.edge_copies(t[k], t[(k + 1) % 3]).empty()) {
        a = t[k];
        b = t[(k + 1) % 3];
      }
    if (a != kInvalid) {
      const Vec3 d = complex.position(b) - complex.position(a);
      const double len2 = d.squaredNorm();
      const double t_split =
          len2 > 0.0 ? std::clamp((complex.position(m) - complex.position(a)).dot(d) / len2, 0.0, 1.0) : 0.5;
      rep.splits.push_back({m, a, b, t_split});
    }
    if (state.sharp_point.size() < static_cast<std::size_t>(complex.points_size()))
      state.sharp_point.resize(static_cast<std::size_t>(complex.points_size()), 0);
    state.sharp_point[static_cast<std::size_t>(m)] =
        a != kInvalid && state.is_sharp_point(a) && state.is_sharp_point(b);
    if (a != kInvalid && state.is_sharp_edge(a, b)) {
      state.remove_sharp_edge(a, b);
      state.add_sharp_edge(a, m);
      state.add_sharp_edge(m, b);
    }
    for (const Origin& o : origins) {
      if (a == kInvalid || !((o.a == a && o.b == b) || (o.a == b && o.b == a))) continue;
      if (o.sharp_face) state.add_sharp_edge(m, o.apex);
    }
    // Copy the recorded and input normals to every triangle around the new point.
    const auto patches = static_cast<std::size_t>(complex.num_patches());
    if (state.recorded_normal.size() < patches) state.recorded_normal.resize(patches);
    if (state.input_normal.size() < patches) state.input_normal.resize(patches);
    for (const VertexRef& r : complex.users(m)) {
      const PatchMesh& pm = complex.patch(r.patch);
      auto& normals = state.recorded_normal[static_cast<std::size_t>(r.patch)];
      auto& inputs = state.input_normal[static_cast<std::size_t>(r.patch)];
      const auto faces = static_cast<std::size_t>(pm.faces_size());
      if (normals.size() < faces) normals.resize(faces, Vec3::Zero());
      if (inputs.size() < faces) inputs.resize(faces, Vec3::Zero());
      pm.for_each_outgoing(r.vertex, [&](HalfedgeId h) {
        const FaceId nf = pm.face(h);
        if (nf == kInvalid) return;
        const Tri nt = pm.face_points(nf);
        for (const Origin& o : origins) {
          if (o.patch != r.patch) continue;
          if (!((o.a == a && o.b == b) || (o.a == b && o.b == a))) continue;
          if (nt[0] == o.apex || nt[1] == o.apex || nt[2] == o.apex) {
            normals[static_cast<std::size_t>(nf)] = o.normal;
            inputs[static_cast<std::size_t>(nf)] = o.input_normal;
            break;
          }
        }
      });
    }
  }
  return rep;
}

}  // namespace whet
