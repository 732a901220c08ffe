#include "recover/split_origins.h"

#include <algorithm>

namespace whet {

void remember_split_origins(const PatchComplex& complex, const MeshRecoveringState& state, const Tri& t,
                            std::vector<SplitFaceOrigin>& out) {
  for (int k = 0; k < 3; ++k) {
    const PointId a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
    for (const HalfedgeRef& h : complex.edge_copies(a, b)) {
      const PatchMesh& m = complex.patch(h.patch);
      for (const HalfedgeId g : {h.halfedge, PatchMesh::opposite(h.halfedge)}) {
        const FaceId f = m.face(g);
        if (f == kInvalid) continue;
        PointId apex = kInvalid;
        for (const PointId q : m.face_points(f))
          if (q != a && q != b) apex = q;
        const FaceRef fr{h.patch, f};
        out.push_back({h.patch, a, b, apex, state.normal(fr), state.input_normal_of(fr),
                       state.is_pseudo_sharp_face(complex, fr)});
      }
    }
  }
}

std::optional<MeshSlicingSplit> find_split_edge(const PatchComplex& complex, const Tri& t, PointId m) {
  for (int k = 0; k < 3; ++k) {
    const PointId a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
    if (!complex.edge_copies(a, b).empty()) continue;
    const Vec3 d = complex.position(b) - complex.position(a);
    const double len2 = d.squaredNorm();
    const double s =
        len2 > 0.0 ? std::clamp((complex.position(m) - complex.position(a)).dot(d) / len2, 0.0, 1.0) : 0.5;
    return MeshSlicingSplit{m, a, b, s};
  }
  return std::nullopt;
}

void inherit_split_normals(const PatchComplex& complex, MeshRecoveringState& state, PointId m, PointId a,
                           PointId b, std::span<const SplitFaceOrigin> origins) {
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
      for (const SplitFaceOrigin& o : origins) {
        if (o.patch != r.patch || !((o.a == a && o.b == b) || (o.a == b && o.b == a))) continue;
        if (nt[0] == o.apex || nt[1] == o.apex || nt[2] == o.apex) {
          normals[static_cast<std::size_t>(nf)] = o.normal;
          inputs[static_cast<std::size_t>(nf)] = o.input_normal;
          break;
        }
      }
    });
  }
}

}  // namespace whet
