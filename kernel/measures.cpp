// Geometric measures of triangles, patches and complexes.
#include "kernel/measures.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "kernel/mesh_soup.h"
#include "kernel/patch_complex.h"

namespace whet {

Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = triangle_cross(a, b, c);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

std::array<double, 3> triangle_angles(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3* x[3] = {&a, &b, &c};
  std::array<double, 3> out{0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = *x[(k + 1) % 3] - *x[k];
    const Vec3 v = *x[(k + 2) % 3] - *x[k];
    const double nu = u.norm(), nv = v.norm();
    if (nu == 0.0 || nv == 0.0) return {0.0, 0.0, 0.0};
    // atan2 of |u x v| and u.v is accurate for angles near 0 and pi, unlike acos.
    out[k] = std::atan2(u.cross(v).norm(), u.dot(v));
  }
  return out;
}

double triangle_min_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto t = triangle_angles(a, b, c);
  return std::min({t[0], t[1], t[2]});
}

double triangle_max_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto t = triangle_angles(a, b, c);
  return std::max({t[0], t[1], t[2]});
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi-region test (Ericson, Real-Time Collision Detection, 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den != 0.0 ? Vec3(a + (d1 / den) * ab) : a;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den != 0.0 ? Vec3(a + (d2 / den) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den != 0.0 ? Vec3(b + ((d4 - d3) / den) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (sum == 0.0) {
    // Degenerate (collinear) triangle: the closest of its three edges.
    auto seg = [&](const Vec3& s, const Vec3& t) {
      const Vec3 d = t - s;
      const double l = d.squaredNorm();
      const double u = l > 0.0 ? std::clamp((p - s).dot(d) / l, 0.0, 1.0) : 0.0;
      return Vec3(s + u * d);
    };
    Vec3 best = seg(a, b);
    for (const Vec3& q : {seg(b, c), seg(c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  const double denom = 1.0 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (closest_point_on_triangle(p, a, b, c) - p).norm();
}

BoundingBox bounding_box(const PatchComplex& complex) {
  BoundingBox box;
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (complex.kind(p) != PointKind::Unused) box.extend(complex.position(p));
  return box;
}

BoundingBox bounding_box(const MeshSoup& soup) {
  BoundingBox box;
  for (const auto& t : soup.triangles)
    for (auto v : t) box.extend(soup.positions[v]);
  return box;
}

namespace {
std::uint64_t pair_key(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}
}  // namespace

double mean_edge_length(const PatchComplex& complex) {
  // An edge can appear in several patches only when both its points are common, so
  // only those edges go through the hash set.
  std::unordered_set<std::uint64_t> shared;
  double sum = 0.0;
  std::size_t n = 0;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e)) continue;
      const PointId a = m.point(m.to_vertex(2 * e));
      const PointId b = m.point(m.to_vertex(2 * e + 1));
      if (complex.is_common(a) && complex.is_common(b) && !shared.insert(pair_key(a, b)).second)
        continue;
      sum += (complex.position(a) - complex.position(b)).norm();
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double mean_edge_length(const MeshSoup& soup) {
  std::unordered_set<std::uint64_t> seen;
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& t : soup.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[k], b = t[(k + 1) % 3];
      if (a == b || !seen.insert(pair_key(a, b)).second) continue;
      sum += (soup.positions[a] - soup.positions[b]).norm();
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double signed_volume(const PatchComplex& complex, PatchId patch) {
  const PatchMesh& m = complex.patch(patch);
  double v = 0.0;
  for (FaceId f = 0; f < m.faces_size(); ++f) {
    if (m.is_deleted_face(f)) continue;
    const Tri t = m.face_points(f);
    v += complex.position(t[0]).dot(complex.position(t[1]).cross(complex.position(t[2])));
  }
  return v / 6.0;
}

double signed_volume(const MeshSoup& soup) {
  double v = 0.0;
  for (const auto& t : soup.triangles)
    v += soup.positions[t[0]].dot(soup.positions[t[1]].cross(soup.positions[t[2]]));
  return v / 6.0;
}

double enclosed_volume(const MeshSoup& soup) {
  if (!soup.labelled()) return signed_volume(soup);
  // Per patch: +1 when the front is outside, -1 when the back is, 0 for an interface
  // (or a patch with outside on both sides, which encloses nothing).
  std::vector<double> sign(soup.patches.size(), 0.0);
  bool any = false;
  for (std::size_t i = 0; i < soup.patches.size(); ++i) {
    const bool front = soup.patches[i].front_material == "outside", back = soup.patches[i].back_material == "outside";
    sign[i] = front == back ? 0.0 : (front ? 1.0 : -1.0);
    any = any || sign[i] != 0.0;
  }
  if (!any) return signed_volume(soup);
  double v = 0.0;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const auto patch = static_cast<std::size_t>(soup.triangle_patch[f]);
    if (patch >= sign.size() || sign[patch] == 0.0) continue;
    const Tri& t = soup.triangles[f];
    v += sign[patch] * soup.positions[t[0]].dot(soup.positions[t[1]].cross(soup.positions[t[2]]));
  }
  return v / 6.0;
}

double patch_area(const PatchComplex& complex, PatchId patch) {
  const PatchMesh& m = complex.patch(patch);
  double a = 0.0;
  for (FaceId f = 0; f < m.faces_size(); ++f) {
    if (m.is_deleted_face(f)) continue;
    const Tri t = m.face_points(f);
    a += triangle_area(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
  }
  return a;
}

PatchTopology patch_topology(const PatchComplex& complex, PatchId patch) {
  const PatchMesh& m = complex.patch(patch);
  PatchTopology t;
  t.vertices = m.num_vertices();
  t.edges = m.num_edges();
  t.faces = m.num_faces();
  t.euler_characteristic = m.euler_characteristic();
  t.boundary_loops = static_cast<int>(m.boundary_loops().size());
  t.components = m.num_components();
  t.genus = m.genus();
  return t;
}

}  // namespace whet
