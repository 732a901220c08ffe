#pragma once
// Bilateral sharp-feature recognition (Sec. 3 of the paper): find the regions that sharp
// edges degenerated into during feature-insensitive sampling. Steps: bilateral
// mollification on a copy of the positions; tau(v) of Eq. 8 over the triangles within
// sigma_c of v (patch-aware support, degenerate triangles excluded); sharp vertices where
// tau(v) < cos(theta); pseudo-sharp triangles and edges; the area test (and ours: the
// stretch and feature-side tests); sharp-region edges and triangles. The input's
// positions are never changed. See docs/recognition.md.
#include <array>
#include <cstddef>
#include <vector>

#include "kernel/patch_complex.h"
#include "kernel/types.h"
#include "recover/parameters.h"

namespace whet {

/// Options of recognize_sharp_features(). Lengths are relative to the mean edge length.
struct RecognitionOptions {
  double sigma_c_rel = kDefaultRecognitionSigmaCRel;  ///< sigma_c / ||e|| (support of tau: sigma_c)
  double sigma_s_rel = kDefaultSigmaSRel;  ///< sigma_s / ||e|| of the mollifier
  double cos_theta = 0.75;                 ///< sharp when tau(v) < cos_theta (Eq. 8)
  int mollification_passes = 5;            ///< bilateral passes before Eq. 8 (>= 0)
  /// Triangles with a smallest angle below this, or a largest angle above the next,
  /// (measured on the mollified positions) are left out of F(v) in Eq. 8.
  double degenerate_min_angle_deg = 25.0;
  double degenerate_max_angle_deg = 130.0;
  /// Area test: a pseudo-sharp triangle unmarks its edges when its mollified area is
  /// larger than (1 + area_growth_tolerance) times its input area.
  double area_growth_tolerance = 0.0;
  /// The area the test compares with (ours, for noisy inputs): 0 = the input area (the
  /// paper); k > 0 = the area after the first k mollification passes. Noise inflates the
  /// input area of every triangle and the first passes take it away, which hides the
  /// growth of a triangle stretched between two features; after k passes the noise is
  /// mostly gone and the remaining passes still pull such a triangle apart. Clamped to
  /// mollification_passes.
  int area_reference_passes = 2;
  /// Stretch test (ours): a pseudo-sharp edge whose mollified length exceeds (1 +
  /// edge_stretch_tolerance) times its length at the area reference is not a sharp-region
  /// edge (the area test per edge: a sliver spanning two features can lose area while its
  /// long edge is pulled apart). Negative = off.
  double edge_stretch_tolerance = 0.2;
  /// Feature-side test (ours, recover/recognition_sides.h): a pseudo-sharp edge is not a
  /// sharp-region edge when it joins two different features, i.e. each end has a side
  /// (a normal of the pair attaining its tau, Eq. 8) that no normal of the other end's
  /// tau support comes within acos(feature_side_cos) of. It removes edges across the
  /// strip between two close parallel features (one rim is where faces A and B meet,
  /// the other where B and C meet) and keeps edges along a feature (both ends see both
  /// sides) and at corners (the end nearer the corner sees every side of the other).
  /// Vertices are not changed. false = off (the paper).
  bool split_feature_sides = true;
  /// Same side when the dot product is >= this: 0.8 (37 degrees), a little tighter than
  /// theta (41.4), so that one blend face at a concave corner does not count as a side
  /// the other end sees (two_grooves' end face), and loose enough for the tilt of the
  /// extreme normals on noisy input (0.9 cuts 1% of a noisy cube's edges along single
  /// features). Must be in (-1, 1).
  double feature_side_cos = 0.8;
  /// Plain-mollification check (ours): when > 0, tau is also evaluated (same support,
  /// same normal mollification) on a copy smoothed by this many passes of the umbrella
  /// Laplacian (lambda 0.5, every point, recover/laplacian_relaxation.h), and a sharp
  /// point stays sharp only when a point sharp on that copy lies within
  /// plain_check_radius_rel * ||e|| of it. The bilateral mollification sharpens blends of
  /// small radius (~3.5 ||e||) into creases (the paper's Sec. 6: "unwanted sharpening on
  /// small radius blends"); a low-pass smoothing removes noise but cannot create a crease,
  /// so the part of a blend away from any crease fails the check. It rounds a real crease
  /// by about an edge, hence the radius: 1.25 keeps the freeform model's 57-degree creases
  /// covered (0.99; 0.5 gives 0.96). 0 = off (the paper).
  int plain_check_passes = 2;
  double plain_check_radius_rel = 1.25;
  /// Robust Eq. 8 (ours, for noisy inputs): a face normal takes part in the min only
  /// when at least this many other normals of the support lie within
  /// acos(agree_cos) of it, so a single tilted triangle cannot make v sharp. 0 = the
  /// paper's plain min over all pairs.
  int tau_min_agreeing = 0;
  double agree_cos = 0.94;  ///< cos 20 degrees
  /// Pruning (ours): a sharp vertex with fewer than this many other sharp vertices
  /// within sigma_c is unmarked (its tau is kept). 0 = no pruning.
  int min_sharp_neighbours = 0;
  /// Normal mollification before Eq. 8 (ours), radius relative to the mean edge
  /// (see TauOptions::normal_smoothing_radius). 0 = off. The default 1.0 is for
  /// detection (whet detect): measured on the bundled models it keeps clean coverage and
  /// lifts noisy purity from 0.33-0.95 to 0.75-1.0. recover_sharp_edges() turns it off
  /// (recovery_recognition_options()): recovery needs the whole chamfered band, which
  /// the smoothing narrows (mean f1 0.97 -> 0.85 at 64^3 with it).
  double normal_smoothing_rel = 1.0;
  int threads = 1;  ///< for the filter passes and tau; the result does not depend on it
};

/// The recognition options recover_sharp_edges() uses by default: the defaults above
/// without the normal mollification (it thins the band recovery needs). The
/// plain-mollification check stays, but recover_sharp_edges() turns it off on noisy
/// input (RecoverOptions::plain_check_on_noisy_input): there it thins the band too.
inline RecognitionOptions recovery_recognition_options() {
  RecognitionOptions o;
  o.normal_smoothing_rel = 0.0;
  return o;
}

/// The recognised regions, aligned with the complex they were computed on.
struct SharpRegions {
  std::vector<char> sharp_point;  ///< per PointId: sharp vertex (tau(v) < cos theta)
  std::vector<double> tau;        ///< per PointId: Eq. 8 (1 where undefined / unused);
                                  ///< sharp_point implies tau < cos theta (pruning may unmark)
  std::vector<std::vector<char>> sharp_region_face;        ///< [patch][face]
  std::vector<std::array<PointId, 2>> sharp_region_edges;  ///< sorted pairs (a < b), unique, ascending
  /// True when the geometric edge {a, b} (either order) is a sharp-region edge. O(log n).
  bool is_sharp_region_edge(PointId a, PointId b) const;
  std::size_t num_sharp_points() const;
};

/// Counts and timings of recognize_sharp_features().
struct RecognitionReport {
  std::size_t sharp_points = 0;
  std::size_t pseudo_sharp_faces = 0;
  std::size_t unmarked_by_area = 0;  ///< pseudo-sharp faces whose area grew
  std::size_t unmarked_by_stretch = 0;  ///< pseudo-sharp edges (not unmarked by area) that stretched
  std::size_t unmarked_by_sides = 0;    ///< edges left that joined two features (feature-side test)
  std::size_t sharp_region_edges = 0;
  std::size_t sharp_region_faces = 0;
  std::size_t degenerate_faces = 0;  ///< left out of Eq. 8
  std::size_t pruned_points = 0;     ///< unmarked by min_sharp_neighbours
  std::size_t unmarked_by_plain_check = 0;  ///< sharp on the bilateral copy, not on the plain one
  double seconds_mollify = 0.0, seconds_tau = 0.0, seconds_regions = 0.0;
  double sigma_c = 0.0, sigma_s = 0.0, mean_edge = 0.0;  ///< absolute, model units
};

/// Sec. 3 on the whole complex. The complex is not modified (its positions stay equal
/// bit for bit). Throws InvalidInput for bad options (the message names the field) or a
/// complex without edges.
SharpRegions recognize_sharp_features(const PatchComplex& complex,
                                      const RecognitionOptions& options = {},
                                      RecognitionReport* report = nullptr);

/// How compute_tau() evaluates Eq. 8.
struct TauOptions {
  double degenerate_min_angle_deg = 25.0;  ///< faces outside [min, max] angles are left out
  double degenerate_max_angle_deg = 130.0;
  /// Robust variant: see RecognitionOptions::tau_min_agreeing (0 = plain min).
  int min_agreeing = 0;
  double agree_cos = 1.0;
  /// Normal mollification (ours): when > 0 (model units), each face normal is replaced
  /// by the area-weighted mean of the usable normals of its patch whose face centroid is
  /// within this distance of its centroid (one Jacobi pass) before the min of Eq. 8.
  double normal_smoothing_radius = 0.0;
  int threads = 1;
};

/// Eq. 8 at every point at the given positions (aligned with the complex's points):
/// min <n_i, n_j> over the non-degenerate faces of support_patches(p) within `radius`,
/// each normal oriented consistently across seams (seam_consistent_face_signs(), so an
/// inverted piece the builder cut off is not a 180-degree fold). 1 for a point with fewer than two such faces. Exposed for the baselines and tests.
/// Throws InvalidInput for a radius that is not finite and > 0.
std::vector<double> compute_tau(const PatchComplex& complex, double radius,
                                double degenerate_min_angle_deg,
                                double degenerate_max_angle_deg, int threads = 1,
                                std::size_t* degenerate_faces = nullptr);

/// Eq. 8 with the options above (robust variant, normal mollification).
std::vector<double> compute_tau(const PatchComplex& complex, double radius,
                                const TauOptions& options,
                                std::size_t* degenerate_faces = nullptr);

}  // namespace whet
