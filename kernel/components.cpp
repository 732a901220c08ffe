#include "kernel/components.h"

#include "kernel/union_find.h"

namespace whet {

std::vector<double> component_mean_edge(const PatchComplex& complex) {
  const auto n = static_cast<std::size_t>(complex.points_size());
  UnionFind components(n);
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      components.unite(t[0], t[1]);
      components.unite(t[1], t[2]);
    }
  }
  std::vector<double> length(n, 0.0), count(n, 0.0);
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
      const PointId a = m.point(m.from_vertex(h)), b = m.point(m.to_vertex(h));
      const auto root = static_cast<std::size_t>(components.find(a));
      length[root] += (complex.position(a) - complex.position(b)).norm();
      count[root] += 1.0;
    }
  }
  std::vector<double> out(n, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    const auto root = static_cast<std::size_t>(components.find(static_cast<std::int32_t>(p)));
    if (count[root] > 0.0) out[p] = length[root] / count[root];
  }
  return out;
}

}  // namespace whet
