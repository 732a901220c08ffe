// Exact orientation predicates and the exact triangle contact classification.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kernel/errors.h"
#include "kernel/predicates.h"
#include "kernel/triangle_intersection.h"

using whet::Vec3;

namespace {
int naive_orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  return (d > 0) - (d < 0);
}
int sgn(long v) { return (v > 0) - (v < 0); }
}  // namespace

TEST_CASE("predicates: orient2d is exact near a line (Shewchuk's 0.5 + k ulp grid)") {
  // a = (12, 12), b = (24, 24): orient2d(a, b, c) = 12 (cy - cx) exactly, so the sign of
  // c = (0.5 + i u, 0.5 + j u) is the sign of j - i, with u = 2^-53 (one ulp of 0.5).
  const double u = std::ldexp(1.0, -53);
  int naive_wrong = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const double cx = 0.5 + i * u, cy = 0.5 + j * u;
      const int expected = sgn(j - i);
      CHECK(whet::orient2d(12, 12, 24, 24, cx, cy) == expected);
      CHECK(whet::orient2d_exact(12, 12, 24, 24, cx, cy) == expected);
      // permutations: cyclic keep, swap flips
      CHECK(whet::orient2d(24, 24, cx, cy, 12, 12) == expected);
      CHECK(whet::orient2d(24, 24, 12, 12, cx, cy) == -expected);
      if (naive_orient2d(12, 12, 24, 24, cx, cy) != expected) ++naive_wrong;
    }
  CHECK(naive_wrong > 0);  // the grid really defeats plain floating point
}

TEST_CASE("predicates: orient3d is exact for points 1 ulp off a plane") {
  // a, b, c lie on the plane x = z; orient3d(a, b, c, d) = 291 (dz - dx) exactly.
  const Vec3 a(12, 0, 12), b(24, 7, 24), c(3, 19, 3);
  const double u = std::ldexp(1.0, -53);
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j)
      for (double y : {0.5, 1.0 / 3.0, 123.456}) {
        const Vec3 d(0.5 + i * u, y, 0.5 + j * u);
        const int expected = sgn(j - i);
        CHECK(whet::orient3d(a, b, c, d) == expected);
        CHECK(whet::orient3d_exact(a, b, c, d) == expected);
        CHECK(whet::orient3d(b, a, c, d) == -expected);
        CHECK(whet::orient3d(b, c, a, d) == expected);
      }
  // One ulp off the plane in either direction, with large coordinates.
  const Vec3 p(1e6 + 0.25, 3.0, 1e6 + 0.25);
  CHECK(whet::orient3d(a, b, c, p) == 0);
  CHECK(whet::orient3d(a, b, c, Vec3(p.x(), p.y(), std::nextafter(p.z(), 2e6))) == 1);
  CHECK(whet::orient3d(a, b, c, Vec3(p.x(), p.y(), std::nextafter(p.z(), 0.0))) == -1);
  CHECK(whet::orient3d(a, b, c, Vec3(std::nextafter(p.x(), 2e6), p.y(), p.z())) == -1);
}

TEST_CASE("predicates: filtered and exact orient3d agree on random near-coplanar points") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const std::uint64_t before = whet::predicate_exact_fallbacks();
  for (int k = 0; k < 3000; ++k) {
    const Vec3 a(uni(rng), uni(rng), uni(rng)), b(uni(rng), uni(rng), uni(rng)),
        c(uni(rng), uni(rng), uni(rng));
    const double s = uni(rng), t = uni(rng);
    Vec3 d = a + s * (b - a) + t * (c - a);  // on the plane up to rounding
    if (k % 3 == 1) d.x() = std::nextafter(d.x(), 10.0);
    const int f = whet::orient3d(a, b, c, d);
    CHECK(f == whet::orient3d_exact(a, b, c, d));
    CHECK(whet::orient3d(a, c, b, d) == -f);
  }
  CHECK(whet::predicate_exact_fallbacks() > before);  // the exact path was exercised
}

namespace {
using T3 = std::array<Vec3, 3>;
whet::TriangleContact classify(const T3& t, const T3& u) { return whet::classify_triangle_pair(t, u); }
}  // namespace

TEST_CASE("predicates: triangle contacts follow the documented rule") {
  using C = whet::TriangleContact;
  const T3 base{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  SUBCASE("sharing one vertex only is touching") {
    CHECK(classify(base, {Vec3(0, 0, 0), Vec3(-1, -1, 1), Vec3(-1, 0, 2)}) == C::Touching);
  }
  SUBCASE("sharing an edge (a fold) is touching") {
    CHECK(classify(base, {Vec3(2, 0, 0), Vec3(0, 0, 0), Vec3(1, -1, 1)}) == C::Touching);
  }
  SUBCASE("two crossing triangles intersect") {
    CHECK(classify(base, {Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3(3, 3, 0.2)}) == C::Intersecting);
  }
  SUBCASE("far apart is disjoint") {
    CHECK(classify(base, {Vec3(5, 5, 5), Vec3(6, 5, 5), Vec3(5, 6, 5)}) == C::Disjoint);
  }
  SUBCASE("coplanar, collinear edges overlapping on opposite sides: touching") {
    CHECK(classify(base, {Vec3(1, 0, 0), Vec3(3, -1, 0), Vec3(3, 0, 0)}) == C::Touching);
  }
  SUBCASE("coplanar overlap intersects; coplanar apart is disjoint") {
    CHECK(classify(base, {Vec3(0.2, 0.2, 0), Vec3(3, 0.2, 0), Vec3(0.2, 3, 0)}) == C::Intersecting);
    CHECK(classify(base, {Vec3(3, 3, 0), Vec3(4, 3, 0), Vec3(3, 4, 0)}) == C::Disjoint);
    // one inside the other, no edges crossing
    CHECK(classify(base, {Vec3(0.1, 0.1, 0), Vec3(0.5, 0.1, 0), Vec3(0.1, 0.5, 0)}) == C::Intersecting);
  }
  SUBCASE("a vertex resting on the interior intersects; on an edge only touches") {
    CHECK(classify(base, {Vec3(0.5, 0.5, 0), Vec3(1, 1, 1), Vec3(0, 1, 1)}) == C::Intersecting);
    CHECK(classify(base, {Vec3(1, 0, 0), Vec3(1, -1, 1), Vec3(2, -1, 1)}) == C::Touching);
  }
  SUBCASE("edges crossing in an X (non-coplanar) only touch") {
    CHECK(classify({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 0, 1)}, {Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(1, 0, -1)}) == C::Touching);
  }
  SUBCASE("a crease T-junction (collinear edges of non-coplanar triangles) only touches") {
    CHECK(classify(base, {Vec3(1, 0, 0), Vec3(3, 0, 0), Vec3(2, 0, 1)}) == C::Touching);
  }
  SUBCASE("coinciding chords through both interiors intersect") {
    // T1's chord on y = 0 and T2's chord on z = 0 are both x in [-1.5, 1.5].
    const T3 t1{Vec3(-2, -1, 0), Vec3(2, -1, 0), Vec3(0, 3, 0)};
    const T3 t2{Vec3(-3, 0, -1), Vec3(3, 0, -1), Vec3(0, 0, 1)};
    CHECK(classify(t1, t2) == C::Intersecting);
    CHECK(classify(t2, t1) == C::Intersecting);
  }
  SUBCASE("a shared corner: touching unless the rest crosses (the shared-corner shortcut)") {
    // The other two corners strictly on one side of base's plane: the shortcut's case.
    CHECK(classify(base, {Vec3(0, 0, 0), Vec3(1, -1, 1), Vec3(-1, 1, 2)}) == C::Touching);
    CHECK(classify({Vec3(1, -1, 1), Vec3(0, 0, 0), Vec3(-1, 1, 2)}, base) == C::Touching);
    // Corners on both sides, the far edge passing through base's interior: a crossing.
    CHECK(classify(base, {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(0.5, 0.2, -1)}) == C::Intersecting);
    // One far corner on base's plane inside base (two corners on the plane): a crossing,
    // which the shortcut must leave to the full test.
    CHECK(classify(base, {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(1, 1, 1)}) == C::Intersecting);
    // On the plane at the corner but not sharing it (u's corner lies inside base): no
    // shortcut either.
    CHECK(classify(base, {Vec3(0.5, 0.5, 0), Vec3(1, 1, 1), Vec3(0, 1, 1)}) == C::Intersecting);
  }
  SUBCASE("degenerate triangles are refused") {
    CHECK_THROWS_AS(classify(base, {Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(2, 2, 1)}), whet::InvalidInput);
    CHECK(whet::is_degenerate_triangle(Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(2, 2, 1)));
    CHECK_FALSE(whet::is_degenerate_triangle(base[0], base[1], base[2]));
  }
}

TEST_CASE("predicates: triangle contact is symmetric and permutation invariant on lattice triangles") {
  // Coordinates on a 3-value lattice make coplanar, collinear and touching cases common.
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> pick(0, 2);
  auto rnd = [&] { return Vec3(pick(rng), pick(rng), pick(rng)); };
  int counts[3] = {0, 0, 0};
  for (int k = 0; k < 4000; ++k) {
    T3 t{rnd(), rnd(), rnd()}, u{rnd(), rnd(), rnd()};
    if (whet::is_degenerate_triangle(t[0], t[1], t[2]) || whet::is_degenerate_triangle(u[0], u[1], u[2]))
      continue;
    const auto c = classify(t, u);
    ++counts[static_cast<int>(c)];
    CHECK(classify(u, t) == c);
    CHECK(classify({t[1], t[2], t[0]}, {u[0], u[2], u[1]}) == c);
    // exact scaling by a power of two and translation by lattice steps change nothing
    const Vec3 shift(4, -8, 2);
    CHECK(classify({0.5 * t[0] + shift, 0.5 * t[1] + shift, 0.5 * t[2] + shift},
                   {0.5 * u[0] + shift, 0.5 * u[1] + shift, 0.5 * u[2] + shift}) == c);
  }
  CHECK(counts[0] > 0);
  CHECK(counts[1] > 0);
  CHECK(counts[2] > 0);
}
