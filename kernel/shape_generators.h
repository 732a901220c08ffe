#pragma once
// Exact ground-truth meshes with matching implicit scenes, for the bundled models
// (docs/models.md). Every generator returns a labelled soup whose patches follow the
// convention of extract_multi_material(): one patch per touching pair of labels (a, b),
// a < b, named "A|B", front = A, normals pointing into A, where label 0 is "outside" and
// label i >= 1 is the i-th material in priority order. Sharp edges are exact: planar
// faces are written as the cells of the model's own breakpoint grid (no boolean on
// triangles, no T-junctions), bodies of revolution are tessellated with `segments`
// steps around the axis.
#include <string>
#include <vector>

#include "kernel/implicit.h"
#include "kernel/mesh_soup.h"

namespace whet {

/// One material of a box assembly: the union of axis-aligned boxes (local frame).
/// The material "outside" (listed anywhere) carves its boxes out of every material.
struct BoxMaterial {
  std::string material;
  std::vector<std::pair<Vec3, Vec3>> boxes;  ///< (min, max), min < max on every axis
};

/// A box assembly placed by a similarity transform (rotated parts have no face aligned
/// with a sampling grid). Labels: a point belongs to "outside" if inside a carving box,
/// else to the first material (in list order) with a box containing it.
struct BoxAssembly {
  std::vector<BoxMaterial> materials;
  Transform placement;
};

/// Exact boundary mesh of a box assembly (patches per label pair, see file comment).
/// Throws InvalidInput for an empty assembly, a bad box or a duplicate material.
MeshSoup box_assembly_mesh(const BoxAssembly& assembly);
/// The same assembly as an implicit scene (union of boxes minus carving boxes per material).
ImplicitScene box_assembly_scene(const BoxAssembly& assembly);

/// One material of a revolved assembly: a union of rectangles [r0, r1] x [z0, z1] of the
/// (r, z) half plane (r >= 0), revolved about the local z axis.
struct RingMaterial {
  std::string material;
  std::vector<std::array<double, 4>> rects;  ///< {r0, r1, z0, z1}
};
struct RevolvedAssembly {
  std::vector<RingMaterial> materials;  ///< priority order
  Transform placement;
};
/// Boundary of a revolved assembly with `segments` steps around the axis (>= 8).
MeshSoup revolved_assembly_mesh(const RevolvedAssembly& assembly, int segments);
ImplicitScene revolved_assembly_scene(const RevolvedAssembly& assembly);

/// Body of revolution of one material: a simple polygon `profile` in the (r, z) half plane
/// (r >= 0; edges on the axis r = 0 are not surface), revolved with `segments` steps.
MeshSoup revolution_mesh(const std::vector<Vec2>& profile, int segments, const std::string& material,
                         const Transform& placement = {});

/// Points of a circular arc in the (r, z) plane from angle a0 to a1 (radians, both
/// included) around `center`, `n` segments: helper for revolution profiles.
std::vector<Vec2> arc_points(const Vec2& center, double radius, double a0, double a1, int n);

/// A labelled mesh of about `target_triangles` triangles for scaling benchmarks: the
/// scene sampled by extract_multi_material at the resolution that gives that count
/// (found from a 32^3 trial: triangles grow with the square of the resolution).
/// `resolution_used` (may be null) receives the cells along the longest side.
MeshSoup scaling_model(const ImplicitScene& scene, std::size_t target_triangles, int* resolution_used = nullptr);

/// One model of the bundled set (models/NAME.json + models/gt/NAME.obj): its implicit
/// scene (sampled by `whet sample`) and its exact ground truth, built from one
/// description so the two agree.
struct BundledModel {
  std::string name;
  std::string description;
  ImplicitScene scene;
  MeshSoup ground_truth;
};

/// The bundled models, in a fixed order ("default" first). docs/models.md lists them.
std::vector<BundledModel> bundled_models();

}  // namespace whet
