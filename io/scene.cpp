#include "io/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "kernel/errors.h"

namespace whet {

namespace {

using nlohmann::json;

const char* type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "number";
    case json::value_t::string: return "string";
    case json::value_t::array: return "array";
    case json::value_t::object: return "object";
    default: return "value";
  }
}

std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// Checks one JSON object: known keys, types, and builds pointers for messages.
class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw IoError(file_, 0, (pointer.empty() ? std::string("/") : pointer) + ": " + message);
  }
  void expect_type(const json& j, const std::string& ptr, json::value_t t, const char* expected) const {
    const bool ok = t == json::value_t::number_float ? j.is_number() : j.type() == t;
    if (!ok) fail(ptr, std::string("expected ") + expected + ", got " + type_name(j));
  }
  // Unknown keys are errors, except `user` (an object, not checked inside).
  void allow_keys(const json& obj, const std::string& ptr, std::initializer_list<const char*> keys) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string& k = it.key();
      if (k == "user") {
        expect_type(*it, ptr + "/user", json::value_t::object, "an object");
        continue;
      }
      if (std::none_of(keys.begin(), keys.end(), [&](const char* a) { return k == a; }))
        fail(ptr + "/" + escape_pointer_token(k), "unknown key '" + k + "' (put your own data under a \"user\" object)");
    }
  }
  std::string string_at(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = obj.at(key);
    expect_type(v, ptr + "/" + key, json::value_t::string, "a string");
    return v.get<std::string>();
  }
  double number_at(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = obj.at(key);
    expect_type(v, ptr + "/" + key, json::value_t::number_float, "a number");
    return v.get<double>();
  }
  void require(const json& obj, const std::string& ptr, const char* key) const {
    if (!obj.contains(key)) fail(ptr, std::string("missing required key '") + key + "'");
  }

 private:
  std::string file_;
};

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path q(p);
  return q.is_absolute() ? q : (base / q).lexically_normal();
}

const char* const kUnits[] = {"unitless", "nm", "um", "mm", "cm", "m", "km", "in", "ft"};

}  // namespace

const MaterialSpec* Scene::material(const std::string& name) const {
  for (const auto& m : materials)
    if (m.name == name) return &m;
  return nullptr;
}

bool is_scene_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".json";
}

namespace {
Scene parse_scene_checked(const nlohmann::json& j, const std::filesystem::path& scene_file);
}  // namespace

Scene parse_scene(const nlohmann::json& j, const std::filesystem::path& scene_file) {
  try {
    return parse_scene_checked(j, scene_file);
  } catch (const nlohmann::json::exception& e) {  // a conversion the checks did not foresee
    throw IoError(scene_file.string(), 0, std::string("bad value: ") + e.what());
  }
}

namespace {
Scene parse_scene_checked(const nlohmann::json& j, const std::filesystem::path& scene_file) {
  const Checker ck(scene_file.string());
  const std::filesystem::path base = scene_file.parent_path().empty() ? "." : scene_file.parent_path();
  Scene s;
  s.file = scene_file;
  ck.expect_type(j, "", json::value_t::object, "an object");
  ck.allow_keys(j, "", {"version", "units", "description", "materials", "patches", "weld", "ground_truth",
                        "recover", "output", "$schema"});
  ck.require(j, "", "version");
  {
    const json& v = j.at("version");
    if (!v.is_number_integer() && !v.is_number_unsigned()) ck.fail("/version", std::string("expected an integer, got ") + type_name(v));
    const auto version = v.is_number_unsigned() ? static_cast<std::int64_t>(std::min<std::uint64_t>(v.get<std::uint64_t>(), 1ull << 62))
                                                : v.get<std::int64_t>();
    if (version != kSceneVersion)
      ck.fail("/version", "unsupported scene version " + std::to_string(version) + " (this build reads " +
                              std::to_string(kSceneVersion) + ")");
  }
  if (j.contains("units")) {
    s.units = ck.string_at(j, "", "units");
    if (std::none_of(std::begin(kUnits), std::end(kUnits), [&](const char* u) { return s.units == u; }))
      ck.fail("/units", "unknown units '" + s.units + "' (expected unitless, nm, um, mm, cm, m, km, in or ft)");
  }
  if (j.contains("description")) s.description = ck.string_at(j, "", "description");
  if (j.contains("user")) s.user = j.at("user");

  // materials
  std::set<std::string> material_names;
  if (j.contains("materials")) {
    const json& ms = j.at("materials");
    ck.expect_type(ms, "/materials", json::value_t::array, "an array");
    for (std::size_t i = 0; i < ms.size(); ++i) {
      const std::string ptr = "/materials/" + std::to_string(i);
      const json& m = ms[i];
      ck.expect_type(m, ptr, json::value_t::object, "an object");
      ck.allow_keys(m, ptr, {"name", "color", "density"});
      ck.require(m, ptr, "name");
      MaterialSpec spec;
      spec.name = ck.string_at(m, ptr, "name");
      if (spec.name.empty() || spec.name.find_first_of(" \t\r\n") != std::string::npos)
        ck.fail(ptr + "/name", "a material name must be a non-empty word without blanks");
      if (spec.name == "outside") ck.fail(ptr + "/name", "'outside' is predefined (the empty space around the model)");
      if (!material_names.insert(spec.name).second) ck.fail(ptr + "/name", "material '" + spec.name + "' is defined twice");
      if (m.contains("color")) {
        const json& c = m.at("color");
        if (!c.is_array() || c.size() != 3)
          ck.fail(ptr + "/color", std::string("expected an array of 3 numbers in [0, 1], got ") + type_name(c));
        std::array<double, 3> rgb{};
        for (std::size_t k = 0; k < 3; ++k) {
          ck.expect_type(c[k], ptr + "/color/" + std::to_string(k), json::value_t::number_float, "a number");
          rgb[k] = c[k].get<double>();
          if (!(rgb[k] >= 0.0 && rgb[k] <= 1.0)) ck.fail(ptr + "/color/" + std::to_string(k), "must be in [0, 1]");
        }
        spec.color = rgb;
      }
      if (m.contains("density")) {
        spec.density = ck.number_at(m, ptr, "density");
        if (!(*spec.density > 0.0) || !std::isfinite(*spec.density)) ck.fail(ptr + "/density", "must be a finite number > 0");
      }
      if (m.contains("user")) spec.user = m.at("user");
      s.materials.push_back(std::move(spec));
    }
  }
  auto check_material = [&](const std::string& name, const std::string& ptr) {
    if (name != "outside" && !material_names.count(name))
      ck.fail(ptr, "unknown material '" + name + "' (declare it in /materials, or use \"outside\")");
  };
  auto side_pair = [&](const json& obj, const std::string& ptr, std::string& front, std::string& back) {
    ck.require(obj, ptr, "back");
    back = ck.string_at(obj, ptr, "back");
    check_material(back, ptr + "/back");
    front = obj.contains("front") ? ck.string_at(obj, ptr, "front") : std::string("outside");
    check_material(front, ptr + "/front");
    if (front == back) ck.fail(ptr, "front and back materials are both '" + front + "'");
  };

  // patches
  if (j.contains("patches")) {
    const json& ps = j.at("patches");
    ck.expect_type(ps, "/patches", json::value_t::array, "an array");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::string ptr = "/patches/" + std::to_string(i);
      const json& p = ps[i];
      ck.expect_type(p, ptr, json::value_t::object, "an object");
      ck.require(p, ptr, "file");
      PatchSource src;
      src.pointer = ptr;
      const std::string f = ck.string_at(p, ptr, "file");
      if (f.empty()) ck.fail(ptr + "/file", "empty file name");
      src.file = resolve(base, f);
      if (p.contains("user")) src.user = p.at("user");
      if (p.contains("groups")) {
        ck.allow_keys(p, ptr, {"file", "groups"});
        src.by_groups = true;
        const json& g = p.at("groups");
        ck.expect_type(g, ptr + "/groups", json::value_t::object, "an object");
        if (g.empty()) ck.fail(ptr + "/groups", "no groups mapped");
        for (auto it = g.begin(); it != g.end(); ++it) {
          const std::string gptr = ptr + "/groups/" + escape_pointer_token(it.key());
          ck.expect_type(*it, gptr, json::value_t::object, "an object");
          ck.allow_keys(*it, gptr, {"front", "back"});
          std::string front, back;
          side_pair(*it, gptr, front, back);
          src.groups[it.key()] = {front, back};
        }
      } else {
        ck.allow_keys(p, ptr, {"file", "name", "front", "back"});
        src.name = p.contains("name") ? ck.string_at(p, ptr, "name") : src.file.stem().string();
        side_pair(p, ptr, src.front, src.back);
      }
      s.patches.push_back(std::move(src));
    }
  }

  if (j.contains("weld")) {
    const json& w = j.at("weld");
    ck.expect_type(w, "/weld", json::value_t::object, "an object");
    ck.allow_keys(w, "/weld", {"tolerance_rel"});
    if (w.contains("tolerance_rel")) {
      s.weld_tolerance_rel = ck.number_at(w, "/weld", "tolerance_rel");
      if (!(s.weld_tolerance_rel >= 0.0) || !(s.weld_tolerance_rel < 1.0))
        ck.fail("/weld/tolerance_rel", "must be in [0, 1) (a fraction of the bounding-box diagonal)");
    }
  }
  if (j.contains("ground_truth")) {
    const json& g = j.at("ground_truth");
    ck.expect_type(g, "/ground_truth", json::value_t::object, "an object");
    ck.allow_keys(g, "/ground_truth", {"mesh", "implicit"});
    if (g.contains("mesh")) s.ground_truth.mesh = resolve(base, ck.string_at(g, "/ground_truth", "mesh"));
    if (g.contains("implicit")) {
      ck.expect_type(g.at("implicit"), "/ground_truth/implicit", json::value_t::object, "an object");
      s.ground_truth.implicit = g.at("implicit");
    }
    if (!g.contains("mesh") && !g.contains("implicit")) ck.fail("/ground_truth", "expected 'mesh' and/or 'implicit'");
  }
  if (j.contains("recover")) {
    ck.expect_type(j.at("recover"), "/recover", json::value_t::object, "an object");
    s.recover = j.at("recover");
  }
  if (j.contains("output")) {
    const json& o = j.at("output");
    ck.expect_type(o, "/output", json::value_t::object, "an object");
    ck.allow_keys(o, "/output", {"mesh", "report"});
    if (o.contains("mesh")) s.output.mesh = resolve(base, ck.string_at(o, "/output", "mesh"));
    if (o.contains("report")) s.output.report = resolve(base, ck.string_at(o, "/output", "report"));
    if (o.contains("user")) s.output.user = o.at("user");
  }
  if (s.patches.empty() && s.ground_truth.implicit.is_null())
    ck.fail("", "the scene has no patches and no ground_truth.implicit: nothing to load");
  return s;
}
}  // namespace

Scene load_scene(const std::filesystem::path& path) {
  return parse_scene_text(io_detail::read_file_bytes(path), path);
}

Scene parse_scene_text(std::string_view text, const std::filesystem::path& path) {
  io_detail::require_not_blank(text, path.string());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte position into a line number.
    const std::size_t byte = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n');
    std::string msg = e.what();
    const auto at = msg.find("parse error");
    if (at != std::string::npos) msg = msg.substr(at);
    throw IoError(path.string(), line, "invalid JSON: " + msg);
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range for 1e999
    throw IoError(path.string(), 0, std::string("invalid JSON: ") + e.what());
  }
  return parse_scene(j, path);
}

MeshSoup read_scene_meshes(const Scene& scene, std::vector<std::filesystem::path>* files_read,
                           std::vector<std::string>* warnings) {
  MeshSoup out;
  for (const auto& src : scene.patches) {
    ReadInfo info;
    MeshSoup part;
    try {
      part = read_mesh(src.file, &info);
    } catch (const IoError& e) {
      if (std::filesystem::exists(src.file)) throw;
      throw IoError(scene.file.string(), 0, src.pointer + "/file: cannot read '" + src.file.string() + "': " + e.message());
    }
    if (files_read) files_read->insert(files_read->end(), info.files.begin(), info.files.end());
    if (warnings) warnings->insert(warnings->end(), info.warnings.begin(), info.warnings.end());
    const auto offset = static_cast<std::int32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    std::vector<std::int32_t> label_of(std::max<std::size_t>(part.patches.size(), 1), kInvalid);
    if (!src.by_groups) {
      out.patches.push_back(PatchInfo{src.name, src.front, src.back});
      std::fill(label_of.begin(), label_of.end(), static_cast<std::int32_t>(out.patches.size() - 1));
    } else {
      if (!part.labelled())
        throw IoError(scene.file.string(), 0, src.pointer + "/groups: '" + src.file.string() +
                                                  "' has no groups (OBJ g/o/usemtl, ASCII STL solids, PLY patch labels)");
      std::set<std::string> mapped;
      for (std::size_t k = 0; k < part.patches.size(); ++k) {
        const std::string& g = part.patches[k].name;
        auto it = src.groups.find(g);
        if (it == src.groups.end())
          throw IoError(scene.file.string(), 0, src.pointer + "/groups: group '" + g + "' of '" + src.file.string() +
                                                    "' is not mapped to materials");
        mapped.insert(g);
        out.patches.push_back(PatchInfo{g, it->second.first, it->second.second});
        label_of[k] = static_cast<std::int32_t>(out.patches.size() - 1);
      }
      for (const auto& [g, sides] : src.groups)
        if (!mapped.count(g))
          throw IoError(scene.file.string(), 0, src.pointer + "/groups/" + g + ": '" + src.file.string() +
                                                    "' has no group named '" + g + "'");
    }
    for (std::size_t t = 0; t < part.triangles.size(); ++t) {
      Tri tri = part.triangles[t];
      for (auto& v : tri) v += offset;
      out.triangles.push_back(tri);
      out.triangle_patch.push_back(label_of[part.labelled() ? static_cast<std::size_t>(part.triangle_patch[t]) : 0]);
    }
  }
  return out;
}

}  // namespace whet
