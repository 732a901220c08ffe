#pragma once
// AabbTree: a bounding-volume hierarchy of axis-aligned boxes over any primitives
// (triangles, segments), for nearest-primitive and box-overlap queries. Primitive-specific
// distances are supplied by the caller, so the same tree serves point-to-mesh distances
// (TriangleBvh below) and point-to-feature-edge distances (kernel/quality_metrics.cpp).
// Queries are read-only and may run concurrently from many threads.
#include <cstdint>
#include <limits>
#include <vector>

#include "kernel/types.h"

namespace whet {

/// A closed axis-aligned box; empty when lo > hi in some coordinate.
struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool overlaps(const Aabb& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
  /// Euclidean distance from p to the box (0 inside).
  double distance(const Vec3& p) const {
    const Vec3 d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    return d.norm();
  }
  Vec3 center() const { return 0.5 * (lo + hi); }
};

/// Result of a nearest-primitive query.
struct Nearest {
  std::int32_t index = kInvalid;  ///< primitive index, kInvalid when the tree is empty
  double distance = std::numeric_limits<double>::infinity();
};

class AabbTree {
 public:
  AabbTree() = default;
  /// Builds the tree over primitive boxes (index i = primitive i): median split on the
  /// longest axis of the box centres, leaves of up to 4 primitives. O(n log n).
  /// Empty boxes are allowed (such primitives are never reported).
  explicit AabbTree(std::vector<Aabb> boxes);

  std::size_t size() const { return boxes_.size(); }
  const Aabb& box(std::int32_t i) const { return boxes_[static_cast<std::size_t>(i)]; }

  /// The primitive nearest to p, where distance_to(i) returns the exact distance from p
  /// to primitive i (it must be >= the distance from p to box(i)). Ties: the smallest
  /// index among primitives with the smallest returned distance, so the answer equals a
  /// brute-force loop over all primitives with that rule, bit for bit.
  template <class DistanceFn>
  Nearest nearest(const Vec3& p, DistanceFn&& distance_to) const;

  /// Calls fn(i) for every primitive whose box overlaps `query` (closed boxes), in a
  /// deterministic order.
  template <class Fn>
  void for_each_overlap(const Aabb& query, Fn&& fn) const;

 private:
  struct Node {
    Aabb box;
    std::int32_t left = kInvalid;   ///< child nodes, or kInvalid for a leaf
    std::int32_t right = kInvalid;
    std::int32_t begin = 0, end = 0;  ///< leaf range in order_
  };
  std::int32_t build(std::int32_t begin, std::int32_t end, const std::vector<Vec3>& centers);

  std::vector<Aabb> boxes_;
  std::vector<std::int32_t> order_;
  std::vector<Node> nodes_;
  /// Slack (model units) below which a box is not pruned against the best distance so
  /// far: covers rounding differences between box and primitive distances.
  double slack_ = 0.0;
};

template <class DistanceFn>
Nearest AabbTree::nearest(const Vec3& p, DistanceFn&& distance_to) const {
  Nearest best;
  if (nodes_.empty()) return best;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (node.box.distance(p) > best.distance + slack_) continue;
    if (node.left == kInvalid) {
      for (std::int32_t k = node.begin; k < node.end; ++k) {
        const std::int32_t i = order_[static_cast<std::size_t>(k)];
        if (boxes_[static_cast<std::size_t>(i)].distance(p) > best.distance + slack_) continue;
        const double d = distance_to(i);
        if (d < best.distance || (d == best.distance && i < best.index)) best = {i, d};
      }
      continue;
    }
    const Node& l = nodes_[static_cast<std::size_t>(node.left)];
    const Node& r = nodes_[static_cast<std::size_t>(node.right)];
    // Push the farther child first so the nearer one is searched first.
    if (l.box.distance(p) <= r.box.distance(p)) {
      stack[top++] = node.right;
      stack[top++] = node.left;
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return best;
}

template <class Fn>
void AabbTree::for_each_overlap(const Aabb& query, Fn&& fn) const {
  if (nodes_.empty()) return;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!node.box.overlaps(query)) continue;
    if (node.left == kInvalid) {
      for (std::int32_t k = node.begin; k < node.end; ++k) {
        const std::int32_t i = order_[static_cast<std::size_t>(k)];
        if (boxes_[static_cast<std::size_t>(i)].overlaps(query)) fn(i);
      }
      continue;
    }
    stack[top++] = node.right;
    stack[top++] = node.left;
  }
}

/// Closest point on a triangle mesh.
struct ClosestPoint {
  FaceId face = kInvalid;  ///< nearest triangle (smallest index among exact ties)
  double distance = std::numeric_limits<double>::infinity();
  Vec3 point = Vec3::Zero();
};

/// AabbTree over the triangles of an indexed mesh with exact point-triangle distances
/// (kernel/measures.h point_triangle_distance). Keeps references to the arrays: they must
/// outlive the tree and not change.
class TriangleBvh {
 public:
  /// Pre-condition: indices in range (not checked). Degenerate triangles are included.
  TriangleBvh(const std::vector<Vec3>& positions, const std::vector<Tri>& triangles);
  /// Nearest triangle to p; face == kInvalid for an empty mesh.
  ClosestPoint closest(const Vec3& p) const;
  /// Distance only (same value as closest(p).distance).
  double distance(const Vec3& p) const;
  const AabbTree& tree() const { return tree_; }

 private:
  const std::vector<Vec3>& positions_;
  const std::vector<Tri>& triangles_;
  AabbTree tree_;
};

}  // namespace whet
