#pragma once
// A small deterministic software rasteriser: a linear-light colour buffer with a depth
// buffer, z-buffered triangles with interpolated colours, anti-aliased (coverage-based)
// lines drawn with a depth test, Lambert shading with a key and a fill light, and the
// box-filter resolve to an 8-bit sRGB image. Pure math, no file I/O (docs/render.md).
//
// Conventions: pixel (x, y) covers [x, x+1) x [y, y+1) of screen space, row 0 at the top;
// a pixel is sampled at its centre (x + 0.5, y + 0.5). Depth is a signed distance along
// the viewing direction in model units: smaller is nearer.
//
// Every function processes its primitives in the order given and each pixel is touched
// by one thread only, so the result never depends on the number of threads.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace whet {

/// A colour in linear light, components in [0, 1] (more is clamped at resolve time).
using Color = Eigen::Vector3f;

/// sRGB transfer function (IEC 61966-2-1) and its inverse, on [0, 1].
float srgb_to_linear(float srgb);
float linear_to_srgb(float linear);
/// Converts an sRGB triple (e.g. a palette entry) to linear light.
Color srgb_to_linear(const Color& srgb);

/// An 8-bit sRGB image, rows top to bottom, 3 bytes (R, G, B) per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< size 3 * width * height

  RgbImage() = default;
  /// A width x height image filled with `fill`. Throws InvalidInput for a size < 1.
  RgbImage(int width, int height, std::array<std::uint8_t, 3> fill = {255, 255, 255});
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                               static_cast<std::size_t>(x));
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
  void set(int x, int y, std::array<std::uint8_t, 3> rgb) {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                               static_cast<std::size_t>(x));
    pixels[i] = rgb[0];
    pixels[i + 1] = rgb[1];
    pixels[i + 2] = rgb[2];
  }
  /// Alpha-blends an sRGB colour (components in [0, 1]) over pixel (x, y) with opacity a
  /// in [0, 1]; pixels outside the image are ignored.
  void blend(int x, int y, const Color& srgb, float a);
};

/// The largest framebuffer side (samples) accepted by FrameBuffer.
inline constexpr int kMaxFrameSide = 32768;

/// A half-open range of rows [begin, end) of a framebuffer: the part one worker owns.
struct RowRange {
  int begin = 0;
  int end = std::numeric_limits<int>::max();
};

/// Colour and depth samples, row-major, row 0 at the top.
class FrameBuffer {
 public:
  /// Throws InvalidInput unless 1 <= width, height <= kMaxFrameSide. Colours start black,
  /// depths at +infinity (nothing drawn).
  FrameBuffer(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  Color& color(int x, int y) { return color_[index(x, y)]; }
  const Color& color(int x, int y) const { return color_[index(x, y)]; }
  float depth(int x, int y) const { return depth_[index(x, y)]; }
  float& depth(int x, int y) { return depth_[index(x, y)]; }
  /// True when some triangle covered the sample.
  bool covered(int x, int y) const { return depth(x, y) < std::numeric_limits<float>::infinity(); }
  /// Sets every colour of row y to `c` (used for backgrounds).
  void fill_row(int y, const Color& c);

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  int width_;
  int height_;
  std::vector<Color> color_;
  std::vector<float> depth_;
};

/// A vertex in screen space: x, y in samples (framebuffer pixels), z = depth.
struct ScreenVertex {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// Draws a triangle with a depth test: a sample takes the triangle's colour when its
/// centre lies inside the closed triangle (either orientation: both sides are drawn)
/// and the interpolated depth is strictly nearer than the stored one; colours and depth
/// are interpolated linearly in screen space (exact for an orthographic camera). Only
/// rows in `rows` are touched. Degenerate (zero screen area) triangles draw nothing.
void draw_triangle(FrameBuffer& fb, const std::array<ScreenVertex, 3>& v,
                   const std::array<Color, 3>& colors, RowRange rows = {});

/// How draw_line() draws a segment.
struct LineStyle {
  Color color = Color(0.05f, 0.05f, 0.06f);  ///< linear light
  float width_samples = 3.0f;   ///< full width in samples (framebuffer pixels)
  float opacity = 1.0f;         ///< in [0, 1]
  /// A point of the line is visible when its depth minus this bias (model units) is not
  /// farther than the surface stored at the line's centre: keeps an edge visible on its
  /// own faces and hides edges behind other surfaces.
  float depth_bias = 0.0f;
};

/// For each sample, the largest depth stored in the 3 x 3 samples around it (+infinity
/// where any of them is uncovered): the surface that draw_line() tests lines against,
/// computed once after all triangles are drawn. Size width * height, row-major.
std::vector<float> line_reference_depth(const FrameBuffer& fb);

/// Draws an anti-aliased segment by coverage: a sample at distance d from the segment
/// (screen space, round caps) gets coverage clamp(width/2 + 0.5 - d, 0, 1) and is blended
/// with the line colour by coverage x opacity, when the segment is visible there: the
/// segment point nearest to the sample is visible when its depth minus the bias is not
/// behind `reference_depth` (line_reference_depth(fb)) at the sample holding that point,
/// so an edge of the surface is not hidden by its own faces while edges behind other
/// surfaces are. Does not write depth. Only rows in `rows` are written.
/// Pre-condition: reference_depth.size() == width * height (throws InvalidInput).
void draw_line(FrameBuffer& fb, const std::vector<float>& reference_depth, const ScreenVertex& a,
               const ScreenVertex& b, const LineStyle& style, RowRange rows = {});

/// A directional light; `direction` points from the surface towards the light, in view
/// space (x right, y up, z towards the viewer), unit length.
struct DirectionalLight {
  Eigen::Vector3f direction = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
  float intensity = 1.0f;
};

/// Lambert lighting with an ambient term, a key light and a fill light (docs/render.md).
struct Lighting {
  float ambient = 0.25f;
  /// Key light from the upper left, in front of the model.
  DirectionalLight key{Eigen::Vector3f(-0.50f, 0.55f, 0.67f).normalized(), 0.70f};
  /// Fill light from the right, slightly below.
  DirectionalLight fill{Eigen::Vector3f(0.80f, -0.10f, 0.60f).normalized(), 0.20f};
};

/// The Lambert factor ambient + sum_l intensity_l * max(0, n . l_l) for a unit view-space
/// normal n; two-sided: n is first turned towards the viewer (n.z >= 0).
float lambert_factor(const Eigen::Vector3f& normal_view, const Lighting& lighting);
/// base * lambert_factor(n): the colour of a surface of linear colour `base`.
Color shade_lambert(const Color& base, const Eigen::Vector3f& normal_view, const Lighting& lighting);

/// Averages factor x factor blocks of samples (box filter, in linear light), converts to
/// 8-bit sRGB (rounded, clamped). Pre-condition: the framebuffer sides are multiples of
/// factor (throws InvalidInput otherwise or for factor < 1).
RgbImage resolve(const FrameBuffer& fb, int factor);

}  // namespace whet
