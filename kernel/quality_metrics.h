#pragma once
// The quality figures of ../shared/metrics.md (docs/quality.md): distances between a
// RESULT mesh and a GROUND_TRUTH mesh relative to the ground truth's bounding-box
// diagonal, normal error, flipped triangles, sharp-edge recall/precision, self-
// intersections, volume ratio, skinny triangles, and the per-patch topology of RESULT;
// optionally what changed relative to the ORIGINAL input of a method.
//
// Everything works on triangle soups welded on exactly equal coordinates (weld_exact).
// The figures are deterministic: the same files, samples and seed give the same numbers
// bit for bit, for any thread count.
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kernel/feature_edges.h"
#include "kernel/mesh_soup.h"

namespace whet {

struct QualityOptions {
  std::size_t samples = 100000;               ///< area samples on each mesh (forward and back)
  std::uint64_t seed = 0x77686574;            ///< "whet"; the back samples use seed ^ kBackSeedXor
  double sharp_cos = 0.75;                    ///< RESULT sharp edge: turn > acos(sharp_cos)
  double feature_angle_deg = 50.0;            ///< GT feature edge: turn > this
  double edge_sample_spacing_rel = 0.1;       ///< edge samples every 0.1 * mean edge (RESULT)
  double recall_radius_rel = 0.5;             ///< recall: RESULT sharp edge within 0.5 * mean edge
  double recall_turn_fraction = 0.75;         ///< ... turning by >= 0.75 * the GT edge's turn
  double precision_radius_rel = 1.0;          ///< precision: within 1.0 * mean edge of a GT edge
  double skinny_angle_deg = 10.0;             ///< skinny: smallest angle under this
  bool count_self_intersections = true;       ///< the exact pair test (the costly part)
  unsigned threads = 0;                       ///< 0: std::thread::hardware_concurrency()
  // ---- task si14 (session 14): contacts between triangles that share points ----
  /// Edge fold (kernel/shared_point_crossings.h): two triangles sharing an edge whose
  /// half-planes make a wedge under this (degrees, [0, 180)). Counted with the
  /// self-intersections (count_self_intersections).
  double fold_wedge_deg = 10.0;
  // ---- session 26: flipped triangles located against the input's ----
  /// InputComparison::flipped_away_from_input: a RESULT flipped triangle counts when no
  /// ORIGINAL flipped triangle has its centroid within this many mean ORIGINAL edges of its
  /// own (> 0).
  double flip_match_edges = 3.0;
  // ---- session 30: the edge effect told apart from the other new flips ----
  /// InputComparison::flipped_away_off_edge: a flipped_away_from_input triangle is the edge
  /// effect of docs/quality.md ("Reading flipped next to an edge") when its centroid lies
  /// within edge_effect_reach_edges mean ORIGINAL edges of a GT feature edge and some GT
  /// triangle at most edge_effect_slack_edges mean ORIGINAL edges farther from the centroid
  /// than the nearest one is within edge_effect_turn_deg of its normal (all > 0; the turn
  /// below 90). The thresholds are session 26's scratch classifier's.
  double edge_effect_reach_edges = 1.0;
  double edge_effect_slack_edges = 0.5;
  double edge_effect_turn_deg = 30.0;
  /// InputComparison::off_edge_flips lists at most this many (the first in RESULT triangle
  /// order); the count is always whole. A method that folds thousands (the bilateral
  /// baseline) would otherwise write megabytes of places into every report.
  std::size_t max_listed_flips = 50;
};
inline constexpr std::uint64_t kBackSeedXor = 0x9E3779B97F4A7C15ull;

/// Topology of one patch of RESULT (PatchComplex::from_soup decomposition).
struct PatchSummary {
  std::string name;
  int faces = 0;
  int euler_characteristic = 0;
  int boundary_loops = 0;
  int components = 0;
  friend bool operator==(const PatchSummary&, const PatchSummary&) = default;
};

/// What RESULT changed relative to the ORIGINAL input of a method (same GT).
struct InputComparison {
  std::vector<PatchSummary> input_patches;
  /// Same number of patches and each patch i has the same Euler characteristic, boundary
  /// loops and components in RESULT and ORIGINAL.
  bool topology_kept = false;
  std::size_t flipped_input = 0;  ///< ORIGINAL triangles flipped against GT
  /// RESULT triangles flipped that were not flipped in ORIGINAL. With equal triangle
  /// counts, triangle i of RESULT corresponds to triangle i of ORIGINAL (patch and face
  /// order); otherwise max(0, flipped(RESULT) - flipped(ORIGINAL)).
  std::size_t new_flipped = 0;
  bool flipped_by_correspondence = false;
  /// RESULT flipped triangles with no ORIGINAL flipped triangle within
  /// QualityOptions::flip_match_edges mean ORIGINAL edges (centroid to centroid): the new
  /// ones by place. When the triangle counts differ, new_flipped is a count difference, so
  /// an input flip removed in one place hides a new one elsewhere; this does not (session 26).
  std::size_t flipped_away_from_input = 0;
  double flip_match_edges = 0.0;  ///< the radius used, in mean ORIGINAL edges
  /// Where a flipped_away_from_input triangle lies against the ground truth (session 30).
  struct FlipPlace {
    Vec3 centroid = Vec3::Zero();  ///< model units
    double nearest_deg = 0.0;      ///< to the nearest GT triangle's normal (> 90: flipped)
    double near_deg = 0.0;         ///< to the best-aligned GT triangle within the slack
    double feature_edges = 0.0;    ///< distance to the nearest GT feature edge, mean ORIGINAL edges (inf: none)
  };
  /// How many flipped_away_from_input triangles are not the edge effect (QualityOptions::
  /// edge_effect_*): the new flips a reader must trace. A diagnostic beside metrics.md's
  /// figures, not one of them (docs/decisions.md).
  std::size_t flipped_away_off_edge = 0;
  /// Where they are, in RESULT triangle order, at most QualityOptions::max_listed_flips.
  std::vector<FlipPlace> off_edge_flips;
  std::size_t self_intersections_input = 0;
  /// Pairs intersecting in RESULT and not in ORIGINAL (by triangle index pairs when the
  /// counts match, else max(0, RESULT - ORIGINAL)).
  std::size_t new_self_intersections = 0;
  // ---- task si14 (session 14): contacts between triangles that share points ----
  std::size_t shared_point_crossings_input = 0;
  std::size_t new_shared_point_crossings = 0;  ///< as new_self_intersections
  std::size_t edge_folds_input = 0;
  std::size_t new_edge_folds = 0;              ///< as new_self_intersections
};

/// Every figure of metrics.md. Lengths with _rel are divided by gt_diagonal.
struct QualityReport {
  // sizes
  std::size_t result_triangles = 0, result_points = 0;
  std::size_t gt_triangles = 0, gt_points = 0;
  double gt_diagonal = 0.0;        ///< model units
  double mean_edge_result = 0.0;   ///< ē (model units)
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  // distances (relative to gt_diagonal)
  double e_mean = 0.0, e_rms = 0.0, e_max = 0.0;
  double e_mean_back = 0.0, e_max_back = 0.0;
  double hausdorff = 0.0;
  // normals
  double normal_err_deg = 0.0;
  std::size_t flipped = 0;
  // sharp edges
  std::size_t result_sharp_edges = 0, gt_feature_edges = 0;
  double result_sharp_length = 0.0, gt_feature_length = 0.0;  ///< model units
  std::size_t recall_samples = 0, precision_samples = 0;
  double recall_strict = 0.0, precision_10 = 0.0, f1 = 0.0;
  double sharp_len_ratio = 0.0;  ///< 0 when GT has no feature edges
  // mesh quality
  std::size_t self_intersections = 0;
  std::size_t degenerate_triangles = 0;  ///< exactly collinear RESULT triangles (not tested)
  std::optional<double> volume_ratio;    ///< enclosed_volume() of RESULT / of GT (origin-independent for multi-material models); none when the GT volume is 0
  double skinny_frac = 0.0;
  // topology of RESULT
  std::vector<PatchSummary> patches;
  std::optional<InputComparison> input;
  // ---- task si14 (session 14): contacts between triangles that share points ----
  /// Pairs of RESULT triangles sharing exactly one point that intersect (exact; the
  /// self-intersection rule, a shared point alone touches): find_shared_contacts().
  std::size_t shared_point_crossings = 0;
  /// Pairs sharing an edge that lie within QualityOptions::fold_wedge_deg of each other
  /// or overlap exactly: find_shared_contacts().
  std::size_t edge_folds = 0;
};

/// Welds a soup on exactly equal coordinates (-0 == +0): points visited in index order,
/// each joins the first earlier point with the same coordinates. Unused points are
/// dropped; triangles (also ones that became degenerate) and labels are kept in order.
/// Throws InvalidInput naming the point for a non-finite coordinate, or the triangle for
/// an out-of-range index or label.
MeshSoup weld_exact(const MeshSoup& soup);

/// The deterministic uniform generator of the figures: std::mt19937_64 with the explicit
/// conversion (x >> 11) * 2^-53 to [0, 1), so numbers repeat across standard libraries.
class SampleRng {
 public:
  explicit SampleRng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

/// `count` points uniformly distributed by area on the soup's triangles: per sample one
/// uniform picks the triangle (binary search on the running area sum, in triangle order),
/// two more give the point (r = sqrt(u1): (1-r) a + r(1-u2) b + r u2 c). Empty when the
/// total area is 0. Pre-condition: indices in range.
std::vector<Vec3> area_samples(const MeshSoup& soup, std::size_t count, std::uint64_t seed);

/// Points every `spacing` along each edge: an edge of length L gets n = max(1, ceil(L /
/// spacing)) samples at the midpoints of n equal parts. Each sample carries its edge.
struct EdgeSample {
  Vec3 point;
  std::size_t edge;
};
std::vector<EdgeSample> edge_samples(const MeshSoup& soup, const std::vector<FeatureEdge>& edges,
                                     double spacing);

/// Number of pairs of triangles that share no point index and intersect (kernel/
/// triangle_intersection.h rule: a common point interior to one of them), exact.
/// Candidates from an AabbTree; degenerate triangles are skipped. When `pairs` is not
/// null it receives the pairs (i < j), sorted. Pre-condition: welded soup.
std::size_t count_self_intersections(const MeshSoup& soup, unsigned threads = 0,
                                     std::vector<std::pair<FaceId, FaceId>>* pairs = nullptr);

/// Per-triangle flip flags of `mesh` against `gt`: the angle between a triangle's normal
/// and the normal of the GT triangle closest to its centroid exceeds 90 degrees
/// (degenerate triangles are never flipped). Both welded.
std::vector<char> flipped_triangles(const MeshSoup& mesh, const MeshSoup& gt, unsigned threads = 0);

/// Patch topology of a soup through PatchComplex::from_soup (kernel/measures.h
/// patch_topology). Throws what from_soup throws.
std::vector<PatchSummary> patch_summaries(const MeshSoup& soup);

/// Computes every figure of RESULT against GT (both are welded first with weld_exact).
/// With `original` (the input the method started from), also fills report.input.
/// Throws InvalidInput when a mesh has no triangles, the GT has zero area or diagonal,
/// an option is out of range, or a soup is malformed (weld_exact).
QualityReport compare_quality(const MeshSoup& result, const MeshSoup& ground_truth,
                              const QualityOptions& options = {},
                              const MeshSoup* original = nullptr);

/// The report as one line of JSON (no trailing newline); non-finite numbers and missing
/// optionals are null.
std::string quality_report_json(const QualityReport& report);
/// The report as a readable two-column table (figure, value), one per line.
std::string quality_report_table(const QualityReport& report);

}  // namespace whet
