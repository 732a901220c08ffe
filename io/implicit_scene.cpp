// JSON <-> implicit scene. See io/implicit_scene.h and docs/implicit-format.md.
#include "io/implicit_scene.h"

#include <Eigen/Geometry>
#include <cmath>
#include <set>

#include "kernel/errors.h"

namespace whet {
namespace {

using nlohmann::json;

std::string type_name(const json& j) {
  if (j.is_number()) return "number";
  return j.type_name();
}

[[noreturn]] void fail(const std::string& ptr, const std::string& message) {
  throw InvalidInput((ptr.empty() ? std::string("/") : ptr) + ": " + message);
}

void allow_keys(const json& j, const std::string& ptr, std::initializer_list<const char*> keys) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : keys) ok = ok || it.key() == k;
    if (!ok) {
      std::string list;
      for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
      fail(ptr + "/" + it.key(), "unknown key '" + it.key() + "' (expected one of: " + list + ")");
    }
  }
}

const json& need(const json& j, const std::string& ptr, const char* key) {
  if (!j.contains(key)) fail(ptr, std::string("missing required key '") + key + "'");
  return j.at(key);
}

double number(const json& j, const std::string& ptr) {
  if (!j.is_number()) fail(ptr, "expected a number, got " + type_name(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(ptr, "expected a finite number");
  return v;
}

double positive(const json& j, const std::string& ptr) {
  const double v = number(j, ptr);
  if (!(v > 0.0)) fail(ptr, "expected a number > 0, got " + j.dump());
  return v;
}

Vec3 vec3(const json& j, const std::string& ptr) {
  if (!j.is_array() || j.size() != 3) fail(ptr, "expected an array of 3 numbers, got " + (j.is_array() ? "an array of " + std::to_string(j.size()) : type_name(j)));
  return Vec3(number(j[0], ptr + "/0"), number(j[1], ptr + "/1"), number(j[2], ptr + "/2"));
}

std::vector<Vec2> polygon(const json& j, const std::string& ptr) {
  if (!j.is_array()) fail(ptr, "expected an array of [x, y] pairs, got " + type_name(j));
  if (j.size() < 3) fail(ptr, "expected at least 3 vertices, got " + std::to_string(j.size()));
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = ptr + "/" + std::to_string(i);
    if (!j[i].is_array() || j[i].size() != 2) fail(p, "expected an array of 2 numbers");
    out.emplace_back(number(j[i][0], p + "/0"), number(j[i][1], p + "/1"));
  }
  return out;
}

Transform transform(const json& j, const std::string& ptr) {
  if (!j.is_object()) fail(ptr, "expected an object, got " + type_name(j));
  allow_keys(j, ptr, {"scale", "rotate", "translate"});
  Transform t;
  if (j.contains("scale")) t = t.then(Transform::uniform_scale(positive(j.at("scale"), ptr + "/scale")));
  if (j.contains("rotate")) {
    const json& r = j.at("rotate");
    const std::string rp = ptr + "/rotate";
    if (!r.is_object()) fail(rp, "expected an object {\"axis\": [x, y, z], \"angle_deg\": a}, got " + type_name(r));
    allow_keys(r, rp, {"axis", "angle_deg"});
    const Vec3 axis = vec3(need(r, rp, "axis"), rp + "/axis");
    if (axis.norm() == 0.0) fail(rp + "/axis", "expected a non-zero axis");
    t = t.then(Transform::rotation_deg(axis, number(need(r, rp, "angle_deg"), rp + "/angle_deg")));
  }
  if (j.contains("translate")) t = t.then(Transform::translate(vec3(j.at("translate"), ptr + "/translate")));
  return t;
}

// Runs a factory and turns its InvalidInput into one that names the node's pointer.
template <class F>
Solid build(const std::string& ptr, F&& f) {
  try {
    return f();
  } catch (const InvalidInput& e) {
    fail(ptr, e.what());
  }
}

}  // namespace

Solid parse_implicit_solid(const json& j, const std::string& ptr) {
  if (!j.is_object()) fail(ptr, "expected an object (a solid), got " + type_name(j));
  const json& tj = need(j, ptr, "type");
  if (!tj.is_string()) fail(ptr + "/type", "expected a string, got " + type_name(tj));
  const std::string type = tj.get<std::string>();
  auto num = [&](const char* k) { return number(need(j, ptr, k), ptr + "/" + k); };
  auto pos = [&](const char* k) { return positive(need(j, ptr, k), ptr + "/" + k); };
  auto v3 = [&](const char* k) { return vec3(need(j, ptr, k), ptr + "/" + k); };
  auto axis = [&]() { return j.contains("axis") ? vec3(j.at("axis"), ptr + "/axis") : Vec3(Vec3::UnitZ()); };
  Solid s;
  if (type == "box") {
    allow_keys(j, ptr, {"type", "min", "max", "rounded", "transform"});
    const Vec3 lo = v3("min"), hi = v3("max");
    for (int a = 0; a < 3; ++a)
      if (!(lo[a] < hi[a])) fail(ptr + "/max/" + std::to_string(a), "expected max > min on every axis");
    const double r = j.contains("rounded") ? number(j.at("rounded"), ptr + "/rounded") : 0.0;
    if (r < 0.0 || r > 0.5 * (hi - lo).minCoeff())
      fail(ptr + "/rounded", "expected a radius in [0, half the smallest side]");
    s = make_box(lo, hi, r);
  } else if (type == "sphere") {
    allow_keys(j, ptr, {"type", "center", "radius", "transform"});
    s = make_sphere(v3("center"), pos("radius"));
  } else if (type == "cylinder") {
    allow_keys(j, ptr, {"type", "center", "axis", "radius", "height", "transform"});
    const Vec3 c = v3("center"), a = axis();
    const double r = pos("radius"), h = pos("height");
    s = build(ptr + "/axis", [&] { return make_cylinder(c, a, r, h); });
  } else if (type == "torus") {
    allow_keys(j, ptr, {"type", "center", "axis", "major_radius", "minor_radius", "transform"});
    const Vec3 c = v3("center"), a = axis();
    const double big = pos("major_radius"), small = pos("minor_radius");
    if (!(big > small)) fail(ptr + "/major_radius", "expected major_radius > minor_radius");
    s = build(ptr + "/axis", [&] { return make_torus(c, a, big, small); });
  } else if (type == "half_space") {
    allow_keys(j, ptr, {"type", "normal", "offset", "transform"});
    const Vec3 n = v3("normal");
    const double o = num("offset");
    s = build(ptr + "/normal", [&] { return make_half_space(n, o); });
  } else if (type == "extrusion") {
    allow_keys(j, ptr, {"type", "polygon", "z", "transform"});
    const auto poly = polygon(need(j, ptr, "polygon"), ptr + "/polygon");
    const json& z = need(j, ptr, "z");
    if (!z.is_array() || z.size() != 2) fail(ptr + "/z", "expected [z_min, z_max]");
    const double z0 = number(z[0], ptr + "/z/0"), z1 = number(z[1], ptr + "/z/1");
    if (!(z0 < z1)) fail(ptr + "/z", "expected z_min < z_max");
    s = build(ptr + "/polygon", [&] { return make_extrusion(poly, z0, z1); });
  } else if (type == "revolution") {
    allow_keys(j, ptr, {"type", "profile", "transform"});
    const auto prof = polygon(need(j, ptr, "profile"), ptr + "/profile");
    s = build(ptr + "/profile", [&] { return make_revolution(prof); });
  } else if (type == "union" || type == "intersection" || type == "difference") {
    allow_keys(j, ptr, {"type", "children", "transform"});
    const json& c = need(j, ptr, "children");
    const std::string cp = ptr + "/children";
    if (!c.is_array()) fail(cp, "expected an array of solids, got " + type_name(c));
    if (c.empty()) fail(cp, "expected at least one solid");
    std::vector<Solid> kids;
    for (std::size_t i = 0; i < c.size(); ++i) kids.push_back(parse_implicit_solid(c[i], cp + "/" + std::to_string(i)));
    s = type == "union" ? make_union(std::move(kids))
        : type == "intersection" ? make_intersection(std::move(kids))
                                 : make_difference(std::move(kids));
  } else {
    fail(ptr + "/type",
         "unknown solid type '" + type +
             "' (expected box, sphere, cylinder, torus, half_space, extrusion, revolution, union, intersection, "
             "difference)");
  }
  if (j.contains("transform")) s = transformed(std::move(s), transform(j.at("transform"), ptr + "/transform"));
  return s;
}

ImplicitScene parse_implicit_scene(const json& j, const std::string& ptr) {
  if (!j.is_object()) fail(ptr, "expected an object, got " + type_name(j));
  allow_keys(j, ptr, {"materials"});
  const json& ms = need(j, ptr, "materials");
  const std::string mp = ptr + "/materials";
  if (!ms.is_array()) fail(mp, "expected an array, got " + type_name(ms));
  if (ms.empty()) fail(mp, "expected at least one material");
  ImplicitScene scene;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const std::string p = mp + "/" + std::to_string(i);
    const json& m = ms[i];
    if (!m.is_object()) fail(p, "expected an object {\"material\": NAME, \"solid\": {...}}, got " + type_name(m));
    allow_keys(m, p, {"material", "solid"});
    const json& name = need(m, p, "material");
    if (!name.is_string()) fail(p + "/material", "expected a string, got " + type_name(name));
    const std::string n = name.get<std::string>();
    if (n.empty() || n == "outside" || n.find('|') != std::string::npos || n.find(' ') != std::string::npos)
      fail(p + "/material", "expected a non-empty name without '|' or spaces, other than 'outside'");
    if (!seen.insert(n).second) fail(p + "/material", "material '" + n + "' is listed twice");
    scene.materials.push_back({n, parse_implicit_solid(need(m, p, "solid"), p + "/solid")});
  }
  return scene;
}

namespace {
json arr(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json arr(const std::vector<Vec2>& poly) {
  json a = json::array();
  for (const auto& v : poly) a.push_back(json::array({v.x(), v.y()}));
  return a;
}
}  // namespace

json implicit_solid_to_json(const Solid& s) {
  json j;
  switch (s.kind) {
    case Solid::Kind::Box:
      j = {{"type", "box"}, {"min", arr(s.min)}, {"max", arr(s.max)}};
      if (s.radius > 0.0) j["rounded"] = s.radius;
      break;
    case Solid::Kind::Sphere:
      j = {{"type", "sphere"}, {"center", arr(s.center)}, {"radius", s.radius}};
      break;
    case Solid::Kind::Cylinder:
      j = {{"type", "cylinder"}, {"center", arr(s.center)}, {"axis", arr(s.axis)}, {"radius", s.radius},
           {"height", s.height}};
      break;
    case Solid::Kind::Torus:
      j = {{"type", "torus"}, {"center", arr(s.center)}, {"axis", arr(s.axis)}, {"major_radius", s.radius},
           {"minor_radius", s.radius2}};
      break;
    case Solid::Kind::HalfSpace:
      j = {{"type", "half_space"}, {"normal", arr(s.axis)}, {"offset", s.offset}};
      break;
    case Solid::Kind::Extrusion:
      j = {{"type", "extrusion"}, {"polygon", arr(s.polygon)}, {"z", json::array({s.min.z(), s.max.z()})}};
      break;
    case Solid::Kind::Revolution:
      j = {{"type", "revolution"}, {"profile", arr(s.polygon)}};
      break;
    case Solid::Kind::Union:
    case Solid::Kind::Intersection:
    case Solid::Kind::Difference: {
      j["type"] = s.kind == Solid::Kind::Union ? "union" : s.kind == Solid::Kind::Intersection ? "intersection" : "difference";
      json c = json::array();
      for (const auto& k : s.children) c.push_back(implicit_solid_to_json(k));
      j["children"] = c;
      break;
    }
  }
  if (!s.transform.is_identity()) {
    json t = json::object();
    if (s.transform.scale != 1.0) t["scale"] = s.transform.scale;
    if (s.transform.rotation != Eigen::Matrix3d::Identity()) {
      const Eigen::AngleAxisd aa(s.transform.rotation);
      t["rotate"] = {{"axis", arr(aa.axis())}, {"angle_deg", aa.angle() * 180.0 / M_PI}};
    }
    if (s.transform.translation != Vec3::Zero()) t["translate"] = arr(s.transform.translation);
    j["transform"] = t;
  }
  return j;
}

json implicit_scene_to_json(const ImplicitScene& scene) {
  json ms = json::array();
  for (const auto& m : scene.materials) ms.push_back({{"material", m.name}, {"solid", implicit_solid_to_json(m.solid)}});
  return json{{"materials", ms}};
}

}  // namespace whet
