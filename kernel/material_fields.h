#pragma once
// Per-material signed-distance fields of a labelled triangle soup, for resampling a
// multi-material mesh with the multi-material extractors (extract_multi_material,
// surface_nets_multi_label). Used by `whet sample MESH` and the other-samplers sweep.
#include <string>
#include <vector>

#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/mesh_soup.h"

namespace whet {

/// The triangles of `soup` that bound `material`: those of every patch with the material
/// on exactly one side, oriented with the material behind them (flipped where it is the
/// front material), so a closed material gives an outward-oriented closed surface.
/// Positions are copied whole (indices unchanged). Pre-condition: soup.labelled().
/// Throws InvalidInput when no triangle bounds the material.
MeshSoup material_boundary(const MeshSoup& soup, const std::string& material);

/// The materials of a labelled soup other than "outside", in the priority order that gives
/// its interfaces back with their own orientation: the multi-material extractors put the
/// earlier material in front of an interface (label a < b: front = a), so for every patch
/// front|back between two materials the front one is moved before the back one; otherwise
/// the order of first use (patch order, back material first). Cyclic interface
/// orientations (a|b, b|c, c|a) cannot all be kept: the order then stops after
/// materials.size() passes. Empty for an unlabelled soup.
std::vector<std::string> material_priority(const MeshSoup& soup);

/// Node labels and one field per label for the extractors' field overloads.
struct MaterialFields {
  LabelGrid labels;               ///< label 0 = "outside", label m + 1 = materials[m]
  std::vector<ScalarGrid> fields; ///< fields[l] < 0 inside label l's region (lengths in model units)
};

/// Samples the materials of a labelled soup on `spec`. `materials` is the priority order:
/// where several materials' boundaries claim a node (overlaps, or the sign noise of two
/// surfaces that coincide along an interface), the earlier material wins. Material m's field
/// is max(d_m, -min_{k < m} d_k) with d the signed distance to material_boundary() (so
/// it is positive inside an earlier material), and the outside field is -min_k d_k. A node
/// is labelled with the first material whose d is negative or zero there (a node on a face
/// that lies on a grid plane belongs to the material, so two materials sharing such a face
/// have no outside layer between them). Memory: one double per
/// node per label. Throws InvalidInput for a material without triangles or a bad grid.
MaterialFields material_distance_fields(const MeshSoup& soup, const std::vector<std::string>& materials,
                                        const GridSpec& spec);

}  // namespace whet
