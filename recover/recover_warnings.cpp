#include "recover/recover_warnings.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "kernel/measures.h"
#include "kernel/union_find.h"

namespace whet {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}
}  // namespace

std::vector<std::string> recover_input_warnings(const PatchComplex& complex, double mean_edge,
                                                const RecoverTrustOptions& options) {
  std::vector<std::string> out;
  const std::int32_t faces = complex.num_faces();
  if (faces < options.min_faces)
    out.push_back("only " + std::to_string(faces) + " triangles (fewer than " +
                  std::to_string(options.min_faces) +
                  "): the automatic parameters and the sharpness statistics rest on too few "
                  "triangles; the result may be unchanged or arbitrary");

  // Open boundary: geometric edges with one triangle over every patch that holds them.
  std::size_t open_edges = 0, skinny = 0;
  double max_coord = 0.0;
  UnionFind components(static_cast<std::size_t>(complex.points_size()));
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (HalfedgeId h = 0; h < m.halfedges_size(); ++h) {
      if (m.is_deleted_edge(PatchMesh::edge(h)) || !m.is_boundary(h)) continue;
      const PointId a = m.point(m.from_vertex(h)), b = m.point(m.to_vertex(h));
      if (complex.edge_copies(a, b).size() == 1) ++open_edges;
    }
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      const Vec3 &a = complex.position(t[0]), &b = complex.position(t[1]), &c = complex.position(t[2]);
      if (triangle_min_angle(a, b, c) * 180.0 / std::numbers::pi < options.skinny_angle_deg) ++skinny;
      components.unite(t[0], t[1]);
      components.unite(t[0], t[2]);
    }
  }
  if (open_edges > 0)
    out.push_back(std::to_string(open_edges) +
                  " edges have a single triangle in the whole model (holes or an open surface): "
                  "recognition near them is one-sided and sharp edges along them are not recovered");
  if (faces > 0 && skinny > options.max_skinny_fraction * faces)
    out.push_back(num(100.0 * double(skinny) / faces) + "% of the triangles are skinny (an angle under " +
                  num(options.skinny_angle_deg) +
                  " degrees); recognition skips them, so it rests on the few others");

  // Per-component mean edge and size.
  struct Acc {
    double length = 0.0;
    std::size_t edges = 0, faces = 0;
  };
  std::vector<Acc> acc(static_cast<std::size_t>(complex.points_size()));
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
      const PointId a = m.point(m.from_vertex(h)), b = m.point(m.to_vertex(h));
      Acc& c = acc[static_cast<std::size_t>(components.find(a))];
      c.length += (complex.position(a) - complex.position(b)).norm();
      ++c.edges;
    }
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f)) ++acc[static_cast<std::size_t>(components.find(m.face_points(f)[0]))].faces;
  }
  double lo = INFINITY, hi = 0.0;
  std::size_t n_components = 0, single = 0;
  for (const Acc& c : acc) {
    if (c.edges == 0) continue;
    ++n_components;
    if (c.faces == 1) ++single;
    const double mean = c.length / double(c.edges);
    if (mean > 0.0) lo = std::min(lo, mean), hi = std::max(hi, mean);
  }
  if (n_components > 1 && single > options.max_single_triangle_fraction * double(n_components))
    out.push_back(std::to_string(single) + " of " + std::to_string(n_components) +
                  " connected components are single triangles: the input looks like an unwelded "
                  "soup; weld it (whet recover --weld) or nothing can be recovered");
  else if (n_components > 1 && hi > options.max_component_edge_ratio * lo)
    out.push_back("the connected components' mean edge lengths differ by a factor " + num(hi / lo) +
                  " (" + num(lo) + " to " + num(hi) + "): the parameters follow the global mean edge " +
                  num(mean_edge) +
                  ", so much finer components are smoothed over and much coarser ones barely "
                  "touched; recover them separately");

  for (PointId p = 0; p < complex.points_size(); ++p)
    if (complex.kind(p) != PointKind::Unused) max_coord = std::max(max_coord, complex.position(p).cwiseAbs().maxCoeff());
  if (mean_edge > 0.0 && max_coord > options.max_coordinate_to_edge * mean_edge)
    out.push_back("coordinates are large relative to the edge length (max |x| / ||e|| = " +
                  num(max_coord / mean_edge) +
                  "): double rounding limits the recovered positions; move the model near the origin");
  return out;
}

}  // namespace whet
