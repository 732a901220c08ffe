#include "kernel/components.h"

#include "kernel/faces_around.h"
#include "kernel/union_find.h"

namespace whet {

ComponentScales component_scales(const PatchComplex& complex) {
  const auto n = static_cast<std::size_t>(complex.points_size());
  UnionFind sets(n);
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      sets.unite(t[0], t[1]);
      sets.unite(t[1], t[2]);
    }
  }
  ComponentScales c;
  c.component_of_point.assign(n, -1);
  std::vector<std::int32_t> id_of_root(n, -1);
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (complex.kind(p) == PointKind::Unused) continue;
    const auto root = static_cast<std::size_t>(sets.find(p));
    if (id_of_root[root] < 0) {
      id_of_root[root] = static_cast<std::int32_t>(c.mean_edge.size());
      c.mean_edge.push_back(0.0);
      c.faces.push_back(0);
    }
    c.component_of_point[static_cast<std::size_t>(p)] = id_of_root[root];
  }
  std::vector<double> edges(c.mean_edge.size(), 0.0);
  for_each_patch_edge(complex, [&](PatchId, const PatchMesh&, EdgeId, PointId a, PointId b) {
    const auto k = static_cast<std::size_t>(c.component_of_point[static_cast<std::size_t>(a)]);
    c.mean_edge[k] += (complex.position(a) - complex.position(b)).norm();
    edges[k] += 1.0;
  });
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f))
        ++c.faces[static_cast<std::size_t>(c.component_of_point[static_cast<std::size_t>(m.face_points(f)[0])])];
  }
  for (std::size_t k = 0; k < c.mean_edge.size(); ++k)
    if (edges[k] > 0.0) c.mean_edge[k] /= edges[k];
  return c;
}

std::vector<double> component_mean_edge(const PatchComplex& complex) {
  const ComponentScales c = component_scales(complex);
  std::vector<double> out(c.component_of_point.size(), 0.0);
  for (std::size_t p = 0; p < out.size(); ++p)
    if (c.component_of_point[p] >= 0) out[p] = c.mean_edge[static_cast<std::size_t>(c.component_of_point[p])];
  return out;
}

}  // namespace whet
