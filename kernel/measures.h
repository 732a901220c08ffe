#pragma once
// Geometric measures of triangles, patches and the complex. Lengths are in model units,
// angles in radians unless a name says _deg.
#include <array>
#include <limits>
#include <vector>

#include "kernel/types.h"

namespace whet {

class PatchComplex;
struct MeshSoup;

/// Twice-area vector (b - a) x (c - a); its direction is the CCW normal.
inline Vec3 triangle_cross(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).cross(c - a);
}
/// Area of triangle abc.
inline double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * triangle_cross(a, b, c).norm();
}
/// Unit normal of abc (CCW); the zero vector for a degenerate triangle.
Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c);
/// Centroid (a + b + c) / 3.
inline Vec3 triangle_centroid(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (a + b + c) / 3.0;
}
/// Interior angles at a, b, c (radians); zeros for a degenerate triangle.
std::array<double, 3> triangle_angles(const Vec3& a, const Vec3& b, const Vec3& c);
/// Smallest and largest interior angles (radians).
double triangle_min_angle(const Vec3& a, const Vec3& b, const Vec3& c);
double triangle_max_angle(const Vec3& a, const Vec3& b, const Vec3& c);

/// Exact Euclidean distance from p to the closed triangle abc (Ericson's region test).
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
/// The closest point of triangle abc to p.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Axis-aligned bounding box.
struct BoundingBox {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.array() <= max.array()).all(); }
  double diagonal() const { return empty() ? 0.0 : (max - min).norm(); }
};

/// Bounding box of the live points of the complex.
BoundingBox bounding_box(const PatchComplex& complex);
/// Bounding box of the points a soup's triangles use.
BoundingBox bounding_box(const MeshSoup& soup);

/// Mean length ||e|| of the geometric edges of the complex (an edge shared by several
/// patches counts once). The unit of every relative parameter of the paper. 0 if none.
double mean_edge_length(const PatchComplex& complex);
/// Mean edge length of a soup (each undirected index pair once).
double mean_edge_length(const MeshSoup& soup);

/// Signed volume enclosed by a patch (divergence theorem over its triangles); meaningful
/// when the patch is closed. Positive for outward (front = outside) orientation.
double signed_volume(const PatchComplex& complex, PatchId patch);
/// Signed volume of a soup (sum over all triangles).
double signed_volume(const MeshSoup& soup);
/// The volume a soup encloses, independent of the origin for a closed model made of
/// several materials: a labelled soup counts only the triangles of patches between a
/// material and "outside" (+ where front is outside, - where back is), which close the
/// union of the materials; an interface between two materials is held once, so its
/// triangles' share of signed_volume() would depend on the origin. A soup without
/// labels, or none of whose patches touches "outside", is signed_volume().
double enclosed_volume(const MeshSoup& soup);
/// Total area of a patch.
double patch_area(const PatchComplex& complex, PatchId patch);

/// Per-patch topology: Euler characteristic, boundary loops, components and genus.
struct PatchTopology {
  int vertices = 0, edges = 0, faces = 0;
  int euler_characteristic = 0;
  int boundary_loops = 0;
  int components = 0;
  int genus = 0;  ///< from chi = 2c - 2g - b; -1 if not integral
  bool closed() const { return boundary_loops == 0; }
  friend bool operator==(const PatchTopology&, const PatchTopology&) = default;
};
PatchTopology patch_topology(const PatchComplex& complex, PatchId patch);

}  // namespace whet
