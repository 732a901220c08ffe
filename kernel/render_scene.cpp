#include "kernel/render_scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <thread>

#include "kernel/bvh.h"
#include "kernel/errors.h"

namespace whet {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

unsigned worker_count(unsigned requested) {
  unsigned n = requested != 0 ? requested : std::thread::hardware_concurrency();
  return std::clamp(n, 1u, 8u);
}

/// Runs job(i) for i in [0, count) on `threads` workers (dynamic assignment: each job
/// writes only its own data, so the result does not depend on the schedule).
template <class Job>
void parallel_for(std::size_t count, unsigned threads, Job&& job) {
  const unsigned n = static_cast<unsigned>(std::min<std::size_t>(threads, count));
  if (n <= 1) {
    for (std::size_t i = 0; i < count; ++i) job(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) job(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(n - 1);
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

std::vector<char> used_points(const MeshSoup& soup) {
  std::vector<char> used(soup.positions.size(), 0);
  const auto n = static_cast<std::int64_t>(soup.positions.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f)
    for (const std::int32_t p : soup.triangles[f]) {
      if (p < 0 || p >= n)
        throw InvalidInput("render: triangle " + std::to_string(f) + " has vertex index " +
                           std::to_string(p) + " out of range (" + std::to_string(n) + " points)");
      used[static_cast<std::size_t>(p)] = 1;
    }
  return used;
}

Color mix(const Color& a, const Color& b, float t) { return a + t * (b - a); }

// ---- the 5 x 7 bitmap font: 7 rows of 5 bits, most significant bit on the left ----
struct Glyph {
  char c;
  std::array<std::uint8_t, 7> rows;
};
constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
};

const Glyph* find_glyph(char c) {
  for (const Glyph& g : kFont)
    if (g.c == c) return &g;
  return nullptr;
}

/// The undirected edges of the soup (non-degenerate faces only) with their sharpness,
/// by the rule of ../shared/metrics.md (kernel/feature_edges.h): 3+ faces, or two faces
/// whose unit normals have a dot product below sharp_cos.
struct EdgeList {
  std::vector<std::pair<PointId, PointId>> all;
  std::vector<std::pair<PointId, PointId>> sharp;
  std::vector<char> face_on_sharp;  ///< per triangle
};

EdgeList classify_edges(const MeshSoup& soup, const std::vector<Vec3>& unit_normals, double sharp_cos,
                        bool want_all) {
  struct Half {
    std::uint64_t key;
    FaceId f;
  };
  std::vector<Half> halves;
  halves.reserve(3 * soup.triangles.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    if (unit_normals[f] == Vec3::Zero()) continue;
    const Tri& t = soup.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint32_t>(std::min(t[k], t[(k + 1) % 3]));
      const auto b = static_cast<std::uint32_t>(std::max(t[k], t[(k + 1) % 3]));
      halves.push_back({(static_cast<std::uint64_t>(a) << 32) | b, static_cast<FaceId>(f)});
    }
  }
  std::sort(halves.begin(), halves.end(),
            [](const Half& x, const Half& y) { return x.key != y.key ? x.key < y.key : x.f < y.f; });
  EdgeList out;
  out.face_on_sharp.assign(soup.triangles.size(), 0);
  for (std::size_t i = 0; i < halves.size();) {
    std::size_t j = i;
    int faces = 0;
    for (; j < halves.size() && halves[j].key == halves[i].key; ++j)
      if (j == i || halves[j].f != halves[j - 1].f) ++faces;
    const PointId a = static_cast<PointId>(halves[i].key >> 32);
    const PointId b = static_cast<PointId>(halves[i].key & 0xffffffffu);
    bool sharp = faces >= 3;
    if (faces == 2) {
      const FaceId f0 = halves[i].f, f1 = halves[j - 1].f;
      sharp = unit_normals[static_cast<std::size_t>(f0)].dot(unit_normals[static_cast<std::size_t>(f1)]) < sharp_cos;
    }
    if (want_all) out.all.emplace_back(a, b);
    if (sharp) {
      out.sharp.emplace_back(a, b);
      for (std::size_t k = i; k < j; ++k) out.face_on_sharp[static_cast<std::size_t>(halves[k].f)] = 1;
    }
    i = j;
  }
  return out;
}

/// Per-corner smooth normals: the area-weighted mean of the normals of the faces around
/// the corner's point whose normal is within the crease angle (dot >= crease_cos) of the
/// corner's face.
std::vector<std::array<Vec3, 3>> smooth_corner_normals(const MeshSoup& soup, const std::vector<Vec3>& area_normals,
                                                       const std::vector<Vec3>& unit_normals, double crease_cos) {
  const std::size_t np = soup.positions.size();
  std::vector<std::int32_t> start(np + 1, 0);
  for (const Tri& t : soup.triangles)
    for (const auto p : t) ++start[static_cast<std::size_t>(p) + 1];
  for (std::size_t i = 0; i < np; ++i) start[i + 1] += start[i];
  std::vector<std::int32_t> faces(static_cast<std::size_t>(start[np]));
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f)
    for (const auto p : soup.triangles[f]) faces[static_cast<std::size_t>(fill[static_cast<std::size_t>(p)]++)] = static_cast<std::int32_t>(f);
  std::vector<std::array<Vec3, 3>> out(soup.triangles.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto p = static_cast<std::size_t>(soup.triangles[f][static_cast<std::size_t>(k)]);
      Vec3 sum = Vec3::Zero();
      for (std::int32_t i = start[p]; i < start[p + 1]; ++i) {
        const auto g = static_cast<std::size_t>(faces[static_cast<std::size_t>(i)]);
        if (unit_normals[g].dot(unit_normals[f]) >= crease_cos) sum += area_normals[g];
      }
      const double len = sum.norm();
      out[f][static_cast<std::size_t>(k)] = len > 0.0 ? Vec3(sum / len) : unit_normals[f];
    }
  }
  return out;
}

void check_options(const RenderOptions& o) {
  if (o.width_px < 1 || o.height_px < 1)
    throw InvalidInput("render: image size " + std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
                       ": both sides must be at least 1 pixel");
  if (o.supersample < 1 || o.supersample > 4)
    throw InvalidInput("render: supersample must be 1..4, got " + std::to_string(o.supersample));
  if (static_cast<long long>(o.width_px) * o.supersample > kMaxFrameSide ||
      static_cast<long long>(o.height_px) * o.supersample > kMaxFrameSide)
    throw InvalidInput("render: image size " + std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
                       " x supersample " + std::to_string(o.supersample) + " exceeds " +
                       std::to_string(kMaxFrameSide) + " samples per side");
  if (!(o.sharp_cos >= -1.0 && o.sharp_cos <= 1.0))
    throw InvalidInput("render: sharp_cos must be in [-1, 1]");
  if (!(o.margin_frac >= 0.0 && o.margin_frac < 0.5)) throw InvalidInput("render: margin_frac must be in [0, 0.5)");
  if (!(o.sharp_edge_width_px > 0.0 && o.sharp_edge_width_px <= 50.0) ||
      !(o.edge_width_px > 0.0 && o.edge_width_px <= 50.0))
    throw InvalidInput("render: edge widths must be in (0, 50] pixels");
  if (!std::isfinite(o.view.azimuth_deg) || !(o.view.elevation_deg >= -90.0 && o.view.elevation_deg <= 90.0))
    throw InvalidInput("render: view azimuth must be finite and elevation in [-90, 90] degrees");
  if (o.error_range && !(std::isfinite(o.error_range->first) && std::isfinite(o.error_range->second) &&
                         o.error_range->first < o.error_range->second))
    throw InvalidInput("render: error range must be two finite numbers MIN < MAX");
}

/// Geometry of the colour bar strip at the right of the image.
struct BarLayout {
  int strip = 0, x = 0, y = 0, w = 0, h = 0, font = 1;
};

BarLayout bar_layout(const RenderOptions& o) {
  BarLayout b;
  b.font = std::max(1, o.height_px / 450);
  const int margin = 8 * b.font;
  b.w = std::max(8, std::min(o.width_px / 50, 14 * b.font));
  const int label_w = text_width("-8.88e-88", b.font);
  b.strip = margin + label_w + 4 * b.font + b.w + margin;
  b.x = o.width_px - margin - b.w;
  b.h = std::max(10, static_cast<int>(std::lround(0.6 * o.height_px)));
  b.y = (o.height_px - b.h) / 2;
  return b;
}

void fill_background(FrameBuffer& fb) {
  for (int y = 0; y < fb.height(); ++y)
    fb.fill_row(y, srgb_to_linear(background_srgb((y + 0.5) / fb.height())));
}

}  // namespace

ViewAngles parse_view(const std::string& text) {
  if (text == "iso") return ViewAngles{};
  if (text == "front") return {0.0, 0.0};
  if (text == "side") return {90.0, 0.0};
  if (text == "top") return {0.0, 90.0};
  const auto comma = text.find(',');
  auto bad = [&] {
    return InvalidInput("view '" + text + "': expected iso, front, top, side or AZ,EL in degrees (EL in [-90, 90])");
  };
  if (comma == std::string::npos) throw bad();
  const std::string az_s = text.substr(0, comma), el_s = text.substr(comma + 1);
  auto number = [&](const std::string& s) {
    if (s.empty()) throw bad();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) throw bad();
    return v;
  };
  const ViewAngles v{number(az_s), number(el_s)};
  if (!(v.elevation_deg >= -90.0 && v.elevation_deg <= 90.0)) throw bad();
  return v;
}

Vec3 OrthoCamera::project(const Vec3& p) const {
  const Vec3 d = p - center;
  return {0.5 * panel_width_px + d.dot(right) * pixels_per_unit,
          0.5 * panel_height_px - d.dot(up) * pixels_per_unit, -d.dot(toward_eye)};
}

OrthoCamera view_axes(const ViewAngles& view) {
  const double az = view.azimuth_deg * kDeg, el = view.elevation_deg * kDeg;
  OrthoCamera c;
  c.right = Vec3(std::cos(az), std::sin(az), 0.0);
  c.toward_eye = Vec3(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  c.up = c.toward_eye.cross(c.right).normalized();
  return c;
}

OrthoCamera fit_camera(const ViewAngles& view, const std::vector<const MeshSoup*>& models, double panel_width_px,
                       double panel_height_px, double margin_frac) {
  OrthoCamera cam = view_axes(view);
  cam.panel_width_px = panel_width_px;
  cam.panel_height_px = panel_height_px;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  const Vec3* axes[3] = {&cam.right, &cam.up, &cam.toward_eye};
  for (const MeshSoup* m : models) {
    if (m == nullptr) continue;
    const std::vector<char> used = used_points(*m);
    for (std::size_t i = 0; i < used.size(); ++i) {
      if (!used[i]) continue;
      for (int k = 0; k < 3; ++k) {
        const double v = m->positions[i].dot(*axes[k]);
        lo[k] = std::min(lo[k], v);
        hi[k] = std::max(hi[k], v);
      }
    }
  }
  if (!(lo[0] <= hi[0])) return cam;  // nothing to fit: identity scale at the origin
  const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]), cz = 0.5 * (lo[2] + hi[2]);
  cam.center = cx * cam.right + cy * cam.up + cz * cam.toward_eye;
  const double ex = hi[0] - lo[0], ey = hi[1] - lo[1];
  const double sx = ex > 0.0 ? panel_width_px * (1.0 - 2.0 * margin_frac) / ex : INFINITY;
  const double sy = ey > 0.0 ? panel_height_px * (1.0 - 2.0 * margin_frac) / ey : INFINITY;
  const double s = std::min(sx, sy);
  cam.pixels_per_unit = std::isfinite(s) && s > 0.0 ? s : 1.0;
  return cam;
}

Color palette_color(int index) {
  static const Color kPalette[] = {
      {0.55f, 0.68f, 0.86f}, {0.93f, 0.68f, 0.42f}, {0.58f, 0.79f, 0.60f}, {0.87f, 0.53f, 0.52f},
      {0.71f, 0.63f, 0.86f}, {0.90f, 0.82f, 0.46f}, {0.49f, 0.79f, 0.80f}, {0.87f, 0.63f, 0.77f},
      {0.69f, 0.72f, 0.54f}, {0.66f, 0.66f, 0.70f}, {0.82f, 0.57f, 0.41f}, {0.44f, 0.60f, 0.76f},
  };
  constexpr int n = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
  return kPalette[((index % n) + n) % n];
}

Color viridis(double t) {
  static const Color kSamples[] = {
      {0.267004f, 0.004874f, 0.329415f}, {0.282623f, 0.140926f, 0.457517f}, {0.229739f, 0.322361f, 0.545706f},
      {0.172719f, 0.448791f, 0.557885f}, {0.127568f, 0.566949f, 0.550556f}, {0.157851f, 0.683765f, 0.501686f},
      {0.369214f, 0.788888f, 0.382914f}, {0.678489f, 0.863742f, 0.189503f}, {0.993248f, 0.906157f, 0.143936f},
  };
  if (!(t > 0.0)) return kSamples[0];
  if (t >= 1.0) return kSamples[8];
  const double u = t * 8.0;
  const int i = std::min(7, static_cast<int>(u));
  return mix(kSamples[i], kSamples[i + 1], static_cast<float>(u - i));
}

Color background_srgb(double y_frac) {
  const float t = static_cast<float>(std::clamp(y_frac, 0.0, 1.0));
  return mix(Color(0.985f, 0.985f, 0.99f), Color(0.86f, 0.87f, 0.89f), t);
}

std::vector<Color> material_face_colors(const MeshSoup& soup, const std::vector<MaterialColor>& materials) {
  std::map<std::string, Color> color_of;
  int next = 0;
  auto add = [&](const std::string& name, const std::optional<Color>& srgb) {
    if (name == "outside" || color_of.count(name)) return;
    color_of[name] = srgb ? *srgb : palette_color(next);
    ++next;
  };
  for (const MaterialColor& m : materials) add(m.name, m.srgb);
  std::vector<PatchInfo> patches = soup.patches;
  if (patches.empty()) patches.push_back(PatchInfo{});
  std::vector<Color> patch_color(patches.size());
  const Color neutral(0.75f, 0.75f, 0.76f);
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const PatchInfo& p = patches[i];
    add(p.back_material, std::nullopt);
    add(p.front_material, std::nullopt);
    const bool fo = p.front_material == "outside", bo = p.back_material == "outside";
    if (fo && bo)
      patch_color[i] = neutral;
    else if (fo)
      patch_color[i] = color_of[p.back_material];
    else if (bo)
      patch_color[i] = color_of[p.front_material];
    else {
      const Color a = srgb_to_linear(color_of[p.front_material]), b = srgb_to_linear(color_of[p.back_material]);
      const Color m = 0.5f * (a + b);
      patch_color[i] = {linear_to_srgb(m.x()), linear_to_srgb(m.y()), linear_to_srgb(m.z())};
    }
  }
  std::vector<Color> out(soup.triangles.size(), patch_color[0]);
  if (soup.labelled())
    for (std::size_t f = 0; f < soup.triangles.size() && f < soup.triangle_patch.size(); ++f) {
      const auto label = soup.triangle_patch[f];
      if (label >= 0 && static_cast<std::size_t>(label) < patch_color.size())
        out[f] = patch_color[static_cast<std::size_t>(label)];
    }
  return out;
}

ColorMode parse_color_mode(const std::string& text) {
  if (text == "material") return ColorMode::Material;
  if (text == "sharp") return ColorMode::Sharp;
  if (text == "patch") return ColorMode::Patch;
  if (text == "error") return ColorMode::Error;
  if (text == "regions") return ColorMode::Regions;
  throw InvalidInput("color '" + text + "': expected material, sharp, patch, error or regions");
}

EdgeMode parse_edge_mode(const std::string& text) {
  if (text == "sharp") return EdgeMode::Sharp;
  if (text == "all") return EdgeMode::All;
  if (text == "none") return EdgeMode::None;
  throw InvalidInput("edges '" + text + "': expected sharp, all or none");
}

ShadingMode parse_shading_mode(const std::string& text) {
  if (text == "flat") return ShadingMode::Flat;
  if (text == "smooth") return ShadingMode::Smooth;
  throw InvalidInput("shading '" + text + "': expected flat or smooth");
}

RgbImage render_background(const RenderOptions& options) {
  check_options(options);
  FrameBuffer fb(options.width_px * options.supersample, options.height_px * options.supersample);
  fill_background(fb);
  return resolve(fb, options.supersample);
}

RgbImage render(const std::vector<RenderModel>& panels, const RenderOptions& options, RenderReport* report) {
  check_options(options);
  if (panels.empty()) throw InvalidInput("render: nothing to render (no panels)");
  for (const RenderModel& p : panels)
    if (p.mesh == nullptr) throw InvalidInput("render: a panel has no mesh");
  const bool error_mode = options.color == ColorMode::Error;
  const int ss = options.supersample;
  const unsigned threads = worker_count(options.threads);
  if (options.color == ColorMode::Regions)
    for (std::size_t k = 0; k < panels.size(); ++k)
      if (panels[k].face_flag.size() != panels[k].mesh->triangles.size())
        throw InvalidInput("render: panel " + std::to_string(k) + " needs one region flag per triangle (" +
                           std::to_string(panels[k].mesh->triangles.size()) + "), got " +
                           std::to_string(panels[k].face_flag.size()));

  // Error range over every used vertex of every panel.
  double err_lo = 0.0, err_hi = 0.0;
  if (error_mode) {
    err_lo = INFINITY;
    err_hi = -INFINITY;
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const RenderModel& p = panels[k];
      if (p.vertex_error.size() != p.mesh->positions.size())
        throw InvalidInput("render: panel " + std::to_string(k) + " needs one error value per position (" +
                           std::to_string(p.mesh->positions.size()) + "), got " +
                           std::to_string(p.vertex_error.size()));
      const std::vector<char> used = used_points(*p.mesh);
      for (std::size_t i = 0; i < used.size(); ++i)
        if (used[i]) {
          const double e = p.vertex_error[i];
          if (!std::isfinite(e))
            throw InvalidInput("render: panel " + std::to_string(k) + ": error of vertex " + std::to_string(i) +
                               " is not finite");
          err_lo = std::min(err_lo, e);
          err_hi = std::max(err_hi, e);
        }
    }
    if (!(err_lo <= err_hi)) err_lo = err_hi = 0.0;
    if (options.error_range) std::tie(err_lo, err_hi) = *options.error_range;
  }

  // Layout: panels side by side, then the colour bar strip.
  const BarLayout bar = error_mode ? bar_layout(options) : BarLayout{};
  const int panel_w = (options.width_px - bar.strip) / static_cast<int>(panels.size());
  if (panel_w < 1)
    throw InvalidInput("render: image width " + std::to_string(options.width_px) + " is too small for " +
                       std::to_string(panels.size()) + " panel(s)" + (error_mode ? " and the colour bar" : ""));
  std::vector<const MeshSoup*> meshes;
  for (const RenderModel& p : panels) meshes.push_back(p.mesh);
  const OrthoCamera cam = fit_camera(options.view, meshes, panel_w, options.height_px, options.margin_frac);

  Lighting lighting;
  if (error_mode) {  // flatter lighting so the colour map reads true, facets still visible
    lighting.ambient = 0.52f;
    lighting.key.intensity = 0.40f;
    lighting.fill.intensity = 0.12f;
  }
  const double crease_cos = options.sharp_cos;

  // Per panel: screen vertices (samples), corner colours, edges.
  struct PanelDraw {
    std::vector<ScreenVertex> screen;
    std::vector<std::array<Color, 3>> colors;
    EdgeList edges;
  };
  std::vector<PanelDraw> draws(panels.size());
  RenderReport rep;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const MeshSoup& m = *panels[k].mesh;
    PanelDraw& d = draws[k];
    used_points(m);  // validates indices
    const double x0 = static_cast<double>(k) * panel_w;
    d.screen.resize(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const Vec3 q = cam.project(m.positions[i]);
      d.screen[i] = {(x0 + q.x()) * ss, q.y() * ss, q.z()};
    }
    std::vector<Vec3> area_n(m.triangles.size()), unit_n(m.triangles.size());
    for (std::size_t f = 0; f < m.triangles.size(); ++f) {
      const Tri& t = m.triangles[f];
      area_n[f] = (m.positions[static_cast<std::size_t>(t[1])] - m.positions[static_cast<std::size_t>(t[0])])
                      .cross(m.positions[static_cast<std::size_t>(t[2])] - m.positions[static_cast<std::size_t>(t[0])]);
      const double len = area_n[f].norm();
      unit_n[f] = len > 0.0 ? Vec3(area_n[f] / len) : Vec3::Zero();
    }
    const bool need_edges = options.edges != EdgeMode::None || options.color == ColorMode::Sharp;
    if (need_edges) d.edges = classify_edges(m, unit_n, options.sharp_cos, options.edges == EdgeMode::All);
    rep.sharp_edges += d.edges.sharp.size();
    std::vector<std::array<Vec3, 3>> corner_n;
    if (options.shading == ShadingMode::Smooth) corner_n = smooth_corner_normals(m, area_n, unit_n, crease_cos);
    std::vector<Color> base;
    if (options.color == ColorMode::Material) {
      base = material_face_colors(m, panels[k].materials);
      for (Color& c : base) c = srgb_to_linear(c);
    }
    auto to_view = [&](const Vec3& n) {
      return Eigen::Vector3f(static_cast<float>(n.dot(cam.right)), static_cast<float>(n.dot(cam.up)),
                             static_cast<float>(n.dot(cam.toward_eye)));
    };
    const Color tint = srgb_to_linear(Color(0.97f, 0.58f, 0.24f));
    const Color neutral = srgb_to_linear(Color(0.80f, 0.81f, 0.83f));
    const Color light_tint = srgb_to_linear(Color(0.98f, 0.80f, 0.60f));
    d.colors.resize(m.triangles.size());
    for (std::size_t f = 0; f < m.triangles.size(); ++f) {
      std::array<Color, 3> corner_base;
      switch (options.color) {
        case ColorMode::Material: corner_base.fill(base[f]); break;
        case ColorMode::Patch: {
          const int label = m.labelled() && f < m.triangle_patch.size() ? m.triangle_patch[f] : 0;
          corner_base.fill(srgb_to_linear(palette_color(label)));
          break;
        }
        case ColorMode::Sharp: corner_base.fill(d.edges.face_on_sharp[f] ? tint : neutral); break;
        case ColorMode::Regions: {
          const int flag = panels[k].face_flag[f];
          corner_base.fill(flag >= 2 ? tint : flag == 1 ? light_tint : neutral);
          break;
        }
        case ColorMode::Error:
          for (int c = 0; c < 3; ++c) {
            const double e = panels[k].vertex_error[static_cast<std::size_t>(m.triangles[f][static_cast<std::size_t>(c)])];
            const double t = err_hi > err_lo ? (e - err_lo) / (err_hi - err_lo) : 0.0;
            corner_base[static_cast<std::size_t>(c)] = srgb_to_linear(viridis(t));
          }
          break;
      }
      for (int c = 0; c < 3; ++c) {
        const Vec3& n = corner_n.empty() ? unit_n[f] : corner_n[f][static_cast<std::size_t>(c)];
        d.colors[f][static_cast<std::size_t>(c)] = shade_lambert(corner_base[static_cast<std::size_t>(c)], to_view(n), lighting);
      }
    }
    rep.triangles += m.triangles.size();
  }

  // Rasterise by bands of rows; each band is drawn by one worker, in primitive order.
  FrameBuffer fb(options.width_px * ss, options.height_px * ss);
  fill_background(fb);
  constexpr int kBand = 32;
  const std::size_t bands = static_cast<std::size_t>((fb.height() + kBand - 1) / kBand);
  struct Item {
    std::uint32_t panel;
    std::int32_t index;
  };
  auto bin = [&](auto&& each_item_rows) {
    std::vector<std::vector<Item>> bins(bands);
    each_item_rows([&](std::uint32_t panel, std::int32_t index, double lo_y, double hi_y) {
      if (!(hi_y >= 0.0) || !(lo_y < fb.height())) return;
      const int b0 = std::max(0, static_cast<int>(std::floor(lo_y)) / kBand);
      const int b1 = std::min(static_cast<int>(bands) - 1, static_cast<int>(std::ceil(hi_y)) / kBand);
      for (int b = b0; b <= b1; ++b) bins[static_cast<std::size_t>(b)].push_back({panel, index});
    });
    return bins;
  };
  const auto tri_bins = bin([&](auto&& put) {
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const auto& tris = panels[k].mesh->triangles;
      const auto& s = draws[k].screen;
      for (std::size_t f = 0; f < tris.size(); ++f) {
        const double y0 = s[static_cast<std::size_t>(tris[f][0])].y, y1 = s[static_cast<std::size_t>(tris[f][1])].y,
                     y2 = s[static_cast<std::size_t>(tris[f][2])].y;
        put(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(f), std::min({y0, y1, y2}) - 1.0,
            std::max({y0, y1, y2}) + 1.0);
      }
    }
  });
  parallel_for(bands, threads, [&](std::size_t b) {
    const RowRange rows{static_cast<int>(b) * kBand, static_cast<int>(b + 1) * kBand};
    for (const Item& it : tri_bins[b]) {
      const Tri& t = panels[it.panel].mesh->triangles[static_cast<std::size_t>(it.index)];
      const auto& s = draws[it.panel].screen;
      draw_triangle(fb, {s[static_cast<std::size_t>(t[0])], s[static_cast<std::size_t>(t[1])], s[static_cast<std::size_t>(t[2])]},
                    draws[it.panel].colors[static_cast<std::size_t>(it.index)], rows);
    }
  });

  // Edge lines after every triangle (they read depth from neighbouring bands).
  LineStyle thin, bold;
  thin.width_samples = static_cast<float>(options.edge_width_px * ss);
  thin.opacity = 0.35f;
  thin.color = srgb_to_linear(Color(0.12f, 0.13f, 0.16f));
  bold.width_samples = static_cast<float>(options.sharp_edge_width_px * ss);
  bold.opacity = 0.92f;
  bold.color = srgb_to_linear(Color(0.08f, 0.08f, 0.10f));
  if (error_mode) {  // dark lines vanish on the dark end of the colour map: light ones
    bold.color = srgb_to_linear(Color(0.96f, 0.96f, 0.97f));
    bold.opacity = 0.75f;
  }
  thin.depth_bias = bold.depth_bias = static_cast<float>(2.0 / cam.pixels_per_unit);
  // index >= 0: an edge of `all`; index < 0: sharp edge -index - 1 (drawn after all thin lines).
  const bool draw_sharp = options.edges != EdgeMode::None;
  const auto line_bins = bin([&](auto&& put) {
    const double reach = 0.5 * std::max(bold.width_samples, thin.width_samples) + 2.0;
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const auto& s = draws[k].screen;
      for (std::size_t e = 0; e < draws[k].edges.all.size(); ++e) {
        const auto [a, b] = draws[k].edges.all[e];
        put(static_cast<std::uint32_t>(k), static_cast<std::int32_t>(e),
            std::min(s[static_cast<std::size_t>(a)].y, s[static_cast<std::size_t>(b)].y) - reach,
            std::max(s[static_cast<std::size_t>(a)].y, s[static_cast<std::size_t>(b)].y) + reach);
      }
    }
    if (!draw_sharp) return;
    for (std::size_t k = 0; k < panels.size(); ++k) {
      const auto& s = draws[k].screen;
      for (std::size_t e = 0; e < draws[k].edges.sharp.size(); ++e) {
        const auto [a, b] = draws[k].edges.sharp[e];
        put(static_cast<std::uint32_t>(k), -static_cast<std::int32_t>(e) - 1,
            std::min(s[static_cast<std::size_t>(a)].y, s[static_cast<std::size_t>(b)].y) - reach,
            std::max(s[static_cast<std::size_t>(a)].y, s[static_cast<std::size_t>(b)].y) + reach);
      }
    }
  });
  const bool any_line = std::any_of(line_bins.begin(), line_bins.end(), [](const auto& v) { return !v.empty(); });
  const std::vector<float> reference = any_line ? line_reference_depth(fb) : std::vector<float>{};
  parallel_for(bands, threads, [&](std::size_t b) {
    const RowRange rows{static_cast<int>(b) * kBand, static_cast<int>(b + 1) * kBand};
    for (const Item& it : line_bins[b]) {
      const auto& d = draws[it.panel];
      const bool sharp = it.index < 0;
      const auto [p, q] = sharp ? d.edges.sharp[static_cast<std::size_t>(-it.index - 1)]
                                : d.edges.all[static_cast<std::size_t>(it.index)];
      draw_line(fb, reference, d.screen[static_cast<std::size_t>(p)], d.screen[static_cast<std::size_t>(q)], sharp ? bold : thin, rows);
    }
  });
  for (const auto& d : draws) rep.edges_drawn += d.edges.all.size() + (draw_sharp ? d.edges.sharp.size() : 0);

  RgbImage image = resolve(fb, ss);
  if (error_mode) draw_color_bar(image, bar.x, bar.y, bar.w, bar.h, err_lo, err_hi, bar.font);
  rep.error_min = err_lo;
  rep.error_max = err_hi;
  rep.pixels_per_unit = cam.pixels_per_unit;
  rep.camera = cam;
  rep.panel_width_px = panel_w;
  if (report) *report = rep;
  return image;
}

std::vector<double> distances_to_mesh(const MeshSoup& from, const MeshSoup& to, unsigned threads) {
  if (to.triangles.empty()) throw InvalidInput("distances_to_mesh: the reference mesh has no triangles");
  used_points(to);
  const std::vector<char> used = used_points(from);
  const TriangleBvh bvh(to.positions, to.triangles);
  std::vector<double> out(from.positions.size(), 0.0);
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (out.size() + kChunk - 1) / kChunk;
  parallel_for(chunks, worker_count(threads), [&](std::size_t c) {
    const std::size_t end = std::min(out.size(), (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i)
      if (used[i]) out[i] = bvh.distance(from.positions[i]);
  });
  return out;
}

int text_width(const std::string& text, int scale) { return static_cast<int>(text.size()) * 6 * scale; }

int draw_text(RgbImage& image, int x, int y, const std::string& text, int scale, const Color& srgb) {
  scale = std::max(1, scale);
  int cx = x;
  for (const char ch : text) {
    if (const Glyph* g = find_glyph(ch)) {
      for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 5; ++c) {
          if (!((g->rows[static_cast<std::size_t>(r)] >> (4 - c)) & 1)) continue;
          for (int j = 0; j < scale; ++j)
            for (int i = 0; i < scale; ++i) image.blend(cx + c * scale + i, y + r * scale + j, srgb, 1.0f);
        }
    }
    cx += 6 * scale;
  }
  return cx - x;
}

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", value);
  return buf;
}

void draw_color_bar(RgbImage& image, int x, int y, int w, int h, double min_value, double max_value, int font_scale) {
  const Color frame(0.25f, 0.25f, 0.28f);
  for (int j = 0; j < h; ++j) {
    const double t = h > 1 ? 1.0 - static_cast<double>(j) / (h - 1) : 0.0;
    const Color c = viridis(t);
    for (int i = 0; i < w; ++i) image.blend(x + i, y + j, c, 1.0f);
  }
  for (int i = -1; i <= w; ++i) {
    image.blend(x + i, y - 1, frame, 1.0f);
    image.blend(x + i, y + h, frame, 1.0f);
  }
  for (int j = -1; j <= h; ++j) {
    image.blend(x - 1, y + j, frame, 1.0f);
    image.blend(x + w, y + j, frame, 1.0f);
  }
  const int gap = 4 * font_scale;
  const Color ink(0.15f, 0.15f, 0.18f);
  for (int k = 0; k <= 4; ++k) {  // ticks at quarters
    const int ty = y + static_cast<int>(std::lround((h - 1) * k / 4.0));
    for (int i = 1; i <= 2 * font_scale; ++i)
      for (int t = 0; t < std::max(1, font_scale / 2); ++t) image.blend(x - 1 - i, ty + t, frame, 1.0f);
  }
  const std::string hi = format_number(max_value), lo = format_number(min_value);
  const int th = 7 * font_scale;
  draw_text(image, x - gap - text_width(hi, font_scale), y - th / 2, hi, font_scale, ink);
  draw_text(image, x - gap - text_width(lo, font_scale), y + h - 1 - th / 2, lo, font_scale, ink);
}

}  // namespace whet
