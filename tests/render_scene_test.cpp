// Tests of kernel/render_scene.h: views, camera fit, the cube's silhouette against its
// analytic projection, shading order, colour schemes, error maps and determinism.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "kernel/errors.h"
#include "kernel/render_scene.h"

using namespace whet;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The unit cube [0,1]^3 (outward CCW normals), optionally scaled about its centre.
MeshSoup unit_cube(double scale = 1.0, const std::string& material = "steel") {
  MeshSoup s;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p((i & 1) ? 1.0 : 0.0, (i & 2) ? 1.0 : 0.0, (i & 4) ? 1.0 : 0.0);
    s.positions.push_back(Vec3::Constant(0.5) + scale * (p - Vec3::Constant(0.5)));
  }
  s.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  s.triangle_patch.assign(12, 0);
  s.patches.push_back(PatchInfo{"cube", "outside", material});
  return s;
}

/// A UV sphere of radius r at c (for bigger meshes).
MeshSoup uv_sphere(int rings, int segments, double r = 1.0, Vec3 c = Vec3::Zero()) {
  MeshSoup s;
  s.positions.push_back(c + Vec3(0, 0, r));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = kPi * i / rings, ph = 2 * kPi * j / segments;
      s.positions.push_back(c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  s.positions.push_back(c + Vec3(0, 0, -r));
  const int south = static_cast<int>(s.positions.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) s.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      s.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      s.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) s.triangles.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
  return s;
}

/// Convex hull (counter-clockwise in a y-down screen frame is irrelevant: we use |area|).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// Signed distance-like value to a convex polygon: min over edges of the distance to the
/// edge's line, positive inside. Exact inside; outside, |value| <= the true distance.
double inside_distance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  double d = INFINITY;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = (b - a).normalized();
    d = std::min(d, e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x()));  // left of a->b
  }
  return d;
}

/// The analytic projection of the cube's corners, from the documented camera formulas
/// (render_scene.h), independently of the renderer's code.
std::vector<Eigen::Vector2d> analytic_cube_outline(double az_deg, double el_deg, double W, double H, double margin) {
  const double az = az_deg * kPi / 180, el = el_deg * kPi / 180;
  const Vec3 right(std::cos(az), std::sin(az), 0);
  const Vec3 eye(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  const Vec3 up = eye.cross(right);
  std::vector<Eigen::Vector2d> uv;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p((i & 1) ? 1.0 : 0.0, (i & 2) ? 1.0 : 0.0, (i & 4) ? 1.0 : 0.0);
    uv.emplace_back(p.dot(right), p.dot(up));
  }
  double lo_u = INFINITY, hi_u = -INFINITY, lo_v = INFINITY, hi_v = -INFINITY;
  for (const auto& q : uv) {
    lo_u = std::min(lo_u, q.x()), hi_u = std::max(hi_u, q.x());
    lo_v = std::min(lo_v, q.y()), hi_v = std::max(hi_v, q.y());
  }
  const double s = std::min(W * (1 - 2 * margin) / (hi_u - lo_u), H * (1 - 2 * margin) / (hi_v - lo_v));
  std::vector<Eigen::Vector2d> px;
  for (const auto& q : uv)
    px.emplace_back(W / 2 + (q.x() - 0.5 * (lo_u + hi_u)) * s, H / 2 - (q.y() - 0.5 * (lo_v + hi_v)) * s);
  return convex_hull(px);
}

int luminance(const RgbImage& img, int x, int y) {
  const auto p = img.at(x, y);
  return p[0] + p[1] + p[2];
}

}  // namespace

TEST_CASE("render: views parse by name and as azimuth,elevation") {
  CHECK(parse_view("iso") == ViewAngles{});
  CHECK(parse_view("front") == ViewAngles{0, 0});
  CHECK(parse_view("side") == ViewAngles{90, 0});
  CHECK(parse_view("top") == ViewAngles{0, 90});
  CHECK(parse_view("30,-15.5") == ViewAngles{30, -15.5});
  for (const char* bad : {"nonsense", "", "30", "30,", ",20", "a,b", "10,91", "1,2,3", "nan,0", "10,20x"})
    CHECK_THROWS_AS(parse_view(bad), InvalidInput);
  CHECK_THROWS_WITH_AS(parse_view("nonsense"), doctest::Contains("nonsense"), InvalidInput);
  CHECK(parse_color_mode("error") == ColorMode::Error);
  CHECK_THROWS_AS(parse_color_mode("rainbow"), InvalidInput);
  CHECK_THROWS_AS(parse_edge_mode("some"), InvalidInput);
  CHECK_THROWS_AS(parse_shading_mode("phong"), InvalidInput);
}

TEST_CASE("render: view axes are orthonormal and the named views look where they say") {
  for (const ViewAngles v : {ViewAngles{}, ViewAngles{0, 0}, ViewAngles{90, 0}, ViewAngles{0, 90},
                             ViewAngles{-120, -60}, ViewAngles{10, -90}}) {
    const OrthoCamera c = view_axes(v);
    CHECK(c.right.norm() == doctest::Approx(1.0));
    CHECK(c.up.norm() == doctest::Approx(1.0));
    CHECK(c.right.dot(c.up) == doctest::Approx(0.0).epsilon(1e-12));
    CHECK((c.right.cross(c.up) - c.toward_eye).norm() < 1e-12);
  }
  const OrthoCamera front = view_axes(parse_view("front"));
  CHECK((front.toward_eye - Vec3(0, -1, 0)).norm() < 1e-12);
  CHECK((front.up - Vec3(0, 0, 1)).norm() < 1e-12);
  const OrthoCamera top = view_axes(parse_view("top"));
  CHECK((top.toward_eye - Vec3(0, 0, 1)).norm() < 1e-12);
  CHECK((top.up - Vec3(0, 1, 0)).norm() < 1e-12);
  const OrthoCamera side = view_axes(parse_view("side"));
  CHECK((side.toward_eye - Vec3(1, 0, 0)).norm() < 1e-12);
  CHECK((side.right - Vec3(0, 1, 0)).norm() < 1e-12);
}

TEST_CASE("render: the camera fits the union of the models with the margin") {
  const MeshSoup a = unit_cube();
  MeshSoup b = unit_cube();
  for (Vec3& p : b.positions) p += Vec3(3, 0, 0);
  const OrthoCamera cam = fit_camera(parse_view("front"), {&a, &b}, 400, 100, 0.1);
  // Union extent 4 x 1 (x by z): scale = min(400 * 0.8 / 4, 100 * 0.8 / 1) = 80.
  CHECK(cam.pixels_per_unit == doctest::Approx(80.0));
  CHECK(cam.project(Vec3(0, 0, 0)).x() == doctest::Approx(40.0));
  CHECK(cam.project(Vec3(4, 0, 1)).x() == doctest::Approx(360.0));
  CHECK(cam.project(Vec3(0, 0, 1)).y() == doctest::Approx(10.0));
  CHECK(cam.project(Vec3(0, 0, 0)).y() == doctest::Approx(90.0));
  // Nearer points have smaller depth: the front view's eye is at -y.
  CHECK(cam.project(Vec3(0, 0, 0)).z() < cam.project(Vec3(0, 1, 0)).z());
}

TEST_CASE("render: a unit cube's silhouette matches its analytic projection within one pixel") {
  const MeshSoup cube = unit_cube();
  for (const std::string view : {"iso", "front", "top", "30,20", "-70,55"}) {
    CAPTURE(view);
    RenderOptions o;
    o.width_px = 160;
    o.height_px = 120;
    o.view = parse_view(view);
    o.edges = EdgeMode::None;
    const RgbImage img = render({RenderModel{&cube, {}, {}, {}}}, o);
    const RgbImage bg = render_background(o);
    REQUIRE(img.width == 160);
    REQUIRE(img.height == 120);
    const auto hull = analytic_cube_outline(o.view.azimuth_deg, o.view.elevation_deg, 160, 120, o.margin_frac);
    int inside = 0, outside = 0, wrong = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const double d = inside_distance(hull, {x + 0.5, y + 0.5});
        const bool is_bg = img.at(x, y) == bg.at(x, y);
        if (d > 1.0) {
          ++inside;
          wrong += is_bg;
        } else if (d < -1.0) {
          ++outside;
          wrong += !is_bg;
        }
      }
    CHECK(wrong == 0);
    CHECK(inside > 2000);
    CHECK(outside > 2000);
  }
}

TEST_CASE("render: cube faces are shaded in the order of their light, the key-lit face brightest") {
  const MeshSoup cube = unit_cube();
  RenderOptions o;
  o.width_px = 200;
  o.height_px = 200;
  o.edges = EdgeMode::None;
  RenderReport rep;
  const RgbImage img = render({RenderModel{&cube, {}, {}, {}}}, o, &rep);
  // The iso view sees +x, -y and +z.
  const Lighting light;
  const std::array<Vec3, 3> normals{Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)};
  const std::array<Vec3, 3> centres{Vec3(1, 0.5, 0.5), Vec3(0.5, 0, 0.5), Vec3(0.5, 0.5, 1)};
  std::array<float, 3> expected{};
  std::array<float, 3> key{};
  std::array<int, 3> seen{};
  for (int i = 0; i < 3; ++i) {
    const Vec3& n = normals[static_cast<std::size_t>(i)];
    const Eigen::Vector3f nv(static_cast<float>(n.dot(rep.camera.right)), static_cast<float>(n.dot(rep.camera.up)),
                             static_cast<float>(n.dot(rep.camera.toward_eye)));
    REQUIRE(nv.z() > 0.1f);  // visible
    expected[static_cast<std::size_t>(i)] = lambert_factor(nv, light);
    key[static_cast<std::size_t>(i)] = nv.dot(light.key.direction);
    const Vec3 q = rep.camera.project(centres[static_cast<std::size_t>(i)]);
    seen[static_cast<std::size_t>(i)] = luminance(img, static_cast<int>(q.x()), static_cast<int>(q.y()));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      REQUIRE(std::abs(expected[static_cast<std::size_t>(i)] - expected[static_cast<std::size_t>(j)]) > 0.02f);
      CHECK((expected[static_cast<std::size_t>(i)] > expected[static_cast<std::size_t>(j)]) ==
            (seen[static_cast<std::size_t>(i)] > seen[static_cast<std::size_t>(j)]));
    }
  const auto key_face = std::max_element(key.begin(), key.end()) - key.begin();
  CHECK(std::max_element(seen.begin(), seen.end()) - seen.begin() == key_face);
}

TEST_CASE("render: the same input gives the same pixels, for any thread count") {
  const MeshSoup sphere = uv_sphere(40, 80, 1.0);
  const MeshSoup cube = unit_cube(1.2);
  const std::vector<double> err = distances_to_mesh(sphere, cube);
  RenderOptions o;
  o.width_px = 240;
  o.height_px = 130;
  o.color = ColorMode::Error;
  o.edges = EdgeMode::All;
  o.shading = ShadingMode::Smooth;
  std::vector<RgbImage> images;
  for (unsigned t : {1u, 2u, 3u, 1u}) {
    o.threads = t;
    images.push_back(render({RenderModel{&sphere, {}, err, {}}, RenderModel{&cube, {}, distances_to_mesh(cube, cube), {}}}, o));
  }
  for (const RgbImage& img : images) CHECK(img.pixels == images[0].pixels);
  o.color = ColorMode::Sharp;
  o.edges = EdgeMode::Sharp;
  o.shading = ShadingMode::Flat;
  o.threads = 1;
  const RgbImage a = render({RenderModel{&sphere, {}, {}, {}}}, o);
  o.threads = 4;
  const RgbImage b = render({RenderModel{&sphere, {}, {}, {}}}, o);
  CHECK(a.pixels == b.pixels);
}

TEST_CASE("render: distances to a mesh are exact on a scaled cube") {
  const MeshSoup small = unit_cube(1.0);
  const MeshSoup big = unit_cube(1.1);  // [-0.05, 1.05]^3
  const std::vector<double> d = distances_to_mesh(small, big, 2);
  REQUIRE(d.size() == 8);
  for (double v : d) CHECK(v == doctest::Approx(0.05).epsilon(1e-9));
  MeshSoup empty;
  CHECK_THROWS_AS(distances_to_mesh(small, empty), InvalidInput);
}

TEST_CASE("render: material colours skip outside and blend interfaces") {
  MeshSoup s = unit_cube();
  s.patches = {PatchInfo{"a", "outside", "steel"}, PatchInfo{"b", "rubber", "outside"},
               PatchInfo{"c", "steel", "rubber"}, PatchInfo{"d", "outside", "outside"}};
  for (std::size_t f = 0; f < 12; ++f) s.triangle_patch[f] = static_cast<std::int32_t>(f % 4);
  const std::vector<MaterialColor> mats{{"outside", std::nullopt}, {"steel", std::nullopt},
                                        {"rubber", Color(0.2f, 0.9f, 0.1f)}};
  const std::vector<Color> c = material_face_colors(s, mats);
  REQUIRE(c.size() == 12);
  CHECK(c[0] == palette_color(0));            // steel: first non-outside material
  CHECK(c[1] == Color(0.2f, 0.9f, 0.1f));     // rubber: its own colour
  CHECK(c[4] == c[0]);
  const Color blend = srgb_to_linear(c[2]);
  const Color expect = 0.5f * (srgb_to_linear(c[0]) + srgb_to_linear(c[1]));
  CHECK((blend - expect).norm() < 1e-4f);
  CHECK(c[3] != c[0]);  // outside/outside: neutral
  CHECK(c[3] != c[1]);
}

TEST_CASE("render: error maps draw a viridis colour bar with min and max labels") {
  const MeshSoup sphere = uv_sphere(16, 32);
  std::vector<double> err(sphere.positions.size());
  for (std::size_t i = 0; i < err.size(); ++i) err[i] = 0.25 + sphere.positions[i].z();  // in [-0.75, 1.25]
  RenderOptions o;
  o.width_px = 400;
  o.height_px = 300;
  o.color = ColorMode::Error;
  RenderReport rep;
  const RgbImage img = render({RenderModel{&sphere, {}, err, {}}}, o, &rep);
  CHECK(rep.error_min == doctest::Approx(-0.75));
  CHECK(rep.error_max == doctest::Approx(1.25));
  CHECK(rep.panel_width_px < 400);  // the bar strip is reserved
  // The bar: the top row is the map's maximum colour, the bottom its minimum.
  const int bw = std::max(8, std::min(400 / 50, 14));
  const int bx = 400 - 8 - bw, bh = 180, by = (300 - bh) / 2;
  auto srgb8 = [](const Color& c) {
    return std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(std::lround(255 * c.x())),
                                       static_cast<std::uint8_t>(std::lround(255 * c.y())),
                                       static_cast<std::uint8_t>(std::lround(255 * c.z()))};
  };
  CHECK(img.at(bx + bw / 2, by) == srgb8(viridis(1.0)));
  CHECK(img.at(bx + bw / 2, by + bh - 1) == srgb8(viridis(0.0)));
  // Labels: dark ink to the left of the bar near its top and bottom.
  auto ink_near = [&](int y0) {
    int n = 0;
    for (int y = y0 - 4; y <= y0 + 4; ++y)
      for (int x = bx - 70; x < bx - 2; ++x) n += luminance(img, x, y) < 200;
    return n;
  };
  CHECK(ink_near(by) > 10);
  CHECK(ink_near(by + bh - 1) > 10);
  // A fixed range is honoured; a mis-sized error array is rejected.
  o.error_range = std::make_pair(0.0, 2.0);
  render({RenderModel{&sphere, {}, err, {}}}, o, &rep);
  CHECK(rep.error_max == 2.0);
  CHECK_THROWS_AS(render({RenderModel{&sphere, {}, {1.0}, {}}}, o), InvalidInput);
  o.error_range = std::make_pair(1.0, 1.0);
  CHECK_THROWS_AS(render({RenderModel{&sphere, {}, err, {}}}, o), InvalidInput);
}

TEST_CASE("render: sharp colouring tints faces next to sharp edges, lines darken them") {
  const MeshSoup cube = unit_cube();
  RenderOptions o;
  o.width_px = 120;
  o.height_px = 120;
  o.color = ColorMode::Sharp;
  RenderReport rep;
  const RgbImage img = render({RenderModel{&cube, {}, {}, {}}}, o, &rep);
  CHECK(rep.sharp_edges == 12);  // the face diagonals are flat
  o.edges = EdgeMode::None;
  const RgbImage no_lines = render({RenderModel{&cube, {}, {}, {}}}, o);
  // The vertical front edge of the iso view (corner (1,0,*)) is dark with lines only.
  const Vec3 q = rep.camera.project(Vec3(1, 0, 0.5));
  const int x = static_cast<int>(q.x()), y = static_cast<int>(q.y());
  CHECK(luminance(img, x, y) < luminance(no_lines, x, y) - 100);
  o.sharp_cos = 1.1;
  CHECK_THROWS_AS(render({RenderModel{&cube, {}, {}, {}}}, o), InvalidInput);
}

TEST_CASE("render: region colouring tints exactly the flagged faces") {
  const MeshSoup cube = unit_cube();
  RenderOptions o;
  o.width_px = 160;
  o.height_px = 160;
  o.color = ColorMode::Regions;
  o.edges = EdgeMode::None;
  RenderModel panel{&cube, {}, {}, std::vector<int>(12, 0)};
  panel.face_flag[2] = panel.face_flag[3] = 2;  // the two triangles of the top face z = 1: tint
  panel.face_flag[10] = panel.face_flag[11] = 1;  // the face x = 1: light tint
  RenderReport rep;
  const RgbImage img = render({panel}, o, &rep);
  auto warmth = [&](const Vec3& p) {  // red minus blue at the projection of p
    const Vec3 q = rep.camera.project(p);
    const auto c = img.at(static_cast<int>(q.x()), static_cast<int>(q.y()));
    return static_cast<int>(c[0]) - static_cast<int>(c[2]);
  };
  const int top = warmth(Vec3(0.5, 0.5, 1.0)), right = warmth(Vec3(1.0, 0.5, 0.5));
  CHECK(top > 60);                                    // top: orange
  CHECK(right > 20);                                  // +x: light orange
  CHECK(right < top);
  CHECK(std::abs(warmth(Vec3(0.5, 0.0, 0.5))) < 15);  // -y: neutral grey
  panel.face_flag.pop_back();
  CHECK_THROWS_WITH_AS(render({panel}, o), doctest::Contains("region flag per triangle"), InvalidInput);
  CHECK(parse_color_mode("regions") == ColorMode::Regions);
}

TEST_CASE("render: bad options and inputs are rejected") {
  const MeshSoup cube = unit_cube();
  RenderOptions o;
  CHECK_THROWS_AS(render({}, o), InvalidInput);
  CHECK_THROWS_AS(render({RenderModel{nullptr, {}, {}, {}}}, o), InvalidInput);
  o.width_px = 0;
  CHECK_THROWS_WITH_AS(render({RenderModel{&cube, {}, {}, {}}}, o), doctest::Contains("0x1200"), InvalidInput);
  o.width_px = 100;
  o.supersample = 5;
  CHECK_THROWS_AS(render({RenderModel{&cube, {}, {}, {}}}, o), InvalidInput);
  o.supersample = 2;
  o.view.elevation_deg = 100;
  CHECK_THROWS_AS(render({RenderModel{&cube, {}, {}, {}}}, o), InvalidInput);
  MeshSoup broken = cube;
  broken.triangles[3][1] = 99;
  o.view = ViewAngles{};
  CHECK_THROWS_WITH_AS(render({RenderModel{&broken, {}, {}, {}}}, o), doctest::Contains("triangle 3"), InvalidInput);
}

TEST_CASE("render: the bitmap font draws digits and sizes text") {
  RgbImage img(40, 10, {255, 255, 255});
  CHECK(text_width("1.5", 1) == 18);
  CHECK(draw_text(img, 1, 1, "1.5", 1, Color(0, 0, 0)) == 18);
  int dark = 0;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 40; ++x) dark += img.at(x, y)[0] == 0;
  CHECK(dark == 10 + 4 + 17);  // pixels of '1', '.', '5'
  CHECK(format_number(0.000123) == "0.000123");
  CHECK(format_number(1.5e-7) == "1.5e-07");
}
