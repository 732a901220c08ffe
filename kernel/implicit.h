#pragma once
// Implicit (CSG) solids and multi-material scenes, sampled on a regular grid into
// material labels for multi-material extraction (kernel/multi_material.h). Lengths are
// in model units, angles in degrees where a name says _deg. Format: docs/implicit-format.md.
//
// A Solid is a small tree: primitives (box, sphere, cylinder, torus, half-space,
// extruded polygon, revolved profile), booleans (union, intersection, difference) and a
// per-node similarity transform (uniform scale, rotation, translation). Its value at a
// point is a signed distance, negative inside: exact for every primitive (rounded boxes
// included) and for rigid/uniformly scaled placements; booleans use min / max, which is
// exact outside a union and inside an intersection and a bound elsewhere (the zero set,
// hence the labels, is always exact).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kernel/grid.h"
#include "kernel/types.h"

namespace whet {

using Vec2 = Eigen::Vector2d;

/// A similarity placement: world = translation + scale * rotation * local.
struct Transform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  double scale = 1.0;  ///< uniform, > 0

  /// Rotation by angle_deg degrees about `axis` (any non-zero length, right-handed).
  /// Throws InvalidInput for a zero or non-finite axis.
  static Transform rotation_deg(const Vec3& axis, double angle_deg);
  static Transform translate(const Vec3& t);
  static Transform uniform_scale(double s);

  Vec3 apply(const Vec3& local) const { return translation + scale * (rotation * local); }
  Vec3 to_local(const Vec3& world) const {
    return rotation.transpose() * (world - translation) / scale;
  }
  /// The composition "first *this, then `outer`".
  Transform then(const Transform& outer) const;
  bool is_identity() const;
};

/// A node of a CSG tree. Build with the factory functions below; fields not used by a
/// kind are ignored.
struct Solid {
  enum class Kind { Box, Sphere, Cylinder, Torus, HalfSpace, Extrusion, Revolution,
                    Union, Intersection, Difference };
  Kind kind = Kind::Box;
  // Box: [min, max], edges rounded with radius `radius` (0 = exact sharp box).
  // Sphere: center, radius.  Cylinder: center, axis, radius, height (capped, centred).
  // Torus: center, axis, radius (major), radius2 (minor).
  // HalfSpace: {x : axis . x <= offset}, axis normalised.
  // Extrusion: `polygon` in the local xy plane, z in [min.z(), max.z()].
  // Revolution: `polygon` in the (r, z) half plane (r >= 0), revolved about local z.
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double radius = 0.0, radius2 = 0.0, height = 0.0, offset = 0.0;
  std::vector<Vec2> polygon;
  /// Union/Intersection: all children; Difference: children[0] minus the others.
  std::vector<Solid> children;
  /// Placement of this node (applied after the node's own geometry and its children's).
  Transform transform;
};

/// Factories. Each checks its arguments and throws InvalidInput naming the bad one.
Solid make_box(const Vec3& min, const Vec3& max, double rounding_radius = 0.0);
Solid make_sphere(const Vec3& center, double radius);
Solid make_cylinder(const Vec3& center, const Vec3& axis, double radius, double height);
Solid make_torus(const Vec3& center, const Vec3& axis, double major_radius, double minor_radius);
Solid make_half_space(const Vec3& normal, double offset);
/// `polygon` simple (not self-intersecting), >= 3 vertices, either orientation.
Solid make_extrusion(const std::vector<Vec2>& polygon, double z_min, double z_max);
/// `profile` simple, >= 3 vertices, every r >= 0.
Solid make_revolution(const std::vector<Vec2>& profile);
Solid make_union(std::vector<Solid> children);
Solid make_intersection(std::vector<Solid> children);
Solid make_difference(std::vector<Solid> children);
/// `solid` placed by `t` (composed after its existing transform).
Solid transformed(Solid solid, const Transform& t);

/// Signed distance of `p` to the solid (negative inside); see the file comment for
/// where it is exact.
double evaluate(const Solid& solid, const Vec3& p);

/// Signed distance to a 2D polygon (negative inside; exact; either orientation).
double polygon_signed_distance(const std::vector<Vec2>& polygon, const Vec2& p);

/// One material of a scene: a name and the solid it fills.
struct SceneMaterial {
  std::string name;
  Solid solid;
};

/// Several solids, one per material, in priority order: a point belongs to the first
/// material whose solid contains it (evaluate < 0), else to "outside".
/// Label 0 is "outside", label i >= 1 is materials[i - 1].
struct ImplicitScene {
  std::vector<SceneMaterial> materials;

  /// The label of p (0 = outside).
  std::int32_t label_at(const Vec3& p) const;
  /// Signed distance to the REGION of label `label` (material minus every earlier
  /// material; label 0: the complement of all of them), negative inside. The region
  /// distances of the two sides of an interface vanish together on it.
  double region_distance(std::int32_t label, const Vec3& p) const;
  /// "outside" followed by the material names.
  std::vector<std::string> label_names() const;
  /// Checks names (non-empty, unique, not "outside") and every solid; throws
  /// InvalidInput naming the material.
  void check() const;
};

/// An axis-aligned box that contains every material's solid, or an empty box (min >
/// max) when some solid is unbounded (a half-space not intersected away). Conservative.
struct Bounds {
  Vec3 min, max;
  bool empty() const { return !(min.array() <= max.array()).all(); }
};
Bounds solid_bounds(const Solid& solid);
Bounds scene_bounds(const ImplicitScene& scene);

/// Material labels at the nodes of a grid; label 0 = "outside", material_names[label].
struct LabelGrid {
  GridSpec spec;
  std::vector<std::int32_t> labels;
  std::vector<std::string> material_names;

  std::int32_t at(int i, int j, int k) const { return labels[spec.index(i, j, k)]; }
};

/// Checks a LabelGrid (valid spec, labels.size() == num_nodes, every label in
/// [0, material_names.size())); throws InvalidInput naming `what`, the node and value.
void check_label_grid(const LabelGrid& grid, const char* what = "label grid");

struct SampleSceneOptions {
  int threads = 0;  ///< 0 = hardware concurrency; the result does not depend on it
};

/// Labels of the scene at every node of `spec`. Throws InvalidInput for a bad spec or
/// scene.
LabelGrid sample_scene_labels(const ImplicitScene& scene, const GridSpec& spec,
                              const SampleSceneOptions& options = {});

/// The region distance fields (ImplicitScene::region_distance) of every label at the nodes of
/// `spec`, for accurate vertex placement by extract_multi_material's field overload.
/// Memory: one double per node per label.
std::vector<ScalarGrid> sample_scene_fields(const ImplicitScene& scene, const GridSpec& spec,
                                            const SampleSceneOptions& options = {});

}  // namespace whet
