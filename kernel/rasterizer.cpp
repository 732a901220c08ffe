#include "kernel/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/errors.h"

namespace whet {

float srgb_to_linear(float s) {
  s = std::clamp(s, 0.0f, 1.0f);
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float l) {
  l = std::clamp(l, 0.0f, 1.0f);
  return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

Color srgb_to_linear(const Color& srgb) {
  return {srgb_to_linear(srgb.x()), srgb_to_linear(srgb.y()), srgb_to_linear(srgb.z())};
}

RgbImage::RgbImage(int w, int h, std::array<std::uint8_t, 3> fill) : width(w), height(h) {
  if (w < 1 || h < 1 || w > kMaxFrameSide || h > kMaxFrameSide)
    throw InvalidInput("image size " + std::to_string(w) + "x" + std::to_string(h) +
                       ": each side must be between 1 and " + std::to_string(kMaxFrameSide));
  pixels.resize(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (std::size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill[0];
    pixels[i + 1] = fill[1];
    pixels[i + 2] = fill[2];
  }
}

void RgbImage::blend(int x, int y, const Color& srgb, float a) {
  if (x < 0 || y < 0 || x >= width || y >= height || !(a > 0.0f)) return;
  a = std::min(a, 1.0f);
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x));
  for (int c = 0; c < 3; ++c) {
    const float old = static_cast<float>(pixels[i + static_cast<std::size_t>(c)]);
    const float target = 255.0f * std::clamp(srgb[c], 0.0f, 1.0f);
    const float v = old + a * (target - old);
    pixels[i + static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 255.0f)));
  }
}

FrameBuffer::FrameBuffer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxFrameSide || height > kMaxFrameSide)
    throw InvalidInput("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                       ": each side must be between 1 and " + std::to_string(kMaxFrameSide));
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  color_.assign(n, Color::Zero());
  depth_.assign(n, std::numeric_limits<float>::infinity());
}

void FrameBuffer::fill_row(int y, const Color& c) {
  std::fill_n(color_.begin() + static_cast<std::ptrdiff_t>(index(0, y)), width_, c);
}

void draw_triangle(FrameBuffer& fb, const std::array<ScreenVertex, 3>& v,
                   const std::array<Color, 3>& colors, RowRange rows) {
  const ScreenVertex& a = v[0];
  const ScreenVertex& b = v[1];
  const ScreenVertex& c = v[2];
  const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (!(std::abs(area) > 0.0) || !std::isfinite(area)) return;
  const double lo_x = std::min({a.x, b.x, c.x}), hi_x = std::max({a.x, b.x, c.x});
  const double lo_y = std::min({a.y, b.y, c.y}), hi_y = std::max({a.y, b.y, c.y});
  // Samples whose centre (i + 0.5) lies in [lo, hi].
  const int x0 = std::max(0, static_cast<int>(std::ceil(lo_x - 0.5)));
  const int x1 = std::min(fb.width() - 1, static_cast<int>(std::floor(hi_x - 0.5)));
  const int y0 = std::max({0, rows.begin, static_cast<int>(std::ceil(lo_y - 0.5))});
  const int y1 = std::min({fb.height() - 1, rows.end - 1, static_cast<int>(std::floor(hi_y - 0.5))});
  if (x0 > x1 || y0 > y1) return;
  // Edge functions w_i(p) = signed area opposite vertex i; positive inside after the
  // orientation sign s is applied.
  const double s = area > 0.0 ? 1.0 : -1.0;
  const double inv_area = 1.0 / std::abs(area);
  struct Edge {
    double dx, dy, c;  // w(p) = dx * p.x + dy * p.y + c
  };
  auto make_edge = [s](const ScreenVertex& p, const ScreenVertex& q) {
    // w(r) = (q - p) x (r - p) = (q.x - p.x)(r.y - p.y) - (q.y - p.y)(r.x - p.x)
    Edge e;
    e.dx = -s * (q.y - p.y);
    e.dy = s * (q.x - p.x);
    e.c = -(e.dx * p.x + e.dy * p.y);
    return e;
  };
  const Edge e0 = make_edge(b, c);  // weight of a
  const Edge e1 = make_edge(c, a);  // weight of b
  const Edge e2 = make_edge(a, b);  // weight of c
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    const double px0 = x0 + 0.5;
    double w0 = e0.dx * px0 + e0.dy * py + e0.c;
    double w1 = e1.dx * px0 + e1.dy * py + e1.c;
    double w2 = e2.dx * px0 + e2.dy * py + e2.c;
    for (int x = x0; x <= x1; ++x, w0 += e0.dx, w1 += e1.dx, w2 += e2.dx) {
      if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
      const double l0 = w0 * inv_area, l1 = w1 * inv_area, l2 = w2 * inv_area;
      const float z = static_cast<float>(l0 * a.z + l1 * b.z + l2 * c.z);
      float& stored = fb.depth(x, y);
      if (!(z < stored)) continue;
      stored = z;
      fb.color(x, y) = static_cast<float>(l0) * colors[0] + static_cast<float>(l1) * colors[1] +
                       static_cast<float>(l2) * colors[2];
    }
  }
}

std::vector<float> line_reference_depth(const FrameBuffer& fb) {
  const int w = fb.width(), h = fb.height();
  // Separable 3-tap maximum: rows first, then columns.
  std::vector<float> rowmax(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float m = fb.depth(x, y);
      if (x > 0) m = std::max(m, fb.depth(x - 1, y));
      if (x + 1 < w) m = std::max(m, fb.depth(x + 1, y));
      rowmax[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = m;
    }
  std::vector<float> out(rowmax.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      float m = rowmax[i];
      if (y > 0) m = std::max(m, rowmax[i - static_cast<std::size_t>(w)]);
      if (y + 1 < h) m = std::max(m, rowmax[i + static_cast<std::size_t>(w)]);
      out[i] = m;
    }
  return out;
}

void draw_line(FrameBuffer& fb, const std::vector<float>& reference_depth, const ScreenVertex& a,
               const ScreenVertex& b, const LineStyle& style, RowRange rows) {
  const int w = fb.width(), h = fb.height();
  if (reference_depth.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    throw InvalidInput("draw_line: the reference depth does not match the framebuffer size");
  const double half = 0.5 * static_cast<double>(style.width_samples);
  const double reach = half + 0.5;
  if (!(reach > 0.0) || !(style.opacity > 0.0f)) return;
  if (!std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z)) return;
  const int y0 = std::max({0, rows.begin, static_cast<int>(std::floor(std::min(a.y, b.y) - reach))});
  const int y1 = std::min({h - 1, rows.end - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach))});
  if (y0 > y1) return;
  const double ux = b.x - a.x, uy = b.y - a.y;
  const double len2 = ux * ux + uy * uy;
  const double inv_len2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  const float opacity = std::min(style.opacity, 1.0f);
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    // Samples of this row within `reach` of the segment lie within `reach` in x of the
    // segment's points whose y is within `reach` of the row.
    double lo_x = std::min(a.x, b.x), hi_x = std::max(a.x, b.x);
    if (uy != 0.0) {
      const double t0 = std::clamp((py - reach - a.y) / uy, 0.0, 1.0);
      const double t1 = std::clamp((py + reach - a.y) / uy, 0.0, 1.0);
      lo_x = std::min(a.x + t0 * ux, a.x + t1 * ux);
      hi_x = std::max(a.x + t0 * ux, a.x + t1 * ux);
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(lo_x - reach)));
    const int x1 = std::min(w - 1, static_cast<int>(std::ceil(hi_x + reach)));
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      const double t = std::clamp(((px - a.x) * ux + (py - a.y) * uy) * inv_len2, 0.0, 1.0);
      const double qx = a.x + t * ux, qy = a.y + t * uy;
      const double d = std::hypot(px - qx, py - qy);
      const double coverage = std::min(1.0, reach - d);
      if (!(coverage > 0.0)) continue;
      const int cx = static_cast<int>(std::floor(qx)), cy = static_cast<int>(std::floor(qy));
      if (cx >= 0 && cy >= 0 && cx < w && cy < h) {
        const float surface =
            reference_depth[static_cast<std::size_t>(cy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(cx)];
        const float z = static_cast<float>(a.z + t * (b.z - a.z));
        if (z - style.depth_bias > surface) continue;
      }
      const float alpha = static_cast<float>(coverage) * opacity;
      Color& dst = fb.color(x, y);
      dst += alpha * (style.color - dst);
    }
  }
}

float lambert_factor(const Eigen::Vector3f& normal_view, const Lighting& lighting) {
  Eigen::Vector3f n = normal_view;
  if (n.z() < 0.0f) n = -n;
  return lighting.ambient + lighting.key.intensity * std::max(0.0f, n.dot(lighting.key.direction)) +
         lighting.fill.intensity * std::max(0.0f, n.dot(lighting.fill.direction));
}

Color shade_lambert(const Color& base, const Eigen::Vector3f& normal_view, const Lighting& lighting) {
  return base * lambert_factor(normal_view, lighting);
}

namespace {
/// linear -> 8-bit sRGB through a table of 2^16 + 1 entries (indexing by rounding).
const std::vector<std::uint8_t>& srgb_table() {
  static const std::vector<std::uint8_t> table = [] {
    constexpr int n = 1 << 16;
    std::vector<std::uint8_t> t(n + 1);
    for (int i = 0; i <= n; ++i) {
      const double l = static_cast<double>(i) / n;
      const double s = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
      t[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
    }
    return t;
  }();
  return table;
}
}  // namespace

RgbImage resolve(const FrameBuffer& fb, int factor) {
  if (factor < 1 || fb.width() % factor != 0 || fb.height() % factor != 0)
    throw InvalidInput("resolve: supersampling factor " + std::to_string(factor) +
                       " does not divide the framebuffer size");
  const int w = fb.width() / factor, h = fb.height() / factor;
  RgbImage img(w, h);
  const auto& table = srgb_table();
  const float inv = 1.0f / static_cast<float>(factor * factor);
  constexpr float scale = static_cast<float>(1 << 16);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Color sum = Color::Zero();
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) sum += fb.color(x * factor + i, y * factor + j);
      sum *= inv;
      std::array<std::uint8_t, 3> px{};
      for (int c = 0; c < 3; ++c) {
        const float l = std::clamp(sum[c], 0.0f, 1.0f);
        px[static_cast<std::size_t>(c)] = table[static_cast<std::size_t>(std::lround(l * scale))];
      }
      img.set(x, y, px);
    }
  }
  return img;
}

}  // namespace whet
