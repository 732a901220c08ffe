#pragma once
// Basic vocabulary types shared by every part of whetstone.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <array>
#include <cstdint>

namespace whet {

using Vec3 = Eigen::Vector3d;

/// Index of a geometric point owned by the PatchComplex (one position per point).
using PointId = std::int32_t;
/// Index of a patch in a PatchComplex.
using PatchId = std::int32_t;
/// Local handles inside one patch's half-edge connectivity.
using VertexId = std::int32_t;
using HalfedgeId = std::int32_t;
using EdgeId = std::int32_t;
using FaceId = std::int32_t;

inline constexpr std::int32_t kInvalid = -1;

/// A triangle as three indices (into a soup's positions or a complex's points),
/// counter-clockwise seen from the front side.
using Tri = std::array<std::int32_t, 3>;

/// A (patch, local vertex) pair: one use of a point by a patch.
struct VertexRef {
  PatchId patch = kInvalid;
  VertexId vertex = kInvalid;
  friend bool operator==(const VertexRef&, const VertexRef&) = default;
};

/// A (patch, local face) pair: a triangle of the complex.
struct FaceRef {
  PatchId patch = kInvalid;
  FaceId face = kInvalid;
  friend bool operator==(const FaceRef&, const FaceRef&) = default;
};

/// A (patch, local halfedge) pair.
struct HalfedgeRef {
  PatchId patch = kInvalid;
  HalfedgeId halfedge = kInvalid;
  friend bool operator==(const HalfedgeRef&, const HalfedgeRef&) = default;
};

}  // namespace whet
