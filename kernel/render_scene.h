#pragma once
// Rendering whole models: views and the orthographic camera fitted to the models,
// colour schemes (material palette, patches, sharp edges, error maps through a
// viridis-like colour map), edge overlays, the colour bar with its bitmap-font labels,
// and side-by-side panels sharing one camera. Built on kernel/rasterizer.h; no file I/O.
// docs/render.md describes the pictures this produces.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kernel/mesh_soup.h"
#include "kernel/rasterizer.h"
#include "kernel/types.h"

namespace whet {

/// A viewing direction: the eye sits at azimuth `azimuth_deg` around +z, measured from
/// -y towards +x, and `elevation_deg` above the xy plane (z is up). front = (0, 0) looks
/// along +y, side = (90, 0) looks along -x, top = (0, 90) looks down -z, iso = (45,
/// 35.264) sees the +x, -y and +z faces of a box.
struct ViewAngles {
  double azimuth_deg = 45.0;
  double elevation_deg = 35.26438968275465;  ///< atan(1 / sqrt(2))
  friend bool operator==(const ViewAngles&, const ViewAngles&) = default;
};

/// Parses "iso", "front", "top", "side" or "AZ,EL" (degrees, EL in [-90, 90], both
/// finite). Throws InvalidInput naming the text otherwise.
ViewAngles parse_view(const std::string& text);

/// An orthographic camera: unit vectors `right`, `up` (screen axes) and `toward_eye`
/// (right x up), `pixels_per_unit` of the final image, and the model point `center` that
/// maps to the panel centre.
struct OrthoCamera {
  Vec3 right = Vec3::UnitX();
  Vec3 up = Vec3::UnitZ();
  Vec3 toward_eye = -Vec3::UnitY();
  Vec3 center = Vec3::Zero();  ///< model point at the panel centre (its depth is 0)
  double pixels_per_unit = 1.0;
  double panel_width_px = 1.0;   ///< panel size in final pixels
  double panel_height_px = 1.0;

  /// Screen position of p in final pixels of a panel whose left edge is at x = 0:
  /// x = W/2 + ((p - c) . right) s, y = H/2 - ((p - c) . up) s, z = -(p - c) . toward_eye
  /// (model units, smaller is nearer).
  Vec3 project(const Vec3& p) const;
};

/// The screen axes of a view: right = (cos az, sin az, 0), toward_eye = (sin az cos el,
/// -cos az cos el, sin el), up = toward_eye x right.
OrthoCamera view_axes(const ViewAngles& view);

/// Fits the camera of `view` to the points used by the triangles of all `models`: their
/// projected extent (ex, ey) along right/up is centred and scaled by
/// s = min(W (1 - 2 margin) / ex, H (1 - 2 margin) / ey) for a panel of W x H pixels (a
/// zero extent is ignored; s = 1 when both are zero or there are no points).
OrthoCamera fit_camera(const ViewAngles& view, const std::vector<const MeshSoup*>& models,
                       double panel_width_px, double panel_height_px, double margin_frac = 0.06);

// ---- colours (sRGB triples in [0, 1]) ----

/// The fixed material/patch palette: 12 soft, distinguishable colours, cycled.
Color palette_color(int index);
/// A viridis-like perceptual colour map (dark purple -> blue -> green -> yellow),
/// t clamped to [0, 1]; piecewise linear through 9 samples of matplotlib's viridis.
Color viridis(double t);
/// Background of final-image row y of `height` rows: a soft vertical gradient from
/// near white at the top to light grey at the bottom.
Color background_srgb(double y_frac);

/// A material name with an optional colour given by the scene (sRGB in [0, 1]).
struct MaterialColor {
  std::string name;
  std::optional<Color> srgb;
};

/// The base colour (sRGB) of every triangle by material: a patch takes the colour of its
/// material that is not "outside"; an interface between two solids takes the 50/50 blend
/// of both (in linear light); a patch with "outside" on both sides is neutral grey.
/// Material k of `materials` (counting only names other than "outside") takes its own
/// colour, or palette_color(k); names not in the list follow it in order of appearance.
std::vector<Color> material_face_colors(const MeshSoup& soup, const std::vector<MaterialColor>& materials);

/// Regions: faces by RenderModel::face_flag: 0 neutral grey, 1 light orange, 2 or more
/// orange (e.g. pseudo-sharp and sharp-region faces of `whet detect`).
enum class ColorMode { Material, Sharp, Patch, Error, Regions };
enum class EdgeMode { Sharp, All, None };
enum class ShadingMode { Flat, Smooth };

/// Parsers for the CLI words (material|sharp|patch|error|regions, sharp|all|none, flat|smooth);
/// throw InvalidInput for anything else.
ColorMode parse_color_mode(const std::string& text);
EdgeMode parse_edge_mode(const std::string& text);
ShadingMode parse_shading_mode(const std::string& text);

struct RenderOptions {
  int width_px = 1600;   ///< whole image, all panels and the colour bar
  int height_px = 1200;
  ViewAngles view;
  ColorMode color = ColorMode::Material;
  EdgeMode edges = EdgeMode::Sharp;
  ShadingMode shading = ShadingMode::Flat;
  int supersample = 2;   ///< samples per pixel along each axis, 1..4
  /// An edge is sharp when the angle between the normals of its two faces exceeds
  /// acos(sharp_cos) (0.75: 41.4 degrees, the paper's cos theta), or it has 3+ faces.
  double sharp_cos = 0.75;
  double sharp_edge_width_px = 1.6;  ///< final pixels
  double edge_width_px = 0.8;        ///< for EdgeMode::All
  double margin_frac = 0.06;         ///< free border around the fitted models
  /// Error colour map range (model units); nullopt: [min, max] over all panels.
  std::optional<std::pair<double, double>> error_range;
  unsigned threads = 0;  ///< 0 = hardware concurrency (at most 8); output never depends on it
};

/// One panel of the picture.
struct RenderModel {
  const MeshSoup* mesh = nullptr;  ///< welded triangles (e.g. PatchComplex::to_soup())
  std::vector<MaterialColor> materials;  ///< palette order for ColorMode::Material
  /// ColorMode::Error: a value (distance, model units) per position of `mesh`.
  std::vector<double> vertex_error;
  /// ColorMode::Regions: a flag per triangle of `mesh` (0 plain, 1 light tint, 2+ tint).
  std::vector<int> face_flag;
};

struct RenderReport {
  std::size_t triangles = 0;     ///< drawn, over all panels
  std::size_t sharp_edges = 0;   ///< over all panels
  std::size_t edges_drawn = 0;
  double error_min = 0.0, error_max = 0.0;  ///< range of the colour map (Error mode)
  double pixels_per_unit = 0.0;
  OrthoCamera camera;            ///< the shared camera (panel 0 coordinates)
  int panel_width_px = 0;
};

/// Renders the panels side by side (left to right) with one camera fitted to all of
/// them; with ColorMode::Error a colour bar with min/max labels is drawn at the right.
/// Deterministic: the same inputs give the same pixels for any thread count.
/// Throws InvalidInput for no panels, a null mesh, bad options (size < 1 or too large,
/// supersample outside 1..4, sharp_cos outside [-1, 1], empty or inverted error range)
/// a missing/mis-sized vertex_error in Error mode, or a mis-sized face_flag in Regions mode.
RgbImage render(const std::vector<RenderModel>& panels, const RenderOptions& options,
                RenderReport* report = nullptr);

/// The background alone, exactly as render() leaves pixels that nothing covers.
RgbImage render_background(const RenderOptions& options);

/// Distance (model units) from every position of `from` used by a triangle to the
/// triangles of `to` (kernel/bvh.h TriangleBvh); unused positions get 0. Parallel over
/// vertices, deterministic. Throws InvalidInput when `to` has no triangles.
std::vector<double> distances_to_mesh(const MeshSoup& from, const MeshSoup& to, unsigned threads = 0);

/// Draws `text` with the built-in 5 x 7 bitmap font (digits, '.', '-', '+', 'e', 'E',
/// space; other characters are drawn as blanks) at integer `scale`, top-left corner at
/// (x, y), colour sRGB. Returns the width drawn in pixels (6 * scale per character).
int draw_text(RgbImage& image, int x, int y, const std::string& text, int scale, const Color& srgb);
/// Width in pixels draw_text() would use.
int text_width(const std::string& text, int scale);

/// A vertical colour bar of the viridis map (max at the top) in the box (x, y, w, h),
/// with a dark frame and the labels format_number(min) at the bottom and
/// format_number(max) at the top, right-aligned against x - gap.
void draw_color_bar(RgbImage& image, int x, int y, int w, int h, double min_value, double max_value,
                    int font_scale);
/// "%.3g" formatting (e.g. "0.0123", "1.5e-05").
std::string format_number(double value);

}  // namespace whet
