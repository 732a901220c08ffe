#pragma once
// What VertexSharpen's movers keep between passes and, through a VertexSharpenCache held
// by the caller, between calls on one Hermite field: each point's candidate units (those
// within radius + slack of an anchor position) and its convex-corner faces (ca19's cap).
// Both are refiltered at the point's current position and rebuilt once it has moved too
// far from where they were made, so an entry gives the same result whichever point holds
// the id and wherever it has moved: keeping entries only saves work (the candidate gathers,
// flat-unit sorts and face groupings of every call's first pass; session 21,
// docs/recover-notes.md "Cut corners ..., sixth part").
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/types.h"
#include "recover/hermite.h"
#include "recover/sharpen_flat_cap.h"

namespace whet {

/// A mover's convex-corner faces. Its support's flat units (those within the radius of the
/// point) stay the same while the point moves less than `margin` from `at`, the smallest
/// gap between the radius and a flat unit's distance (units outside the candidate list are
/// at least slack - |at - anchor| beyond the radius); so the list is refiltered, and the
/// faces compared, only when the point has moved that far.
struct MoverCornerFaces {
  std::vector<std::int32_t> flat_candidates;  ///< flat units of the candidate list, area order
  bool candidates_stale = true;               ///< the candidate list was gathered again
  ConvexCornerFaces faces;
  Vec3 at = Vec3::Zero();
  double margin = -1.0;  ///< < 0: nothing known
};

/// One mover's support: its candidate units, gathered for `patches` within radius + slack
/// of `anchor` (ascending indices; valid while the point stays within slack / 2 of the
/// anchor), and its corner faces.
struct MoverSupport {
  std::vector<PatchId> patches;  ///< the patches the candidates were gathered from (sorted)
  Vec3 anchor = Vec3::Zero();
  bool anchored = false;  ///< false: gather at the next pass
  std::vector<std::int32_t> candidates;
  MoverCornerFaces corner;
};

/// Per point id, the movers' supports, kept between VertexSharpen calls on one field.
/// Call compact() after PatchComplex::garbage_collection() so entries follow their points
/// (not needed for correctness, only for the saving).
class VertexSharpenCache {
 public:
  /// Readies the cache for a call on `field` with support `radius` (model units) and the
  /// cap's `cap` options, for `points` point ids: every entry is dropped when one of them
  /// differs from the last call's. Pre-condition: the field is the same object, unchanged,
  /// as long as its address and unit count are (the Recoverer's field lives the whole run).
  void prepare(const HermiteCollection& field, double radius, const SharpenFlatCapOptions& cap,
               std::size_t points);
  /// The entry of point p (p < the `points` of the last prepare()).
  MoverSupport& at(PointId p) { return per_point_[static_cast<std::size_t>(p)]; }
  /// Renumbers the entries by garbage_collection()'s point map (kInvalid: dropped).
  void compact(std::span<const PointId> point_map);
  /// Drops every entry.
  void clear();

 private:
  const HermiteCollection* field_ = nullptr;
  std::size_t units_ = 0;
  double radius_ = 0.0;
  SharpenFlatCapOptions cap_{};
  std::vector<MoverSupport> per_point_;
};

}  // namespace whet
