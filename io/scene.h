#pragma once
// The JSON scene format (docs/scene-format.md, schema docs/scene.schema.json): a
// multi-material model described by its materials, its patches (several files, or one
// file whose groups map to materials), the weld tolerance, optional ground truth, a
// `recover` parameter block and an `output` block. Paths are relative to the scene file.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/mesh_soup.h"

namespace whet {

/// The only scene format version this build reads.
inline constexpr int kSceneVersion = 1;

struct MaterialSpec {
  std::string name;
  std::optional<std::array<double, 3>> color;  ///< RGB in [0, 1]
  std::optional<double> density;               ///< user units (e.g. g/cm^3), > 0
  nlohmann::json user = nlohmann::json::object();  ///< kept as given
};

/// One entry of `patches`: either a whole file as one patch (`front`/`back`), or a file
/// whose groups (OBJ groups, ASCII STL solids, PLY labels) map to material pairs.
struct PatchSource {
  std::filesystem::path file;  ///< resolved against the scene's folder
  std::string pointer;         ///< JSON pointer of the entry, e.g. "/patches/2"
  bool by_groups = false;
  // whole-file mode
  std::string name;            ///< defaults to the file's stem
  std::string front = "outside", back;
  // group mode: group name -> (front, back)
  std::map<std::string, std::pair<std::string, std::string>> groups;
  nlohmann::json user = nlohmann::json::object();
};

struct GroundTruthSpec {
  std::optional<std::filesystem::path> mesh;     ///< resolved against the scene's folder
  /// The implicit description, kept as JSON (parsed by io/implicit_scene.h, format in
  /// docs/implicit-format.md); null when absent.
  nlohmann::json implicit;
};

struct OutputSpec {
  std::optional<std::filesystem::path> mesh;    ///< resolved against the scene's folder
  std::optional<std::filesystem::path> report;  ///< resolved against the scene's folder
  nlohmann::json user = nlohmann::json::object();
};

struct Scene {
  std::filesystem::path file;  ///< the scene file itself (empty for parse_scene on memory)
  int version = kSceneVersion;
  std::string units = "unitless";
  std::string description;
  std::vector<MaterialSpec> materials;
  std::vector<PatchSource> patches;
  double weld_tolerance_rel = 0.0;  ///< relative to the bounding-box diagonal; 0 = exact
  GroundTruthSpec ground_truth;
  nlohmann::json recover;  ///< the `recover` parameter object, null when absent
  OutputSpec output;
  nlohmann::json user = nlohmann::json::object();

  /// True for a scene to be sampled: no patches, only ground_truth.implicit.
  bool implicit_only() const { return patches.empty() && !ground_truth.implicit.is_null(); }
  /// The material named `name`, or nullptr.
  const MaterialSpec* material(const std::string& name) const;
};

/// Reads and checks a scene file. Throws IoError(file, line, ...) for JSON syntax errors
/// and IoError(file, 0, "/json/pointer: ...") for unknown keys (allowed only inside a
/// `user` object), wrong types ("expected a string, got number"), bad values, unknown
/// material names and a scene with neither patches nor an implicit ground truth.
/// Does not read the mesh files (see read_scene_meshes()).
Scene load_scene(const std::filesystem::path& path);

/// load_scene() on the text of a scene file already in memory (`path` names it in
/// errors and is the base for relative paths).
Scene parse_scene_text(std::string_view text, const std::filesystem::path& path);

/// Checks a parsed scene; `scene_file` names it in errors and is the base for
/// relative paths (its folder). Throws like load_scene().
Scene parse_scene(const nlohmann::json& json, const std::filesystem::path& scene_file);

/// Reads every patch file of a scene and concatenates them into one labelled soup
/// (not welded: points of different files are distinct until weld()). Labels follow
/// the scene: one per whole-file entry, one per mapped group. `files_read` and
/// `warnings` (may be null) receive what was read and what was noticed.
/// Throws IoError for unreadable/malformed files and for groups that do not match the
/// file (pointer of the entry in the message). An implicit-only scene gives an empty soup.
MeshSoup read_scene_meshes(const Scene& scene, std::vector<std::filesystem::path>* files_read = nullptr,
                           std::vector<std::string>* warnings = nullptr);

/// True when `path` has a .json extension (case-insensitive).
bool is_scene_path(const std::filesystem::path& path);

}  // namespace whet
