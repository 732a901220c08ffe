#pragma once
// Rounded sampling (Fig. 1a of the paper): relaxing extracted vertices inside the grid
// cells they came from, as shrink-wrap / surface-nets extraction does, which rounds the
// sharp edges instead of chamfering them.
#include "kernel/grid.h"
#include "kernel/mesh_soup.h"

namespace whet {

/// Relaxes the vertices of `mesh` (positions only; triangles, labels and patches are
/// unchanged) by `iterations` Jacobi steps of the uniform Laplacian with step 0.5, each
/// vertex clamped after every step to the box of the grid cell(s) its ORIGINAL position
/// lies in (a vertex on a grid edge may move within the four cells around that edge, one
/// strictly inside a cell stays in it). Feature curves are kept as curves: a vertex on
/// non-manifold, boundary or patch-boundary edges moves only along them (smoothed with
/// its neighbours on those edges), and a vertex where such curves meet or end stays.
/// Throws InvalidInput for an index out of range, a bad grid or iterations < 0.
void relax_in_cells(MeshSoup& mesh, const GridSpec& grid, int iterations = 10);

}  // namespace whet
