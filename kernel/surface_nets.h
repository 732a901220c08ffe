#pragma once
// Surface nets: the dual extractor (Gibson 1998; dual contouring without the QEF), for a
// scalar field and for a grid of material labels. One vertex per connected surface
// component of a cell (the "MC patch" rule of Nielson's dual marching cubes, which keeps
// the output two-manifold where naive surface nets would glue two sheets), placed at the
// mean of the component's edge crossings; one quad per crossed grid edge, joining the
// four cells around it, split along its shorter diagonal. Method and invariants:
// docs/sampling.md ("Surface nets").
#include <cstddef>
#include <functional>

#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/mesh_soup.h"
#include "kernel/multi_material.h"

namespace whet {

struct SurfaceNetsOptions {
  /// Treat the outside of the grid as outside, so a field that is inside at the grid's
  /// border still gives a closed surface (it closes 1e-3 cells beyond the border).
  /// false: the surface is open where it meets the border.
  bool close_at_border = true;
  /// Edge crossings are kept at least this fraction of a cell away from grid nodes. In
  /// (0, 0.5).
  double min_edge_fraction = 1e-3;
  /// Optional exact inside test (e.g. evaluate(solid, p) < 0). When set, edge crossings
  /// are found by bisection along the edge instead of linear interpolation of the field,
  /// and ambiguous cell faces are decided by the test at the face centre (instead of the
  /// asymptotic decider).
  std::function<bool(const Vec3&)> inside_function;
  int bisection_steps = 24;  ///< with inside_function; error <= spacing / 2^steps
  /// Name and materials of the single patch of the output (front = outside).
  PatchInfo patch{"isosurface", "outside", "solid"};
};

struct SurfaceNetsReport {
  std::size_t crossed_edges = 0;    ///< grid edges with a sign / label change (= quads)
  std::size_t active_cells = 0;     ///< cells with at least one crossed edge
  std::size_t vertices = 0;         ///< output vertices: one per cell component, + 2 per doubled link
  std::size_t split_cells = 0;      ///< cells with two or more components (more than one vertex)
  std::size_t ambiguous_faces = 0;  ///< cell faces with the same label on each diagonal (counted once)
  std::size_t junction_cells = 0;   ///< components touching three or more labels
  /// Cell faces through which the same two vertices would be joined twice (a tube thinner
  /// than a cell along an ambiguous face, connected by the decider). Each of the face's two
  /// segments then gets a vertex of its own (at the mean of its two crossings, on the
  /// face), inserted into the quads of both crossings, which are fanned from it: 2
  /// vertices and a few more triangles per doubled link. 0 on every bundled model.
  std::size_t doubled_links = 0;
  std::size_t triangles = 0;
  std::size_t patches = 0;
};

/// Iso-surface {f = iso} of `field` by surface nets, inside where f < iso (values equal to
/// iso count as outside), triangles counter-clockwise seen from the outside (the
/// marching_cubes convention). Every vertex lies inside its cell (the mean of crossing
/// points on the cell's edges; the 2 vertices of a doubled link on a cell face). Closed
/// with close_at_border and two-manifold, with the topology of marching_cubes on the same
/// field (the same face decisions). Output: one labelled patch (options.patch). Throws
/// InvalidInput for a bad grid, a non-finite value or iso, or bad options.
MeshSoup surface_nets(const ScalarGrid& field, double iso, const SurfaceNetsOptions& options = {},
                      SurfaceNetsReport* report = nullptr);

/// Multi-label surface nets: every grid edge whose two labels a < b differ gives a quad of
/// patch "NAMEa|NAMEb" (front_material NAMEa, back NAMEb, normal from the higher label into
/// the lower one: the same patches, names and orientation as extract_multi_material). A
/// cell component's vertex is shared by every label pair around it, so curves where three
/// labels meet are polylines of common vertices. Options as for extract_multi_material
/// (close_at_border, min_edge_fraction, label_function + bisection_steps, rounded +
/// relax_iterations). Crossings: bisection with label_function, else edge midpoints.
/// Throws InvalidInput for a bad grid (check_label_grid) or bad options.
MeshSoup surface_nets_multi_label(const LabelGrid& grid, const MultiMaterialOptions& options = {},
                                  SurfaceNetsReport* report = nullptr);

/// The same with one field per label (fields[l] negative inside label l's region, as for
/// extract_multi_material's field overload): a crossing between labels a and b is the zero
/// of the linear interpolation of f_a - f_b along the edge. Throws InvalidInput when
/// fields.size() != material_names.size() or a field's spec differs from the grid's.
MeshSoup surface_nets_multi_label(const LabelGrid& grid, const std::vector<ScalarGrid>& fields,
                                  const MultiMaterialOptions& options = {}, SurfaceNetsReport* report = nullptr);

}  // namespace whet
