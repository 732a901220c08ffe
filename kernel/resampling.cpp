#include "kernel/resampling.h"

#include <string>
#include <vector>

#include "kernel/cell_relaxation.h"
#include "kernel/errors.h"
#include "kernel/marching_cubes.h"
#include "kernel/material_fields.h"
#include "kernel/multi_material.h"
#include "kernel/signed_distance.h"
#include "kernel/surface_nets.h"

namespace whet {

MeshSoup resample_scene(const ImplicitScene& scene, int cells, const ResamplingOptions& options, int margin_cells) {
  const Bounds b = scene_bounds(scene);
  if (b.empty()) throw InvalidInput("resample_scene: the implicit scene is unbounded");
  const LabelGrid labels = sample_scene_labels(scene, grid_for_bounds(b.min, b.max, cells, margin_cells));
  MultiMaterialOptions opt;
  opt.rounded = options.rounded;
  opt.label_function = [&](const Vec3& p) { return scene.label_at(p); };
  return options.extractor == GridExtractor::SurfaceNets ? surface_nets_multi_label(labels, opt)
                                                         : extract_multi_material(labels, opt);
}

MeshSoup extract_field(const ScalarGrid& field, const GridSpec& grid, const PatchInfo& patch,
                       const ResamplingOptions& options) {
  MeshSoup out;
  if (options.extractor == GridExtractor::SurfaceNets) {
    SurfaceNetsOptions sn;
    sn.patch = patch;
    out = surface_nets(field, 0.0, sn);
  } else {
    MarchingCubesOptions mc;
    mc.patch = patch;
    out = marching_cubes(field, 0.0, mc);
  }
  if (options.rounded) relax_in_cells(out, grid, 10);
  return out;
}

MeshSoup resample_labelled_mesh(const MeshSoup& mesh, const GridSpec& grid, const ResamplingOptions& options) {
  if (!mesh.labelled()) throw InvalidInput("resample_labelled_mesh: the mesh has no material labels");
  const std::vector<std::string> materials = material_priority(mesh);
  if (materials.empty()) throw InvalidInput("resample_labelled_mesh: the mesh bounds no material");
  if (materials.size() == 1)
    return extract_field(signed_distance_grid(material_boundary(mesh, materials[0]), grid), grid,
                         PatchInfo{"outside|" + materials[0], "outside", materials[0]}, options);
  const MaterialFields f = material_distance_fields(mesh, materials, grid);
  MultiMaterialOptions opt;
  opt.rounded = options.rounded;
  const bool nets = options.extractor == GridExtractor::SurfaceNets;
  return nets ? surface_nets_multi_label(f.labels, f.fields, opt) : extract_multi_material(f.labels, f.fields, opt);
}

}  // namespace whet
