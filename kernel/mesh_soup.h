#pragma once
// MeshSoup: the exchange format between readers, samplers, evaluators and the
// PatchComplex. An indexed triangle soup with optional per-triangle patch labels.
#include <string>
#include <vector>

#include "kernel/types.h"

namespace whet {

/// The name and the two side materials of a patch. The front side is the side the
/// triangle normal (counter-clockwise order) points into; a closed part with outward
/// normals has front = "outside" and back = the part's material.
struct PatchInfo {
  std::string name;
  std::string front_material = "outside";
  std::string back_material = "solid";
  friend bool operator==(const PatchInfo&, const PatchInfo&) = default;
};

/// An indexed triangle soup. `triangle_patch` is either empty (no labels: everything is
/// one label, patches are found by decomposition) or holds one index into `patches` per
/// triangle. Indices in `triangles` refer to `positions`.
struct MeshSoup {
  std::vector<Vec3> positions;
  std::vector<Tri> triangles;
  std::vector<std::int32_t> triangle_patch;
  std::vector<PatchInfo> patches;

  bool labelled() const { return !triangle_patch.empty(); }
};

}  // namespace whet
