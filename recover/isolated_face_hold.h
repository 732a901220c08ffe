#pragma once
// The corners of isolated triangles are held (ours). A triangle with no neighbour in its
// own patch across any edge -- an inverted triangle that the builder cut off into a patch
// of its own instead of flipping it, a sliver glued onto a non-manifold edge -- cannot
// be removed by any collapse without changing its patch's topology. When its corners are
// sharp points next to a box corner, VertexSharpen pulls all three to the same corner
// position: the triangle shrinks to nothing (0.0004 across on the duplicated + inverted
// hostile box, docs/hardening.md), turns over, and the triangles of the surface around
// it that end at its corners become needles with arbitrary normals. Held like the points
// next to an open boundary, the corners stay where the input put them and the
// triangle keeps its shape; the surface around it is sharpened up to them.
#include <cstddef>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// Unmarks (sets to 0) the points of every isolated face (kernel/faces_around.h
/// is_isolated_face) in `sharp_point` (indexed by PointId; entries past its end are
/// left alone); returns how many sharp points were unmarked. O(F).
std::size_t hold_isolated_face_corners(const PatchComplex& complex, std::vector<char>& sharp_point);

}  // namespace whet
