// Exact triangle contact classification. Proof sketch of completeness (docs/quality.md):
// for non-coplanar triangles the common set lies on the line of the two planes and its
// end points lie on edges, so the six edge-against-triangle tests see every contact; the
// only intersection they can miss is two chords that coincide end to end, found by
// checking whether one triangle's chord (when it crosses the other's plane) lies wholly
// in the other triangle. Coplanar tests use the separating-line argument on exact 2D
// orientations of a projection chosen so the triangle does not degenerate.
#include "kernel/triangle_intersection.h"

#include "kernel/errors.h"
#include "kernel/predicates.h"

namespace whet {
namespace {

/// A coordinate to drop so that abc projects to a non-degenerate 2D triangle, or -1.
int projection_axis(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Prefer the dominant normal component (best conditioned), but decide exactly.
  const Vec3 n = (b - a).cross(c - a);
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) > std::abs(n[best])) best = k;
  if (orient2d_projected(a, b, c, best) != 0) return best;
  for (int k = 0; k < 3; ++k)
    if (orient2d_projected(a, b, c, k) != 0) return k;
  return -1;
}

struct Tri2 {
  std::array<Vec3, 3> v;  // counter-clockwise in the projection
  int axis;
  int orient(const Vec3& p, const Vec3& q, const Vec3& r) const {
    return orient2d_projected(p, q, r, axis);
  }
};

Tri2 make_tri2(const Vec3& a, const Vec3& b, const Vec3& c) {
  const int axis = projection_axis(a, b, c);
  if (axis < 0) throw InvalidInput("classify_triangle_pair: degenerate triangle");
  Tri2 t{{a, b, c}, axis};
  if (orient2d_projected(a, b, c, axis) < 0) std::swap(t.v[1], t.v[2]);
  return t;
}

/// Segment pq lying in the plane of t (both coplanar), in the projection of t.
SegmentContact coplanar_segment_contact(const Vec3& p, const Vec3& q, const Tri2& t) {
  int sp[3], sq[3], sv[3];
  for (int e = 0; e < 3; ++e) {
    sp[e] = t.orient(t.v[e], t.v[(e + 1) % 3], p);
    sq[e] = t.orient(t.v[e], t.v[(e + 1) % 3], q);
    sv[e] = t.orient(p, q, t.v[e]);
  }
  // Weak separation from the open triangle: an edge line with pq on its closed outer
  // side, or the line through pq with the triangle on one closed side.
  bool weak = (sv[0] >= 0 && sv[1] >= 0 && sv[2] >= 0) || (sv[0] <= 0 && sv[1] <= 0 && sv[2] <= 0);
  bool strict = (sv[0] > 0 && sv[1] > 0 && sv[2] > 0) || (sv[0] < 0 && sv[1] < 0 && sv[2] < 0);
  for (int e = 0; e < 3; ++e) {
    if (sp[e] <= 0 && sq[e] <= 0) weak = true;
    if (sp[e] < 0 && sq[e] < 0) strict = true;
  }
  if (!weak) return SegmentContact::Interior;
  if (!strict) return SegmentContact::Boundary;
  return SegmentContact::None;
}

SegmentContact segment_contact_impl(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                                    const Vec3& c, int sp, int sq, const Tri2* t2) {
  if (sp * sq > 0) return SegmentContact::None;
  if (sp == 0 && sq == 0) {
    const Tri2 local = t2 ? *t2 : make_tri2(a, b, c);
    return coplanar_segment_contact(p, q, local);
  }
  // The segment reaches the plane; where does its line cross the triangle?
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  const bool pos = s1 > 0 || s2 > 0 || s3 > 0;
  const bool neg = s1 < 0 || s2 < 0 || s3 < 0;
  if (pos && neg) return SegmentContact::None;
  if (s1 != 0 && s2 != 0 && s3 != 0) return SegmentContact::Interior;
  return SegmentContact::Boundary;
}

/// Non-coplanar triangles, only boundary contacts seen by the edge tests: does t's chord
/// through u's plane lie in the interior of t and wholly inside u?
bool chord_inside(const int s[3],
                  const SegmentContact edge_hit[3]) {
  // t must strictly straddle u's plane (vertices strictly on both sides), so that the
  // open chord lies in t's interior.
  const bool has_pos = s[0] > 0 || s[1] > 0 || s[2] > 0;
  const bool has_neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
  if (!has_pos || !has_neg) return false;
  // The chord's two end points: crossings of the straddling edges (edge e = v_e v_{e+1})
  // and vertices on the plane (seen by either incident edge, which then is not coplanar).
  for (int e = 0; e < 3; ++e) {
    const int a = s[e], b = s[(e + 1) % 3];
    if (a * b < 0 && edge_hit[e] == SegmentContact::None) return false;
  }
  for (int v = 0; v < 3; ++v) {
    if (s[v] != 0) continue;
    if (edge_hit[v] == SegmentContact::None) return false;  // edge v starts at vertex v
  }
  return true;
}

/// True when exactly one corner of `u` lies on the plane of `t` (side[k] == 0, side = the
/// corners' orientations against that plane), the other two strictly on one side, and that
/// corner is also a corner of `t`: u meets t's plane in that point only, which lies on the
/// boundary of both, so the contact is Touching.
bool touches_at_shared_corner_only(const int side[3], const std::array<Vec3, 3>& u,
                                   const std::array<Vec3, 3>& t) {
  int on = -1;
  for (int k = 0; k < 3; ++k) {
    if (side[k] != 0) continue;
    if (on >= 0) return false;  // two corners on the plane
    on = k;
  }
  if (on < 0) return false;
  if (side[(on + 1) % 3] != side[(on + 2) % 3]) return false;
  const Vec3& x = u[static_cast<std::size_t>(on)];
  return x == t[0] || x == t[1] || x == t[2];
}

}  // namespace

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return orient2d_projected(a, b, c, 0) == 0 && orient2d_projected(a, b, c, 1) == 0 &&
         orient2d_projected(a, b, c, 2) == 0;
}

SegmentContact segment_triangle_contact(const Vec3& p, const Vec3& q, const Vec3& a,
                                        const Vec3& b, const Vec3& c) {
  if (is_degenerate_triangle(a, b, c))
    throw InvalidInput("segment_triangle_contact: degenerate triangle");
  return segment_contact_impl(p, q, a, b, c, orient3d(a, b, c, p), orient3d(a, b, c, q),
                              nullptr);
}

TriangleContact classify_triangle_pair(const std::array<Vec3, 3>& t,
                                       const std::array<Vec3, 3>& u) {
  if (is_degenerate_triangle(t[0], t[1], t[2]) || is_degenerate_triangle(u[0], u[1], u[2]))
    throw InvalidInput("classify_triangle_pair: degenerate triangle");
  int st[3], su[3];  // sides of t's vertices w.r.t. u's plane, and of u's w.r.t. t's
  for (int i = 0; i < 3; ++i) {
    st[i] = orient3d(u[0], u[1], u[2], t[i]);
    su[i] = orient3d(t[0], t[1], t[2], u[i]);
  }
  if ((st[0] > 0 && st[1] > 0 && st[2] > 0) || (st[0] < 0 && st[1] < 0 && st[2] < 0) ||
      (su[0] > 0 && su[1] > 0 && su[2] > 0) || (su[0] < 0 && su[1] < 0 && su[2] < 0))
    return TriangleContact::Disjoint;
  // A shared corner with the rest of one triangle strictly on one side of the other's plane
  // meets that plane at the corner alone: touching. Neighbours around a point (the
  // untangling's and the metrics' shared-point pairs) are mostly this case; deciding it
  // here skips the twelve orientation tests below.
  if (touches_at_shared_corner_only(su, u, t) || touches_at_shared_corner_only(st, t, u))
    return TriangleContact::Touching;

  const bool coplanar = st[0] == 0 && st[1] == 0 && st[2] == 0;
  if (coplanar) {
    // Identical triangles (same three points) overlap although no edge enters the other.
    int same = 0;
    for (const Vec3& x : t)
      for (const Vec3& y : u)
        if (x == y) ++same;
    if (same == 3) return TriangleContact::Intersecting;
  }
  const Tri2 tt = make_tri2(t[0], t[1], t[2]);
  const Tri2 uu = make_tri2(u[0], u[1], u[2]);

  SegmentContact hit_t[3], hit_u[3];  // edge e of t against u, edge e of u against t
  bool any = false;
  for (int e = 0; e < 3; ++e) {
    const int n = (e + 1) % 3;
    hit_t[e] = segment_contact_impl(t[e], t[n], u[0], u[1], u[2], st[e], st[n], &uu);
    hit_u[e] = segment_contact_impl(u[e], u[n], t[0], t[1], t[2], su[e], su[n], &tt);
    if (hit_t[e] == SegmentContact::Interior || hit_u[e] == SegmentContact::Interior)
      return TriangleContact::Intersecting;
    any = any || hit_t[e] != SegmentContact::None || hit_u[e] != SegmentContact::None;
  }
  if (!any) return TriangleContact::Disjoint;
  if (coplanar) return TriangleContact::Touching;
  if (chord_inside(st, hit_t) || chord_inside(su, hit_u))
    return TriangleContact::Intersecting;
  return TriangleContact::Touching;
}

bool triangles_intersect(const std::array<Vec3, 3>& t, const std::array<Vec3, 3>& u) {
  return classify_triangle_pair(t, u) == TriangleContact::Intersecting;
}

}  // namespace whet
