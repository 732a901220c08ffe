#include "recover/needle_edges.h"

namespace whet {

std::size_t mark_needle_edges(const PatchComplex& complex, MeshRecoveringState& state,
                              const NeedleEdgeOptions& options) {
  if (!(options.max_length > 0.0)) return 0;
  std::size_t marked = 0;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      for (int side = 0; side < 2; ++side) {
        const HalfedgeId h = PatchMesh::edge_halfedge(e, side);
        if (m.is_boundary(h)) continue;
        const PointId a = m.point(m.from_vertex(h)), b = m.point(m.to_vertex(h));
        if (!state.is_sharp_point(a) || !state.is_sharp_point(b) || state.is_sharp_edge(a, b)) break;
        const double l = (complex.position(a) - complex.position(b)).norm();
        if (l > options.max_length) break;
        if (options.keel_needles_only &&
            (complex.kind(a) != PointKind::Inner || complex.kind(b) != PointKind::Inner))
          break;
        const PointId c = m.point(m.to_vertex(m.next(h)));
        if (options.keel_needles_only && state.is_sharp_point(c)) continue;  // the other side's triangle may be one
        const double lmin = options.min_ratio * l;
        if ((complex.position(c) - complex.position(a)).norm() >= lmin &&
            (complex.position(c) - complex.position(b)).norm() >= lmin) {
          state.add_sharp_edge(a, b);
          ++marked;
          break;
        }
      }
    }
  }
  return marked;
}

}  // namespace whet
