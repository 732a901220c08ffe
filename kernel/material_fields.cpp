#include "kernel/material_fields.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "kernel/errors.h"
#include "kernel/signed_distance.h"

namespace whet {

MeshSoup material_boundary(const MeshSoup& soup, const std::string& material) {
  MeshSoup part;
  part.positions = soup.positions;
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const PatchInfo& info = soup.patches[std::size_t(soup.triangle_patch[t])];
    const Tri& tri = soup.triangles[t];
    if (info.back_material == material && info.front_material != material) part.triangles.push_back(tri);
    else if (info.front_material == material && info.back_material != material)
      part.triangles.push_back(Tri{tri[0], tri[2], tri[1]});
  }
  if (part.triangles.empty()) throw InvalidInput("material '" + material + "' has no triangles");
  return part;
}

std::vector<std::string> material_priority(const MeshSoup& soup) {
  std::vector<std::string> mats;
  for (const PatchInfo& p : soup.patches)
    for (const std::string& m : {p.back_material, p.front_material})
      if (m != "outside" && std::find(mats.begin(), mats.end(), m) == mats.end()) mats.push_back(m);
  for (std::size_t pass = 0; pass < mats.size(); ++pass) {
    bool changed = false;
    for (const PatchInfo& p : soup.patches) {
      if (p.front_material == "outside" || p.back_material == "outside") continue;
      const auto f = std::find(mats.begin(), mats.end(), p.front_material);
      const auto b = std::find(mats.begin(), mats.end(), p.back_material);
      if (f == mats.end() || b == mats.end() || f < b) continue;
      const std::string front = *f;  // move the front material just before the back one
      mats.erase(f);
      mats.insert(std::find(mats.begin(), mats.end(), p.back_material), front);
      changed = true;
    }
    if (!changed) break;
  }
  return mats;
}

MaterialFields material_distance_fields(const MeshSoup& soup, const std::vector<std::string>& materials,
                                        const GridSpec& spec) {
  MaterialFields out;
  LabelGrid& labels = out.labels;
  labels.spec = spec;
  labels.material_names = {"outside"};
  labels.material_names.insert(labels.material_names.end(), materials.begin(), materials.end());
  labels.labels.assign(spec.num_nodes(), 0);
  out.fields.resize(materials.size() + 1);
  // Smallest signed distance of the materials sampled so far, per node.
  std::vector<double> earlier(spec.num_nodes(), std::numeric_limits<double>::infinity());
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const ScalarGrid d = signed_distance_grid(material_boundary(soup, materials[m]), spec);
    ScalarGrid& field = out.fields[m + 1];
    field.spec = spec;
    field.values.resize(spec.num_nodes());
    for (std::size_t i = 0; i < spec.num_nodes(); ++i) {
      field.values[i] = std::max(d.values[i], -earlier[i]);
      // A node exactly on a boundary (d == 0: a face on a grid plane) joins the material, so
      // two materials that share a face aligned with the grid get no "outside" layer between them.
      if (labels.labels[i] == 0 && d.values[i] <= 0.0) labels.labels[i] = static_cast<std::int32_t>(m + 1);
      earlier[i] = std::min(earlier[i], d.values[i]);
    }
  }
  out.fields[0].spec = spec;
  out.fields[0].values.resize(spec.num_nodes());
  for (std::size_t i = 0; i < spec.num_nodes(); ++i) out.fields[0].values[i] = -earlier[i];
  return out;
}

}  // namespace whet
