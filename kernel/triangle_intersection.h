#pragma once
// Exact triangle-triangle contact classification (orientation predicates only, no
// constructed points), used to count self-intersections in `whet compare`.
//
// Rule (docs/quality.md): two closed triangles *intersect* when they have a common point
// that lies in the relative interior of at least one of them. Contact confined to the
// boundaries of both (edge touching edge, a vertex on an edge, collinear overlapping
// edges, coplanar triangles touching along an edge) is *touching*, not an intersection.
// A vertex of one triangle resting on the interior of the other is an intersection.
// Coplanar triangles intersect exactly when their interiors overlap.
#include <array>

#include "kernel/types.h"

namespace whet {

/// How two closed triangles meet.
enum class TriangleContact {
  Disjoint,     ///< no common point
  Touching,     ///< common points, all on the boundary of both triangles
  Intersecting  ///< a common point in the relative interior of one of them
};

/// True when a, b, c are exactly collinear (including repeated points): the triangle has
/// no interior. Exact.
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

/// Classifies the contact of triangles t and u exactly.
/// Pre-condition: neither triangle is degenerate (is_degenerate_triangle); throws
/// InvalidInput otherwise. Triangles sharing vertices are allowed: a shared vertex or
/// shared edge alone is Touching.
TriangleContact classify_triangle_pair(const std::array<Vec3, 3>& t,
                                       const std::array<Vec3, 3>& u);

/// classify_triangle_pair(t, u) == TriangleContact::Intersecting.
bool triangles_intersect(const std::array<Vec3, 3>& t, const std::array<Vec3, 3>& u);

/// How a closed segment pq meets a non-degenerate triangle abc.
enum class SegmentContact {
  None,      ///< no common point
  Boundary,  ///< common points, all on the triangle's boundary
  Interior   ///< a common point in the triangle's relative interior
};
/// Exact segment-triangle test (p != q; abc not degenerate).
SegmentContact segment_triangle_contact(const Vec3& p, const Vec3& q, const Vec3& a,
                                        const Vec3& b, const Vec3& c);

}  // namespace whet
