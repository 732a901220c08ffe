#pragma once
// Models made of shells of very different sizes (a screw meshed at 0.1 mm beside a housing
// meshed at 5 mm): every parameter of the method is relative to the mean edge length, and
// no single mean edge fits both, so the connected components are grouped by their own
// mean edge and each group is recovered with its own parameters (ours; the paper assumes
// one sampling density). See docs/decisions.md.
#include <cstdint>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// Connected components grouped by scale: `group_of_point[p]` is the group of point p
/// (-1 for unused points); groups are numbered from the finest (smallest mean edge).
struct ScaleGroups {
  std::vector<std::int32_t> group_of_point;
  std::vector<double> mean_edge;  ///< per group, model units
  std::int32_t count() const { return static_cast<std::int32_t>(mean_edge.size()); }
};

/// Sorts the connected components of at least 20 faces by mean edge length and starts a
/// new group whenever one's mean edge exceeds `max_ratio` (> 1) times the smallest of
/// the current group; smaller components join the group whose range holds their mean
/// edge (the finest below it). A complex with one scale gives one group. Group mean
/// edges are face-weighted over their components.
ScaleGroups scale_groups(const PatchComplex& complex, double max_ratio);

/// The sub-complex of one group: the faces whose points are in `group`, with patch infos
/// kept (patch i of the result comes from the i-th patch of `complex` that has faces in
/// the group: see `patch_of`). `point_of[q]` is the complex's point of sub-point q.
struct ScaleGroupPart {
  PatchComplex complex;
  std::vector<PatchId> patch_of;   ///< sub-patch -> patch of the whole complex
  std::vector<PointId> point_of;   ///< sub-point -> point of the whole complex
};
ScaleGroupPart extract_scale_group(const PatchComplex& complex, const ScaleGroups& groups,
                                   std::int32_t group);

/// Joins recovered parts back into one complex whose patch i is patch i of `original`
/// (names and materials kept); the parts' points are concatenated in part order.
/// `point_offset[k]` receives the first point of part k in the result. Throws
/// TopologyError when the parts do not rebuild into the original's patches (a bug).
PatchComplex join_scale_groups(const PatchComplex& original, const std::vector<ScaleGroupPart>& parts,
                               std::vector<PointId>* point_offset = nullptr);

}  // namespace whet
