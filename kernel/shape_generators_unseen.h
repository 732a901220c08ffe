#pragma once
// Models the bundled set lacks (docs/quality.md, "Unseen models"): acute and shallow
// planar edges, an apex where four faces meet, a curved sharp edge whose angle varies
// along it, four materials meeting along one circle, and a rib two cells thick at 64^3.
// Same contract as bundled_models() (kernel/shape_generators.h): an implicit scene and an
// exact ground truth from one description. They are written by
// `whet make-models --set unseen -o bench/models_unseen` and are NOT part of models/.
#include <vector>

#include "kernel/shape_generators.h"

namespace whet {

/// A closed half-space {x : normal . x <= offset} of a convex polyhedron (normal need not
/// be unit).
struct UnseenHalfSpace {
  Vec3 normal;
  double offset = 0.0;
};

/// Exact boundary of the bounded convex polyhedron given by `planes` (every plane must
/// carry a face), one material, outward normals (patch "outside|MATERIAL"), placed by
/// `placement`. Vertices are the triple intersections of planes inside all the others
/// (merged within 1e-9 of the size); each face is fanned from one vertex (convex
/// polygon, no T-junctions). Throws InvalidInput when the polyhedron is empty, unbounded
/// or a plane carries fewer than three vertices.
MeshSoup convex_polyhedron_mesh(const std::vector<UnseenHalfSpace>& planes, const std::string& material,
                                const Transform& placement = {});

/// The same polyhedron as an implicit solid in world coordinates: the half-spaces (placed)
/// intersected with the world bounding box of its vertices grown by 1 % (so the scene is
/// bounded and the sampling grid fits it tightly).
Solid convex_polyhedron_solid(const std::vector<UnseenHalfSpace>& planes, const Transform& placement = {});

/// The unseen models, in a fixed order.
std::vector<BundledModel> unseen_models();

}  // namespace whet
