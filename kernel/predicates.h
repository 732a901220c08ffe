#pragma once
// Robust geometric predicates: the signs of the orientation determinants, exact for every
// finite double input (no overflow or underflow assumed). A floating-point filter with
// Shewchuk's forward error bound answers almost every call; when the filter cannot decide,
// the determinant is evaluated exactly with floating-point expansions (Shewchuk 1997,
// "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric Predicates").
// Used by the self-intersection count of `whet compare` (kernel/triangle_intersection.h).
#include "kernel/types.h"

namespace whet {

/// Sign (+1, 0, -1) of ((b - a) x (c - a)) . (d - a): +1 when d lies on the side of the
/// plane through a, b, c into which the counter-clockwise normal of abc points, 0 when the
/// four points are exactly coplanar. Exact (filtered, exact fallback). Note: this is the
/// opposite sign of Shewchuk's orient3d.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Sign (+1, 0, -1) of (b - a) x (c - a) for 2D points (ax, ay), ...: +1 when a, b, c turn
/// counter-clockwise, 0 when exactly collinear. Exact (filtered, exact fallback).
int orient2d(double ax, double ay, double bx, double by, double cx, double cy);

/// orient2d of the projections of a, b, c that drop coordinate `axis` (0, 1 or 2): the
/// remaining coordinates are taken in cyclic order (axis+1, axis+2), so the sign equals the
/// sign of the `axis` component of (b - a) x (c - a). Exact.
int orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int axis);

/// The same determinants evaluated exactly without the filter (for tests and for callers
/// that want to bypass the filter).
int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
int orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy);

/// How many calls of orient3d/orient2d fell through the filter to the exact evaluation
/// since program start (all threads; for tests and benchmarks).
std::uint64_t predicate_exact_fallbacks();

}  // namespace whet
