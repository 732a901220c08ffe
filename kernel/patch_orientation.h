#pragma once
// Relative orientation of the pieces of a patch complex across two-face common edges.
//
// The builder never flips a face (docs/decisions.md): a face whose neighbour disagrees in
// orientation is cut into a patch of its own. Where such a cut is a plain seam (the common
// edge has exactly two faces, one on each side), the surface continues through it, and a
// test that compares normals across patches (Eq. 8's tau) must see the two sides as one
// surface, not as a 180-degree fold. This gives, per face, the sign that makes its normal
// agree with its neighbours across such seams; it changes nothing in the complex.
#include <cstdint>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// Per patch and per face (indexed [patch][face], sizes faces_size()): +1 or -1, such that
/// the normal of every face times its sign is consistently oriented with its neighbours
/// across every common edge that has exactly two faces in two different patches (a seam).
/// Computed per connected piece (faces of one patch joined by their interior edges):
/// pieces joined by seams form a graph whose edges vote "consistent" or "inconsistent"
/// (one vote per seam edge); each connected group of pieces keeps its largest piece as it
/// is (+1) and gives the others the sign their majority votes ask for, in breadth-first
/// order from it (a group that cannot be oriented, a Moebius-like chain, keeps the first
/// sign reached). Pieces meeting only at junctions of three or more faces, or not at all,
/// stay +1. Deleted faces get +1. O(F log F).
std::vector<std::vector<signed char>> seam_consistent_face_signs(const PatchComplex& complex);

}  // namespace whet
