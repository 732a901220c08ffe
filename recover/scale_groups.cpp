#include "recover/scale_groups.h"

#include <algorithm>
#include <string>

#include "kernel/components.h"
#include "kernel/errors.h"

namespace whet {

namespace {
// A component needs this many faces to start a scale group of its own.
constexpr std::size_t kMinFacesForScaleGroup = 20;
}  // namespace

ScaleGroups scale_groups(const PatchComplex& complex, double max_ratio) {
  const ComponentScales c = component_scales(complex);
  // Group starts from the components big enough to have a scale of their own, finest
  // first; a group spans at most max_ratio. (Fragments, e.g. the single triangles of an
  // unwelded soup, join the group of their scale and never start one.)
  std::vector<double> scales;
  for (std::size_t k = 0; k < c.mean_edge.size(); ++k)
    if (c.faces[k] >= kMinFacesForScaleGroup && c.mean_edge[k] > 0.0) scales.push_back(c.mean_edge[k]);
  std::sort(scales.begin(), scales.end());
  std::vector<double> group_start;  // smallest mean edge of each group
  for (const double s : scales)
    if (group_start.empty() || s > max_ratio * group_start.back()) group_start.push_back(s);
  ScaleGroups g;
  g.group_of_point.assign(c.component_of_point.size(), -1);
  if (group_start.empty()) group_start.push_back(0.0);
  std::vector<std::int32_t> group_of_component(c.mean_edge.size(), 0);
  std::vector<double> sum(group_start.size(), 0.0), count(group_start.size(), 0.0);
  for (std::size_t k = 0; k < c.mean_edge.size(); ++k) {
    const auto it = std::upper_bound(group_start.begin(), group_start.end(), c.mean_edge[k]);
    const auto gk = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - group_start.begin() - 1));
    group_of_component[k] = static_cast<std::int32_t>(gk);
    sum[gk] += c.mean_edge[k] * static_cast<double>(c.faces[k]);
    count[gk] += static_cast<double>(c.faces[k]);
  }
  for (std::size_t p = 0; p < g.group_of_point.size(); ++p)
    if (c.component_of_point[p] >= 0)
      g.group_of_point[p] = group_of_component[static_cast<std::size_t>(c.component_of_point[p])];
  for (std::size_t k = 0; k < group_start.size(); ++k) g.mean_edge.push_back(count[k] > 0.0 ? sum[k] / count[k] : 0.0);
  return g;
}

ScaleGroupPart extract_scale_group(const PatchComplex& complex, const ScaleGroups& groups,
                                   std::int32_t group) {
  ScaleGroupPart part;
  MeshSoup soup;
  std::vector<PointId> local(static_cast<std::size_t>(complex.points_size()), kInvalid);
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (groups.group_of_point[static_cast<std::size_t>(p)] == group) {
      local[static_cast<std::size_t>(p)] = static_cast<PointId>(soup.positions.size());
      soup.positions.push_back(complex.position(p));
      part.point_of.push_back(p);
    }
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    const auto label = static_cast<std::int32_t>(part.patch_of.size());
    bool any = false;
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      if (local[static_cast<std::size_t>(t[0])] == kInvalid) continue;  // (a component is whole)
      soup.triangles.push_back({local[static_cast<std::size_t>(t[0])], local[static_cast<std::size_t>(t[1])],
                                local[static_cast<std::size_t>(t[2])]});
      soup.triangle_patch.push_back(label);
      any = true;
    }
    if (any) {
      soup.patches.push_back(PatchInfo{m.name, m.front_material, m.back_material});
      part.patch_of.push_back(i);
    }
  }
  part.complex = PatchComplex::from_soup(soup);
  if (part.complex.num_patches() != static_cast<PatchId>(part.patch_of.size()))
    throw TopologyError("extract_scale_group: group " + std::to_string(group) + " rebuilt into " +
                        std::to_string(part.complex.num_patches()) + " patches instead of " +
                        std::to_string(part.patch_of.size()));
  return part;
}

PatchComplex join_scale_groups(const PatchComplex& original, const std::vector<ScaleGroupPart>& parts,
                               std::vector<PointId>* point_offset) {
  MeshSoup soup;
  for (PatchId i = 0; i < original.num_patches(); ++i) {
    const PatchMesh& m = original.patch(i);
    soup.patches.push_back(PatchInfo{m.name, m.front_material, m.back_material});
  }
  // Triangles in patch order, so that the rebuilt patches come in the original's order.
  std::vector<std::vector<std::pair<Tri, std::int32_t>>> by_patch(static_cast<std::size_t>(original.num_patches()));
  if (point_offset) point_offset->clear();
  for (const ScaleGroupPart& part : parts) {
    const auto base = static_cast<PointId>(soup.positions.size());
    if (point_offset) point_offset->push_back(base);
    const PatchComplex& c = part.complex;
    for (PointId p = 0; p < c.points_size(); ++p) soup.positions.push_back(c.position(p));
    for (PatchId i = 0; i < c.num_patches(); ++i) {
      const PatchMesh& m = c.patch(i);
      const PatchId target = part.patch_of[static_cast<std::size_t>(i)];
      for (FaceId f = 0; f < m.faces_size(); ++f) {
        if (m.is_deleted_face(f)) continue;
        const Tri t = m.face_points(f);
        by_patch[static_cast<std::size_t>(target)].push_back({Tri{t[0] + base, t[1] + base, t[2] + base}, target});
      }
    }
  }
  std::size_t faces = 0;
  for (const auto& list : by_patch)
    for (const auto& [t, label] : list) {
      soup.triangles.push_back(t);
      soup.triangle_patch.push_back(label);
      ++faces;
    }
  BuildReport build;
  PatchComplex joined = PatchComplex::from_soup(soup, &build);
  if (joined.num_patches() != original.num_patches() || static_cast<std::size_t>(joined.num_faces()) != faces)
    throw TopologyError("join_scale_groups: the recovered parts rebuilt into " +
                        std::to_string(joined.num_patches()) + " patches / " +
                        std::to_string(joined.num_faces()) + " faces instead of " +
                        std::to_string(original.num_patches()) + " / " + std::to_string(faces));
  return joined;
}

}  // namespace whet
