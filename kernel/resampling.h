#pragma once
// A model sampled again on a regular grid and extracted, the way every input of the
// project's measurements is made: an implicit scene as the quality harness and
// `whet sample SCENE` sample it (labels on the grid, the exact label function), and a
// labelled mesh as the other-samplers sweep does (mesh -> signed distance -> extractor;
// bench/sampler_variants, bench/other_samplers.sh). Tests that reproduce one of those
// inputs call these, so they measure exactly what the harness or the sweep measured.
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/mesh_soup.h"

namespace whet {

/// Which extractor turns the grid into triangles.
enum class GridExtractor {
  MarchingCubes,  ///< marching_cubes / extract_multi_material (primal: vertices on grid edges)
  SurfaceNets,    ///< surface_nets / surface_nets_multi_label (dual: one vertex per cell)
};

struct ResamplingOptions {
  GridExtractor extractor = GridExtractor::MarchingCubes;
  /// Rounded sampling (Fig. 1a, docs/sampling.md): the extracted vertices relaxed inside
  /// their cells (MultiMaterialOptions::rounded; relax_in_cells with 10 iterations on a
  /// one-material mesh).
  bool rounded = false;
};

/// `scene` sampled on grid_for_bounds(scene_bounds(scene), cells, margin_cells): node
/// labels, then the multi-material extractor with the scene's exact label function (its
/// crossings bisected on the surface). The quality harness's variants mc64 / rounded64 /
/// sn64 are cells 64 with the three extractor settings (noise64 adds add_gaussian_noise
/// with seed 1). Pre-condition: a bounded scene (throws InvalidInput otherwise).
MeshSoup resample_scene(const ImplicitScene& scene, int cells, const ResamplingOptions& options = {},
                        int margin_cells = 2);

/// One signed-distance field (negative inside, on `grid`) extracted at 0 as the one patch
/// `patch` by options.extractor, relaxed in the cells when options.rounded (10 iterations,
/// as `whet sample --rounded`). Used by resample_labelled_mesh for one material and by
/// `whet sample` for unlabelled meshes.
MeshSoup extract_field(const ScalarGrid& field, const GridSpec& grid, const PatchInfo& patch,
                       const ResamplingOptions& options = {});

/// The labelled mesh `mesh` sampled on `grid` and extracted again. One material: the
/// signed distance to its boundary (material_boundary) and the one-patch extractor, the
/// patch named "outside|MATERIAL"; several: per-material fields in material_priority()
/// order and the multi-material extractor (as `whet sample MESH` samples several
/// materials). Lengths in model units. Pre-condition: mesh.labelled() with at least one
/// material (throws InvalidInput otherwise). The result is empty when the grid is too
/// coarse for the model.
MeshSoup resample_labelled_mesh(const MeshSoup& mesh, const GridSpec& grid, const ResamplingOptions& options = {});

}  // namespace whet
