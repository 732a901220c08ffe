#include "io/model_io.h"

#include <set>

#include "kernel/errors.h"

namespace whet {

namespace {

std::vector<MaterialSpec> materials_of(const MeshSoup& soup, const ReadInfo& info) {
  std::vector<MaterialSpec> out;
  std::set<std::string> seen;
  for (const auto& p : soup.patches)
    for (const auto& m : {p.back_material, p.front_material}) {
      if (m == "outside" || !seen.insert(m).second) continue;
      MaterialSpec spec;
      spec.name = m;
      auto it = info.material_colors.find(m);
      if (it != info.material_colors.end()) spec.color = it->second;
      out.push_back(spec);
    }
  return out;
}

}  // namespace

LoadedModel load_model(const std::filesystem::path& path, const LoadOptions& options) {
  LoadedModel model;
  MeshSoup soup;
  double tol = 0.0;
  if (is_scene_path(path)) {
    model.scene = load_scene(path);
    model.inputs.push_back(path);
    model.format = "scene";
    soup = read_scene_meshes(*model.scene, &model.inputs, &model.warnings);
    model.materials = model.scene->materials;
    tol = model.scene->weld_tolerance_rel;
  } else {
    ReadInfo info;
    soup = read_mesh(path, &info);
    model.inputs = info.files;
    model.warnings = info.warnings;
    model.format = mesh_format_name(info.format) + (info.encoding == "ascii" || info.encoding.empty()
                                                        ? std::string(info.format == MeshFormat::Obj || info.format == MeshFormat::Off ? "" : " ascii")
                                                        : " " + info.encoding);
    model.materials = materials_of(soup, info);
  }
  if (options.weld_tolerance_rel) tol = *options.weld_tolerance_rel;
  if (soup.triangles.empty()) return model;  // implicit-only scene
  model.weld = weld(soup, WeldOptions{tol});
  model.weld.point_map.clear();
  model.weld.point_map.shrink_to_fit();
  model.complex = PatchComplex::from_soup(soup, &model.build);
  const BuildReport& b = model.build;
  const std::string file = path.string() + ": ";
  if (b.dropped_degenerate > 0)
    model.warnings.push_back(file + std::to_string(b.dropped_degenerate) +
                             " degenerate triangles (repeated corner or zero area) were dropped");
  if (b.split_collinear > 0)
    model.warnings.push_back(file + std::to_string(b.split_collinear) +
                             " zero-area triangles of three collinear points were removed by splitting the "
                             "triangles on their long edge (no slit left)");
  if (b.dropped_duplicate > 0)
    model.warnings.push_back(file + std::to_string(b.dropped_duplicate) +
                             " duplicated triangles (same three points) were dropped");
  if (b.orientation_cuts > 0)
    model.warnings.push_back(file + std::to_string(b.orientation_cuts) +
                             " edges join triangles of opposite orientation; the mesh was cut there "
                             "into separate patches (faces are never flipped)");
  return model;
}

std::vector<std::string> save_model(const std::filesystem::path& path, const PatchComplex& complex,
                                    const SaveOptions& options) {
  MeshWriteOptions write = options.write;
  for (const auto& m : options.materials)
    if (m.color && !write.material_colors.count(m.name)) write.material_colors[m.name] = *m.color;
  return write_mesh(path, complex.to_soup(), write);
}

std::vector<std::filesystem::path> sidecar_outputs(const std::filesystem::path& path) {
  if (mesh_format_from_extension(path) == MeshFormat::Obj) {
    std::filesystem::path mtl = path;
    mtl.replace_extension(".mtl");
    return {mtl};
  }
  return {};
}

}  // namespace whet
