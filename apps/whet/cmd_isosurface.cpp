// `whet isosurface VOLUME --iso V -o OUT` and `whet isosurface VOLUME --material LO:HI:NAME
// ... -o OUT` [--method mc|surface-nets]: a CAE density field or distance volume (.vtk, .npy,
// .raw/.json) to a mesh by marching cubes (or surface nets), or to a multi-material surface
// (one band of values per material) by multi-material extraction (or multi-label surface
// nets). docs/sampling.md.
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/mesh_io.h"
#include "io/volume_io.h"
#include "kernel/cell_relaxation.h"
#include "kernel/errors.h"
#include "kernel/marching_cubes.h"
#include "kernel/multi_material.h"
#include "kernel/surface_nets.h"

namespace {

struct IsoArgs {
  std::string input, output, encoding = "binary", inside = "above";
  std::string method = "mc";  ///< "mc" or "surface-nets"
  std::optional<double> iso;
  std::vector<std::string> materials;
  bool rounded = false;
  int relax_iterations = 10;
  bool quiet = false;
};

struct Band {
  double lo, hi;
  std::string name;
};

double parse_bound(const std::string& s, const std::string& whole) {
  if (s == "inf" || s == "+inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty() || std::isnan(v))
    throw whet::InvalidInput("--material " + whole + ": '" + s + "' is not a number (or inf, -inf)");
  return v;
}

// "LO:HI:NAME" -> a band [LO, HI) of values that is material NAME.
Band parse_band(const std::string& text) {
  const auto a = text.find(':');
  const auto b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos) throw whet::InvalidInput("--material " + text + ": expected LO:HI:NAME");
  Band band{parse_bound(text.substr(0, a), text), parse_bound(text.substr(a + 1, b - a - 1), text), text.substr(b + 1)};
  if (!(band.lo < band.hi)) throw whet::InvalidInput("--material " + text + ": LO must be below HI");
  if (band.name.empty() || band.name == "outside" || band.name.find_first_of(" \t|") != std::string::npos)
    throw whet::InvalidInput("--material " + text + ": NAME must be non-empty, not 'outside', without blanks or '|'");
  return band;
}

// Labels (0 = no band, else 1 + the first band containing the value) and one field per
// label, negative inside it, for vertex placement: a band's field is max(lo - v, v - hi),
// the outside's is minus the smallest band field.
whet::MeshSoup extract_bands(const whet::ScalarGrid& volume, const std::vector<Band>& bands, bool rounded,
                             int iterations, bool surface_nets, std::size_t* patches) {
  whet::LabelGrid labels;
  labels.spec = volume.spec;
  labels.material_names = {"outside"};
  for (const Band& b : bands) labels.material_names.push_back(b.name);
  const std::size_t n = volume.values.size();
  labels.labels.assign(n, 0);
  std::vector<whet::ScalarGrid> fields(bands.size() + 1);
  for (auto& f : fields) {
    f.spec = volume.spec;
    f.values.assign(n, 0.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double v = volume.values[i];
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < bands.size(); ++b) {
      // Infinite bounds: the distance to the finite one only.
      const double below = std::isfinite(bands[b].lo) ? bands[b].lo - v : -std::numeric_limits<double>::max();
      const double above = std::isfinite(bands[b].hi) ? v - bands[b].hi : -std::numeric_limits<double>::max();
      double f = std::max(below, above);
      if (f == -std::numeric_limits<double>::max()) f = -1.0;  // (-inf, inf): everything
      fields[b + 1].values[i] = f;
      if (labels.labels[i] == 0 && v >= bands[b].lo && v < bands[b].hi) labels.labels[i] = std::int32_t(b + 1);
      smallest = std::min(smallest, f);
    }
    fields[0].values[i] = -smallest;
  }
  whet::MultiMaterialOptions opt;
  opt.rounded = rounded;
  opt.relax_iterations = iterations;
  whet::MeshSoup soup =
      surface_nets ? whet::surface_nets_multi_label(labels, fields, opt) : whet::extract_multi_material(labels, fields, opt);
  *patches = soup.patches.size();
  return soup;
}

const bool registered = whet::app::register_command("isosurface", [](CLI::App& root) {
  auto* sub = root.add_subcommand("isosurface", "Extract an iso-surface (or material bands) from a volume file");
  auto args = std::make_shared<IsoArgs>();
  sub->add_option("volume", args->input, "Volume file: .vtk (STRUCTURED_POINTS), .npy, .raw/.json (raw + sidecar)")
      ->required();
  whet::app::add_output_option(sub, args->output);
  sub->add_option("--iso", args->iso, "Iso-value of the surface");
  sub->add_option("--inside", args->inside,
                  "Which side of the iso-value is material: above (density, default) or below (signed distance)")
      ->check(CLI::IsMember({"above", "below"}));
  sub->add_option("--material", args->materials,
                  "LO:HI:NAME: values in [LO, HI) are material NAME (repeatable; LO/HI may be inf, -inf); "
                  "gives one patch per pair of touching materials")
      ->type_name("LO:HI:NAME");
  sub->add_option("--method", args->method,
                  "Extractor: mc (marching cubes, default) or surface-nets (dual: one vertex per cell patch)")
      ->check(CLI::IsMember({"mc", "surface-nets"}));
  sub->add_flag("--rounded", args->rounded, "Relax vertices inside their cells (rounded edges, Fig. 1a)");
  sub->add_option("--relax-iterations", args->relax_iterations, "Relaxation steps with --rounded")
      ->check(CLI::Range(0, 1000));
  whet::app::add_encoding_option(sub, args->encoding);
  sub->add_flag("-q,--quiet", args->quiet, "No summary line");

  sub->callback([args] {
    const auto t0 = std::chrono::steady_clock::now();
    if (args->iso && !args->materials.empty())
      throw whet::InvalidInput("isosurface: give either --iso or --material bands, not both");
    if (!args->iso && args->materials.empty())
      throw whet::InvalidInput("isosurface: give --iso V (or --material LO:HI:NAME bands)");
    if (args->iso && !std::isfinite(*args->iso)) throw whet::InvalidInput("isosurface: --iso must be finite");
    std::vector<Band> bands;
    for (const auto& m : args->materials) {
      bands.push_back(parse_band(m));
      for (std::size_t b = 0; b + 1 < bands.size(); ++b)
        if (bands[b].name == bands.back().name)
          throw whet::InvalidInput("--material " + m + ": material '" + bands.back().name + "' given twice");
    }
    whet::app::check_outputs(args->output, {args->input});
    const whet::ScalarGrid volume = whet::read_volume(args->input);
    whet::MeshSoup soup;
    std::string method;
    const bool nets = args->method == "surface-nets";
    if (args->iso) {
      whet::ScalarGrid field = volume;
      double iso = *args->iso;
      if (args->inside == "above") {  // marching_cubes takes inside = below: negate
        for (double& v : field.values) v = -v;
        iso = -iso;
      }
      soup = nets ? whet::surface_nets(field, iso) : whet::marching_cubes(field, iso);
      if (args->rounded) whet::relax_in_cells(soup, volume.spec, args->relax_iterations);
      method = std::string(nets ? "surface nets" : "marching cubes") + " at " + std::to_string(*args->iso) +
               " (inside " + args->inside + ")";
    } else {
      std::size_t patches = 0;
      soup = extract_bands(volume, bands, args->rounded, args->relax_iterations, nets, &patches);
      method = std::string(nets ? "multi-label surface nets" : "multi-material extraction") + " of " +
               std::to_string(bands.size()) + " bands, " + std::to_string(patches) + " patches";
    }
    if (soup.triangles.empty())
      throw whet::InvalidInput(args->input + ": the surface is empty (no value crosses the iso-value or bands)");
    whet::MeshWriteOptions wo;
    wo.encoding = whet::app::parse_encoding(args->encoding);
    const auto warnings = whet::write_mesh(args->output, soup, wo);
    whet::app::print_warnings(warnings);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!args->quiet)
      std::cout << args->output << ": " << soup.triangles.size() << " triangles, " << soup.positions.size()
                << " vertices; grid " << volume.spec.dims[0] << "x" << volume.spec.dims[1] << "x"
                << volume.spec.dims[2] << " nodes, spacing " << volume.spec.spacing << "; " << method
                << (args->rounded ? ", rounded" : "") << "; " << seconds << " s\n";
  });
});

}  // namespace
