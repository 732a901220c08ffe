// Tests of kernel/rasterizer.h: coverage, depth test, lines, shading, resolve.
#include <doctest/doctest.h>

#include <cmath>

#include "kernel/errors.h"
#include "kernel/rasterizer.h"

using namespace whet;

namespace {
int count_covered(const FrameBuffer& fb) {
  int n = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) n += fb.covered(x, y) ? 1 : 0;
  return n;
}
const std::array<Color, 3> kRed{Color(1, 0, 0), Color(1, 0, 0), Color(1, 0, 0)};
const std::array<Color, 3> kBlue{Color(0, 0, 1), Color(0, 0, 1), Color(0, 0, 1)};
}  // namespace

TEST_CASE("render: framebuffer and image sizes are checked") {
  CHECK_THROWS_AS(FrameBuffer(0, 10), InvalidInput);
  CHECK_THROWS_AS(FrameBuffer(10, -1), InvalidInput);
  CHECK_THROWS_AS(FrameBuffer(kMaxFrameSide + 1, 1), InvalidInput);
  CHECK_THROWS_AS(RgbImage(0, 3), InvalidInput);
  FrameBuffer fb(3, 2);
  CHECK(count_covered(fb) == 0);
  CHECK(fb.color(2, 1) == Color::Zero());
  CHECK_THROWS_AS(resolve(fb, 2), InvalidInput);  // 3 is not a multiple of 2
}

TEST_CASE("render: a triangle covers the samples whose centres lie inside it") {
  FrameBuffer fb(64, 48);
  // Right triangle with legs 40 along x and 30 along y: area 600 samples.
  draw_triangle(fb, {ScreenVertex{4, 6, 1}, ScreenVertex{44, 6, 1}, ScreenVertex{4, 36, 1}}, kRed);
  int inside = 0, mismatches = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const bool in = px >= 4 && py >= 6 && (px - 4) / 40.0 + (py - 6) / 30.0 <= 1.0;
      inside += in;
      mismatches += in != fb.covered(x, y);
    }
  CHECK(mismatches == 0);
  CHECK(std::abs(inside - 600) < 40);  // area up to perimeter effects
  // Both orientations draw the same samples.
  FrameBuffer fb2(64, 48);
  draw_triangle(fb2, {ScreenVertex{4, 6, 1}, ScreenVertex{4, 36, 1}, ScreenVertex{44, 6, 1}}, kRed);
  CHECK(count_covered(fb2) == count_covered(fb));
  // A degenerate triangle draws nothing.
  FrameBuffer fb3(8, 8);
  draw_triangle(fb3, {ScreenVertex{1, 1, 0}, ScreenVertex{5, 5, 0}, ScreenVertex{3, 3, 0}}, kRed);
  CHECK(count_covered(fb3) == 0);
}

TEST_CASE("render: two triangles sharing an edge leave no gap") {
  FrameBuffer fb(50, 50);
  const ScreenVertex a{3.3, 2.7, 0}, b{47.1, 5.2, 0}, c{44.9, 46.8, 0}, d{1.2, 44.4, 0};
  draw_triangle(fb, {a, b, c}, kRed);
  draw_triangle(fb, {a, c, d}, kBlue);
  // Every sample strictly inside the quad (convex) is covered.
  auto side = [](const ScreenVertex& p, const ScreenVertex& q, double x, double y) {
    return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
  };
  int holes = 0;
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 50; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const bool in = side(a, b, px, py) > 0 && side(b, c, px, py) > 0 && side(c, d, px, py) > 0 &&
                      side(d, a, px, py) > 0;
      if (in && !fb.covered(x, y)) ++holes;
    }
  CHECK(holes == 0);
}

TEST_CASE("render: the depth test keeps the nearer triangle in either order") {
  const std::array<ScreenVertex, 3> near_tri{ScreenVertex{0, 0, 1.0}, ScreenVertex{20, 0, 1.0}, ScreenVertex{0, 20, 1.0}};
  const std::array<ScreenVertex, 3> far_tri{ScreenVertex{0, 0, 2.0}, ScreenVertex{20, 0, 2.0}, ScreenVertex{0, 20, 2.0}};
  for (int order = 0; order < 2; ++order) {
    FrameBuffer fb(20, 20);
    if (order == 0) {
      draw_triangle(fb, near_tri, kRed);
      draw_triangle(fb, far_tri, kBlue);
    } else {
      draw_triangle(fb, far_tri, kBlue);
      draw_triangle(fb, near_tri, kRed);
    }
    CHECK(fb.color(3, 3) == Color(1, 0, 0));
    CHECK(fb.depth(3, 3) == doctest::Approx(1.0));
  }
  // Depth is interpolated linearly.
  FrameBuffer fb(40, 4);
  draw_triangle(fb, {ScreenVertex{0, 0, 0.0}, ScreenVertex{40, 0, 4.0}, ScreenVertex{0, 40, 0.0}}, kRed);
  CHECK(fb.depth(9, 0) == doctest::Approx(0.95).epsilon(1e-5));  // x = 9.5
}

TEST_CASE("render: rows outside the given range are not touched") {
  FrameBuffer fb(16, 16);
  draw_triangle(fb, {ScreenVertex{0, 0, 0}, ScreenVertex{16, 0, 0}, ScreenVertex{0, 16, 0}}, kRed, RowRange{4, 8});
  for (int y = 0; y < 16; ++y) {
    const bool any = fb.covered(0, y);
    CHECK(any == (y >= 4 && y < 8));
  }
}

TEST_CASE("render: lines are anti-aliased and hidden behind nearer surfaces") {
  FrameBuffer fb(40, 20);
  LineStyle style;
  style.color = Color(1, 1, 1);
  style.width_samples = 3.0f;  // half width 1.5: coverage = 2 - distance
  draw_line(fb, line_reference_depth(fb), ScreenVertex{5, 10, 0}, ScreenVertex{35, 10, 0}, style);
  CHECK(fb.color(20, 9).x() == doctest::Approx(1.0));   // centre y 9.5: distance 0.5
  CHECK(fb.color(20, 10).x() == doctest::Approx(1.0));
  CHECK(fb.color(20, 11).x() == doctest::Approx(0.5));  // distance 1.5
  CHECK(fb.color(20, 8).x() == doctest::Approx(0.5));   // symmetric
  CHECK(fb.color(20, 12).x() == doctest::Approx(0.0));  // distance 2.5
  CHECK(fb.color(20, 7).x() == doctest::Approx(0.0));
  CHECK(fb.color(40 - 1, 10).x() == doctest::Approx(0.0));  // beyond the round cap
  CHECK(!fb.covered(20, 10));  // lines do not write depth

  FrameBuffer hidden(40, 20);
  draw_triangle(hidden, {ScreenVertex{0, 0, 1.0}, ScreenVertex{80, 0, 1.0}, ScreenVertex{0, 40, 1.0}}, kBlue);
  LineStyle behind = style;
  behind.depth_bias = 0.1f;
  draw_line(hidden, line_reference_depth(hidden), ScreenVertex{5, 10, 2.0}, ScreenVertex{35, 10, 2.0}, behind);  // behind the surface
  CHECK((hidden.color(20, 10) - Color(0, 0, 1)).norm() < 1e-5f);  // untouched
  draw_line(hidden, line_reference_depth(hidden), ScreenVertex{5, 10, 1.05}, ScreenVertex{35, 10, 1.05}, behind);  // on it, within the bias
  CHECK(hidden.color(20, 10).x() == doctest::Approx(1.0));
}

TEST_CASE("render: Lambert shading is two-sided and brightest towards the key light") {
  const Lighting light;
  const Eigen::Vector3f n(0.3f, 0.4f, 0.866f);
  CHECK(lambert_factor(n.normalized(), light) == doctest::Approx(lambert_factor(-n.normalized(), light)));
  const float towards_key = lambert_factor(light.key.direction, light);
  for (const Eigen::Vector3f& m : {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0),
                                   light.fill.direction, Eigen::Vector3f(-1, 0, 0)})
    CHECK(lambert_factor(m.normalized(), light) < towards_key);
  CHECK(lambert_factor(Eigen::Vector3f(0.f, -1.f, 0.f), light) >= light.ambient);
  const Color c = shade_lambert(Color(0.5f, 0.5f, 0.5f), Eigen::Vector3f(0, 0, 1), light);
  CHECK(c.x() == doctest::Approx(0.5f * lambert_factor(Eigen::Vector3f(0, 0, 1), light)));
}

TEST_CASE("render: resolve averages samples in linear light and encodes sRGB") {
  for (float s : {0.0f, 0.01f, 0.2f, 0.5f, 0.73f, 1.0f})
    CHECK(linear_to_srgb(srgb_to_linear(s)) == doctest::Approx(s).epsilon(1e-5));
  FrameBuffer fb(4, 2);
  for (int y = 0; y < 2; ++y) {
    fb.color(0, y) = Color(1, 1, 1);
    fb.color(1, y) = Color(0, 0, 0);
    fb.color(2, y) = Color(0.2f, 0.2f, 0.2f);
    fb.color(3, y) = Color(0.2f, 0.2f, 0.2f);
  }
  const RgbImage img = resolve(fb, 2);
  REQUIRE(img.width == 2);
  REQUIRE(img.height == 1);
  const auto half = static_cast<int>(std::lround(255.0 * linear_to_srgb(0.5f)));  // 188
  CHECK(std::abs(img.at(0, 0)[0] - half) <= 1);
  CHECK(std::abs(img.at(1, 0)[1] - static_cast<int>(std::lround(255.0 * linear_to_srgb(0.2f)))) <= 1);
}

TEST_CASE("render: RgbImage blending clips and mixes") {
  RgbImage img(2, 2, {0, 0, 0});
  img.blend(5, 5, Color(1, 1, 1), 1.0f);  // outside: ignored
  img.blend(1, 1, Color(1, 1, 1), 0.5f);
  CHECK(img.at(1, 1)[0] == 128);
  CHECK(img.at(0, 0)[0] == 0);
  img.blend(0, 0, Color(1, 0, 0), 1.0f);
  CHECK(img.at(0, 0) == std::array<std::uint8_t, 3>{255, 0, 0});
}
