#include "io/model_info.h"

#include "kernel/union_find.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace whet {

namespace {

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c) { return a.dot(b.cross(c)) / 6.0; }

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

ModelInfo describe_model(const LoadedModel& model, const std::string& file) {
  ModelInfo info;
  info.file = file;
  info.format = model.format;
  info.units = model.scene ? model.scene->units : "unitless";
  info.weld = model.weld;
  info.build = model.build;
  info.warnings = model.warnings;
  info.implicit_only = model.scene && model.scene->implicit_only();
  if (model.scene && model.scene->ground_truth.mesh) info.ground_truth_mesh = model.scene->ground_truth.mesh->string();
  const PatchComplex& c = model.complex;
  if (c.num_patches() == 0) return info;
  info.points = static_cast<std::size_t>(c.num_points());
  info.triangles = static_cast<std::size_t>(c.num_faces());
  for (PointId p = 0; p < c.points_size(); ++p)
    if (c.kind(p) == PointKind::Common) ++info.common_vertices;
  info.box = bounding_box(c);
  info.mean_edge_length = mean_edge_length(c);
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    ModelPatchSummary s;
    s.name = c.patch(i).name;
    s.front_material = c.patch(i).front_material;
    s.back_material = c.patch(i).back_material;
    s.topology = patch_topology(c, i);
    s.area = patch_area(c, i);
    s.signed_volume = signed_volume(c, i);
    info.patches.push_back(s);
  }

  // Shells over the labelled soup of the complex.
  const MeshSoup soup = c.to_soup();
  UnionFind uf(soup.positions.size());
  for (const auto& t : soup.triangles) {
    uf.unite(t[0], t[1]);
    uf.unite(t[0], t[2]);
  }
  std::unordered_map<std::uint64_t, int> edge_count;
  auto key = [](std::int32_t a, std::int32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  };
  for (const auto& t : soup.triangles)
    for (int k = 0; k < 3; ++k) ++edge_count[key(t[k], t[(k + 1) % 3])];
  std::map<std::int32_t, std::size_t> shell_of_root;
  std::vector<std::set<PatchId>> shell_patches;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Tri& t = soup.triangles[f];
    const std::int32_t r = uf.find(t[0]);
    auto [it, inserted] = shell_of_root.try_emplace(r, info.shells.size());
    if (inserted) {
      info.shells.push_back(ShellSummary{});
      info.shells.back().closed = true;
      shell_patches.emplace_back();
    }
    ShellSummary& s = info.shells[it->second];
    ++s.triangles;
    shell_patches[it->second].insert(soup.triangle_patch[f]);
    for (int k = 0; k < 3; ++k)
      if (edge_count[key(t[k], t[(k + 1) % 3])] == 1) s.closed = false;
    // Enclosed (material) volume: a triangle counts +1 for a material behind it and -1
    // for one in front, so an interface between two materials counts 0 for the shell.
    const PatchInfo& pi = soup.patches[static_cast<std::size_t>(soup.triangle_patch[f])];
    const double weight = (pi.back_material != "outside" ? 1.0 : 0.0) - (pi.front_material != "outside" ? 1.0 : 0.0);
    s.volume += weight * tet_volume(soup.positions[static_cast<std::size_t>(t[0])],
                                    soup.positions[static_cast<std::size_t>(t[1])],
                                    soup.positions[static_cast<std::size_t>(t[2])]);
  }
  info.all_closed = true;
  for (std::size_t i = 0; i < info.shells.size(); ++i) {
    info.shells[i].patches.assign(shell_patches[i].begin(), shell_patches[i].end());
    if (!info.shells[i].closed) {
      info.shells[i].volume = 0.0;
      info.all_closed = false;
    }
  }
  if (info.all_closed) {
    std::map<std::string, double> vol;
    for (const auto& p : info.patches) {
      if (p.back_material != "outside") vol[p.back_material] += p.signed_volume;
      if (p.front_material != "outside") vol[p.front_material] -= p.signed_volume;
    }
    for (const auto& [m, v] : vol) info.material_volumes.push_back({m, v});
  }
  return info;
}

nlohmann::json model_info_json(const ModelInfo& info) {
  using nlohmann::json;
  json j;
  j["file"] = info.file;
  j["format"] = info.format;
  j["units"] = info.units;
  j["implicit_only"] = info.implicit_only;
  if (!info.ground_truth_mesh.empty()) j["ground_truth_mesh"] = info.ground_truth_mesh;
  j["points"] = info.points;
  j["triangles"] = info.triangles;
  j["common_vertices"] = info.common_vertices;
  j["weld"] = {{"input_points", info.weld.input_points},
               {"merged_points", info.weld.merged_points},
               {"tolerance_abs", info.weld.tolerance_abs}};
  j["input"] = {{"triangles", info.build.input_triangles},
                {"nonmanifold_edges", info.build.nonmanifold_edges},
                {"nonmanifold_vertices", info.build.nonmanifold_vertices},
                {"dropped_degenerate", info.build.dropped_degenerate},
                {"dropped_duplicate", info.build.dropped_duplicate},
                {"split_collinear", info.build.split_collinear},
                {"orientation_cuts", info.build.orientation_cuts},
                {"unused_points", info.build.unused_points}};
  if (!info.box.empty())
    j["bounding_box"] = {{"min", {info.box.min.x(), info.box.min.y(), info.box.min.z()}},
                         {"max", {info.box.max.x(), info.box.max.y(), info.box.max.z()}},
                         {"diagonal", info.box.diagonal()}};
  j["mean_edge_length"] = info.mean_edge_length;
  j["patches"] = json::array();
  for (const auto& p : info.patches) {
    json q = {{"name", p.name},
              {"front", p.front_material},
              {"back", p.back_material},
              {"vertices", p.topology.vertices},
              {"edges", p.topology.edges},
              {"triangles", p.topology.faces},
              {"boundary_loops", p.topology.boundary_loops},
              {"components", p.topology.components},
              {"euler_characteristic", p.topology.euler_characteristic},
              {"closed", p.topology.closed()},
              {"area", p.area}};
    q["genus"] = p.topology.closed() && p.topology.genus >= 0 ? json(p.topology.genus) : json(nullptr);
    q["volume"] = p.topology.closed() ? json(p.signed_volume) : json(nullptr);
    j["patches"].push_back(q);
  }
  j["shells"] = json::array();
  for (const auto& s : info.shells)
    j["shells"].push_back({{"triangles", s.triangles},
                           {"patches", s.patches},
                           {"closed", s.closed},
                           {"volume", s.closed ? json(s.volume) : json(nullptr)}});
  j["material_volumes"] = json::object();
  for (const auto& m : info.material_volumes) j["material_volumes"][m.material] = m.volume;
  j["warnings"] = info.warnings;
  return j;
}

std::string model_info_text(const ModelInfo& info) {
  std::string o;
  o += "model: " + info.file + " (" + info.format + ")\n";
  if (info.implicit_only) {
    o += "implicit-only scene: no mesh to describe (sample it with `whet sample`)\n";
    if (!info.ground_truth_mesh.empty()) o += "ground truth mesh: " + info.ground_truth_mesh + "\n";
    return o;
  }
  o += "units: " + info.units + "\n";
  o += "points: " + std::to_string(info.points) + " (input " + std::to_string(info.weld.input_points) + ", welded " +
       std::to_string(info.weld.merged_points) + ", tolerance " + fmt(info.weld.tolerance_abs) + ")\n";
  o += "triangles: " + std::to_string(info.triangles) + " (input " + std::to_string(info.build.input_triangles) +
       ", dropped " + std::to_string(info.build.dropped_degenerate) + " degenerate and " +
       std::to_string(info.build.dropped_duplicate) + " duplicate; " +
       (info.build.split_collinear > 0
            ? std::to_string(info.build.split_collinear) + " collinear split (kernel/collinear_split.h); "
            : std::string()) +
       std::to_string(info.build.orientation_cuts) + " orientation cuts" + ")\n";
  o += "input union: " + std::to_string(info.build.nonmanifold_edges) + " non-manifold edges, " +
       std::to_string(info.build.nonmanifold_vertices) + " non-manifold vertices\n";
  o += "common vertices: " + std::to_string(info.common_vertices) + "\n";
  if (!info.box.empty())
    o += "bounding box: [" + fmt(info.box.min.x()) + " " + fmt(info.box.min.y()) + " " + fmt(info.box.min.z()) + "] - [" +
         fmt(info.box.max.x()) + " " + fmt(info.box.max.y()) + " " + fmt(info.box.max.z()) + "], diagonal " +
         fmt(info.box.diagonal()) + "\n";
  o += "mean edge length: " + fmt(info.mean_edge_length) + "\n";
  o += "patches: " + std::to_string(info.patches.size()) + "\n";
  for (std::size_t i = 0; i < info.patches.size(); ++i) {
    const auto& p = info.patches[i];
    o += "  [" + std::to_string(i) + "] " + p.name + "  front=" + p.front_material + " back=" + p.back_material +
         "  V=" + std::to_string(p.topology.vertices) + " T=" + std::to_string(p.topology.faces) +
         " loops=" + std::to_string(p.topology.boundary_loops) + " chi=" + std::to_string(p.topology.euler_characteristic);
    if (p.topology.closed())
      o += p.topology.genus >= 0 ? " genus=" + std::to_string(p.topology.genus) : std::string(" genus=?");
    o += p.topology.closed() ? " closed volume=" + fmt(p.signed_volume) : std::string(" open");
    o += "\n";
  }
  o += "shells: " + std::to_string(info.shells.size()) + "\n";
  for (std::size_t i = 0; i < info.shells.size(); ++i) {
    const auto& s = info.shells[i];
    o += "  (" + std::to_string(i) + ") T=" + std::to_string(s.triangles) + " patches=" + std::to_string(s.patches.size()) +
         (s.closed ? " closed volume=" + fmt(s.volume) : std::string(" open")) + "\n";
  }
  for (const auto& m : info.material_volumes) o += "material volume: " + m.material + " = " + fmt(m.volume) + "\n";
  for (const auto& w : info.warnings) o += "warning: " + w + "\n";
  return o;
}

}  // namespace whet
