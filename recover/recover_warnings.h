#pragma once
// Trust checks of recover_sharp_edges(): plain-language warnings for inputs on which the
// result cannot be trusted (too few triangles for the automatic parameters, open
// boundaries, mostly skinny triangles, components of very different edge lengths, an
// unwelded soup, coordinates far from the origin relative to the edge length) and for
// outputs that broke a promise. The pipeline still runs; the caller (the CLI) prints
// them. Found by the hostile-mesh tests (tests/hostile_mesh_test.cpp, docs/hardening.md).
#include <string>
#include <vector>

#include "kernel/patch_complex.h"

namespace whet {

/// Thresholds of recover_input_warnings(); the defaults are what docs/hardening.md gives.
struct RecoverTrustOptions {
  int min_faces = 50;                  ///< fewer triangles: statistics unreliable
  double skinny_angle_deg = 10.0;      ///< a triangle with a smaller angle is skinny
  double max_skinny_fraction = 0.2;    ///< more skinny triangles than this: warn
  double max_component_edge_ratio = 8.0;  ///< largest / smallest per-component mean edge
  double max_coordinate_to_edge = 1e9;    ///< max |coordinate| / mean edge
  double max_single_triangle_fraction = 0.5;  ///< components that are one triangle
};

/// Warnings about the input complex (before recovering); `mean_edge` is ||e|| in model
/// units (> 0). Each message says what was found, with numbers, and what it means.
std::vector<std::string> recover_input_warnings(const PatchComplex& complex, double mean_edge,
                                                const RecoverTrustOptions& options = {});

}  // namespace whet
