// AabbTree construction and TriangleBvh.
#include "kernel/bvh.h"

#include <algorithm>
#include <numeric>

#include "kernel/measures.h"

namespace whet {

AabbTree::AabbTree(std::vector<Aabb> boxes) : boxes_(std::move(boxes)) {
  const auto n = static_cast<std::int32_t>(boxes_.size());
  if (n == 0) return;
  std::vector<Vec3> centers(boxes_.size());
  Aabb all;
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const bool empty = !(boxes_[i].lo.array() <= boxes_[i].hi.array()).all();
    centers[i] = empty ? Vec3::Zero() : boxes_[i].center();
    if (!empty) all.extend(boxes_[i]);
  }
  order_.resize(boxes_.size());
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * boxes_.size() / 3 + 2);
  build(0, n, centers);
  // Box distances and primitive distances round differently; a slack far above the
  // rounding error (relative to the model's size) keeps near-ties from being pruned.
  if ((all.lo.array() <= all.hi.array()).all())
    slack_ = 1e-10 * std::max((all.hi - all.lo).norm(),
                              std::max(all.lo.cwiseAbs().maxCoeff(), all.hi.cwiseAbs().maxCoeff()));
}

std::int32_t AabbTree::build(std::int32_t begin, std::int32_t end,
                             const std::vector<Vec3>& centers) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  Aabb box, cbox;
  for (std::int32_t k = begin; k < end; ++k) {
    const auto i = static_cast<std::size_t>(order_[static_cast<std::size_t>(k)]);
    box.extend(boxes_[i]);
    cbox.extend(centers[i]);
  }
  nodes_[static_cast<std::size_t>(id)].box = box;
  if (end - begin <= 4) {
    nodes_[static_cast<std::size_t>(id)].begin = begin;
    nodes_[static_cast<std::size_t>(id)].end = end;
    return id;
  }
  int axis = 0;
  const Vec3 ext = cbox.hi - cbox.lo;
  if (ext.y() > ext[axis]) axis = 1;
  if (ext.z() > ext[axis]) axis = 2;
  const std::int32_t mid = begin + (end - begin) / 2;
  // Order by centre coordinate, ties by index: a total order, so the tree is the same
  // with every standard library.
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::int32_t a, std::int32_t b) {
                     const double ca = centers[static_cast<std::size_t>(a)][axis];
                     const double cb = centers[static_cast<std::size_t>(b)][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const std::int32_t left = build(begin, mid, centers);
  const std::int32_t right = build(mid, end, centers);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

namespace {
std::vector<Aabb> triangle_boxes(const std::vector<Vec3>& positions,
                                 const std::vector<Tri>& triangles) {
  std::vector<Aabb> boxes(triangles.size());
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) boxes[f].extend(positions[static_cast<std::size_t>(triangles[f][k])]);
  return boxes;
}
}  // namespace

TriangleBvh::TriangleBvh(const std::vector<Vec3>& positions, const std::vector<Tri>& triangles)
    : positions_(positions), triangles_(triangles), tree_(triangle_boxes(positions, triangles)) {}

double TriangleBvh::distance(const Vec3& p) const {
  return tree_
      .nearest(p,
               [&](std::int32_t f) {
                 const Tri& t = triangles_[static_cast<std::size_t>(f)];
                 return point_triangle_distance(p, positions_[static_cast<std::size_t>(t[0])],
                                                positions_[static_cast<std::size_t>(t[1])],
                                                positions_[static_cast<std::size_t>(t[2])]);
               })
      .distance;
}

ClosestPoint TriangleBvh::closest(const Vec3& p) const {
  const Nearest n = tree_.nearest(p, [&](std::int32_t f) {
    const Tri& t = triangles_[static_cast<std::size_t>(f)];
    return point_triangle_distance(p, positions_[static_cast<std::size_t>(t[0])],
                                   positions_[static_cast<std::size_t>(t[1])],
                                   positions_[static_cast<std::size_t>(t[2])]);
  });
  ClosestPoint out;
  if (n.index == kInvalid) return out;
  const Tri& t = triangles_[static_cast<std::size_t>(n.index)];
  out.face = n.index;
  out.distance = n.distance;
  out.point = closest_point_on_triangle(p, positions_[static_cast<std::size_t>(t[0])],
                                        positions_[static_cast<std::size_t>(t[1])],
                                        positions_[static_cast<std::size_t>(t[2])]);
  return out;
}

}  // namespace whet
