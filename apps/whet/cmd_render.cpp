// `whet render MESH|SCENE -o OUT.png [--size WxH] [--view iso|front|top|side|AZ,EL]
// [--color material|sharp|patch|error|regions --against GT] [--edges sharp|all|none]
// [--shading flat|smooth] [--side-by-side OTHER] ...`: a picture of a model with the
// headless software renderer (kernel/render_scene.h, docs/render.md).
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/mesh_io.h"
#include "io/model_io.h"
#include "io/png_write.h"
#include "io/weld.h"
#include "kernel/errors.h"
#include "kernel/render_scene.h"

namespace {

constexpr int kMaxSide = 8192;

struct RenderArgs {
  std::string input, output, against, other;
  std::string size = "1600x1200";
  std::string view = "iso";
  std::string color = "material";
  std::string edges = "sharp";
  std::string shading = "flat";
  std::string error_range;
  int supersample = 2;
  unsigned threads = 0;
  std::optional<double> weld;
};

/// "WxH" with 1 <= W, H <= kMaxSide; false when malformed.
bool parse_size(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return false;
  auto number = [](const std::string& s, int& out) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::atoi(s.c_str());
    return out >= 1 && out <= kMaxSide;
  };
  return number(text.substr(0, x), w) && number(text.substr(x + 1), h);
}

/// "MIN,MAX" finite with MIN < MAX.
bool parse_range(const std::string& text, double& lo, double& hi) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) return false;
  auto number = [](const std::string& s, double& out) {
    if (s.empty()) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
  };
  return number(text.substr(0, comma), lo) && number(text.substr(comma + 1), hi) && lo < hi;
}

std::vector<whet::MaterialColor> material_colors(const whet::LoadedModel& model) {
  std::vector<whet::MaterialColor> out;
  for (const auto& m : model.materials) {
    whet::MaterialColor c{m.name, std::nullopt};
    if (m.color) c.srgb = whet::Color(static_cast<float>((*m.color)[0]), static_cast<float>((*m.color)[1]),
                                      static_cast<float>((*m.color)[2]));
    out.push_back(std::move(c));
  }
  return out;
}

whet::LoadedModel load_nonempty(const std::string& path, const std::optional<double>& weld) {
  whet::LoadOptions opts;
  opts.weld_tolerance_rel = weld;
  whet::LoadedModel model = whet::load_model(path, opts);
  if (model.empty() || model.complex.num_faces() == 0)
    throw whet::InvalidInput(path + ": nothing to render (no triangles; an implicit-only scene must be sampled first)");
  whet::app::print_warnings(model.warnings);
  return model;
}

/// The name of the per-face PLY property `whet detect` writes and `--color regions` shows.
constexpr const char* kRegionProperty = "sharp_region";

/// A mesh for `--color regions`: read as it is (no patch decomposition, so the triangles
/// keep the file's order and stay aligned with its per-face `sharp_region` property),
/// welded like load_model, and one flag per triangle: 2 for a sharp-region face, 1 for
/// a face whose three corners have the vertex property `sharp` (pseudo-sharp, Sec. 3),
/// else 0. Throws InvalidInput naming the file when it has no triangles or no
/// `sharp_region` property.
struct RegionMesh {
  whet::MeshSoup soup;
  std::vector<int> flags;
  std::vector<std::filesystem::path> inputs;
};

RegionMesh load_regions(const std::string& path, const std::optional<double>& weld) {
  whet::ReadInfo info;
  RegionMesh out;
  out.soup = whet::read_mesh(path, &info);
  out.inputs = info.files;
  if (out.soup.triangles.empty()) throw whet::InvalidInput(path + ": nothing to render (no triangles)");
  for (auto& [name, values] : info.ply_extras.face_int)
    if (name == kRegionProperty) out.flags = std::move(values);
  if (out.flags.size() != out.soup.triangles.size())
    throw whet::InvalidInput(path + ": --color regions needs a PLY with the per-face int property '" +
                             std::string(kRegionProperty) + "' (written by `whet detect IN -o OUT.ply`)");
  const std::vector<int>* sharp = nullptr;
  for (const auto& [name, values] : info.ply_extras.vertex_int)
    if (name == "sharp" && values.size() == out.soup.positions.size()) sharp = &values;
  for (std::size_t f = 0; f < out.flags.size(); ++f) {
    if (out.flags[f] != 0) {
      out.flags[f] = 2;
      continue;
    }
    if (!sharp) continue;
    const auto& t = out.soup.triangles[f];
    bool all = true;
    for (int c = 0; c < 3; ++c) all = all && (*sharp)[static_cast<std::size_t>(t[static_cast<std::size_t>(c)])] != 0;
    out.flags[f] = all ? 1 : 0;
  }
  whet::WeldOptions wo;
  wo.tolerance_rel = weld.value_or(0.0);
  whet::weld(out.soup, wo);
  return out;
}

// Renders the panels and writes the PNG to `out` (shown to the user as `shown`), with the
// progress line; `report` receives the renderer's counts.
whet::RgbImage render_to_png(const std::vector<whet::RenderModel>& panels, const whet::RenderOptions& opts,
                             const std::filesystem::path& out, const std::string& shown,
                             whet::app::Progress& progress, whet::RenderReport& report) {
  progress.status("rendering");
  whet::RgbImage image = whet::render(panels, opts, &report);
  progress.status("writing " + shown);
  whet::write_png(out, image);
  progress.clear();
  return image;
}

const bool registered = whet::app::register_command("render", [](CLI::App& root) {
  auto args = std::make_shared<RenderArgs>();
  auto* sub = root.add_subcommand("render", "Render a mesh or scene to a PNG picture (headless, docs/render.md)");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl) or scene (.json)")->required();
  whet::app::add_output_option(sub, args->output)->description("Output picture (.png, written atomically)");
  sub->add_option("--size", args->size, "Image size WxH in pixels, each side 1..8192 (default 1600x1200)")
      ->check(CLI::Validator(
          [](std::string& s) {
            int w = 0, h = 0;
            return parse_size(s, w, h) ? std::string()
                                       : "size '" + s + "': expected WxH with whole numbers 1.." +
                                             std::to_string(kMaxSide) + " (e.g. 1600x1200)";
          },
          "WxH", "size"));
  sub->add_option("--view", args->view, "iso (default), front, top, side, or AZ,EL in degrees")
      ->check(CLI::Validator(
          [](std::string& s) {
            try {
              whet::parse_view(s);
              return std::string();
            } catch (const whet::InvalidInput& e) {
              return std::string(e.what());
            }
          },
          "VIEW", "view"));
  sub->add_option("--color", args->color,
                  "material (default), sharp, patch, error (needs --against) or regions (a PLY from whet detect)")
      ->check(CLI::IsMember({"material", "sharp", "patch", "error", "regions"}));
  sub->add_option("--against", args->against, "Ground truth (mesh or scene) for --color error");
  sub->add_option("--edges", args->edges, "Edge lines: sharp (default), all, none")
      ->check(CLI::IsMember({"sharp", "all", "none"}));
  sub->add_option("--shading", args->shading, "flat (default, shows facets) or smooth")
      ->check(CLI::IsMember({"flat", "smooth"}));
  sub->add_option("--side-by-side", args->other, "A second model drawn to the right with the same camera");
  sub->add_option("--supersample", args->supersample, "Samples per pixel along each axis, 1..4 (default 2)")
      ->check(CLI::Range(1, 4));
  sub->add_option("--error-range", args->error_range,
                  "Colour map range MIN,MAX in model units for --color error (default: data min,max)")
      ->check(CLI::Validator(
          [](std::string& s) {
            double lo = 0, hi = 0;
            return parse_range(s, lo, hi) ? std::string()
                                          : "error range '" + s + "': expected MIN,MAX with MIN < MAX";
          },
          "MIN,MAX", "range"));
  sub->add_option("--threads", args->threads, "Worker threads (0 = all cores; the picture does not depend on it)");
  whet::app::add_weld_option(sub, args->weld);
  sub->callback([args] {
    whet::RenderOptions opts;
    parse_size(args->size, opts.width_px, opts.height_px);
    opts.view = whet::parse_view(args->view);
    opts.color = whet::parse_color_mode(args->color);
    opts.edges = whet::parse_edge_mode(args->edges);
    opts.shading = whet::parse_shading_mode(args->shading);
    opts.supersample = args->supersample;
    opts.threads = args->threads;
    if (opts.color == whet::ColorMode::Error && args->against.empty())
      throw CLI::ValidationError("--color error", "needs --against GT (the ground truth to measure against)");
    if (opts.color != whet::ColorMode::Error && !args->against.empty())
      throw CLI::ValidationError("--against", "is only used with --color error");
    if (!args->error_range.empty()) {
      if (opts.color != whet::ColorMode::Error)
        throw CLI::ValidationError("--error-range", "is only used with --color error");
      double lo = 0, hi = 0;
      parse_range(args->error_range, lo, hi);
      opts.error_range = std::make_pair(lo, hi);
    }
    std::filesystem::path out(args->output);
    std::string ext = out.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png") throw CLI::ValidationError("-o", "the picture must be a .png file, got '" + args->output + "'");

    whet::app::Progress progress;
    if (opts.color == whet::ColorMode::Regions) {
      std::vector<RegionMesh> meshes;
      for (const std::string* path : {&args->input, &args->other}) {
        if (path->empty()) continue;
        progress.status("reading " + *path);
        meshes.push_back(load_regions(*path, args->weld));
      }
      std::vector<std::filesystem::path> inputs;
      for (const auto& m : meshes) inputs.insert(inputs.end(), m.inputs.begin(), m.inputs.end());
      whet::app::check_outputs(out, inputs);
      std::vector<whet::RenderModel> panels;
      std::size_t flagged = 0;
      for (const auto& m : meshes) {
        whet::RenderModel p;
        p.mesh = &m.soup;
        p.face_flag = m.flags;
        for (int f : m.flags) flagged += f >= 2 ? 1 : 0;
        panels.push_back(std::move(p));
      }
      whet::RenderReport report;
      const whet::RgbImage image = render_to_png(panels, opts, out, args->output, progress, report);
      std::cout << "wrote " << args->output << " (" << image.width << "x" << image.height << ", "
                << report.triangles << " triangles, " << flagged << " sharp-region faces, " << report.sharp_edges
                << " sharp edges)\n";
      return;
    }
    progress.status("reading " + args->input);
    std::vector<whet::LoadedModel> models;
    models.push_back(load_nonempty(args->input, args->weld));
    if (!args->other.empty()) {
      progress.status("reading " + args->other);
      models.push_back(load_nonempty(args->other, args->weld));
    }
    std::vector<std::filesystem::path> inputs;
    for (const auto& m : models) inputs.insert(inputs.end(), m.inputs.begin(), m.inputs.end());
    std::optional<whet::LoadedModel> gt;
    if (!args->against.empty()) {
      progress.status("reading " + args->against);
      gt = load_nonempty(args->against, args->weld);
      inputs.insert(inputs.end(), gt->inputs.begin(), gt->inputs.end());
    }
    whet::app::check_outputs(out, inputs);

    std::vector<whet::MeshSoup> soups;
    for (const auto& m : models) soups.push_back(m.complex.to_soup());
    std::vector<whet::RenderModel> panels;
    const whet::MeshSoup gt_soup = gt ? gt->complex.to_soup() : whet::MeshSoup{};
    for (std::size_t i = 0; i < models.size(); ++i) {
      whet::RenderModel p;
      p.mesh = &soups[i];
      p.materials = material_colors(models[i]);
      if (gt) {
        progress.status("measuring distances to " + args->against);
        p.vertex_error = whet::distances_to_mesh(soups[i], gt_soup, args->threads);
      }
      panels.push_back(std::move(p));
    }
    whet::RenderReport report;
    const whet::RgbImage image = render_to_png(panels, opts, out, args->output, progress, report);
    std::cout << "wrote " << args->output << " (" << image.width << "x" << image.height << ", "
              << report.triangles << " triangles, " << report.sharp_edges << " sharp edges";
    if (gt)
      std::cout << ", distance to " << args->against << " from " << whet::format_number(report.error_min) << " to "
                << whet::format_number(report.error_max);
    std::cout << ")\n";
  });
});

}  // namespace
