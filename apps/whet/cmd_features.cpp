// `whet features MESH [--angle DEG] -o EDGES.obj`: the sharp edges (turn above DEG,
// default acos(0.75) = 41.41 degrees) and non-manifold edges of a mesh, chained into OBJ
// `l` polylines, for viewing and comparison. The mesh is welded on exactly equal
// coordinates first (docs/quality.md).
#include <cstdio>
#include <iostream>
#include <memory>
#include <unordered_map>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/feature_edges.h"
#include "kernel/quality_metrics.h"

namespace {

struct FeaturesArgs {
  std::string input, output;
  double angle_deg = whet::default_sharp_angle_deg();
  bool no_nonmanifold = false;
};

std::string polylines_obj(const whet::MeshSoup& soup, const std::vector<std::vector<whet::PointId>>& lines,
                          const std::string& source, const std::vector<whet::FeatureEdge>& edges,
                          double angle_deg) {
  std::string out = "# whet features of " + source + "\n";
  char buf[128];
  std::snprintf(buf, sizeof buf, "# %zu edges (turn > %.4f deg or non-manifold) in %zu polylines\n",
                edges.size(), angle_deg, lines.size());
  out += buf;
  std::unordered_map<whet::PointId, std::size_t> index;  // soup point -> OBJ vertex (1-based)
  for (const auto& line : lines)
    for (whet::PointId p : line) {
      if (index.count(p)) continue;
      index.emplace(p, index.size() + 1);
      const whet::Vec3& x = soup.positions[static_cast<std::size_t>(p)];
      std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", x.x(), x.y(), x.z());
      out += buf;
    }
  for (const auto& line : lines) {
    out += "l";
    for (whet::PointId p : line) out += " " + std::to_string(index.at(p));
    out += "\n";
  }
  return out;
}

const bool registered = whet::app::register_command("features", [](CLI::App& root) {
  auto args = std::make_shared<FeaturesArgs>();
  auto* sub = root.add_subcommand("features", "Write the sharp and non-manifold edges of a mesh as OBJ polylines");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl)")->required();
  sub->add_option("--angle", args->angle_deg, "Sharp when the turn exceeds DEG (default 41.41 = acos 0.75)")
      ->check(CLI::Range(0.0, 180.0));
  sub->add_flag("--no-nonmanifold", args->no_nonmanifold, "Leave out edges with 3+ faces");
  whet::app::add_output_option(sub, args->output);
  sub->callback([args] {
    const std::filesystem::path out_path(args->output);
    if (out_path.extension() != ".obj")
      throw whet::IoError(args->output, 0, "the output of `whet features` is an OBJ file (.obj)");
    const whet::MeshSoup soup = whet::weld_exact(whet::read_mesh(args->input));
    whet::app::check_outputs(args->output, {args->input});
    whet::FeatureEdgeOptions opts;
    opts.angle_deg = args->angle_deg;
    opts.include_nonmanifold = !args->no_nonmanifold;
    const auto edges = whet::feature_edges(soup, opts);
    const auto lines = whet::chain_polylines(edges);
    std::size_t nonmanifold = 0;
    for (const auto& e : edges) nonmanifold += e.nonmanifold() ? 1 : 0;
    whet::write_file_atomically(args->output, polylines_obj(soup, lines, args->input, edges, args->angle_deg));
    std::cout << edges.size() << " sharp edges (" << nonmanifold << " non-manifold) in " << lines.size()
              << " polylines, total length " << whet::total_length(soup, edges) << "\n";
  });
});

}  // namespace
