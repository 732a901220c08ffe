#pragma once
// The edge-ring guard beside held regions (ours, session 13, hold13; docs/recover-notes.md
// "The edge-ring sharpening beside held regions (session 13, hold13)").
//
// The region hold (geometry_hold_outcome.h, GeometryRecoveringOptions::hold_mask /
// hold_turn_full_deg) keeps a crease-sampled obtuse region's input faces as its Hermite
// units. Its points are not filtered, so the side of the crease keeps marching cubes' small
// triangles (edges of 0.05-0.1 ||e|| where a grid point lies near the surface) up to the
// band's edge, 2-3 ||e|| from the crease. The edge-ring sharpening (edge_ring_sharpen.h)
// then moves the keel points there by about 0.1 ||e|| onto their side's units; such a move
// turns a 0.1 ||e|| sliver by 45-60 degrees, and its edges count as sharp edges 2-3 ||e||
// from any true edge (freeform mc64r: 44 of 336 sharp edges, precision 0.874). A keel point
// is by definition not on a crease: a move of it that makes one of its edges sharp is
// taken back. The guard acts only within reach of a held region: rounded sampling, which
// the edge-ring sharpening exists for, is never held (the far-keel gate).
#include <cstddef>
#include <span>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// The points within `rings` edge rings (across patches) of a marked point of `seed`
/// (per PointId; entries past its end count as unmarked), the marked points included.
/// Returns one entry per PointId (points_size()). rings >= 0.
std::vector<char> points_within_rings(const PatchComplex& complex, std::span<const char> seed, int rings);

/// Moves back to its `before` position every point that is marked in `only` (per PointId;
/// past its end: unmarked), has moved (its position differs from `before`), and whose move
/// made an edge of one of its faces sharp: two faces (of any patch) on the edge whose unit
/// normals' cosine is below `cos_theta` now and was not below it at the `before`
/// positions. Repeats over the points still moved until none goes back, at most
/// `max_rounds` times (a point that goes back changes its neighbours' edges). `before` has
/// one position per PointId (the positions() of the complex before the moves; the
/// connectivity must not have changed since). Returns the number of points moved back
/// (a point counted once per round it goes back in; it stays back). Throws InvalidInput
/// when before.size() != points_size() or max_rounds < 1.
std::size_t undo_new_sharp_edges(PatchComplex& complex, const std::vector<Vec3>& before, double cos_theta,
                                 std::span<const char> only, int max_rounds = 4);

/// The points the forced region hold (GeometryRecoveringOptions::hold_turn_full_deg > 0)
/// keeps out of some geometry-recovering passes, as recover_geometry() decides them: the
/// movable sharp points (movable_sharp_points) of the regions (sharp_region_profile,
/// support sigma_c, at the current positions, which must be the input's) whose median turn
/// gives them fewer than `passes` passes: lround(passes (1 - h)) < passes with h = 1 at or
/// below hold_full_deg, 0 at or above hold_free_deg, linear between (degrees). One entry per
/// PointId; all 0 when hold_full_deg <= 0.
std::vector<char> forced_hold_points(const PatchComplex& complex, std::span<const char> sharp_point, double sigma_c,
                                     int passes, double hold_full_deg, double hold_free_deg);

}  // namespace whet
