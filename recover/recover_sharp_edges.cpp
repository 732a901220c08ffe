#include "recover/recover_sharp_edges.h"
#include "recover/recover_warnings.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

#include "kernel/errors.h"

namespace whet {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void check_options(const RecoverOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InvalidInput(std::string("RecoverOptions.") + name + " must be finite and > 0, got " +
                         std::to_string(v));
  };
  auto non_negative = [](int v, const char* name) {
    if (v < 0)
      throw InvalidInput(std::string("RecoverOptions.") + name + " must be >= 0, got " +
                         std::to_string(v));
  };
  positive(o.sigma_c_rel, "sigma_c_rel");
  positive(o.sigma_s_rel, "sigma_s_rel");
  positive(o.alpha, "alpha");
  if (!(o.min_normal_cos >= 0.0 && o.min_normal_cos < 1.0))
    throw InvalidInput("RecoverOptions.min_normal_cos must be in [0, 1), got " +
                       std::to_string(o.min_normal_cos));
  non_negative(o.geometry_passes, "geometry_passes");
  non_negative(o.relaxation_passes, "relaxation_passes");
  non_negative(o.rounds, "rounds");
  non_negative(o.sharpen_passes, "sharpen_passes");
  non_negative(o.final_sharpen_passes, "final_sharpen_passes");
  non_negative(o.bisection_steps, "bisection_steps");
  if (!(o.relaxation_lambda > 0.0 && o.relaxation_lambda <= 1.0))
    throw InvalidInput("RecoverOptions.relaxation_lambda must be in (0, 1], got " +
                       std::to_string(o.relaxation_lambda));
  if (!(o.cap_min_angle_deg > 90.0 && o.cap_min_angle_deg < 180.0))
    throw InvalidInput("RecoverOptions.cap_min_angle_deg must be in (90, 180), got " +
                       std::to_string(o.cap_min_angle_deg));
  if (!(o.min_area_rel >= 0.0) || !std::isfinite(o.min_area_rel))
    throw InvalidInput("RecoverOptions.min_area_rel must be finite and >= 0");
  if (!(o.noise_threshold_deg >= 0.0))
    throw InvalidInput("RecoverOptions.noise_threshold_deg must be >= 0");
}

std::vector<PatchTopology> topology_of(const PatchComplex& complex) {
  std::vector<PatchTopology> t;
  for (PatchId i = 0; i < complex.num_patches(); ++i) t.push_back(patch_topology(complex, i));
  return t;
}

// The worker: holds the complex, the options and the shared state of the operators.
class Recoverer {
 public:
  Recoverer(PatchComplex& complex, const RecoverOptions& options)
      : complex_(complex), options_(options) {}

  RecoverReport run() {
    const auto t_total = Clock::now();
    check_options(options_);
    report_.mean_edge = mean_edge_length(complex_);
    if (!(report_.mean_edge > 0.0))
      throw InvalidInput("recover_sharp_edges: the model has no edges (mean edge length 0)");
    report_.warnings = recover_input_warnings(complex_, report_.mean_edge);
    report_.params = absolute_parameters(report_.mean_edge,
                                         RelativeParameters{options_.sigma_c_rel, options_.sigma_s_rel});
    min_area_ = options_.min_area_rel * report_.mean_edge * report_.mean_edge;
    report_.input_points = static_cast<std::size_t>(complex_.num_points());
    report_.input_faces = static_cast<std::size_t>(complex_.num_faces());
    report_.input_topology = topology_of(complex_);
    report_.input_sharp_edges = count_sharp_edges(complex_, options_.recognition.cos_theta);
    total_steps_ = 7.0 + options_.rounds * 3.0;

    recognize();
    const HermiteCollection field = recover_geometry_step();
    relax();
    state_.record_normals(complex_);
    state_.min_normal_cos = options_.min_normal_cos;
    for (int r = 0; r < options_.rounds; ++r) round(field, r);
    {
      const auto t0 = Clock::now();
      report_.final_sharpen = sharpen(field, options_.final_sharpen_passes);
      report_.seconds.sharpen += seconds_since(t0);
      checkpoint("final VertexSharpen");
    }
    if (options_.final_cleanup) cleanup();
    post_filter();
    const auto t0 = Clock::now();
    complex_.validate();
    report_.valid = true;
    report_.output_topology = topology_of(complex_);
    report_.topology_unchanged = same_topology(report_.input_topology, report_.output_topology);
    if (!report_.topology_unchanged)
      report_.warnings.push_back("the topology of a patch changed (a bug): do not use the result");
    report_.sharp_point = state_.sharp_point;
    report_.sharp_point.resize(static_cast<std::size_t>(complex_.points_size()), 0);
    report_.output_points = static_cast<std::size_t>(complex_.num_points());
    report_.output_faces = static_cast<std::size_t>(complex_.num_faces());
    report_.output_sharp_edges = count_sharp_edges(complex_, options_.recognition.cos_theta);
    report_.seconds.checks += seconds_since(t0);
    report_.seconds.total = seconds_since(t_total);
    return report_;
  }

 private:
  void progress(const std::string& step) {
    ++done_steps_;
    if (options_.progress) options_.progress(step, std::min(1.0, done_steps_ / total_steps_));
  }

  // Optional per-operator invariant check (tests).
  void checkpoint(const std::string& step) {
    if (options_.validate_each_step) {
      const auto t0 = Clock::now();
      complex_.validate();
      if (!same_topology(topology_of(complex_), report_.input_topology))
        throw TopologyError("recover_sharp_edges: patch topology changed by " + step);
      report_.seconds.checks += seconds_since(t0);
    }
    progress(step);
  }

  void recognize() {
    const auto t0 = Clock::now();
    SharpRegions regions = recognize_sharp_features(complex_, options_.recognition, &report_.recognition);
    state_.sharp_point = regions.sharp_point;
    state_.sharp_point.resize(static_cast<std::size_t>(complex_.points_size()), 0);
    for (const auto& e : regions.sharp_region_edges) state_.add_sharp_edge(e[0], e[1]);
    report_.sharp_points = regions.num_sharp_points();
    report_.sharp_region_edges = regions.sharp_region_edges.size();
    for (const auto& faces : regions.sharp_region_face)
      report_.sharp_region_faces += static_cast<std::size_t>(std::count(faces.begin(), faces.end(), 1));
    // Noise is judged on the input, away from the sharp regions.
    report_.noise_deg = median_smooth_dihedral_deg(complex_, state_.sharp_point);
    report_.seconds.recognition = seconds_since(t0);
    progress("recognition");
  }

  HermiteCollection recover_geometry_step() {
    const auto t0 = Clock::now();
    GeometryRecoveringOptions g;
    g.passes = options_.geometry_passes;
    HermiteCollection field =
        recover_geometry(complex_, state_.sharp_point, report_.params, g, &report_.geometry);
    report_.seconds.geometry = seconds_since(t0);
    progress("geometry recovering");
    return field;
  }

  void relax() {
    const auto t0 = Clock::now();
    LaplacianRelaxationOptions l;
    l.passes = options_.relaxation_passes;
    l.lambda = options_.relaxation_lambda;
    l.bisection_steps = options_.bisection_steps;
    l.min_area = min_area_;
    report_.relaxation = relax_sharp_points(complex_, state_.sharp_point, l);
    report_.seconds.relaxation = seconds_since(t0);
    checkpoint("Laplacian relaxation");
  }

  VertexSharpenReport sharpen(const HermiteCollection& field, int passes) {
    VertexSharpenOptions v;
    v.params = report_.params;
    v.passes = passes;
    v.bisection_steps = options_.bisection_steps;
    v.min_area = min_area_;
    return vertex_sharpen(complex_, field, state_, v);
  }

  void round(const HermiteCollection& field, int r) {
    RecoverRoundReport rr;
    auto t0 = Clock::now();
    rr.sharpen = sharpen(field, options_.sharpen_passes);
    report_.seconds.sharpen += seconds_since(t0);
    checkpoint("VertexSharpen (round " + std::to_string(r + 1) + ")");

    t0 = Clock::now();
    MeshSlicingOptions s;
    s.cap_min_angle_deg = options_.cap_min_angle_deg;
    rr.slicing = slice_caps(complex_, state_, s);
    report_.seconds.slicing += seconds_since(t0);
    checkpoint("MeshSlicing (round " + std::to_string(r + 1) + ")");

    t0 = Clock::now();
    EdgeCollapseOptions c;
    c.max_length = options_.alpha * report_.params.sigma_c;
    c.min_area = min_area_;
    rr.collapse = collapse_short_edges(complex_, state_, c);
    report_.seconds.collapse += seconds_since(t0);
    t0 = Clock::now();
    if (complex_.has_garbage()) state_.compact(complex_.garbage_collection());
    report_.seconds.compaction += seconds_since(t0);
    checkpoint("EdgeCollapse (round " + std::to_string(r + 1) + ")");
    report_.rounds.push_back(rr);
  }

  // MeshSlicing and EdgeCollapse once more after the last VertexSharpen, so that the
  // caps it made are split and collapsed instead of staying as slivers.
  void cleanup() {
    auto t0 = Clock::now();
    MeshSlicingOptions s;
    s.cap_min_angle_deg = options_.cap_min_angle_deg;
    report_.cleanup.slicing = slice_caps(complex_, state_, s);
    report_.seconds.slicing += seconds_since(t0);
    checkpoint("final MeshSlicing");
    t0 = Clock::now();
    EdgeCollapseOptions c;
    c.max_length = options_.alpha * report_.params.sigma_c;
    c.min_area = min_area_;
    report_.cleanup.collapse = collapse_short_edges(complex_, state_, c);
    report_.seconds.collapse += seconds_since(t0);
    t0 = Clock::now();
    if (complex_.has_garbage()) state_.compact(complex_.garbage_collection());
    report_.seconds.compaction += seconds_since(t0);
    checkpoint("final EdgeCollapse");
  }

  void post_filter() {
    const auto t0 = Clock::now();
    bool run = options_.post_filter == PostFilter::Always;
    if (options_.post_filter == PostFilter::Automatic)
      run = report_.noise_deg > options_.noise_threshold_deg;
    if (run) {
      std::vector<char> mask(static_cast<std::size_t>(complex_.points_size()), 0);
      for (PointId p = 0; p < complex_.points_size(); ++p) {
        const PointKind k = complex_.kind(p);
        mask[static_cast<std::size_t>(p)] =
            !state_.is_sharp_point(p) && (k == PointKind::Inner || k == PointKind::Common);
      }
      bilateral_pass(complex_, report_.params, mask);
      report_.post_filtered = true;
    }
    report_.seconds.post_filter = seconds_since(t0);
    checkpoint("post-filter");
  }

  PatchComplex& complex_;
  const RecoverOptions& options_;
  MeshRecoveringState state_;
  RecoverReport report_;
  double min_area_ = 0.0;
  double total_steps_ = 1.0;
  double done_steps_ = 0.0;
};

}  // namespace

RecoverReport recover_sharp_edges(PatchComplex& complex, const RecoverOptions& options) {
  return Recoverer(complex, options).run();
}

bool same_topology(const PatchTopology& a, const PatchTopology& b) {
  return a.euler_characteristic == b.euler_characteristic && a.boundary_loops == b.boundary_loops &&
         a.components == b.components && a.genus == b.genus;
}

bool same_topology(const std::vector<PatchTopology>& a, const std::vector<PatchTopology>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_topology(a[i], b[i])) return false;
  return true;
}

std::size_t count_sharp_edges(const PatchComplex& complex, double cos_theta) {
  std::unordered_map<std::uint64_t, std::vector<Vec3>> normals;
  const auto& x = complex.positions();
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      const Vec3 n = triangle_normal(x[static_cast<std::size_t>(t[0])], x[static_cast<std::size_t>(t[1])],
                                     x[static_cast<std::size_t>(t[2])]);
      for (int k = 0; k < 3; ++k)
        normals[MeshRecoveringState::edge_key(t[static_cast<std::size_t>(k)],
                                              t[static_cast<std::size_t>((k + 1) % 3)])]
            .push_back(n);
    }
  }
  std::size_t count = 0;
  for (const auto& [key, ns] : normals) {
    if (ns.size() < 2) continue;
    if (ns.size() >= 3) {
      ++count;
      continue;
    }
    if (ns[0].dot(ns[1]) < cos_theta) ++count;
  }
  return count;
}

double median_smooth_dihedral_deg(const PatchComplex& complex, std::span<const char> sharp_point) {
  std::vector<double> angles;
  const auto& x = complex.positions();
  auto sharp = [&](PointId p) {
    return static_cast<std::size_t>(p) < sharp_point.size() && sharp_point[static_cast<std::size_t>(p)];
  };
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e) || m.is_boundary_edge(e)) continue;
      const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
      if (sharp(m.point(m.from_vertex(h))) || sharp(m.point(m.to_vertex(h)))) continue;
      const Tri a = m.face_points(m.face(h));
      const Tri b = m.face_points(m.face(PatchMesh::opposite(h)));
      auto n = [&](const Tri& t) {
        return triangle_normal(x[static_cast<std::size_t>(t[0])], x[static_cast<std::size_t>(t[1])],
                               x[static_cast<std::size_t>(t[2])]);
      };
      const double c = std::clamp(n(a).dot(n(b)), -1.0, 1.0);
      angles.push_back(std::acos(c) * 180.0 / std::numbers::pi);
    }
  }
  if (angles.empty()) return 0.0;
  auto mid = angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2);
  std::nth_element(angles.begin(), mid, angles.end());
  return *mid;
}

}  // namespace whet
