// Unseen models (kernel/shape_generators_unseen.h): convex polyhedra from half-spaces,
// a cylinder cut by a slanted plane, and assemblies built by the bundled generators.
#include "kernel/shape_generators_unseen.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "kernel/errors.h"

namespace whet {
namespace {

// Appends triangle (a, b, c) turned so that its normal agrees with `outward`.
void add_oriented(MeshSoup& soup, std::int32_t a, std::int32_t b, std::int32_t c, const Vec3& outward) {
  const Vec3& pa = soup.positions[std::size_t(a)];
  const Vec3 n = (soup.positions[std::size_t(b)] - pa).cross(soup.positions[std::size_t(c)] - pa);
  if (n.dot(outward) < 0.0) std::swap(b, c);
  soup.triangles.push_back(Tri{a, b, c});
  soup.triangle_patch.push_back(0);
}

MeshSoup one_material_soup(const std::string& material) {
  MeshSoup soup;
  soup.patches.push_back(PatchInfo{"outside|" + material, "outside", material});
  return soup;
}

std::pair<Vec3, Vec3> box_pair(double x0, double y0, double z0, double x1, double y1, double z1) {
  return {Vec3(x0, y0, z0), Vec3(x1, y1, z1)};
}

Transform turn(const Vec3& axis, double deg, const Vec3& shift = Vec3::Zero()) {
  return Transform::rotation_deg(axis, deg).then(Transform::translate(shift));
}

// Vertices of the polyhedron (local frame), merged.
std::vector<Vec3> polyhedron_vertices(const std::vector<UnseenHalfSpace>& planes, double* size) {
  const std::size_t n = planes.size();
  if (n < 4) throw InvalidInput("convex polyhedron: needs at least 4 planes");
  std::vector<Vec3> verts;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Matrix3d m;
        m.row(0) = planes[i].normal.transpose();
        m.row(1) = planes[j].normal.transpose();
        m.row(2) = planes[k].normal.transpose();
        if (std::abs(m.determinant()) < 1e-12) continue;
        const Vec3 x = m.partialPivLu().solve(Vec3(planes[i].offset, planes[j].offset, planes[k].offset));
        bool inside = true;
        for (const auto& p : planes)
          if (p.normal.dot(x) > p.offset + 1e-9 * p.normal.norm()) inside = false;
        if (inside) verts.push_back(x);
      }
  if (verts.size() < 4) throw InvalidInput("convex polyhedron: empty or degenerate");
  Vec3 lo = verts[0], hi = verts[0];
  for (const Vec3& v : verts) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double s = (hi - lo).norm();
  std::vector<Vec3> merged;
  for (const Vec3& v : verts)
    if (std::none_of(merged.begin(), merged.end(), [&](const Vec3& w) { return (w - v).norm() < 1e-9 * s; }))
      merged.push_back(v);
  if (size) *size = s;
  return merged;
}

}  // namespace

MeshSoup convex_polyhedron_mesh(const std::vector<UnseenHalfSpace>& planes, const std::string& material,
                                const Transform& placement) {
  double size = 0.0;
  const std::vector<Vec3> verts = polyhedron_vertices(planes, &size);
  MeshSoup soup = one_material_soup(material);
  soup.positions = verts;
  for (const auto& p : planes) {
    const Vec3 nu = p.normal.normalized();
    std::vector<std::int32_t> face;
    for (std::size_t v = 0; v < verts.size(); ++v)
      if (std::abs(nu.dot(verts[v]) - p.offset / p.normal.norm()) < 1e-9 * size) face.push_back(std::int32_t(v));
    if (face.size() < 3) throw InvalidInput("convex polyhedron: a plane carries no face");
    Vec3 c = Vec3::Zero();
    for (auto v : face) c += verts[std::size_t(v)];
    c /= double(face.size());
    const Vec3 u = (verts[std::size_t(face[0])] - c).normalized();
    const Vec3 w = nu.cross(u);
    auto angle = [&](std::int32_t v) {
      const Vec3 d = verts[std::size_t(v)] - c;
      return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(face.begin(), face.end(), [&](std::int32_t a, std::int32_t b) { return angle(a) < angle(b); });
    for (std::size_t t = 1; t + 1 < face.size(); ++t) add_oriented(soup, face[0], face[t], face[t + 1], nu);
  }
  for (auto& x : soup.positions) x = placement.apply(x);
  return soup;
}

Solid convex_polyhedron_solid(const std::vector<UnseenHalfSpace>& planes, const Transform& placement) {
  const std::vector<Vec3> verts = polyhedron_vertices(planes, nullptr);
  Vec3 lo = placement.apply(verts[0]), hi = lo;
  for (const Vec3& v : verts) {
    const Vec3 p = placement.apply(v);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const Vec3 grow = 0.01 * (hi - lo);
  std::vector<Solid> parts{make_box(lo - grow, hi + grow)};
  for (const auto& p : planes) {
    const Vec3 n = placement.rotation * p.normal;
    parts.push_back(make_half_space(n, placement.scale * p.offset + n.dot(placement.translation)));
  }
  return make_intersection(std::move(parts));
}

namespace {

// A prism over the polygon circumscribed about the circle of radius `r` whose side
// normals point at the given angles (degrees, increasing, consecutive turns < 180),
// z in [-h/2, h/2]. Consecutive normal angles are the turns of the prism's side edges.
std::vector<UnseenHalfSpace> tangential_prism(const std::vector<double>& normal_deg, double r, double h) {
  std::vector<UnseenHalfSpace> planes;
  for (double a : normal_deg) {
    const double t = a * M_PI / 180.0;
    planes.push_back({Vec3(std::cos(t), std::sin(t), 0.0), r});
  }
  planes.push_back({Vec3(0, 0, 1), 0.5 * h});
  planes.push_back({Vec3(0, 0, -1), 0.5 * h});
  return planes;
}

BundledModel polyhedron_model(const std::string& name, const std::string& description,
                              const std::vector<UnseenHalfSpace>& planes, const Transform& place) {
  ImplicitScene scene;
  scene.materials.push_back({"steel", convex_polyhedron_solid(planes, place)});
  return BundledModel{name, description, scene, convex_polyhedron_mesh(planes, "steel", place)};
}

// Cylinder x^2 + y^2 <= r^2 between z = z0 and the plane z = slope * x + c (local frame),
// `segments` steps around the axis: every ground-truth vertex on the top rim lies exactly
// on both the cylinder and the plane.
BundledModel slant_cylinder_model(double r, double z0, double slope, double c, int segments, const Transform& place) {
  MeshSoup soup = one_material_soup("steel");
  const std::int32_t bottom_c = 0, top_c = 1;
  soup.positions.push_back(Vec3(0, 0, z0));
  soup.positions.push_back(Vec3(0, 0, c));
  for (int k = 0; k < segments; ++k) {
    const double t = 2.0 * M_PI * k / segments;
    const double x = r * std::cos(t), y = r * std::sin(t);
    soup.positions.push_back(Vec3(x, y, z0));
    soup.positions.push_back(Vec3(x, y, slope * x + c));
  }
  const Vec3 up(-slope, 0.0, 1.0);
  for (int k = 0; k < segments; ++k) {
    const std::int32_t b0 = 2 + 2 * k, t0 = b0 + 1;
    const std::int32_t b1 = 2 + 2 * ((k + 1) % segments), t1 = b1 + 1;
    const double tm = 2.0 * M_PI * (k + 0.5) / segments;
    const Vec3 out(std::cos(tm), std::sin(tm), 0.0);
    add_oriented(soup, bottom_c, b0, b1, Vec3(0, 0, -1));
    add_oriented(soup, top_c, t0, t1, up);
    add_oriented(soup, b0, b1, t1, out);
    add_oriented(soup, b0, t1, t0, out);
  }
  for (auto& x : soup.positions) x = place.apply(x);
  // Implicit: capped cylinder (taller than needed) cut by the plane, inside a tight box.
  const double ztop = std::abs(slope) * r + c;
  const double hc = 2.0 * (ztop - z0);
  std::vector<Solid> parts{make_box(Vec3(-r, -r, z0) - Vec3::Constant(0.01 * r), Vec3(r, r, ztop) + Vec3::Constant(0.01 * r)),
                           make_cylinder(Vec3(0, 0, z0 + 0.5 * hc), Vec3::UnitZ(), r, hc),
                           make_half_space(up, c)};
  ImplicitScene scene;
  scene.materials.push_back({"steel", transformed(make_intersection(std::move(parts)), place)});
  return BundledModel{"slant_cylinder",
                      "Cylinder r = 0.35 cut by a plane slanted 35 degrees: an elliptic sharp edge whose turn "
                      "varies from 55 degrees (shallow) to 125 degrees (acute, a 55-degree wedge) along it; tilted.",
                      scene, soup};
}

}  // namespace

std::vector<BundledModel> unseen_models() {
  std::vector<BundledModel> out;
  // Knife wedge: triangular prism with interior angles 40, 60, 80 degrees (side-edge turns
  // 140, 120, 100): an acute edge below a cell thick near its tip at 64^3.
  out.push_back(polyhedron_model("knife_wedge",
                                 "Triangular prism with interior angles 40, 60 and 80 degrees (turns 140, 120, "
                                 "100): an acute knife edge, thinner than a cell near its tip at 64^3; rotated.",
                                 tangential_prism({0.0, 140.0, 260.0}, 0.25, 1.2),
                                 turn(Vec3(0.3, 1.0, 0.2), 23.0).then(Transform::rotation_deg(Vec3(0, 0, 1), 8.0))));
  // Shallow prism: side-edge turns 90, 30, 40, 55, 60, 85 degrees: two edges under the
  // metric's 50-degree feature cut (must stay under 41.4 degrees) and two just above it.
  out.push_back(polyhedron_model("shallow_prism",
                                 "Hexagonal prism with side-edge turns 90, 30, 40, 55, 60 and 85 degrees: shallow "
                                 "edges on both sides of the metric's 50-degree feature cut; rotated.",
                                 tangential_prism({0.0, 90.0, 120.0, 160.0, 215.0, 275.0}, 0.4, 0.9),
                                 turn(Vec3(1.0, 0.4, 0.3), 19.0)));
  // Square pyramid: an apex where four faces meet, base edges turning 122 degrees.
  {
    const double h = 0.8, a = 0.5;  // height, half base
    std::vector<UnseenHalfSpace> planes{{Vec3(0, 0, -1), 0.0}};
    for (int k = 0; k < 4; ++k) {
      const double t = 0.5 * M_PI * k;
      planes.push_back({Vec3(h * std::cos(t), h * std::sin(t), a), h * a});
    }
    out.push_back(polyhedron_model("pyramid",
                                   "Square pyramid, base 1 x 1, height 0.8: an apex where four faces meet (side "
                                   "edges turn 74 degrees, base edges 122); tilted.",
                                   planes, turn(Vec3(0.6, 1.0, 0.1), 27.0)));
  }
  {
    const double slope = std::tan(35.0 * M_PI / 180.0);
    out.push_back(slant_cylinder_model(0.35, -0.45, slope, 0.35, 256, turn(Vec3(1.0, 0.2, 0.0), 15.0)));
  }
  {  // four materials meeting along one circle
    RevolvedAssembly a;
    a.materials = {{"core_low", {{0.0, 0.3, 0.0, 0.5}}},
                   {"ring_low", {{0.3, 0.55, 0.0, 0.5}}},
                   {"core_high", {{0.0, 0.3, 0.5, 1.0}}},
                   {"ring_high", {{0.3, 0.55, 0.5, 1.0}}}};
    a.placement = turn(Vec3(1.0, 0.3, 0.0), 70.0);
    out.push_back(BundledModel{"mm_quad_ring",
                               "Cylinder of four materials (two cores stacked, two rings around them): four "
                               "materials meet along the circle r = 0.3, z = 0.5 inside it, three along r = 0.55 "
                               "on its surface; tilted 70 degrees.",
                               revolved_assembly_scene(a), revolved_assembly_mesh(a, 192)});
  }
  {  // a rib about two cells thick at 64^3
    BoxAssembly a;
    a.materials = {{"steel", {box_pair(0.0, 0.0, 0.0, 2.0, 1.0, 0.2), box_pair(0.2, 0.467, 0.2, 1.8, 0.533, 0.6)}}};
    a.placement = turn(Vec3(0.1, 0.3, 1.0), 21.0);
    out.push_back(BundledModel{"thin_rib",
                               "Plate with a rib 0.066 thick (about two cells at 64^3) and 0.4 high: two sharp "
                               "edges two cells apart on a thin wall; rotated.",
                               box_assembly_scene(a), box_assembly_mesh(a)});
  }
  return out;
}

}  // namespace whet
