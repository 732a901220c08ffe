#pragma once
// Multi-material surface extraction from a grid of material labels: a non-manifold
// surface made of one patch per pair of materials that touch. Method and proofs:
// docs/multi-material.md (multi-material marching cubes with per-face segments and a
// junction point per cube, after Bloomenthal & Ferguson 1995 and Wu & Sullivan 2003).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/mesh_soup.h"

namespace whet {

struct MultiMaterialOptions {
  /// Treat every node beyond the grid as label 0 ("outside"), so a material touching the
  /// grid's border still gets a closed boundary (it closes 1e-3 cells beyond the border).
  /// false: surfaces are open where they meet the border.
  bool close_at_border = true;
  /// Crossing points on grid edges are kept at least this fraction of a cell away from
  /// the nodes, so no two points coincide. In (0, 0.5).
  double min_edge_fraction = 0.01;
  /// Optional exact label function (e.g. ImplicitScene::label_at). When set, crossing points on
  /// grid edges are found by bisection of the label along the edge instead of by linear
  /// interpolation of the fields (or the edge midpoint without fields), and ambiguous
  /// faces are decided by the label at the face centre.
  std::function<std::int32_t(const Vec3&)> label_function;
  int bisection_steps = 24;  ///< with label_function; error <= spacing / 2^steps
  /// Rounded sampling (Fig. 1a): relax_in_cells() after extraction; junction curves
  /// stay curves (their vertices slide along them) and the points where they meet stay.
  bool rounded = false;
  int relax_iterations = 10;
};

struct MultiMaterialReport {
  std::size_t crossed_edges = 0;    ///< grid edges whose two labels differ (= edge points)
  std::size_t junction_faces = 0;   ///< grid faces with three or four labels (a face point)
  std::size_t junction_cells = 0;   ///< cell components with three or more labels (a centre point)
  std::size_t ambiguous_faces = 0;  ///< faces with two labels on each diagonal
  /// Cell components whose labels do not each form one disk on the cell's boundary (the
  /// single centre point may make a patch non-manifold there; 0 on every bundled model).
  std::size_t nonsimple_cells = 0;
  std::size_t triangles = 0;
  std::size_t patches = 0;
};

/// Extracts the interfaces between the labels of `grid`. Output: a labelled soup with one
/// patch per pair of labels (a, b), a < b, that touch: name "NAMEa|NAMEb", front_material
/// = material_names[a], back_material = material_names[b], triangles CCW seen from the
/// front, i.e. normals point from the higher label into the lower one (so with label 0 =
/// "outside" the boundary of every material has outward normals). Vertices are shared
/// (welded by grid element): points on curves where three or more labels meet are
/// common to all the patches that meet there. Every label's region is closed (with
/// close_at_border), every patch is two-manifold where report.nonsimple_cells == 0.
/// Crossing points are edge midpoints unless options.label_function is set.
/// Throws InvalidInput for a bad grid (check_label_grid) or bad options.
MeshSoup extract_multi_material(const LabelGrid& grid, const MultiMaterialOptions& options = {},
                                MultiMaterialReport* report = nullptr);

/// The same, with one field per label (fields[l] negative inside label l's region, e.g.
/// sample_scene_fields() or per-material density bands) for vertex placement: a crossing
/// between labels a and b is the zero of the linear interpolation of f_a - f_b along the
/// edge, and an ambiguous face connects the label whose f_a - f_b averages negative.
/// Throws InvalidInput when fields.size() != material_names.size() or a field's spec
/// differs from the grid's.
MeshSoup extract_multi_material(const LabelGrid& grid, const std::vector<ScalarGrid>& fields,
                                const MultiMaterialOptions& options = {},
                                MultiMaterialReport* report = nullptr);

/// Whether every material's region in a labelled soup is closed: the triangles of the
/// patches that have the material on one side, oriented with the material behind them
/// (flipped where it is the front material), use every directed edge exactly once and
/// its opposite exactly once. "outside" is checked like any other material.
struct MaterialClosure {
  std::vector<std::string> materials;      ///< every material named by a used patch
  std::vector<std::size_t> bad_edges;      ///< per material: edges failing the test
  std::vector<double> signed_volumes;      ///< per material: enclosed volume (> 0 when closed and outward)
  bool closed() const {
    for (auto b : bad_edges)
      if (b != 0) return false;
    return true;
  }
};
/// Checks a labelled soup (see MaterialClosure). Throws InvalidInput when it is not
/// labelled or an index is out of range.
MaterialClosure material_closure(const MeshSoup& soup);

}  // namespace whet
