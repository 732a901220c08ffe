// Format dispatch of read_mesh()/write_mesh() and the checks shared by the writers.
#include "io/mesh_io.h"
#include "io/resource_limits.h"

#include <algorithm>
#include <cctype>

#include "io/atomic_file.h"
#include "io/text_scan.h"
#include "kernel/errors.h"

namespace whet {

std::optional<MeshFormat> mesh_format_from_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  return std::nullopt;
}

std::string mesh_format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Obj: return "OBJ";
    case MeshFormat::Off: return "OFF";
    case MeshFormat::Ply: return "PLY";
    case MeshFormat::Stl: return "STL";
  }
  return "?";
}

MeshSoup read_mesh(const std::filesystem::path& path, ReadInfo* info) {
  const auto format = mesh_format_from_extension(path);
  if (!format)
    throw IoError(path.string(), 0, "unknown extension '" + path.extension().string() +
                                        "' (expected .obj, .off, .ply, .stl or a .json scene)");
  const std::string data = io_detail::read_file_bytes(path);
  const std::string name = path.string();
  ReadInfo local;
  ReadInfo& ri = info ? *info : local;
  ri.format = *format;
  ri.files.push_back(path);
  MeshSoup soup;
  switch (*format) {
    case MeshFormat::Obj: {
      std::filesystem::path dir = path.parent_path();
      if (dir.empty()) dir = ".";
      soup = parse_obj(data, name, dir, &ri);
      break;
    }
    case MeshFormat::Off:
      ri.encoding = "ascii";
      soup = parse_off(data, name);
      break;
    case MeshFormat::Ply: soup = parse_ply(data, name, &ri); break;
    case MeshFormat::Stl: soup = parse_stl(data, name, &ri); break;
  }
  check_triangle_budget(soup.triangles.size(), name);
  return soup;
}

void check_soup_for_writing(const MeshSoup& soup) {
  const auto n = static_cast<std::int64_t>(soup.positions.size());
  for (std::size_t t = 0; t < soup.triangles.size(); ++t)
    for (auto v : soup.triangles[t])
      if (v < 0 || v >= n)
        throw InvalidInput("triangle " + std::to_string(t) + " has point index " + std::to_string(v) +
                           " out of range [0, " + std::to_string(n) + ")");
  for (std::size_t i = 0; i < soup.positions.size(); ++i)
    if (!soup.positions[i].allFinite()) throw InvalidInput("point " + std::to_string(i) + " is not finite");
  if (soup.labelled()) {
    if (soup.triangle_patch.size() != soup.triangles.size())
      throw InvalidInput("soup has " + std::to_string(soup.triangle_patch.size()) + " labels for " +
                         std::to_string(soup.triangles.size()) + " triangles");
    for (std::size_t t = 0; t < soup.triangle_patch.size(); ++t)
      if (soup.triangle_patch[t] < 0 || static_cast<std::size_t>(soup.triangle_patch[t]) >= soup.patches.size())
        throw InvalidInput("triangle " + std::to_string(t) + " has patch label " +
                           std::to_string(soup.triangle_patch[t]) + " out of range");
  }
}

std::vector<std::string> write_mesh(const std::filesystem::path& path, const MeshSoup& soup,
                                    const MeshWriteOptions& options) {
  const auto format = mesh_format_from_extension(path);
  if (!format)
    throw IoError(path.string(), 0, "unknown output extension '" + path.extension().string() +
                                        "' (expected .obj, .off, .ply or .stl)");
  std::vector<std::string> warnings;
  const bool extras = !options.ply_extras.vertex_int.empty() || !options.ply_extras.face_int.empty() ||
                      !options.ply_extras.vertex_rgb.empty() || !options.ply_extras.face_rgb.empty();
  if (extras && *format != MeshFormat::Ply)
    warnings.push_back(mesh_format_name(*format) + " cannot carry per-vertex/per-face properties and colours: dropped");
  if (options.encoding != Encoding::BinaryLittleEndian && (*format == MeshFormat::Obj || *format == MeshFormat::Off) &&
      options.encoding != Encoding::Ascii)
    warnings.push_back(mesh_format_name(*format) + " is a text format: encoding option ignored");
  switch (*format) {
    case MeshFormat::Obj: {
      std::filesystem::path mtl = path;
      mtl.replace_extension(".mtl");
      const bool with_mtl = soup.labelled();
      const std::string text = format_obj(soup, with_mtl ? mtl.filename().string() : std::string(), warnings);
      if (with_mtl) {
        // Both files are complete in memory before either is renamed into place.
        AtomicFile mtl_file(mtl);
        mtl_file.write(format_mtl(soup, options.material_colors));
        AtomicFile obj_file(path);
        obj_file.write(text);
        mtl_file.commit();
        obj_file.commit();
      } else {
        write_file_atomically(path, text);
      }
      break;
    }
    case MeshFormat::Off: write_file_atomically(path, format_off(soup, warnings)); break;
    case MeshFormat::Ply:
      write_file_atomically(path, format_ply(soup, options.encoding, options.ply_extras, warnings));
      break;
    case MeshFormat::Stl: write_file_atomically(path, format_stl(soup, options.encoding, warnings)); break;
  }
  return warnings;
}

}  // namespace whet
