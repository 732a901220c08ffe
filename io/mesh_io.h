#pragma once
// Mesh file readers and writers on MeshSoup: OBJ, OFF, PLY (ASCII, binary little and big
// endian) and STL (ASCII, binary). Readers return what the file has (STL corners are
// not shared; welding comes after, see io/weld.h). Every reader throws IoError naming
// the file and the line (text) or byte offset (binary) and what was expected; writers
// build the whole file in memory and write it atomically (io/atomic_file.h).
// Formats and what each carries: docs/io.md.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kernel/mesh_soup.h"

namespace whet {

enum class MeshFormat { Obj, Off, Ply, Stl };

/// The format for a file name's extension (case-insensitive .obj .off .ply .stl), or
/// nullopt.
std::optional<MeshFormat> mesh_format_from_extension(const std::filesystem::path& path);
/// "OBJ", "OFF", "PLY", "STL".
std::string mesh_format_name(MeshFormat format);

/// Byte encoding of PLY and STL output (OBJ and OFF are always text; binary STL is
/// always little endian).
enum class Encoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

/// Extra PLY data written by tools such as `whet detect`: integer properties and RGB
/// colours per vertex (aligned with soup.positions) and per face (aligned with
/// soup.triangles). Property names must be PLY identifiers (no blanks) and must not
/// clash with x, y, z, red, green, blue, vertex_indices, patch.
struct PlyExtras {
  std::vector<std::pair<std::string, std::vector<int>>> vertex_int, face_int;
  std::vector<std::array<std::uint8_t, 3>> vertex_rgb, face_rgb;
};

/// What a reader saw besides the soup.
struct ReadInfo {
  MeshFormat format = MeshFormat::Obj;
  std::string encoding;                      ///< "ascii", "binary_little_endian", ...
  std::vector<std::filesystem::path> files;  ///< every file read (an OBJ's .mtl too)
  /// Diffuse colours (0..1) of materials found in an OBJ's .mtl.
  std::map<std::string, std::array<double, 3>> material_colors;
  std::vector<std::string> warnings;
  /// PLY only: integer scalar properties other than x/y/z/patch/material, and RGB
  /// colours, of vertices and faces, as the file had them (faces before triangulation
  /// of polygons are repeated for each fan triangle).
  PlyExtras ply_extras;
};

struct MeshWriteOptions {
  Encoding encoding = Encoding::BinaryLittleEndian;  ///< PLY and STL
  /// Colours (0..1) for the .mtl an OBJ writer emits; materials without one get a
  /// colour from a fixed palette.
  std::map<std::string, std::array<double, 3>> material_colors;
  PlyExtras ply_extras;  ///< PLY only (a warning is returned for other formats)
};

// ---- whole-file entry points ----

/// Reads a mesh file by extension. Throws IoError (unknown extension, unreadable or
/// malformed file); the soup it returns has finite positions, indices in range and,
/// when labelled, one valid label per triangle.
MeshSoup read_mesh(const std::filesystem::path& path, ReadInfo* info = nullptr);

/// Writes a soup by extension, atomically. Returns warnings for what the format cannot
/// carry (patches, materials, extras, double precision). Throws IoError (unknown
/// extension, cannot write) or InvalidInput (indices out of range, extras misaligned).
std::vector<std::string> write_mesh(const std::filesystem::path& path, const MeshSoup& soup,
                                    const MeshWriteOptions& options = {});

// ---- per-format parsers on memory buffers (`name` is used in error messages) ----

/// OBJ (tinyobjloader does the parsing after a line-checking pass that gives line
/// numbers). `o`/`g` groups and `usemtl` define labels; `mtl_dir` (may be empty) is
/// where `mtllib` files are looked up. Polygons are fan-triangulated.
MeshSoup parse_obj(std::string_view text, const std::string& name,
                   const std::filesystem::path& mtl_dir, ReadInfo* info = nullptr);
MeshSoup parse_off(std::string_view text, const std::string& name);
MeshSoup parse_ply(std::string_view data, const std::string& name, ReadInfo* info = nullptr);
MeshSoup parse_stl(std::string_view data, const std::string& name, ReadInfo* info = nullptr);

// ---- per-format serialisers (whole file as bytes); warnings appended to `warnings` ----

/// The OBJ text; `mtl_file_name` (may be empty: no mtllib line) is referenced by mtllib.
std::string format_obj(const MeshSoup& soup, const std::string& mtl_file_name,
                       std::vector<std::string>& warnings);
/// The .mtl text with one colour per material used by the soup's patches.
std::string format_mtl(const MeshSoup& soup,
                       const std::map<std::string, std::array<double, 3>>& colors);
std::string format_off(const MeshSoup& soup, std::vector<std::string>& warnings);
std::string format_ply(const MeshSoup& soup, Encoding encoding, const PlyExtras& extras,
                       std::vector<std::string>& warnings);
std::string format_stl(const MeshSoup& soup, Encoding encoding,
                       std::vector<std::string>& warnings);

/// Checks a soup's indices and labels before writing; throws InvalidInput naming the
/// first bad triangle.
void check_soup_for_writing(const MeshSoup& soup);

}  // namespace whet
