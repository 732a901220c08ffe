#pragma once
// VertexSharpen (Sec. 4.2 of the paper): moves every sharp vertex to the position the
// bilateral filter (Eq. 4) predicts from the recorded Hermite data units within 2 sigma_c,
// with flip prevention by binary search along v -> v' against the normals recorded
// after Laplacian relaxation (never updated). Also holds the state that the three
// mesh-recovering operators share.
#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/hermite.h"
#include "recover/sharpen_flat_cap.h"

namespace whet {

/// The state shared by VertexSharpen, MeshSlicing and EdgeCollapse: which points are
/// sharp, which geometric edges are sharp-region edges (Sec. 3; a face is a sharp-region
/// triangle when its three edges are), and the recorded normal of every face
/// ([patch][face], unit length, copied to the faces a split creates), and the input
/// normal of every face (the normal before any operator moved it, also copied by
/// splits). Keyed by point ids and face ids; call compact() after
/// PatchComplex::garbage_collection().
struct MeshRecoveringState {
  std::vector<char> sharp_point;
  std::unordered_set<std::uint64_t> sharp_edges;
  std::vector<std::vector<Vec3>> recorded_normal;
  /// The normals of the input (recorded before Laplacian relaxation). A move or collapse
  /// must also keep a positive cosine with these: the guard against the recorded normals
  /// alone lets relaxation and sharpening add up to more than 90 degrees.
  std::vector<std::vector<Vec3>> input_normal;
  /// A moved triangle counts as flipped when the cosine between its normal and its
  /// recorded normal is not above this (0: the paper's strict flip; larger values also
  /// refuse triangles that stand up on edge, the "fins" a sharp edge can grow).
  double min_normal_cos = 0.0;

  static std::uint64_t edge_key(PointId a, PointId b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  }
  bool is_sharp_point(PointId p) const {
    return static_cast<std::size_t>(p) < sharp_point.size() && sharp_point[static_cast<std::size_t>(p)];
  }
  bool is_sharp_edge(PointId a, PointId b) const { return sharp_edges.count(edge_key(a, b)) > 0; }
  void add_sharp_edge(PointId a, PointId b) { sharp_edges.insert(edge_key(a, b)); }
  void remove_sharp_edge(PointId a, PointId b) { sharp_edges.erase(edge_key(a, b)); }
  /// A sharp-region triangle: all three of its edges are sharp-region edges.
  bool is_sharp_face(const PatchComplex& complex, FaceRef f) const;
  /// A pseudo-sharp triangle (Sec. 3): its three points are sharp, so VertexSharpen
  /// moves all of its corners.
  bool is_pseudo_sharp_face(const PatchComplex& complex, FaceRef f) const;
  /// The recorded normal of a face (zero when none was recorded).
  Vec3 normal(FaceRef f) const;
  /// The input normal of a face (zero when none was recorded).
  Vec3 input_normal_of(FaceRef f) const;
  /// True when a triangle of face f whose (unnormalised) cross product is `cross` keeps
  /// its orientation: cosine with the recorded normal above min_normal_cos and with the
  /// input normal above 0 (a normal not recorded is not checked);
  /// with neither recorded, a positive dot product with `current`, the face's cross
  /// product before the move.
  bool keeps_orientation(FaceRef f, const Vec3& cross, const Vec3& current) const;
  /// Records the current unit normals of every face (after Laplacian relaxation).
  void record_normals(const PatchComplex& complex);
  /// Records the current unit normals of every face as the input normals.
  void record_input_normals(const PatchComplex& complex);
  /// Keeps the state aligned after garbage collection (points renumbered, faces compacted).
  void compact(const CompactionMaps& maps);
};

/// True when moving point p to x leaves every triangle around p (in every patch) with
/// an area of at least `min_area` and an orientation that state.keeps_orientation()
/// accepts (not flipped against the recorded or the input normals).
bool move_keeps_orientation(const PatchComplex& complex, const MeshRecoveringState& state,
                            PointId p, const Vec3& x, double min_area);

/// The position on the segment from the current position of p towards `target` closest
/// to `target` that flips no triangle: `target` itself when that is safe, else the end of
/// a binary search with `steps` halvings (the current position when nothing is safe).
Vec3 flip_safe_position(const PatchComplex& complex, const MeshRecoveringState& state,
                        PointId p, const Vec3& target, double min_area, int steps);

/// Options of VertexSharpen. Lengths in model units.
struct VertexSharpenOptions {
  BilateralParams params{};  ///< sigma_c, sigma_s (model units); support is 2 sigma_c
  int passes = 10;           ///< runs of the operator (10 in the loop, 2 at the end)
  int bisection_steps = 12;  ///< halvings of the flip-preventing binary search
  double min_area = 0.0;     ///< smallest area a moved triangle may keep (model units^2)
  /// Threads for the predictions (0 = all cores); the result does not depend on it.
  int threads = 1;
  /// Stop early after a pass in which no point moved further than this (model units;
  /// 0 = always run every pass, the paper's fixed count).
  double converged_step = 0.0;
  // ---- task ff14 (session 14): held points on their own side ----
  /// Per point (may be shorter than the point count: missing = 0): points whose Eq. 4 uses
  /// only the units whose normal is within own_side_cone_deg of the point's input normal
  /// (the area-weighted input normals of its faces); all units when none is that close.
  std::span<const char> own_side_points{};
  double own_side_cone_deg = 0.0;  ///< degrees; 0 = off
  /// Only points whose input faces all lie within this of their mean normal (degrees; 0 =
  /// every own_side_points point).
  double own_side_flat_deg = 0.0;
  // ---- task ca19 (session 19): moves capped at the third face of a convex corner ----
  /// flat_cap.mean_edge > 0: each move is shortened so that the point rises no more than
  /// flat_cap.tol_rel ||e|| over the plane of a flat unit that is the third face of a
  /// convex corner at it (recover/sharpen_flat_cap.h). mean_edge 0 = off.
  SharpenFlatCapOptions flat_cap{};
  /// FlatUnits(field, 2 sigma_c, flat_cap) of the field this call is given (throws
  /// InvalidInput when they are of another field): a caller that runs several calls on one
  /// field keeps them, each flag decided once (the field's units never change). Null =
  /// made in this call.
  const FlatUnits* flat_units = nullptr;
};

/// What VertexSharpen did (summed over passes).
struct VertexSharpenReport {
  std::size_t moves = 0;     ///< vertex moves to the full prediction v'
  std::size_t clamped = 0;   ///< moves shortened by the binary search to v*
  std::size_t blocked = 0;   ///< vertices that could not move at all
  double last_max_step = 0;  ///< largest displacement in the last pass (model units)
  int passes_run = 0;        ///< passes made (fewer than asked when converged early)
  /// Movers that used only their own side's units (VertexSharpenOptions::own_side_points;
  /// counted once per call, not per pass; ff14).
  std::size_t own_side = 0;
  /// Moves shortened by the convex-corner flat cap (VertexSharpenOptions::flat_cap; ca19).
  std::size_t flat_capped = 0;
};

/// Sec. 4.2: moves each sharp point `options.passes` times (Gauss-Seidel order) to Eq. 4 on
/// the Hermite units of `field` within 2 sigma_c of it, from the patches around it (Sec.
/// 2.1; an own_side_points point: its own side's units only), with flip prevention. Points
/// on an open patch boundary do not move. Never flips a triangle against its recorded
/// normal. Pre-condition: state.sharp_point and state.recorded_normal are sized for the complex.
VertexSharpenReport vertex_sharpen(PatchComplex& complex, const HermiteCollection& field,
                                   const MeshRecoveringState& state,
                                   const VertexSharpenOptions& options);

}  // namespace whet
