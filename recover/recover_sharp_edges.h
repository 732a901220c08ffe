#pragma once
// recover_sharp_edges(): the whole bilateral sharp-edge recovering of the paper on a patch
// complex, in place. Sec. 3 (recognition) finds the sharp regions; Sec. 4.1 (geometry
// recovering) sharpens them with the bilateral filter and records the result as Hermite
// data units; Sec. 4.2/4.3 (mesh recovering) relaxes the sharp vertices, then repeats
// { VertexSharpen x10, MeshSlicing, EdgeCollapse } and finishes with VertexSharpen x2;
// a noisy input gets one post-filter pass on the non-sharp vertices. Non-sharp vertices
// never move except by that post-filter. See docs/recover.md.
#include <functional>
#include <string>
#include <vector>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/edge_collapse.h"
#include "recover/geometry_recovering.h"
#include "recover/laplacian_relaxation.h"
#include "recover/mesh_slicing.h"
#include "recover/parameters.h"
#include "recover/recognition.h"
#include "recover/vertex_sharpen.h"

namespace whet {

/// When the final post-filter pass on the non-sharp vertices runs (Sec. 4.3).
enum class PostFilter {
  Automatic,  ///< when the input looks noisy (see RecoverOptions::noise_threshold_deg)
  Always,
  Never
};

/// Options of recover_sharp_edges(). Lengths are relative to the mean edge length ||e||.
struct RecoverOptions {
  /// Sec. 3 (its own sigma_c_rel / sigma_s_rel / cos_theta / mollification passes).
  RecognitionOptions recognition{};
  /// The filter of Sec. 4 (geometry recovering, VertexSharpen, post-filter).
  double sigma_c_rel = kDefaultSigmaCRel;
  double sigma_s_rel = kDefaultSigmaSRel;
  int geometry_passes = 10;       ///< Sec. 4.1 filter passes on the sharp vertices
  int relaxation_passes = 3;      ///< Laplacian relaxation passes before the loop
  double relaxation_lambda = 0.5; ///< umbrella step
  int rounds = 4;                 ///< loop rounds (the paper: 3 to 5)
  int sharpen_passes = 10;        ///< VertexSharpen runs per round
  int final_sharpen_passes = 2;   ///< VertexSharpen runs after the loop
  /// MeshSlicing + EdgeCollapse once more after the final VertexSharpen (not in the
  /// paper: removes the caps the last sharpening made, which would stay as slivers).
  bool final_cleanup = true;
  double alpha = 0.4;             ///< EdgeCollapse length limit alpha * sigma_c
  double cap_min_angle_deg = 150.0;  ///< MeshSlicing: a cap has an angle above this
  int bisection_steps = 12;       ///< flip-preventing binary search halvings
  /// Flip prevention: a triangle may not turn further than acos(this) from its normal
  /// recorded after relaxation (0 = only true flips are refused).
  double min_normal_cos = 0.0;
  /// Smallest area a moved triangle may keep, relative to ||e||^2.
  double min_area_rel = 1e-6;
  PostFilter post_filter = PostFilter::Automatic;
  /// Automatic post-filter: the input counts as noisy when the median angle between the
  /// normals of adjacent triangles away from the sharp regions exceeds this (degrees).
  double noise_threshold_deg = 8.0;
  /// Check validate() and every patch's topology after every operator (slow; tests).
  bool validate_each_step = false;
  /// Called after each step with its name and the fraction of the job done, for
  /// progress output. May be empty.
  std::function<void(const std::string& step, double fraction)> progress;
};

/// Counts of one round of the mesh-recovering loop.
struct RecoverRoundReport {
  VertexSharpenReport sharpen;
  MeshSlicingReport slicing;
  EdgeCollapseReport collapse;
};

/// Seconds spent per step.
struct RecoverTimings {
  double recognition = 0, geometry = 0, relaxation = 0, sharpen = 0, slicing = 0,
         collapse = 0, compaction = 0, post_filter = 0, checks = 0, total = 0;
};

/// What recover_sharp_edges() did.
struct RecoverReport {
  double mean_edge = 0.0;  ///< ||e|| of the input (model units)
  BilateralParams params;  ///< absolute sigma_c, sigma_s of Sec. 4
  RecognitionReport recognition;
  std::size_t sharp_points = 0, sharp_region_edges = 0, sharp_region_faces = 0;
  GeometryRecoveringReport geometry;
  LaplacianRelaxationReport relaxation;
  std::vector<RecoverRoundReport> rounds;
  VertexSharpenReport final_sharpen;
  RecoverRoundReport cleanup;  ///< the final MeshSlicing / EdgeCollapse (sharpen unused)
  double noise_deg = 0.0;       ///< the median non-sharp dihedral angle measured
  bool post_filtered = false;
  std::size_t input_points = 0, input_faces = 0, output_points = 0, output_faces = 0;
  std::size_t input_sharp_edges = 0, output_sharp_edges = 0;  ///< by dihedral, cos_theta
  std::vector<PatchTopology> input_topology, output_topology;
  bool topology_unchanged = false;  ///< same_topology(input_topology, output_topology)
  bool valid = false;  ///< validate() passed at the end
  /// Per output PointId: the point was treated as sharp (moved by the recovering); the
  /// others moved only by the post-filter, if it ran.
  std::vector<char> sharp_point;
  /// Where the result cannot be trusted, in plain words (recover/recover_warnings.h:
  /// tiny, open, skinny, unwelded, multi-scale or far-off input; a changed topology).
  std::vector<std::string> warnings;
  RecoverTimings seconds;
};

/// Recovers single-wide sharp edges and corners on `complex` in place (the paper's whole
/// method, see the file comment). The non-sharp region is untouched (unless the
/// post-filter runs), no triangle is flipped against its orientation after relaxation,
/// every patch keeps its topology, common vertices keep one position. The output is
/// garbage-collected (point ids renumbered). Throws InvalidInput for bad options (the
/// message names the field) or a complex without edges; TopologyError if an invariant
/// breaks (a bug).
RecoverReport recover_sharp_edges(PatchComplex& complex, const RecoverOptions& options = {});

/// True when two patch topologies have the same invariants (Euler characteristic,
/// boundary loops, components, genus); element counts may differ.
bool same_topology(const PatchTopology& a, const PatchTopology& b);
/// same_topology() for every patch, and the same number of patches.
bool same_topology(const std::vector<PatchTopology>& a, const std::vector<PatchTopology>& b);

/// Number of geometric edges whose triangles (over every patch holding the edge) include
/// two with <n_i, n_j> < cos_theta, or that have 3+ triangles (junctions); boundary edges
/// (one triangle) are not counted. The "sharp edge" of docs/metrics.
std::size_t count_sharp_edges(const PatchComplex& complex, double cos_theta = 0.75);

/// The median angle (degrees) between the normals of the two triangles of the interior
/// edges of each patch whose ends are both not sharp (sharp_point may be empty: every
/// edge). The noise measure of the automatic post-filter; 0 when there is no such edge.
double median_smooth_dihedral_deg(const PatchComplex& complex, std::span<const char> sharp_point);

}  // namespace whet
