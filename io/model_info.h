#pragma once
// What `whet info` reports about a loaded model: per-patch topology, common vertices,
// the build report (non-manifold edges/vertices of the input union, dropped triangles),
// bounding box, mean edge length, shells (connected components of the union) with
// closedness and volume, and the volume of each material.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/model_io.h"
#include "kernel/measures.h"

namespace whet {

struct ModelPatchSummary {
  std::string name, front_material, back_material;
  PatchTopology topology;
  double area = 0.0;
  double signed_volume = 0.0;  ///< meaningful when topology.closed()
};

/// A connected component of the union of all patches (triangles linked through shared
/// points). Closed when no geometric edge of it has exactly one triangle.
struct ShellSummary {
  std::size_t triangles = 0;
  std::vector<PatchId> patches;
  bool closed = false;
  /// Volume it encloses: signed volume of its triangles, each weighted by (back side is a
  /// material) - (front side is a material), so interfaces between materials cancel; 0 if open.
  double volume = 0.0;
};

struct MaterialVolume {
  std::string material;
  double volume = 0.0;  ///< sum of the closed patches' signed volumes, back side minus front side
};

struct ModelInfo {
  std::string file, format, units;
  std::size_t points = 0, triangles = 0, common_vertices = 0;
  WeldReport weld;
  BuildReport build;
  BoundingBox box;
  double mean_edge_length = 0.0;
  std::vector<ModelPatchSummary> patches;
  std::vector<ShellSummary> shells;
  bool all_closed = false;
  std::vector<MaterialVolume> material_volumes;  ///< only when every shell is closed
  std::vector<std::string> warnings;
  bool implicit_only = false;
  std::string ground_truth_mesh;  ///< a scene's ground_truth.mesh, when it has one
};

/// Computes the summary of a loaded model (kernel/measures.h for topology and measures).
ModelInfo describe_model(const LoadedModel& model, const std::string& file);

/// The summary as JSON (stable keys; see docs/io.md "whet info").
nlohmann::json model_info_json(const ModelInfo& info);
/// The summary as human-readable text (several lines, ends with a newline).
std::string model_info_text(const ModelInfo& info);

}  // namespace whet
