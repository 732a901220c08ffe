#pragma once
// The model loader of the CLI and the library: a mesh file or a JSON scene in, a welded
// PatchComplex out (with its BuildReport and material list); and the matching saver.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "io/scene.h"
#include "io/weld.h"
#include "kernel/patch_complex.h"

namespace whet {

struct LoadOptions {
  /// Weld tolerance relative to the bounding-box diagonal; nullopt takes the scene's
  /// `weld.tolerance_rel` (0 = exact for a mesh file).
  std::optional<double> weld_tolerance_rel;
};

struct LoadedModel {
  PatchComplex complex;
  BuildReport build;   ///< from PatchComplex::from_soup
  WeldReport weld;     ///< point_map cleared to save memory
  std::vector<MaterialSpec> materials;  ///< the scene's, or those the patches name
  std::optional<Scene> scene;           ///< set when the input was a .json scene
  std::vector<std::filesystem::path> inputs;  ///< every file read (scene, meshes, .mtl)
  std::vector<std::string> warnings;
  std::string format;  ///< "OBJ", "PLY binary_little_endian", ..., or "scene"
  bool empty() const { return complex.num_patches() == 0; }
};

/// Reads a mesh file (.obj .off .ply .stl) or a scene (.json), welds its points
/// (io/weld.h) and builds the patch complex with PatchComplex::from_soup. An
/// implicit-only scene gives an empty complex (see LoadedModel::empty()) and its Scene.
/// Throws IoError (unreadable or malformed input, naming the file and line/byte or JSON
/// pointer) and InvalidInput (bad weld tolerance, a soup the kernel rejects).
LoadedModel load_model(const std::filesystem::path& path, const LoadOptions& options = {});

struct SaveOptions {
  MeshWriteOptions write;                ///< encoding, .mtl colours, PLY extras
  std::vector<MaterialSpec> materials;   ///< colours for the .mtl (others: palette)
};

/// Writes the complex by the path's extension, atomically (for OBJ also NAME.mtl).
/// Returns warnings saying what the format could not carry (patches, materials,
/// precision). Throws IoError (unknown extension, cannot write) or InvalidInput.
std::vector<std::string> save_model(const std::filesystem::path& path, const PatchComplex& complex,
                                    const SaveOptions& options = {});

/// Files that writing `path` creates besides `path` itself (an OBJ's .mtl), so a CLI
/// can check them against its inputs (check_not_overwriting_input).
std::vector<std::filesystem::path> sidecar_outputs(const std::filesystem::path& path);

}  // namespace whet
