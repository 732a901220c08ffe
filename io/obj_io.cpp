// OBJ reader and writer. Reading: a checking pass over the lines gives line-numbered
// errors (non-numeric tokens, non-finite coordinates, bad indices, short faces) and the
// group/material of every face; tinyobjloader then parses the polygons (and the .mtl's
// diffuse colours), and the two are cross-checked. Coordinates come from the checking
// pass (std::from_chars, correctly rounded) because tinyobjloader's own number parser
// is not correctly rounded, and text round trips must be exact.
#include <tiny_obj_loader.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "kernel/errors.h"

namespace whet {

using namespace io_detail;

namespace {

struct FaceKey {
  std::string group, material;
  auto operator<=>(const FaceKey&) const = default;
};

struct ObjScan {
  std::vector<Vec3> positions;
  std::vector<std::int32_t> face_key;    // per polygon: index into keys
  std::vector<FaceKey> keys;
  std::map<std::string, std::pair<std::string, std::string>> whet_patch;  // group -> front/back
  std::vector<std::string> mtllibs;
  bool labelled = false;
};

ObjScan scan_obj(std::string_view text, const std::string& name) {
  ObjScan s;
  LineCursor cur(text);
  std::string_view line;
  std::vector<std::string_view> tok;
  std::string group, material;
  std::map<FaceKey, std::int32_t> key_index;
  std::int64_t faces = 0;
  std::int64_t max_index = -1, max_index_line = 0;
  while (cur.next(line)) {
    split_tokens(line, tok);
    if (tok.empty()) continue;
    for (std::size_t k = 1; k < tok.size(); ++k)
      if (tok[k].front() == '#') {  // an inline comment ends the statement
        tok.resize(k);
        break;
      }
    const std::int64_t ln = cur.number();
    const std::string_view kw = tok[0];
    if (kw == "#whet_patch") {
      if (tok.size() != 4) throw IoError(name, ln, "expected '#whet_patch NAME FRONT BACK'");
      s.whet_patch[std::string(tok[1])] = {std::string(tok[2]), std::string(tok[3])};
      continue;
    }
    if (kw.front() == '#') continue;
    if (kw == "v") {
      if (tok.size() < 4) throw IoError(name, ln, "vertex with " + std::to_string(tok.size() - 1) + " values, expected 3 coordinates");
      Vec3 p;
      for (std::size_t k = 1; k < tok.size(); ++k) {
        double v = 0;
        if (!parse_double(tok[k], v)) throw IoError(name, ln, "expected a number, got " + quote_token(tok[k]));
        if (k <= 3) {
          if (!std::isfinite(v)) throw IoError(name, ln, "non-finite coordinate " + quote_token(tok[k]));
          p[static_cast<int>(k - 1)] = v;
        }
      }
      if (tok.size() > 8) throw IoError(name, ln, "vertex with " + std::to_string(tok.size() - 1) + " values, expected at most 7");
      s.positions.push_back(p);
      continue;
    }
    if (kw == "vt" || kw == "vn") {
      for (std::size_t k = 1; k < tok.size(); ++k) {
        double v = 0;
        if (!parse_double(tok[k], v)) throw IoError(name, ln, "expected a number, got " + quote_token(tok[k]));
      }
      continue;
    }
    if (kw == "f") {
      const std::size_t n = tok.size() - 1;
      if (n < 3) throw IoError(name, ln, "face with " + std::to_string(n) + " vertices, expected at least 3");
      if (n > 255) throw IoError(name, ln, "face with " + std::to_string(n) + " vertices, at most 255 supported");
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view ref = tok[k];
        const std::size_t slash = ref.find('/');
        const std::string_view vi = ref.substr(0, slash);
        std::int64_t idx = 0;
        if (!parse_int(vi, idx)) throw IoError(name, ln, "expected a vertex index, got " + quote_token(ref));
        if (slash != std::string_view::npos) {
          // vt and vn parts: empty or integers, at most two slashes
          std::string_view rest = ref.substr(slash + 1);
          const std::size_t s2 = rest.find('/');
          const std::string_view parts[2] = {rest.substr(0, s2), s2 == std::string_view::npos ? std::string_view{} : rest.substr(s2 + 1)};
          for (auto part : parts) {
            std::int64_t t = 0;
            if (!part.empty() && (!parse_int(part, t) || t == 0)) throw IoError(name, ln, "bad vertex reference " + quote_token(ref));
          }
        }
        if (idx == 0) throw IoError(name, ln, "vertex index 0 (OBJ indices start at 1)");
        const auto nv = static_cast<std::int64_t>(s.positions.size());
        if (idx < 0) {
          if (nv + idx < 0)
            throw IoError(name, ln, "relative vertex index " + std::to_string(idx) + " reaches before the first vertex (" +
                                        std::to_string(nv) + " defined so far)");
        } else if (idx - 1 > max_index) {
          max_index = idx - 1;
          max_index_line = ln;
        }
        if (idx > std::numeric_limits<std::int32_t>::max())
          throw IoError(name, ln, "vertex index " + std::to_string(idx) + " is too large");
      }
      const FaceKey key{group, material};
      auto [it, inserted] = key_index.try_emplace(key, static_cast<std::int32_t>(s.keys.size()));
      if (inserted) s.keys.push_back(key);
      s.face_key.push_back(it->second);
      ++faces;
      continue;
    }
    if (kw == "g" || kw == "o") {
      std::string n;
      for (std::size_t k = 1; k < tok.size(); ++k) n += (k > 1 ? " " : "") + std::string(tok[k]);
      group = n;
      s.labelled = true;
      continue;
    }
    if (kw == "usemtl") {
      if (tok.size() < 2) throw IoError(name, ln, "expected a material name after 'usemtl'");
      material = std::string(tok[1]);
      s.labelled = true;
      continue;
    }
    if (kw == "mtllib") {
      for (std::size_t k = 1; k < tok.size(); ++k) s.mtllibs.emplace_back(tok[k]);
      continue;
    }
    // l, p, s, vp, curves, ...: not geometry whetstone uses.
  }
  if (faces == 0) {
    if (s.positions.empty()) throw IoError(name, 0, "no vertices and no faces (not an OBJ mesh?)");
    throw IoError(name, 0, "no faces ('f' lines)");
  }
  if (max_index >= static_cast<std::int64_t>(s.positions.size()))
    throw IoError(name, max_index_line, "vertex index " + std::to_string(max_index + 1) + " out of range [1, " +
                                            std::to_string(s.positions.size()) + "]");
  return s;
}

}  // namespace

MeshSoup parse_obj(std::string_view text, const std::string& name, const std::filesystem::path& mtl_dir,
                   ReadInfo* info) {
  require_not_blank(text, name);
  if (text.find('\0') != std::string_view::npos) {
    const auto at = static_cast<std::int64_t>(text.find('\0'));
    throw IoError(name, 0, "NUL byte in a text file (binary data?)", at);
  }
  ObjScan scan = scan_obj(text, name);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in{std::string(text)};
  std::string dir = mtl_dir.string();
  if (!dir.empty() && dir.back() != '/') dir += '/';
  tinyobj::MaterialFileReader mtl_reader(dir);
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in,
                                   mtl_dir.empty() ? nullptr : &mtl_reader, /*triangulate=*/false);
  if (!ok) throw IoError(name, 0, "tinyobjloader: " + err);

  MeshSoup soup;
  soup.positions = std::move(scan.positions);
  if (attrib.vertices.size() != 3 * soup.positions.size())
    throw IoError(name, 0, "inconsistent vertex count between the checking pass and tinyobjloader");
  std::size_t poly = 0;
  const auto nv = static_cast<std::int64_t>(soup.positions.size());
  for (const auto& sh : shapes) {
    std::size_t base = 0;
    for (std::size_t f = 0; f < sh.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = sh.mesh.num_face_vertices[f];
      if (poly >= scan.face_key.size() || base + n > sh.mesh.indices.size())
        throw IoError(name, 0, "inconsistent face count between the checking pass and tinyobjloader");
      std::vector<std::int32_t> ids;
      for (std::size_t k = 0; k < n; ++k) {
        const int v = sh.mesh.indices[base + k].vertex_index;
        if (v < 0 || v >= nv) throw IoError(name, 0, "vertex index out of range in polygon " + std::to_string(poly + 1));
        ids.push_back(v);
      }
      for (std::size_t k = 1; k + 1 < ids.size(); ++k) {
        soup.triangles.push_back({ids[0], ids[k], ids[k + 1]});
        if (scan.labelled) soup.triangle_patch.push_back(scan.face_key[poly]);
      }
      base += n;
      ++poly;
    }
  }
  if (poly != scan.face_key.size())
    throw IoError(name, 0, "inconsistent face count between the checking pass and tinyobjloader");

  if (scan.labelled) {
    std::map<std::string, int> name_uses;
    for (const auto& k : scan.keys) ++name_uses[k.group.empty() ? k.material : k.group];
    for (const auto& k : scan.keys) {
      PatchInfo p;
      std::string base = k.group.empty() ? k.material : k.group;
      p.name = base.empty() ? "default" : base;
      if (name_uses[base] > 1 && !k.material.empty() && !k.group.empty()) p.name = k.group + "/" + k.material;
      if (!k.material.empty()) p.back_material = k.material;
      auto it = scan.whet_patch.find(k.group);
      if (it != scan.whet_patch.end()) {
        p.front_material = it->second.first;
        p.back_material = it->second.second;
      }
      soup.patches.push_back(p);
    }
  }
  if (info) {
    info->format = MeshFormat::Obj;
    info->encoding = "ascii";
    for (const auto& m : materials)
      info->material_colors[m.name] = {static_cast<double>(m.diffuse[0]), static_cast<double>(m.diffuse[1]),
                                       static_cast<double>(m.diffuse[2])};
    if (!mtl_dir.empty())
      for (const auto& lib : scan.mtllibs) {
        std::error_code ec;
        if (std::filesystem::exists(mtl_dir / lib, ec)) info->files.push_back(mtl_dir / lib);
        else info->warnings.push_back("material library '" + lib + "' not found");
      }
  }
  return soup;
}

namespace {
// A fixed palette for materials without a colour.
const std::array<double, 3> kPalette[] = {{0.80, 0.30, 0.25}, {0.25, 0.55, 0.80}, {0.35, 0.70, 0.35},
                                          {0.85, 0.70, 0.25}, {0.60, 0.40, 0.75}, {0.30, 0.70, 0.70},
                                          {0.75, 0.50, 0.35}, {0.55, 0.55, 0.55}};

std::vector<std::string> unique_patch_names(const MeshSoup& soup) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (std::size_t p = 0; p < soup.patches.size(); ++p) {
    std::string n = token_safe_name(soup.patches[p].name, "patch" + std::to_string(p));
    std::string u = n;
    for (int k = 2; used.count(u); ++k) u = n + "_" + std::to_string(k);
    used.insert(u);
    names.push_back(u);
  }
  return names;
}
}  // namespace

std::string format_obj(const MeshSoup& soup, const std::string& mtl_file_name, std::vector<std::string>& warnings) {
  check_soup_for_writing(soup);
  std::string out = "# written by whetstone\n";
  if (!mtl_file_name.empty() && soup.labelled()) out += "mtllib " + mtl_file_name + "\n";
  for (const auto& p : soup.positions) {
    out += "v ";
    append_double(out, p.x());
    out += ' ';
    append_double(out, p.y());
    out += ' ';
    append_double(out, p.z());
    out += '\n';
  }
  auto face = [&](const Tri& t) {
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  };
  if (!soup.labelled()) {
    for (const auto& t : soup.triangles) face(t);
    return out;
  }
  const auto names = unique_patch_names(soup);
  for (std::size_t p = 0; p < soup.patches.size(); ++p) {
    if (names[p] != soup.patches[p].name)
      warnings.push_back("OBJ group name of patch '" + soup.patches[p].name + "' written as '" + names[p] + "'");
    const std::string front = token_safe_name(soup.patches[p].front_material, "outside");
    const std::string back = token_safe_name(soup.patches[p].back_material, "solid");
    out += "#whet_patch " + names[p] + " " + front + " " + back + "\n";
    out += "g " + names[p] + "\nusemtl " + back + "\n";
    for (std::size_t t = 0; t < soup.triangles.size(); ++t)
      if (soup.triangle_patch[t] == static_cast<std::int32_t>(p)) face(soup.triangles[t]);
  }
  return out;
}

std::string format_mtl(const MeshSoup& soup, const std::map<std::string, std::array<double, 3>>& colors) {
  std::vector<std::string> mats;
  std::set<std::string> seen;
  for (const auto& p : soup.patches)
    for (const auto& m : {p.back_material, p.front_material}) {
      const std::string n = token_safe_name(m, "solid");
      if (n != "outside" && seen.insert(n).second) mats.push_back(n);
    }
  std::string out = "# written by whetstone: one colour per material\n";
  std::size_t k = 0;
  for (const auto& m : mats) {
    auto it = colors.find(m);
    const auto c = it != colors.end() ? it->second : kPalette[k++ % std::size(kPalette)];
    out += "newmtl " + m + "\nKd ";
    for (int i = 0; i < 3; ++i) {
      if (i) out += ' ';
      append_double(out, c[static_cast<std::size_t>(i)]);
    }
    out += "\nKa 0 0 0\nKs 0 0 0\nd 1\nillum 1\n\n";
  }
  return out;
}

}  // namespace whet
