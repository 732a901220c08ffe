// CSG solids, scenes and label sampling. See kernel/implicit.h.
#include "kernel/implicit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

#include "kernel/errors.h"

namespace whet {
namespace {

bool finite3(const Vec3& v) { return v.allFinite(); }

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidInput(message);
}

Vec3 unit_axis(const Vec3& axis, const char* what) {
  require(finite3(axis) && axis.norm() > 0.0, std::string(what) + ": axis must be a finite non-zero vector");
  return axis.normalized();
}

double length2(double x, double y) { return std::sqrt(x * x + y * y); }

// Exact signed distance of a 2D point to the box |q| <= 0 style (IQ's formula).
double box2_combine(double a, double b) {
  const double ax = std::max(a, 0.0), bx = std::max(b, 0.0);
  return std::min(std::max(a, b), 0.0) + length2(ax, bx);
}

double evaluate_local(const Solid& s, const Vec3& p);

double evaluate_primitive(const Solid& s, const Vec3& p) {
  switch (s.kind) {
    case Solid::Kind::Box: {
      const Vec3 c = 0.5 * (s.min + s.max);
      const Vec3 half = 0.5 * (s.max - s.min) - Vec3::Constant(s.radius);
      const Vec3 q = (p - c).cwiseAbs() - half;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - s.radius;
    }
    case Solid::Kind::Sphere:
      return (p - s.center).norm() - s.radius;
    case Solid::Kind::Cylinder: {
      const Vec3 d = p - s.center;
      const double h = d.dot(s.axis);
      const double r = (d - h * s.axis).norm();
      return box2_combine(r - s.radius, std::abs(h) - 0.5 * s.height);
    }
    case Solid::Kind::Torus: {
      const Vec3 d = p - s.center;
      const double h = d.dot(s.axis);
      const double r = (d - h * s.axis).norm();
      return length2(r - s.radius, h) - s.radius2;
    }
    case Solid::Kind::HalfSpace:
      return s.axis.dot(p) - s.offset;
    case Solid::Kind::Extrusion: {
      const double d2 = polygon_signed_distance(s.polygon, Vec2(p.x(), p.y()));
      const double zc = 0.5 * (s.min.z() + s.max.z()), hz = 0.5 * (s.max.z() - s.min.z());
      return box2_combine(d2, std::abs(p.z() - zc) - hz);
    }
    case Solid::Kind::Revolution: {
      // Profile edges on the axis (r = 0) are not surface: a point on the axis takes its
      // sign from just off the axis and its distance from the other edges.
      const double r = length2(p.x(), p.y());
      const Vec2 q(std::max(r, 1e-12), p.z());
      const double d = polygon_signed_distance(s.polygon, q);
      if (std::abs(d) < r) return d;  // the nearest edge is not on the axis
      double best = std::numeric_limits<double>::infinity();
      const std::size_t n = s.polygon.size();
      for (std::size_t i = 0, j = n - 1; i < n; j = i, ++i) {
        const Vec2& a = s.polygon[j];
        const Vec2& b = s.polygon[i];
        if (a.x() == 0.0 && b.x() == 0.0) continue;
        const Vec2 e = b - a, w = q - a;
        const double t = std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (w - e * t).norm());
      }
      return d < 0.0 ? -best : best;
    }
    default:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

double evaluate_local(const Solid& s, const Vec3& p) {
  switch (s.kind) {
    case Solid::Kind::Union: {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& c : s.children) d = std::min(d, evaluate(c, p));
      return d;
    }
    case Solid::Kind::Intersection: {
      double d = -std::numeric_limits<double>::infinity();
      for (const auto& c : s.children) d = std::max(d, evaluate(c, p));
      return d;
    }
    case Solid::Kind::Difference: {
      double d = evaluate(s.children.front(), p);
      for (std::size_t i = 1; i < s.children.size(); ++i) d = std::max(d, -evaluate(s.children[i], p));
      return d;
    }
    default:
      return evaluate_primitive(s, p);
  }
}

void check_polygon(const std::vector<Vec2>& poly, const char* what) {
  require(poly.size() >= 3, std::string(what) + ": needs at least 3 vertices");
  double area2 = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    require(poly[i].allFinite(), std::string(what) + ": vertex " + std::to_string(i) + " is not finite");
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  require(std::abs(area2) > 0.0, std::string(what) + ": polygon has zero area");
}

struct BoundsX {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
  bool unbounded = false;
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

BoundsX bounds_of(const Solid& s) {
  BoundsX b;
  switch (s.kind) {
    case Solid::Kind::Box:
      b.extend(s.min);
      b.extend(s.max);
      break;
    case Solid::Kind::Sphere:
      b.extend(s.center - Vec3::Constant(s.radius));
      b.extend(s.center + Vec3::Constant(s.radius));
      break;
    case Solid::Kind::Cylinder: {
      const double e = 0.5 * s.height + s.radius;
      b.extend(s.center - Vec3::Constant(e));
      b.extend(s.center + Vec3::Constant(e));
      break;
    }
    case Solid::Kind::Torus: {
      const double e = s.radius + s.radius2;
      b.extend(s.center - Vec3::Constant(e));
      b.extend(s.center + Vec3::Constant(e));
      break;
    }
    case Solid::Kind::HalfSpace:
      b.unbounded = true;
      break;
    case Solid::Kind::Extrusion:
      for (const auto& v : s.polygon) {
        b.extend(Vec3(v.x(), v.y(), s.min.z()));
        b.extend(Vec3(v.x(), v.y(), s.max.z()));
      }
      break;
    case Solid::Kind::Revolution: {
      double rmax = 0.0, zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
      for (const auto& v : s.polygon) {
        rmax = std::max(rmax, v.x());
        zmin = std::min(zmin, v.y());
        zmax = std::max(zmax, v.y());
      }
      b.extend(Vec3(-rmax, -rmax, zmin));
      b.extend(Vec3(rmax, rmax, zmax));
      break;
    }
    case Solid::Kind::Union:
      for (const auto& c : s.children) {
        const BoundsX cb = bounds_of(c);
        if (cb.unbounded) b.unbounded = true;
        b.extend(cb.min);
        b.extend(cb.max);
      }
      break;
    case Solid::Kind::Intersection: {
      bool any = false;
      for (const auto& c : s.children) {
        const BoundsX cb = bounds_of(c);
        if (cb.unbounded) continue;
        if (!any) {
          b = cb;
          any = true;
        } else {
          b.min = b.min.cwiseMax(cb.min);
          b.max = b.max.cwiseMin(cb.max);
        }
      }
      if (!any) b.unbounded = true;
      break;
    }
    case Solid::Kind::Difference:
      b = bounds_of(s.children.front());
      break;
  }
  if (b.unbounded || s.transform.is_identity()) return b;
  if (!(b.min.array() <= b.max.array()).all()) return b;  // empty stays empty
  BoundsX t;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? b.max.x() : b.min.x(), (c & 2) ? b.max.y() : b.min.y(),
                      (c & 4) ? b.max.z() : b.min.z());
    t.extend(s.transform.apply(corner));
  }
  return t;
}

void check_solid(const Solid& s, const std::string& where) {
  require(std::isfinite(s.transform.scale) && s.transform.scale > 0.0, where + ": scale must be > 0");
  require(s.transform.rotation.allFinite() && s.transform.translation.allFinite(),
          where + ": transform is not finite");
  switch (s.kind) {
    case Solid::Kind::Union:
    case Solid::Kind::Intersection:
    case Solid::Kind::Difference:
      require(!s.children.empty(), where + ": boolean needs at least one child");
      for (std::size_t i = 0; i < s.children.size(); ++i)
        check_solid(s.children[i], where + "/children/" + std::to_string(i));
      break;
    default:
      break;
  }
}

}  // namespace

Transform Transform::rotation_deg(const Vec3& axis, double angle_deg) {
  require(std::isfinite(angle_deg), "rotation: angle is not finite");
  Transform t;
  t.rotation = Eigen::AngleAxisd(angle_deg * M_PI / 180.0, unit_axis(axis, "rotation")).toRotationMatrix();
  return t;
}

Transform Transform::translate(const Vec3& v) {
  require(finite3(v), "translation is not finite");
  Transform t;
  t.translation = v;
  return t;
}

Transform Transform::uniform_scale(double s) {
  require(std::isfinite(s) && s > 0.0, "scale must be a finite number > 0");
  Transform t;
  t.scale = s;
  return t;
}

Transform Transform::then(const Transform& outer) const {
  // outer(inner(x)) = t_o + s_o R_o (t_i + s_i R_i x)
  Transform r;
  r.rotation = outer.rotation * rotation;
  r.scale = outer.scale * scale;
  r.translation = outer.translation + outer.scale * (outer.rotation * translation);
  return r;
}

bool Transform::is_identity() const {
  return scale == 1.0 && translation == Vec3::Zero() && rotation == Eigen::Matrix3d::Identity();
}

Solid make_box(const Vec3& min, const Vec3& max, double rounding_radius) {
  require(finite3(min) && finite3(max), "box: corners must be finite");
  require((min.array() < max.array()).all(), "box: min must be below max on every axis");
  require(std::isfinite(rounding_radius) && rounding_radius >= 0.0 &&
              rounding_radius <= 0.5 * (max - min).minCoeff(),
          "box: rounded must be in [0, half the smallest side]");
  Solid s;
  s.kind = Solid::Kind::Box;
  s.min = min;
  s.max = max;
  s.radius = rounding_radius;
  return s;
}

Solid make_sphere(const Vec3& center, double radius) {
  require(finite3(center), "sphere: center must be finite");
  require(std::isfinite(radius) && radius > 0.0, "sphere: radius must be > 0");
  Solid s;
  s.kind = Solid::Kind::Sphere;
  s.center = center;
  s.radius = radius;
  return s;
}

Solid make_cylinder(const Vec3& center, const Vec3& axis, double radius, double height) {
  require(finite3(center), "cylinder: center must be finite");
  require(std::isfinite(radius) && radius > 0.0, "cylinder: radius must be > 0");
  require(std::isfinite(height) && height > 0.0, "cylinder: height must be > 0");
  Solid s;
  s.kind = Solid::Kind::Cylinder;
  s.center = center;
  s.axis = unit_axis(axis, "cylinder");
  s.radius = radius;
  s.height = height;
  return s;
}

Solid make_torus(const Vec3& center, const Vec3& axis, double major_radius, double minor_radius) {
  require(finite3(center), "torus: center must be finite");
  require(std::isfinite(minor_radius) && minor_radius > 0.0, "torus: minor_radius must be > 0");
  require(std::isfinite(major_radius) && major_radius > minor_radius,
          "torus: major_radius must be > minor_radius");
  Solid s;
  s.kind = Solid::Kind::Torus;
  s.center = center;
  s.axis = unit_axis(axis, "torus");
  s.radius = major_radius;
  s.radius2 = minor_radius;
  return s;
}

Solid make_half_space(const Vec3& normal, double offset) {
  require(std::isfinite(offset), "half_space: offset must be finite");
  Solid s;
  s.kind = Solid::Kind::HalfSpace;
  s.axis = unit_axis(normal, "half_space");
  s.offset = offset / normal.norm();
  return s;
}

Solid make_extrusion(const std::vector<Vec2>& polygon, double z_min, double z_max) {
  check_polygon(polygon, "extrusion");
  require(std::isfinite(z_min) && std::isfinite(z_max) && z_min < z_max, "extrusion: z_min must be below z_max");
  Solid s;
  s.kind = Solid::Kind::Extrusion;
  s.polygon = polygon;
  s.min = Vec3(0, 0, z_min);
  s.max = Vec3(0, 0, z_max);
  return s;
}

Solid make_revolution(const std::vector<Vec2>& profile) {
  check_polygon(profile, "revolution");
  for (std::size_t i = 0; i < profile.size(); ++i)
    require(profile[i].x() >= 0.0, "revolution: profile vertex " + std::to_string(i) + " has r < 0");
  Solid s;
  s.kind = Solid::Kind::Revolution;
  s.polygon = profile;
  return s;
}

namespace {
Solid make_boolean(Solid::Kind kind, std::vector<Solid> children, const char* what) {
  require(!children.empty(), std::string(what) + ": needs at least one child");
  Solid s;
  s.kind = kind;
  s.children = std::move(children);
  return s;
}
}  // namespace

Solid make_union(std::vector<Solid> c) { return make_boolean(Solid::Kind::Union, std::move(c), "union"); }
Solid make_intersection(std::vector<Solid> c) {
  return make_boolean(Solid::Kind::Intersection, std::move(c), "intersection");
}
Solid make_difference(std::vector<Solid> c) {
  return make_boolean(Solid::Kind::Difference, std::move(c), "difference");
}

Solid transformed(Solid solid, const Transform& t) {
  solid.transform = solid.transform.then(t);
  return solid;
}

double evaluate(const Solid& solid, const Vec3& p) {
  if (solid.transform.is_identity()) return evaluate_local(solid, p);
  return solid.transform.scale * evaluate_local(solid, solid.transform.to_local(p));
}

double polygon_signed_distance(const std::vector<Vec2>& v, const Vec2& p) {
  // Inigo Quilez's exact polygon distance with a crossing-number sign.
  const std::size_t n = v.size();
  double d = (p - v[0]).squaredNorm();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i, ++i) {
    const Vec2 e = v[j] - v[i];
    const Vec2 w = p - v[i];
    const double t = std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (w - e * t).squaredNorm());
    const bool c1 = p.y() >= v[i].y(), c2 = p.y() < v[j].y(), c3 = e.x() * w.y() > e.y() * w.x();
    if ((c1 && c2 && c3) || (!c1 && !c2 && !c3)) inside = !inside;
  }
  return inside ? -std::sqrt(d) : std::sqrt(d);
}

std::int32_t ImplicitScene::label_at(const Vec3& p) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (evaluate(materials[i].solid, p) < 0.0) return static_cast<std::int32_t>(i + 1);
  return 0;
}

double ImplicitScene::region_distance(std::int32_t label, const Vec3& p) const {
  // region_m = S_m \ (S_1 u ... u S_{m-1}); outside = complement of the union.
  const std::size_t n = label == 0 ? materials.size() : static_cast<std::size_t>(label - 1);
  double earlier = std::numeric_limits<double>::infinity();  // min over earlier solids
  for (std::size_t i = 0; i < n; ++i) earlier = std::min(earlier, evaluate(materials[i].solid, p));
  if (label == 0) return -earlier;
  return std::max(evaluate(materials[n].solid, p), -earlier);
}

std::vector<std::string> ImplicitScene::label_names() const {
  std::vector<std::string> names{"outside"};
  for (const auto& m : materials) names.push_back(m.name);
  return names;
}

void ImplicitScene::check() const {
  require(!materials.empty(), "scene: no materials");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const std::string where = "scene material " + std::to_string(i) + " '" + materials[i].name + "'";
    require(!materials[i].name.empty(), where + ": empty name");
    require(materials[i].name != "outside", where + ": the name 'outside' is reserved");
    require(materials[i].name.find('|') == std::string::npos, where + ": name must not contain '|'");
    require(seen.insert(materials[i].name).second, where + ": duplicate name");
    check_solid(materials[i].solid, where);
  }
}

Bounds solid_bounds(const Solid& solid) {
  const BoundsX b = bounds_of(solid);
  if (b.unbounded) return Bounds{Vec3::Constant(1.0), Vec3::Constant(-1.0)};
  return Bounds{b.min, b.max};
}

Bounds scene_bounds(const ImplicitScene& scene) {
  BoundsX b;
  for (const auto& m : scene.materials) {
    const BoundsX mb = bounds_of(m.solid);
    if (mb.unbounded) return Bounds{Vec3::Constant(1.0), Vec3::Constant(-1.0)};
    b.extend(mb.min);
    b.extend(mb.max);
  }
  return Bounds{b.min, b.max};
}

void check_label_grid(const LabelGrid& grid, const char* what) {
  check_grid_spec(grid.spec, what);
  require(grid.labels.size() == grid.spec.num_nodes(),
          std::string(what) + ": " + std::to_string(grid.labels.size()) + " labels for " +
              std::to_string(grid.spec.num_nodes()) + " nodes");
  require(!grid.material_names.empty(), std::string(what) + ": no material names");
  const auto n = static_cast<std::int32_t>(grid.material_names.size());
  for (std::size_t i = 0; i < grid.labels.size(); ++i) {
    if (grid.labels[i] < 0 || grid.labels[i] >= n) {
      const std::size_t nx = std::size_t(grid.spec.dims[0]), ny = std::size_t(grid.spec.dims[1]);
      throw InvalidInput(std::string(what) + ": node (" + std::to_string(i % nx) + ", " +
                         std::to_string((i / nx) % ny) + ", " + std::to_string(i / (nx * ny)) +
                         ") has label " + std::to_string(grid.labels[i]) + ", expected 0.." +
                         std::to_string(n - 1));
    }
  }
}

namespace {
template <class F>
void for_each_slice(const GridSpec& spec, int threads, F&& f) {
  int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  n = std::clamp(n, 1, std::max(1, spec.dims[2]));
  if (n == 1) {
    for (int k = 0; k < spec.dims[2]; ++k) f(k);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < n; ++t)
    pool.emplace_back([&, t] {
      for (int k = t; k < spec.dims[2]; k += n) f(k);
    });
  for (auto& th : pool) th.join();
}
}  // namespace

LabelGrid sample_scene_labels(const ImplicitScene& scene, const GridSpec& spec, const SampleSceneOptions& options) {
  scene.check();
  check_grid_spec(spec, "sample_scene_labels grid");
  LabelGrid out;
  out.spec = spec;
  out.material_names = scene.label_names();
  out.labels.assign(spec.num_nodes(), 0);
  for_each_slice(spec, options.threads, [&](int k) {
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) out.labels[spec.index(i, j, k)] = scene.label_at(spec.node(i, j, k));
  });
  return out;
}

std::vector<ScalarGrid> sample_scene_fields(const ImplicitScene& scene, const GridSpec& spec,
                                            const SampleSceneOptions& options) {
  scene.check();
  check_grid_spec(spec, "sample_scene_fields grid");
  const std::size_t labels = scene.materials.size() + 1;
  std::vector<ScalarGrid> fields(labels);
  for (auto& f : fields) {
    f.spec = spec;
    f.values.assign(spec.num_nodes(), 0.0);
  }
  for_each_slice(spec, options.threads, [&](int k) {
    std::vector<double> d(scene.materials.size());
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) {
        const Vec3 p = spec.node(i, j, k);
        for (std::size_t m = 0; m < d.size(); ++m) d[m] = evaluate(scene.materials[m].solid, p);
        double earlier = std::numeric_limits<double>::infinity();
        const std::size_t idx = spec.index(i, j, k);
        for (std::size_t m = 0; m < d.size(); ++m) {
          fields[m + 1].values[idx] = std::max(d[m], -earlier);
          earlier = std::min(earlier, d[m]);
        }
        fields[0].values[idx] = -earlier;
      }
  });
  return fields;
}

}  // namespace whet
