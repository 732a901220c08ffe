#pragma once
// ca19 (session 19): VertexSharpen's moves capped at the third face of a convex corner
// (class A's cut corners). Where a short face F cuts a convex edge A-B short, Eq. 4 at the
// tip of F follows the two faces A and B (F's units are 3-10 % of the weight there) and
// the point runs on along the A-B line 0.6-0.8 ||e|| out of F's plane. ca18's flat cap
// (every flat face's plane) fixed those rows but held groove walls short of their concave
// edges; this form caps only at convex corners, where "the point lies below the plane of
// each of its faces" holds: A, B and F pairwise convex, the point on or below A and B, and
// the A-B line crossing F's plane. ca19b: only where that line runs into F's plane at a
// shallow angle (the tip of a cut face tapering along the edge); at box-like corners, where
// it runs in steeply, the cap moved right points but changed which sliver later operators
// leave (new flipped triangles). Ours (issue 7), not in the paper: Eq. 4 places the point,
// the cap only shortens the move. docs/recover-notes.md "Cut corners ..., third part" (ca19)
// and "..., fourth part" (session 19, ca19b).
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "kernel/types.h"
#include "recover/hermite.h"

namespace whet {

/// Options of the convex-corner flat cap. Lengths as multiples of ||e|| (mean_edge).
struct SharpenFlatCapOptions {
  double mean_edge = 0.0;    ///< ||e|| (model units); 0 = the cap is off
  int mates = 3;             ///< a flat unit: this many units (itself included) of its patch
                             ///< within the support radius, mate_deg of its normal and
                             ///< plane_rel ||e|| of its plane
  double mate_deg = 2.0;     ///< degrees, in (0, 90)
  double plane_rel = 0.05;   ///< x ||e||, > 0
  double spread_rel = 0.7;   ///< the mates' centres spread at least this (the smaller standard
                             ///< deviation of their in-plane positions, x ||e||) both ways
  double tol_rel = 0.06;     ///< a move may rise this far (x ||e||) over a capping plane
                             ///< (0.06-0.08 fix class A's rows without a new flip; 0.05
                             ///< flips two random rows, 0.1 leaves seed-2 rand_poly_4 above)
  double group_deg = 5.0;    ///< flat units within this of a face's seed normal ...
  double group_plane_rel = 0.2;  ///< ... and this far (x ||e||) of its plane are one face
  double min_turn_deg = 10.0;    ///< the three faces' normals at least this far apart, and the
                                 ///< A-B line at least this far out of F's plane
  double convex_rel = 0.1;   ///< convex pair: each face's units lie on average this far (x ||e||)
                             ///< below the other's plane, and none more than plane_rel above it
  double on_rel = 0.1;       ///< the point lies at most this far (x ||e||) above A's and B's planes
  double max_cross_deg = 45.0;   ///< ca19b: and at most this steeply (degrees, in [min_turn_deg,
                                 ///< 90]; 90 = any crossing): the tip of a short cut face that
                                 ///< tapers along the A-B edge (class A: 24 and 39 degrees),
                                 ///< not a box-like corner (90; the corners where ca19's cap made
                                 ///< new flips: 51-84)
};

/// The flat units of a Hermite field and the order in which the grouping seeds faces. A
/// unit is flat when at least SharpenFlatCapOptions::mates units (itself included) of its
/// patch lie within `radius` (model units, the VertexSharpen support, 2 sigma_c), within
/// mate_deg of its normal and plane_rel ||e|| of its plane, and their centres spread
/// spread_rel ||e|| both ways; degenerate units are not flat. Each flag is decided the
/// first time it is asked (VertexSharpen asks only for the units near sharp points, about
/// 60 % of the benchmark model's), and may be asked from many threads at once: a flag's
/// value does not depend on which thread decides it. The field's units never change, so a
/// caller running several VertexSharpen calls on one field keeps one FlatUnits. The field
/// must outlive it.
class FlatUnits {
 public:
  FlatUnits() = default;
  /// Nothing decided yet; the area order is sorted here (O(n log n)).
  FlatUnits(const HermiteCollection& field, double radius, const SharpenFlatCapOptions& options);
  /// The field the flags are of (null for a default-constructed one).
  const HermiteCollection* field() const { return field_; }
  std::size_t size() const { return rank_.size(); }
  /// Whether unit i (< size()) is flat; decided now if it was not yet.
  bool is_flat(std::int32_t i) const;
  /// Every flag (1 = flat), deciding those not decided yet; `threads` as parallel_for's
  /// (kernel/parallel.h); the result does not depend on it.
  std::vector<char> all(int threads = 1) const;
  /// Per unit: its place by decreasing area, ties by index.
  const std::vector<std::int32_t>& rank() const { return rank_; }
  /// The unit at each place (rank's inverse).
  const std::vector<std::int32_t>& by_rank() const { return by_rank_; }

 private:
  bool decide(std::size_t i) const;

  const HermiteCollection* field_ = nullptr;
  double radius_ = 0.0;
  SharpenFlatCapOptions options_{};
  std::vector<std::int32_t> rank_, by_rank_;
  /// Per unit: -1 not decided yet, else the flag. Relaxed atomics: two threads deciding
  /// one unit store the same value.
  std::unique_ptr<std::atomic<std::int8_t>[]> state_;
};

/// FlatUnits(field, radius, options) with every flag decided now, on `threads` threads.
FlatUnits find_flat_units(const HermiteCollection& field, double radius, const SharpenFlatCapOptions& options,
                          int threads = 1);

/// A capping plane: height h(x) = normal . x - offset (model units), and the move limit.
struct FlatCapPlane {
  Vec3 normal = Vec3::Zero();
  double offset = 0.0;
  double height(const Vec3& x) const { return normal.dot(x) - offset; }
};

/// One face of a support: its flat units (ConvexCornerFaces::members[first, first + count),
/// indices into ConvexCornerFaces::flat_ids) and their area-weighted plane (unit normal,
/// centre in model units).
struct CornerFace {
  std::size_t first = 0, count = 0;
  Vec3 normal = Vec3::Zero();
  Vec3 centre = Vec3::Zero();
};

/// The part of convex_corner_planes that does not depend on the point: a support's flat
/// units, grouped into faces, and the (F, A, B) face triples that pass every test but (3).
/// It depends on the list of the support's flat units only, so a VertexSharpen mover keeps
/// one and rebuilds it only when that list changes (the cap's cost, docs/recover-notes.md
/// "Cut corners ..., fifth part").
struct ConvexCornerFaces {
  std::vector<std::int32_t> flat_ids;  ///< the support's flat units, in sort_by_area order
  std::vector<CornerFace> faces;       ///< largest seed area first
  std::vector<std::size_t> members;    ///< the faces' members, face after face
  /// (f, a, b), a < b, indices into `faces`: tests (1), (2) and (4) hold, F = faces[f]
  std::vector<std::array<std::uint32_t, 3>> corners;
  bool built = false;
  std::vector<char> taken;  ///< scratch of the grouping, kept to spare allocations
};

/// Sorts unit indices by FlatUnits::rank() (decreasing area, ties by increasing index): the
/// order in which the grouping seeds faces (update_convex_corner_faces' pre-condition).
void sort_by_area(const FlatUnits& flat, std::vector<std::int32_t>& ids);

/// Makes `out` the ConvexCornerFaces of a support whose flat units (find_flat_units) are
/// `flat_support` (indices into `units`, the flat units within 2 sigma_c of the point, in
/// sort_by_area order: a mover sorts its candidates once and filters them as it moves).
/// Returns false, leaving `out` as it was, when `out` already holds the same list (its
/// faces would be the same: the grouping is deterministic).
bool update_convex_corner_faces(std::span<const std::int32_t> flat_support, std::span<const HermiteUnit> units,
                                const SharpenFlatCapOptions& options, ConvexCornerFaces& out);

/// The planes of the flat units of `faces` (update_convex_corner_faces) whose face is the
/// third face F of a convex corner at v (convex_corner_planes' test (3) on each stored
/// triple). Appends to `out` in face order; GT-free.
void convex_corner_planes(const Vec3& v, const ConvexCornerFaces& faces, std::span<const HermiteUnit> units,
                          const SharpenFlatCapOptions& options, std::vector<FlatCapPlane>& out);

/// The planes of the flat units (of `support`, indices into `units`, the units within
/// 2 sigma_c of v) that are the third face F of a convex corner at v: the support's flat
/// units grouped into faces (largest area first; group_deg, group_plane_rel), and F
/// counts when two other faces A and B exist with (1) the three normals pairwise at least
/// min_turn_deg apart, (2) every pair of the three convex (each face's units on average at
/// least convex_rel ||e|| below the other's plane, none more than plane_rel ||e|| above),
/// (3) v at most on_rel ||e|| above A's and B's planes (on or below a convex edge line) and
/// (4) the A-B line crossing F's plane at least min_turn_deg and at most max_cross_deg
/// (sin min_turn_deg <= |n_F . (n_A x n_B)| / |n_A x n_B| <= sin max_cross_deg: F's tip, ca19b).
/// A concave pair (a groove's wall and floor, whose units stand above each
/// other's planes) never takes part. Appends to `out`; GT-free. The same as
/// update_convex_corner_faces then the overload above.
void convex_corner_planes(const Vec3& v, std::span<const std::int32_t> support,
                          std::span<const HermiteUnit> units, const FlatUnits& flat,
                          const SharpenFlatCapOptions& options, std::vector<FlatCapPlane>& out);

/// The fraction t in [0, 1] of the move v -> target that keeps the point within the cap
/// of every plane: h(v + t (target - v)) <= max(max(h(v0), 0) + tol_rel ||e||, h(v)), v0
/// the point's position at the start of the VertexSharpen call (ca18's limit: never higher
/// than it was, nor than the plane plus tol, whichever is more). 1 = no cap.
double flat_cap_fraction(const Vec3& v, const Vec3& v0, const Vec3& target,
                         std::span<const FlatCapPlane> planes, const SharpenFlatCapOptions& options);

}  // namespace whet
