// Exact orientation predicates: floating-point filter + exact expansion arithmetic.
// Expansions follow Shewchuk (1997): a value is an unevaluated sum of non-overlapping
// doubles in increasing magnitude, zeros eliminated, so its sign is the sign of its last
// component. Products use std::fma for the exact low part (two_product).
#include "kernel/predicates.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace whet {
namespace {

std::atomic<std::uint64_t> g_exact_fallbacks{0};

constexpr double kEps = 0x1.0p-53;  // half an ulp of 1: the unit round-off
constexpr double kO3dErrBoundA = (7.0 + 56.0 * kEps) * kEps;
constexpr double kCcwErrBoundA = (3.0 + 16.0 * kEps) * kEps;

/// A fixed-capacity expansion: n non-overlapping components in increasing magnitude,
/// zeros eliminated (n == 0 means the value 0). 256 components cover orient3d's 192.
struct Expansion {
  int n = 0;
  double v[256];
};

inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  const double br = b - bv;
  const double ar = a - av;
  y = ar + br;
}

inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  y = b - bv;
}

inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  const double br = bv - b;
  const double ar = a - av;
  y = ar + br;
}

inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

/// to = from, copying only its n components (a whole Expansion is 2 KB).
inline void assign(const Expansion& from, Expansion& to) {
  to.n = from.n;
  std::copy(from.v, from.v + from.n, to.v);
}

/// h = a - b exactly.
void diff(double a, double b, Expansion& h) {
  double x, y;
  two_diff(a, b, x, y);
  h.n = 0;
  if (y != 0.0) h.v[h.n++] = y;
  if (x != 0.0) h.v[h.n++] = x;
}

/// h = e + f (Shewchuk's fast_expansion_sum_zeroelim, linear merge by magnitude).
void add(const Expansion& e, const Expansion& f, Expansion& h) {
  if (e.n == 0) {
    assign(f, h);
    return;
  }
  if (f.n == 0) {
    assign(e, h);
    return;
  }
  int ei = 0, fi = 0;
  h.n = 0;
  double enow = e.v[0], fnow = f.v[0];
  double q, qn, hh;
  // Takes the smaller-magnitude next component.
  auto take_e = [&] { return (fnow > enow) == (fnow > -enow); };
  if (take_e()) {
    q = enow;
    ++ei;
  } else {
    q = fnow;
    ++fi;
  }
  if (ei < e.n) enow = e.v[ei];
  if (fi < f.n) fnow = f.v[fi];
  if (ei < e.n && fi < f.n) {
    if (take_e()) {
      fast_two_sum(enow, q, qn, hh);
      if (++ei < e.n) enow = e.v[ei];
    } else {
      fast_two_sum(fnow, q, qn, hh);
      if (++fi < f.n) fnow = f.v[fi];
    }
    q = qn;
    if (hh != 0.0) h.v[h.n++] = hh;
    while (ei < e.n && fi < f.n) {
      if (take_e()) {
        two_sum(q, enow, qn, hh);
        if (++ei < e.n) enow = e.v[ei];
      } else {
        two_sum(q, fnow, qn, hh);
        if (++fi < f.n) fnow = f.v[fi];
      }
      q = qn;
      if (hh != 0.0) h.v[h.n++] = hh;
    }
  }
  while (ei < e.n) {
    two_sum(q, enow, qn, hh);
    if (++ei < e.n) enow = e.v[ei];
    q = qn;
    if (hh != 0.0) h.v[h.n++] = hh;
  }
  while (fi < f.n) {
    two_sum(q, fnow, qn, hh);
    if (++fi < f.n) fnow = f.v[fi];
    q = qn;
    if (hh != 0.0) h.v[h.n++] = hh;
  }
  if (q != 0.0) h.v[h.n++] = q;
}

void negate(Expansion& e) {
  for (int i = 0; i < e.n; ++i) e.v[i] = -e.v[i];
}

/// h = e * b (scale_expansion_zeroelim).
void scale(const Expansion& e, double b, Expansion& h) {
  h.n = 0;
  if (e.n == 0 || b == 0.0) return;
  double q, hh;
  two_product(e.v[0], b, q, hh);
  if (hh != 0.0) h.v[h.n++] = hh;
  for (int i = 1; i < e.n; ++i) {
    double p1, p0, sum;
    two_product(e.v[i], b, p1, p0);
    two_sum(q, p0, sum, hh);
    if (hh != 0.0) h.v[h.n++] = hh;
    fast_two_sum(p1, sum, q, hh);
    if (hh != 0.0) h.v[h.n++] = hh;
  }
  if (q != 0.0) h.v[h.n++] = q;
}

/// h = e * f for an f of at most two components (a difference).
void multiply(const Expansion& e, const Expansion& f, Expansion& h) {
  h.n = 0;
  if (f.n == 0) return;
  if (f.n == 1) return scale(e, f.v[0], h);
  Expansion a, b;
  scale(e, f.v[0], a);
  scale(e, f.v[1], b);
  add(a, b, h);
}

/// h = a * b - c * d for differences a, b, c, d.
void cross_minor(const Expansion& a, const Expansion& b, const Expansion& c, const Expansion& d,
                 Expansion& h) {
  Expansion x, y;
  multiply(a, b, x);
  multiply(c, d, y);
  negate(y);
  add(x, y, h);
}

int sign_of(const Expansion& e) {
  if (e.n == 0) return 0;
  return e.v[e.n - 1] > 0.0 ? 1 : -1;
}

inline int sign_of(double x) { return (x > 0.0) - (x < 0.0); }

}  // namespace

int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // D . (B x C) with B = b - a, C = c - a, D = d - a, every difference exact.
  Expansion bx, by, bz, cx, cy, cz, dx, dy, dz;
  diff(b.x(), a.x(), bx);
  diff(b.y(), a.y(), by);
  diff(b.z(), a.z(), bz);
  diff(c.x(), a.x(), cx);
  diff(c.y(), a.y(), cy);
  diff(c.z(), a.z(), cz);
  diff(d.x(), a.x(), dx);
  diff(d.y(), a.y(), dy);
  diff(d.z(), a.z(), dz);
  Expansion m, t1, t2, t3, s12, det;
  cross_minor(by, cz, bz, cy, m);
  multiply(m, dx, t1);
  cross_minor(bz, cx, bx, cz, m);
  multiply(m, dy, t2);
  cross_minor(bx, cy, by, cx, m);
  multiply(m, dz, t3);
  add(t1, t2, s12);
  add(s12, t3, det);
  return sign_of(det);
}

int orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy) {
  Expansion ux, uy, vx, vy, det;
  diff(bx, ax, ux);
  diff(by, ay, uy);
  diff(cx, ax, vx);
  diff(cy, ay, vy);
  cross_minor(ux, vy, uy, vx, det);
  return sign_of(det);
}

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double bx = b.x() - a.x(), by = b.y() - a.y(), bz = b.z() - a.z();
  const double cx = c.x() - a.x(), cy = c.y() - a.y(), cz = c.z() - a.z();
  const double dx = d.x() - a.x(), dy = d.y() - a.y(), dz = d.z() - a.z();
  const double bycz = by * cz, bzcy = bz * cy;
  const double bzcx = bz * cx, bxcz = bx * cz;
  const double bxcy = bx * cy, bycx = by * cx;
  const double det = dx * (bycz - bzcy) + dy * (bzcx - bxcz) + dz * (bxcy - bycx);
  const double permanent = (std::abs(bycz) + std::abs(bzcy)) * std::abs(dx) +
                           (std::abs(bzcx) + std::abs(bxcz)) * std::abs(dy) +
                           (std::abs(bxcy) + std::abs(bycx)) * std::abs(dz);
  const double bound = kO3dErrBoundA * permanent;
  if (det > bound || -det > bound) return sign_of(det);
  g_exact_fallbacks.fetch_add(1, std::memory_order_relaxed);
  return orient3d_exact(a, b, c, d);
}

int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  const double left = (bx - ax) * (cy - ay);
  const double right = (by - ay) * (cx - ax);
  const double det = left - right;
  double sum;
  if (left > 0.0) {
    if (right <= 0.0) return sign_of(det);
    sum = left + right;
  } else if (left < 0.0) {
    if (right >= 0.0) return sign_of(det);
    sum = -left - right;
  } else {
    return sign_of(det);  // left == 0: det = -right is exact
  }
  const double bound = kCcwErrBoundA * sum;
  if (det >= bound || -det >= bound) return sign_of(det);
  g_exact_fallbacks.fetch_add(1, std::memory_order_relaxed);
  return orient2d_exact(ax, ay, bx, by, cx, cy);
}

int orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  return orient2d(a[i], a[j], b[i], b[j], c[i], c[j]);
}

std::uint64_t predicate_exact_fallbacks() {
  return g_exact_fallbacks.load(std::memory_order_relaxed);
}

}  // namespace whet
