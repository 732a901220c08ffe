#include "recover/recover_sharp_edges.h"

#include "recover/corner_unit_refit.h"
#include "recover/recover_option_table.h"
#include "recover/recover_warnings.h"
#include "recover/isolated_face_hold.h"
#include "recover/geometry_hold_outcome.h"
#include "recover/held_ring_guard.h"
#include "recover/scale_groups.h"
#include "recover/needle_edges.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <limits>

#include "kernel/errors.h"
#include "kernel/faces_around.h"

namespace whet {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The geometry-recovering options RecoverOptions sets (side lock, slide, passes, threads).
GeometryRecoveringOptions geometry_options(const RecoverOptions& o) {
  GeometryRecoveringOptions g;
  g.passes = o.geometry_passes;
  g.threads = o.threads;
  g.side_lock_full = o.side_lock_full;
  g.side_lock_free = o.side_lock_free;
  g.side_lock_cone_deg = o.side_lock_cone_deg;
  g.thin_wall_lock = o.thin_wall_lock;
  g.slide_cone_deg = o.geometry_slide_cone_deg;
  g.slide_keel_full_deg = o.geometry_slide_keel_full_deg;
  g.slide_keel_free_deg = o.geometry_slide_keel_free_deg;
  g.straddle_slide_cone_deg = o.geometry_straddle_slide_deg;
  g.straddle_wide_max_deg = o.geometry_straddle_slide_deg > 0.0 ? o.geometry_straddle_wide_deg : 0.0;  // geo13
  g.hold_turn_full_deg = o.geometry_hold_turn_full_deg;
  g.hold_turn_free_deg = o.geometry_hold_turn_free_deg;
  return g;
}

void check_options(const RecoverOptions& o) {
  // The option table's ranges (recover/recover_option_table.h, kValidated); below, the
  // rules that are not one option's range.
  check_option_ranges(o);
  auto non_negative = [](int v, const char* name) {
    if (v < 0)
      throw InvalidInput(std::string("RecoverOptions.") + name + " must be >= 0, got " +
                         std::to_string(v));
  };
  // the library accepts more than the batch format here (bisection_steps <= 64,
  // keel_collapse_held_rings <= 16 there)
  non_negative(o.bisection_steps, "bisection_steps");
  non_negative(o.keel_collapse_held_rings, "keel_collapse_held_rings");
  non_negative(o.post_filter_mollification_passes, "post_filter_mollification_passes");  // no table entry
  non_negative(o.post_filter_passes, "post_filter_passes");
  if (o.boundary_hold_rings != RecoverOptions::kAutomaticBoundaryHold)
    non_negative(o.boundary_hold_rings, "boundary_hold_rings");
  if (!(o.scale_group_ratio == 0.0 || o.scale_group_ratio > 1.0) || !std::isfinite(o.scale_group_ratio))
    throw InvalidInput("RecoverOptions.scale_group_ratio must be 0 (off) or > 1, got " +
                       std::to_string(o.scale_group_ratio));
  check_side_lock(geometry_options(o), "RecoverOptions");
  if (o.geometry_hold_check_rounds < 1)
    throw InvalidInput("RecoverOptions.geometry_hold_check_rounds must be >= 1");
  if (!(o.edge_ring_curved_full >= 0.0 && o.edge_ring_curved_free > o.edge_ring_curved_full) ||
      !std::isfinite(o.edge_ring_curved_free))
    throw InvalidInput("RecoverOptions.edge_ring_curved_full and edge_ring_curved_free must satisfy 0 <= full < "
                       "free, got " + std::to_string(o.edge_ring_curved_full) + " and " +
                       std::to_string(o.edge_ring_curved_free));
  // >= 0 (infinity: never noisy); the batch format wants it finite
  if (!(o.noise_threshold_deg >= 0.0))
    throw InvalidInput("RecoverOptions.noise_threshold_deg must be >= 0");
}

}  // namespace

int edge_ring_passes(const RecoverOptions& o) {
  return o.edge_ring_passes < 0 ? o.final_sharpen_passes : o.edge_ring_passes;
}

double keel_collapse_rel(const RecoverOptions& o) {
  return o.keel_collapse_rel < 0.0 ? o.alpha * o.sigma_c_rel : o.keel_collapse_rel;
}

int boundary_hold_rings(const RecoverOptions& o) {
  if (o.boundary_hold_rings != RecoverOptions::kAutomaticBoundaryHold) return o.boundary_hold_rings;
  return static_cast<int>(std::ceil(2.0 * o.sigma_c_rel - 1e-9));
}

namespace {

// Unmarks the sharp points within `rings` edge rings of a boundary point; returns how many.
std::size_t hold_near_boundary(const PatchComplex& complex, int rings, std::vector<char>& sharp_point) {
  std::vector<char> near(sharp_point.size(), 0);
  std::vector<PointId> front;
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (complex.kind(p) == PointKind::Boundary && static_cast<std::size_t>(p) < near.size()) {
      near[static_cast<std::size_t>(p)] = 1;
      front.push_back(p);
    }
  for (int ring = 0; ring < rings && !front.empty(); ++ring) {
    std::vector<PointId> next;
    for (const PointId p : front)
      for (const PointId q : complex.point_neighbours(p))
        if (static_cast<std::size_t>(q) < near.size() && !near[static_cast<std::size_t>(q)]) {
          near[static_cast<std::size_t>(q)] = 1;
          next.push_back(q);
        }
    front.swap(next);
  }
  std::size_t held = 0;
  for (std::size_t p = 0; p < near.size(); ++p)
    if (near[p] && sharp_point[p] && complex.kind(static_cast<PointId>(p)) != PointKind::Boundary) {
      sharp_point[p] = 0;
      ++held;
    }
  return held;
}

// Per point: 1 when an edge whose two triangles meet at a dihedral cosine below cos_theta
// (or a junction of 3+ triangles) ends there.
std::vector<char> points_on_sharp_edges(const PatchComplex& complex, double cos_theta) {
  std::vector<char> out(static_cast<std::size_t>(complex.points_size()), 0);
  for_each_patch_edge(complex, [&](PatchId, const PatchMesh& m, EdgeId e, PointId a, PointId b) {
    bool sharp = complex.edge_copies(a, b).size() > 1;
    if (!sharp && !m.is_boundary_edge(e)) {
      auto normal = [&](FaceId f) {
        const Tri t = m.face_points(f);
        return triangle_normal(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      };
      const HalfedgeId h = PatchMesh::edge_halfedge(e, 0);
      sharp = normal(m.face(h)).dot(normal(m.face(PatchMesh::opposite(h)))) < cos_theta;
    }
    if (sharp) out[static_cast<std::size_t>(a)] = out[static_cast<std::size_t>(b)] = 1;
  });
  return out;
}

std::vector<PatchTopology> topology_of(const PatchComplex& complex) {
  std::vector<PatchTopology> t;
  for (PatchId i = 0; i < complex.num_patches(); ++i) t.push_back(patch_topology(complex, i));
  return t;
}

// The end-of-run checks: validate() (throws on a broken invariant), the output topology
// against r.input_topology (a warning if it changed) and the output counts.
void check_output(const PatchComplex& complex, double cos_theta, RecoverReport& r) {
  complex.validate();
  r.valid = true;
  r.output_topology = topology_of(complex);
  r.topology_unchanged = same_topology(r.input_topology, r.output_topology);
  if (!r.topology_unchanged)
    r.warnings.push_back("the topology of a patch changed (a bug): do not use the result");
  r.output_points = static_cast<std::size_t>(complex.num_points());
  r.output_faces = static_cast<std::size_t>(complex.num_faces());
  r.output_sharp_edges = count_sharp_edges(complex, cos_theta);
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
    report_.input_points = static_cast<std::size_t>(complex_.num_points());
    report_.input_faces = static_cast<std::size_t>(complex_.num_faces());
    report_.input_topology = topology_of(complex_);
    report_.input_sharp_edges = count_sharp_edges(complex_, options_.recognition.cos_theta);
    total_steps_ = 16.0 + options_.rounds * 3.0;  // sf16: + the edge-fold collapse; s28: + corners
    remove_slivers();
    report_.params = absolute_parameters(report_.mean_edge,
                                         RelativeParameters{options_.sigma_c_rel, options_.sigma_s_rel});
    min_area_ = options_.min_area_rel * report_.mean_edge * report_.mean_edge;

    recognize();
    const HermiteCollection field = recover_geometry_step();
    state_.record_input_normals(complex_);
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
    edge_ring(field);
    {
      const std::vector<Vec3> before_rims = complex_.positions();  // ca17: rim_cut_guard
      rim_far_planes();
      guard_rim_cuts(before_rims);
    }
    keel_collapse();
    if (options_.final_cleanup) cleanup();
    final_steps();  // kw17: the final sliver clean-up .. the edge-fold collapse
    post_filter();
    const auto t0 = Clock::now();
    check_output(complex_, options_.recognition.cos_theta, report_);
    report_.sharp_point = state_.sharp_point;
    report_.sharp_point.resize(static_cast<std::size_t>(complex_.points_size()), 0);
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

  // The steps after the last operator, run again with the sliver clean-ups' guard on every
  // shared-point pair where the first pass left such a crossing (task kw17,
  // RecoverOptions::final_slivers_retry; recover/shared_point_retry.h).
  struct TailState {
    PatchComplex complex;
    MeshRecoveringState state;
    RecoverReport report;
    std::vector<char> held, held_near;
    std::vector<Vec3> reference;
  };
  TailState save_tail() const { return {complex_, state_, report_, held_, held_near_, reference_}; }
  void restore_tail(TailState&& t) {
    const RecoverTimings seconds = report_.seconds;  // time spent stays booked
    const SharedPointRetryReport retry = report_.shared_point_retry;
    complex_ = std::move(t.complex);
    state_ = std::move(t.state);
    report_ = std::move(t.report);
    held_ = std::move(t.held);
    held_near_ = std::move(t.held_near);
    reference_ = std::move(t.reference);
    report_.seconds = seconds;
    report_.shared_point_retry = retry;
  }
  void tail_steps() {
    final_slivers();
    if (options_.final_cleanup) needles_after_slivers();
    corner_far_planes();
    untangle();
    fold_collapse();
  }
  void final_steps() {
    // rt18: the whole of it booked once more (restore_tail keeps the times booked).
    struct Booked {
      double& to;
      Clock::time_point t0;
      ~Booked() { to += seconds_since(t0); }
    } booked{report_.seconds.final_steps, Clock::now()};
    const bool may_retry = options_.final_slivers_retry && options_.untangle && !report_.noisy &&
                           options_.final_slivers_shared_point < 2;
    if (!may_retry) {
      tail_steps();
      return;
    }
    auto t0 = Clock::now();
    TailState before = save_tail();
    report_.seconds.checks += seconds_since(t0);
    tail_steps();
    // The untangling's last search found no pair (shared-point ones included): nothing to
    // count (a whole-mesh count cost about a fifth of a run at 64^3 before rt18's local one).
    if (report_.untangle.pairs_after == 0) return;
    t0 = Clock::now();
    const unsigned threads = static_cast<unsigned>(options_.threads);
    SharedPointRetryReport r;
    // rt18: the crossings are counted only at the triangles the tail made (not in the
    // mesh before it) and the pairs they make, not over the whole mesh.
    const MeshSoup first_soup = complex_.to_soup();
    {
      const MeshSoup start = before.complex.to_soup();
      r.crossings_first =
          count_crossings_near(first_soup, triangles_outside_common(start, first_soup).second, false, threads)
              .shared_point;
    }
    if (r.crossings_first == 0) {
      r.seconds_counts = seconds_since(t0);
      report_.shared_point_retry = r;
      report_.seconds.checks += seconds_since(t0);
      return;
    }
    r.retried = true;
    r.seconds_counts = seconds_since(t0);
    const auto t_retry = Clock::now();
    TailState first = save_tail();
    restore_tail(std::move(before));
    report_.seconds.checks += seconds_since(t0);
    slivers_shared_point_ = 2;
    tail_steps();
    slivers_shared_point_ = -1;
    r.seconds_retry = seconds_since(t_retry);
    t0 = Clock::now();
    // Both results counted where they differ: the differences are the whole-mesh counts'
    // (recover/shared_point_retry.h), the self-intersecting pairs only feed the keep rule.
    {
      const MeshSoup retry_soup = complex_.to_soup();
      const auto outside = triangles_outside_common(first_soup, retry_soup);
      const CrossingCounts a = count_crossings_near(first_soup, outside.first, true, threads);
      const CrossingCounts b = count_crossings_near(retry_soup, outside.second, true, threads);
      r.crossings_first = a.shared_point;
      r.self_intersections_first = a.self_intersections;
      r.crossings_retry = b.shared_point;
      r.self_intersections_retry = b.self_intersections;
    }
    r.kept = keep_retry(r);
    r.seconds_counts += seconds_since(t0);
    if (!r.kept) restore_tail(std::move(first));
    report_.shared_point_retry = r;
    report_.seconds.checks += seconds_since(t0);
  }

  // Sampler slivers go first so that nothing downstream sees their arbitrary normals.
  // The filter parameters use the mean edge of the cleaned mesh.
  void remove_slivers() {
    const auto t0 = Clock::now();
    // Noise is judged on the input as it came (the median ignores the few sharp edges).
    report_.noise_deg = median_smooth_dihedral_deg(complex_, {});
    report_.noisy = report_.noise_deg > options_.noise_threshold_deg;
    sliver_options_ = options_.slivers;
    if (report_.noisy) sliver_options_.max_edge_rel = options_.noisy_sliver_edge_rel;
    // On noisy input every clean-up holds the triangles to the local surface normal; this
    // first one, with its thousands of collapses, to the narrower cone.
    if (report_.noisy) sliver_options_.hold_to_local_normal = true;
    SliverCleanupOptions first = sliver_options_;
    if (report_.noisy)
      first.local_normal_min_cos = std::cos(options_.noisy_sliver_local_cone_deg * std::numbers::pi / 180.0);
    report_.slivers = collapse_slivers(complex_, report_.mean_edge, first);
    report_.slivers.splits.clear();  // before the references are taken: nothing to carry
    if (complex_.has_garbage()) complex_.garbage_collection();
    reference_ = complex_.positions();  // where every point starts, for the untangling
    report_.mean_edge = mean_edge_length(complex_);
    // The input's triangles as units, for the fold repair's local input surface.
    if (report_.mean_edge > 0.0) input_units_ = HermiteCollection(encode_hermite_units(complex_), report_.mean_edge);
    report_.seconds.slivers = seconds_since(t0);
    checkpoint("sliver clean-up");
  }

  // The operators can leave a few slivers of their own (a collapse or a clamped move
  // that ends next to a vertex); the same clean-up removes them at the end.
  void final_slivers() {
    const auto t0 = Clock::now();
    // The points of the recovered sharp edges stay: a sliver next to an edge collapses
    // into the edge, never the edge into the sliver's other end.
    const std::vector<char> on_edge = points_on_sharp_edges(complex_, options_.recognition.cos_theta);
    report_.final_slivers = final_sliver_sweeps(on_edge);
    compact();
    report_.seconds.slivers += seconds_since(t0);
    checkpoint("final sliver clean-up");
  }

  // The final sliver clean-up removes degenerate triangles (zero-length edges between two
  // sharp points, not sharp-region edges) that made EdgeCollapse refuse a needle beside
  // them: their normal is arbitrary, so the flip guard fails on them, and coincident
  // points break the link condition. EdgeCollapse gets the needles once more; the slivers
  // its collapses can leave go as before.
  void needles_after_slivers() {
    if (report_.final_slivers.collapsed == 0) return;
    auto t0 = Clock::now();
    {
      EdgeCollapseOptions c = edge_collapse_options();
      c.pseudo_sharp_max_length = options_.collapse_pseudo_sharp_rel * report_.mean_edge;
      c.shared_point_crossings = final_collapse_shared_point();  // sp16
      mark_needles();
      report_.needle_collapse = collapse_short_edges(complex_, state_, c);
    }
    compact();
    report_.seconds.collapse += seconds_since(t0);
    checkpoint("EdgeCollapse after the sliver clean-up");
    if (report_.needle_collapse.collapsed == 0) return;
    t0 = Clock::now();
    const std::vector<char> on_edge = points_on_sharp_edges(complex_, options_.recognition.cos_theta);
    report_.needle_slivers = final_sliver_sweeps(on_edge);
    compact();
    report_.seconds.slivers += seconds_since(t0);
    checkpoint("sliver clean-up after EdgeCollapse");
  }

  // A clean-up after the loop: at the first clean-up's limit, then (session 24,
  // RecoverOptions::final_slivers_edge_rel) once more at the higher limit for the flat caps
  // MeshSlicing and EdgeCollapse leave, from the mesh the first limit cleaned (one sweep at
  // the higher limit alone takes other collapses first, and on unseen thin_rib mc64 left a
  // tangle of coincident points with two triangles turned over). The cap splits of both go
  // to the references, as MeshSlicing's.
  SliverCleanupReport final_sliver_sweeps(const std::vector<char>& on_edge) {
    const SliverCleanupOptions first = final_sliver_options();
    SliverCleanupReport rep = collapse_slivers(complex_, report_.mean_edge, first, on_edge, &state_);
    carry_references(rep.splits);
    if (report_.noisy || !(options_.final_slivers_edge_rel > first.max_edge_rel)) return rep;
    compact();  // renumbers the points: the edges' points are found again
    SliverCleanupOptions higher = first;
    higher.max_edge_rel = options_.final_slivers_edge_rel;
    const std::vector<char> on_edge_now = points_on_sharp_edges(complex_, options_.recognition.cos_theta);
    SliverCleanupReport more = collapse_slivers(complex_, report_.mean_edge, higher, on_edge_now, &state_);
    carry_references(more.splits);
    add_sliver_counts(rep, more);
    return rep;
  }

  // The clean-ups after the loop: the first one's options with the guard's shared-point
  // test (sp16, RecoverOptions::final_slivers_shared_point). Not on noisy input: its
  // clean-ups collapse up to 0.6 ||e|| among thousands of crossings, and refusing them
  // left more counted pairs (random seed 2 noise64 rand_mm_2: 7 -> 18).
  SliverCleanupOptions final_sliver_options() const {
    SliverCleanupOptions o = sliver_options_;
    o.shared_point_crossings = report_.noisy                ? 0
                               : slivers_shared_point_ >= 0 ? slivers_shared_point_  // kw17's retry
                                                            : options_.final_slivers_shared_point;
    o.apex_max_rel = options_.final_slivers_apex_rel;  // tg18
    return o;
  }
  // The final EdgeCollapses' shared-point test (sp16), not on noisy input either.
  int final_collapse_shared_point() const { return report_.noisy ? 0 : options_.final_collapse_shared_point; }

  // Garbage collection keeping the shared state and the reference positions aligned
  // (points made by splits have no reference: NaN).
  void compact() {
    if (!complex_.has_garbage()) return;
    reference_.resize(static_cast<std::size_t>(complex_.points_size()),
                      Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
    const CompactionMaps maps = complex_.garbage_collection();
    state_.compact(maps);
    if (!held_.empty()) held_ = compact_by_map(held_, maps.point_map, char{0});
    reference_ = compact_by_map(reference_, maps.point_map,
                                Vec3::Constant(std::numeric_limits<double>::quiet_NaN()).eval());
  }

  // A point made by MeshSlicing starts where its split edge started: at the same
  // parameter between the ends' reference positions (NaN when an end has none), so the
  // untangling can move it back too. Splits in order: a later split may use an earlier
  // split's point. Reports keep only the counts (the records are dropped here).
  void carry_references(std::vector<MeshSlicingSplit>& splits) {
    const Vec3 none = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    reference_.resize(static_cast<std::size_t>(complex_.points_size()), none);
    if (!held_.empty()) held_.resize(static_cast<std::size_t>(complex_.points_size()), 0);
    for (const MeshSlicingSplit& s : splits) {
      if (!held_.empty())  // a split point of a held edge is held
        held_[static_cast<std::size_t>(s.point)] =
            held_[static_cast<std::size_t>(s.a)] || held_[static_cast<std::size_t>(s.b)];
      const Vec3& ra = reference_[static_cast<std::size_t>(s.a)];
      const Vec3& rb = reference_[static_cast<std::size_t>(s.b)];
      reference_[static_cast<std::size_t>(s.point)] = (1.0 - s.t) * ra + s.t * rb;
    }
    splits.clear();
    splits.shrink_to_fit();
  }

  // Edge folds the operators left (task sf16, recover/fold_collapse.h): not on noisy
  // input, where the post-filter follows and the folds are the noise's.
  void fold_collapse() {
    if (options_.fold_collapse_rel > 0.0 && !report_.noisy) {
      const auto t0 = Clock::now();
      FoldCollapseOptions f;
      f.max_edge_rel = options_.fold_collapse_rel;
      f.fold_wedge_deg = options_.fold_collapse_wedge_deg;
      f.min_area_rel = options_.min_area_rel;
      report_.fold_collapse = collapse_edge_folds(complex_, report_.mean_edge, f);
      if (report_.fold_collapse.collapsed > 0) compact();
      report_.seconds.fold_collapse += seconds_since(t0);
    }
    checkpoint("edge-fold collapse");
  }

  // Folds and self-intersections the operators let through go back towards the input.
  void untangle() {
    const auto t0 = Clock::now();
    UntangleOptions u;
    u.min_area = min_area_;
    u.threads = options_.threads;
    u.shared_point_pairs = options_.untangle_shared_point;  // sp15
    u.undo_new_pairs = options_.untangle_shared_point;  // sp15b
    if (options_.untangle) {
      // Folds against the input surface first (they move few points), then crossings.
      UnfoldReport folds;
      if (report_.mean_edge > 0.0) {
        UnfoldOptions f;
        f.radius = report_.mean_edge;
        f.min_area = min_area_;
        f.threads = options_.threads;
        f.shared_point_pairs = options_.untangle_shared_point;  // sp15
        folds = unfold_triangles(complex_, state_, reference_, input_units_, f);
      }
      report_.untangle = untangle_self_intersections(complex_, state_, reference_, u);
      report_.untangle.unfold = folds;
    }
    report_.seconds.untangle += seconds_since(t0);
    checkpoint("untangling");
  }

  void recognize() {
    const auto t0 = Clock::now();
    RecognitionOptions ro = options_.recognition;
    ro.threads = options_.threads;
    if (report_.noisy && !options_.plain_check_on_noisy_input) ro.plain_check_passes = 0;
    SharpRegions regions = recognize_sharp_features(complex_, ro, &report_.recognition);
    state_.sharp_point = regions.sharp_point;
    state_.sharp_point.resize(static_cast<std::size_t>(complex_.points_size()), 0);
    for (const auto& e : regions.sharp_region_edges) state_.add_sharp_edge(e[0], e[1]);
    report_.held_near_boundary = hold_near_boundary(complex_, boundary_hold_rings(options_), state_.sharp_point);
    report_.held_isolated_corners =
        hold_isolated_face_corners(complex_, state_.sharp_point);  // recover/isolated_face_hold.h
    report_.sharp_points = regions.num_sharp_points();
    report_.sharp_region_edges = regions.sharp_region_edges.size();
    for (const auto& faces : regions.sharp_region_face)
      report_.sharp_region_faces += static_cast<std::size_t>(std::count(faces.begin(), faces.end(), 1));
    report_.seconds.recognition = seconds_since(t0);
    progress("recognition");
  }

  HermiteCollection recover_geometry_step() {
    const auto t0 = Clock::now();
    GeometryRecoveringOptions g = geometry_options(options_);
    // Noise scatters the face normals: opposite faces are everywhere, so no thin wall is
    // told from them (the noise bends every surface, as for the edge-ring sharpening).
    if (report_.noisy) g.thin_wall_lock = 0.0;
    // hold13: the forced hold's points, for the edge-ring guard (at the input positions)
    if ((options_.edge_ring_held_guard || options_.sharpen_held_own_side_deg > 0.0 ||
         !options_.keel_collapse_held_bent) && g.hold_turn_full_deg > 0.0)  // and ff14's
      held_ = forced_hold_points(complex_, state_.sharp_point, report_.params.sigma_c, g.passes,
                                 g.hold_turn_full_deg, g.hold_turn_free_deg);
    // fe13: a forced region hold declares the input crease-sampled; the keel collapse's
    // side guard then applies at every point (the check's mask below otherwise).
    side_everywhere_ = g.hold_turn_full_deg > 0.0 && options_.keel_collapse_side_flat_deg > 0.0;
    HermiteCollection field =
        recover_geometry(complex_, state_.sharp_point, report_.params, g, &report_.geometry);
    // frf11: the region hold decided by its outcome (recover/geometry_hold_outcome.h), when
    // the hold is not forced; not on noisy input (its regions' turns are the noise's)
    if (options_.geometry_hold_check_deg > 0.0 && !(g.hold_turn_full_deg > 0.0) && !report_.noisy) {
      const std::vector<char> mask = hold_check_mask(complex_, state_, field, hold_check_options(), &report_.hold_check);
      if (report_.hold_check.held_points > 0) {
        // for the keel collapse's side guard (fe13) and the edge-ring guard (hold13)
        if (options_.keel_collapse_side_flat_deg > 0.0 || options_.edge_ring_held_guard ||
            options_.sharpen_held_own_side_deg > 0.0 || !options_.keel_collapse_held_bent)  // ff14
          held_ = mask;
        g.hold_mask = mask;
        field = recover_geometry(complex_, state_.sharp_point, report_.params, g, &report_.geometry);
      }
    }
    // sw15: narrow slots held by their outcome (recover/slot_hold_outcome.h); not on noisy
    // input (noise puts opposite faces in every support)
    if (options_.slot_hold_share > 0.0 && !report_.noisy) {
      const std::vector<char> mask =
          slot_hold_outcome_mask(complex_, state_, field, report_.mean_edge, slot_outcome_options(), &report_.slot_hold);
      if (report_.slot_hold.held_points > 0) {
        unmark_sharp_points(mask);
        field = recover_geometry(complex_, state_.sharp_point, report_.params, g, &report_.geometry);
      }
    }
    // kd20: at corners of three faces, a face's near units tilted against its far ring are
    // re-encoded from the far fit (recover/corner_unit_refit.h); not on noisy input (noise
    // turns every unit, so near and far fits differ everywhere)
    if (options_.corner_refit_deg > 0.0 && !report_.noisy) {
      CornerUnitRefitOptions ro;
      ro.sigma_c = report_.params.sigma_c;
      ro.tilt_deg = options_.corner_refit_deg;
      ro.offset_rel = options_.corner_refit_offset_rel;
      ro.offset_flat_deg = options_.corner_refit_flat_deg;
      ro.offset_flat_share = options_.corner_refit_flat_share;
      field = corner_unit_refit(complex_, state_.sharp_point, field, ro, &report_.corner_refit);
    }
    report_.seconds.geometry = seconds_since(t0);
    progress("geometry recovering");
    return field;
  }

  // The slot hold's settings (sw15): its share and the pipeline's own trial options.
  SlotOutcomeOptions slot_outcome_options() const {
    SlotOutcomeOptions so;
    so.min_collapse_share = options_.slot_hold_share;
    so.params = report_.params;
    so.sharpen_passes = options_.sharpen_passes;
    so.relaxation_passes = options_.relaxation_passes;
    so.relaxation_lambda = options_.relaxation_lambda;
    so.bisection_steps = options_.bisection_steps;
    so.min_area = min_area_;
    so.min_normal_cos = options_.min_normal_cos;
    return so;
  }

  // The points of `mask` (per PointId) leave the sharp region, with every sharp edge at them.
  void unmark_sharp_points(const std::vector<char>& mask) {
    for (std::size_t p = 0; p < mask.size(); ++p)
      if (mask[p]) state_.sharp_point[p] = 0;
    std::erase_if(state_.sharp_edges, [&](std::uint64_t key) {
      const auto a = static_cast<std::size_t>(key >> 32), b = static_cast<std::size_t>(key & 0xffffffffu);
      return (a < mask.size() && mask[a]) || (b < mask.size() && mask[b]);
    });
  }

  // The hold check's settings: its limits and the pipeline's own mesh-recovering options.
  HoldOutcomeOptions hold_check_options() const {
    HoldOutcomeOptions h;
    h.candidate_turn_deg = options_.geometry_hold_check_deg;
    h.min_ratio = options_.geometry_hold_check_ratio;
    h.rounds = options_.geometry_hold_check_rounds;
    h.gate_right_deg = options_.geometry_hold_gate_deg;  // kgt12
    h.gate_max_share = options_.geometry_hold_gate_share;
    h.pool_min_points = options_.geometry_hold_pool_min_points;  // hold13
    h.mean_edge = report_.mean_edge;
    h.params = report_.params;
    h.sharpen_passes = options_.sharpen_passes;
    h.relaxation_passes = options_.relaxation_passes;
    h.relaxation_lambda = options_.relaxation_lambda;
    h.alpha = options_.alpha;
    h.cap_min_angle_deg = options_.cap_min_angle_deg;
    h.bisection_steps = options_.bisection_steps;
    h.min_area = min_area_;
    h.min_normal_cos = options_.min_normal_cos;
    h.cos_theta = options_.recognition.cos_theta;
    return h;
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
    v.converged_step = options_.sharpen_converged_rel * report_.mean_edge;
    v.threads = options_.threads;
    // ff14: the held points off the chamfer on their own side's units
    if (options_.sharpen_held_own_side_deg > 0.0 && !held_.empty()) {
      held_.resize(static_cast<std::size_t>(complex_.points_size()), 0);
      v.own_side_points = held_;
      v.own_side_cone_deg = options_.sharpen_held_own_side_deg;
      v.own_side_flat_deg = options_.sharpen_held_flat_deg;
    }
    // ca19: the cap at convex corners' third faces (not on noisy input: its faces are not flat)
    if (options_.sharpen_convex_cap && !report_.noisy) {
      v.flat_cap.mean_edge = report_.mean_edge;
      // Every call sharpens against the one field: one set of flat units, decided as asked.
      if (flat_units_.field() != &field) flat_units_ = FlatUnits(field, 2.0 * v.params.sigma_c, v.flat_cap);
      v.flat_units = &flat_units_;
    }
    return vertex_sharpen(complex_, field, state_, v);
  }

  void round(const HermiteCollection& field, int r) {
    RecoverRoundReport rr;
    auto t0 = Clock::now();
    // (one patch: no pair of two patches, nothing to do)
    const bool undo_junction = options_.sharpen_undo_junction_crossings && complex_.num_patches() > 1;
    std::vector<Vec3> before;
    if (undo_junction) before = complex_.positions();
    rr.sharpen = sharpen(field, options_.sharpen_passes);
    // Two sheets of different patches meeting at a junction can be moved into each other
    // in their plane, where no triangle turns (the flip guard cannot see it): such moves
    // go back, as after the edge-ring sharpening (RecoverOptions::
    // sharpen_undo_junction_crossings).
    if (undo_junction)
      rr.sharpen_crossings_undone = undo_crossing_moves(complex_, before, 4, options_.threads, true);
    report_.seconds.sharpen += seconds_since(t0);
    checkpoint("VertexSharpen (round " + std::to_string(r + 1) + ")");

    t0 = Clock::now();
    MeshSlicingOptions s;
    s.cap_min_angle_deg = options_.cap_min_angle_deg;
    rr.slicing = slice_caps(complex_, state_, s);
    carry_references(rr.slicing.splits);
    report_.seconds.slicing += seconds_since(t0);
    checkpoint("MeshSlicing (round " + std::to_string(r + 1) + ")");

    t0 = Clock::now();
    {
      // In the rounds a rebuilt corner stays on its corner when it merges with a point of
      // one of its creases (EdgeCollapseOptions::quadric_placement, session 10); the
      // final clean-ups keep the paper's midpoint (measured: docs/recover-notes.md).
      EdgeCollapseOptions c = edge_collapse_options();
      c.quadric_placement = options_.collapse_keeps_corners;
      c.corner_min_share = options_.collapse_corner_share;  // only a corner (flpa11)
      rr.keel_needles = mark_keel_needles();
      rr.collapse = collapse_short_edges(complex_, state_, c);
    }
    report_.seconds.collapse += seconds_since(t0);
    t0 = Clock::now();
    compact();
    report_.seconds.compaction += seconds_since(t0);
    checkpoint("EdgeCollapse (round " + std::to_string(r + 1) + ")");
    report_.rounds.push_back(rr);
  }

  // EdgeCollapse's options, the same in the rounds, the final clean-up and after the
  // sliver clean-up: alpha * sigma_c, the smallest area, the intersection guard's cell.
  EdgeCollapseOptions edge_collapse_options() const {
    EdgeCollapseOptions c;
    c.max_length = options_.alpha * report_.params.sigma_c;
    c.min_area = min_area_;
    c.guard_cell = report_.mean_edge;
    return c;
  }

  // The keel points beside a recovered edge whose input surface bends at the filter's
  // scale go onto their own side's units (recover/edge_ring_sharpen.h).
  // The edge-ring sharpening's "does the input bend here" test (parameters, curvature
  // limits, own-side cone), shared by that step and the keel-sliver collapse's longer limit.
  EdgeRingSharpenOptions edge_ring_bend_test() const {
    EdgeRingSharpenOptions e;
    e.params = report_.params;
    e.curved_full = options_.edge_ring_curved_full;
    e.curved_free = options_.edge_ring_curved_free;
    e.cone_deg = options_.edge_ring_cone_deg;
    return e;
  }

  void edge_ring(const HermiteCollection& field) {
    // Not on noisy input: the noise bends every point's surface beyond the curvature
    // limit, so the rule cannot tell a blend there, and the non-sharp region of a noisy
    // input moves only by the post-filter (Sec. 4.3), which moves all of it anyway.
    const int passes = edge_ring_passes(options_);
    if (passes <= 0 || report_.noisy) return;
    const auto t0 = Clock::now();
    EdgeRingSharpenOptions e = edge_ring_bend_test();
    e.passes = passes;
    e.rings = options_.edge_ring_rings;
    e.bisection_steps = options_.bisection_steps;
    e.min_area = min_area_;
    e.cos_theta = options_.recognition.cos_theta;
    std::vector<char> inward;
    if (options_.edge_ring_held_inward != 0 && !held_.empty()) {  // ff16 (ff15's candidate)
      inward = points_within_rings(complex_, held_, options_.edge_ring_rings + 1);
      e.inward_points = inward;
      e.inward_mode = options_.edge_ring_held_inward;
    }
    const std::vector<Vec3> before = complex_.positions();
    report_.edge_ring = sharpen_edge_ring(complex_, field, state_, input_units_, e);
    // A keel point beside a junction curve can be pushed through the patch that meets
    // there (mm_sandwich at 96^3: 6 -> 34 crossing pairs, 4 of which the untangling could
    // not undo); such moves go back, the others stay.
    report_.edge_ring.crossings_undone = undo_crossing_moves(complex_, before, 4, options_.threads);
    // hold13: beside a held region, a keel point's move must not make a sharp edge
    // (recover/held_ring_guard.h); the reach: the edge ring's rings past the apex ring
    if (options_.edge_ring_held_guard && !held_.empty()) {
      const std::vector<char> near = points_within_rings(complex_, held_, options_.edge_ring_rings + 1);
      report_.edge_ring_held_undone =
          undo_new_sharp_edges(complex_, before, options_.recognition.cos_theta, near);
    }
    report_.seconds.sharpen += seconds_since(t0);
    checkpoint("edge-ring sharpening");
  }

  // The far-keel rim planes and the steps that depend on them (the corner far planes, the
  // rim cut guard) run: on, on clean input, with a mean edge to scale by.
  bool rim_far_planes_run() const {
    return options_.rim_far_planes_move_rel > 0.0 && !report_.noisy && report_.mean_edge > 0.0;
  }

  RimFarPlaneOptions rim_far_plane_options() const {
    RimFarPlaneOptions r;
    r.mean_edge = report_.mean_edge;
    r.max_move_rel = options_.rim_far_planes_move_rel;
    r.cos_theta = options_.recognition.cos_theta;
    r.bisection_steps = options_.bisection_steps;
    r.min_area = min_area_;
    r.one_side = options_.rim_far_planes_one_side;
    r.fill_gaps = options_.rim_far_planes_fill_gaps;
    r.fill_max_turn_deg = options_.rim_far_planes_fill_turn_deg;
    r.prune_spurs = options_.rim_far_planes_prune_spurs;
    return r;
  }

  // Recovered rims onto the far keel's planes (recover/rim_far_planes.h). Not on noisy
  // input: the keel's planes there carry the noise, and the post-filter (Sec. 4.3) moves
  // the whole region anyway.
  void rim_far_planes() {
    if (!rim_far_planes_run()) return;
    const auto t0 = Clock::now();
    report_.rim_far_planes = move_rims_to_far_planes(complex_, state_, rim_far_plane_options());
    report_.seconds.sharpen += seconds_since(t0);
    checkpoint("far-keel rim planes");
  }

  // Session 28: the corners of recovered edges onto their chains' far planes, after the
  // final clean-ups (recover/rim_far_planes.h, RimFarPlaneOptions::corners_only): at the
  // far-keel rim planes' own step the corners' fans still hold the slivers those clean-ups
  // take, and the flip guard refused most corner moves there (rotated_cube rounded64: 5 of
  // 7). Off with the far-keel rim planes and on noisy input, as they are.
  void corner_far_planes() {
    if (!options_.rim_far_planes_corners || !rim_far_planes_run()) return;
    const auto t0 = Clock::now();
    RimFarPlaneOptions r = rim_far_plane_options();
    r.corners_only = true;
    report_.corner_far_planes = move_rims_to_far_planes(complex_, state_, r);
    report_.seconds.sharpen += seconds_since(t0);
    checkpoint("corner far planes");
  }

  // ca17: the far-keel rim planes' moves past a flat face beside them go back to its plane
  // (recover/rim_cut_guard.h); only when the far-keel rim planes ran.
  void guard_rim_cuts(const std::vector<Vec3>& before) {
    if (!options_.rim_cut_guard || !rim_far_planes_run()) return;
    const auto t0 = Clock::now();
    RimCutGuardOptions g;
    g.mean_edge = report_.mean_edge;
    g.min_area = min_area_;
    report_.rim_cut_guard = guard_rim_cut_corners(complex_, before, g);
    report_.seconds.sharpen += seconds_since(t0);  // booked with the rim planes it guards
    checkpoint("rim cut guard");
  }

  // The short edges between the recovered edges and the points beside them go (the
  // caps this can leave along an edge are for the final cleanup that follows).
  void keel_collapse() {
    const double keel_rel = keel_collapse_rel(options_);
    if (!(keel_rel > 0.0 && report_.mean_edge > 0.0)) return;
    const auto t0 = Clock::now();
    KeelCollapseOptions k;
    k.max_length = keel_rel * report_.mean_edge;
    k.min_area = min_area_;
    k.cell = report_.mean_edge;
    k.cos_theta = options_.recognition.cos_theta;
    k.cap_min_angle_deg = options_.cap_min_angle_deg;
    k.fold_turn_deg = options_.keel_collapse_fold_turn_deg;
    k.fold_recorded_deg = options_.keel_collapse_fold_recorded_deg;
    k.short_turn_guard = options_.keel_collapse_turn_guard;
    k.slide_rel = options_.keel_collapse_slide_rel;
    k.slide_deg = options_.keel_collapse_slide_deg;
    // fe13: the side guard at the points the region hold kept.
    if (side_everywhere_) {
      k.side_flat_deg = options_.keel_collapse_side_flat_deg;
      k.side_at = [](PointId) { return true; };
    } else if (options_.keel_collapse_side_flat_deg > 0.0 && !held_.empty()) {
      held_.resize(static_cast<std::size_t>(complex_.points_size()), 0);
      k.side_flat_deg = options_.keel_collapse_side_flat_deg;
      k.side_at = [&](PointId p) { return held_[static_cast<std::size_t>(p)] != 0; };
    }
    // The longer limit where the input surface beside the edge bends (the edge-ring
    // sharpening's test, the same limits); not on noisy input, whose noise bends it
    // everywhere.
    const double bent_rel = options_.keel_collapse_bent_rel;
    const EdgeRingSharpenOptions e = edge_ring_bend_test();
    if (bent_rel > keel_rel && !report_.noisy) {
      k.bent_max_length = bent_rel * report_.mean_edge;
      k.bent = [&](PointId p) { return edge_ring_point_weight(complex_, state_, input_units_, p, e) > 0.0; };
      // ff14: not at the points the region hold kept (crease-sampled, not bent by a blend)
      if (!options_.keel_collapse_held_bent && !held_.empty()) {
        held_.resize(static_cast<std::size_t>(complex_.points_size()), 0);
        k.bent = [&](PointId p) {
          return !held_[static_cast<std::size_t>(p)] &&
                 edge_ring_point_weight(complex_, state_, input_units_, p, e) > 0.0;
        };
        if (options_.keel_collapse_held_rings > 0) {  // ff16: beside them
          held_near_ = points_within_rings(complex_, held_, options_.keel_collapse_held_rings);
          if (options_.keel_collapse_near_flat_deg > 0.0) {  // the side guard there
            k.near_side_flat_deg = options_.keel_collapse_near_flat_deg;
            k.near_side_at = [&](PointId p) { return held_near_[static_cast<std::size_t>(p)] != 0; };
          } else {  // ff15: no bent collapse there
            k.bent = [&](PointId p) {
              return !held_near_[static_cast<std::size_t>(p)] &&
                     edge_ring_point_weight(complex_, state_, input_units_, p, e) > 0.0;
            };
          }
        }
      }
    }
    k.shared_point_crossings = options_.keel_collapse_shared_point;  // si14
    report_.keel_collapse = collapse_keel_slivers(complex_, state_, k);
    compact();
    report_.seconds.collapse += seconds_since(t0);
    checkpoint("keel-sliver collapse");
  }

  // MeshSlicing and EdgeCollapse once more after the last VertexSharpen, so that the
  // caps it made are split and collapsed instead of staying as slivers.
  void cleanup() {
    auto t0 = Clock::now();
    MeshSlicingOptions s;
    s.cap_min_angle_deg = options_.cap_min_angle_deg;
    report_.cleanup.slicing = slice_caps(complex_, state_, s);
    carry_references(report_.cleanup.slicing.splits);
    report_.seconds.slicing += seconds_since(t0);
    checkpoint("final MeshSlicing");
    t0 = Clock::now();
    {
      EdgeCollapseOptions c = edge_collapse_options();
      c.pseudo_sharp_max_length = options_.collapse_pseudo_sharp_rel * report_.mean_edge;
      c.shared_point_crossings = final_collapse_shared_point();  // sp16
      mark_needles();
      report_.cleanup.collapse = collapse_short_edges(complex_, state_, c);
    }
    report_.seconds.collapse += seconds_since(t0);
    t0 = Clock::now();
    compact();
    report_.seconds.compaction += seconds_since(t0);
    checkpoint("final EdgeCollapse");
  }

  // The short edges of needles between two sharp points join the sharp-region edges
  // before a final clean-up's EdgeCollapse (RecoverOptions::collapse_needle_rel).
  void mark_needles() {
    NeedleEdgeOptions n;
    n.max_length = options_.collapse_needle_rel * report_.mean_edge;
    mark_needle_edges(complex_, state_, n);
  }

  // The short edges of keel needles join the sharp-region edges before a round's
  // EdgeCollapse (RecoverOptions::round_keel_needle_ratio); returns how many. Not on noisy
  // input, like the other steps of ours around the rounds: there the needles are the
  // noise's, and the sweep's nz64r normal error rose (3.326 -> 3.345 degrees) with them.
  std::size_t mark_keel_needles() {
    if (!(options_.round_keel_needle_ratio > 0.0) || report_.noisy) return 0;
    NeedleEdgeOptions n;
    n.max_length = options_.collapse_needle_rel * report_.mean_edge;
    n.min_ratio = options_.round_keel_needle_ratio;
    n.keel_needles_only = true;
    return mark_needle_edges(complex_, state_, n);
  }

  void post_filter() {
    const auto t0 = Clock::now();
    bool run = options_.post_filter == PostFilter::Always;
    if (options_.post_filter == PostFilter::Automatic)
      run = report_.noisy;
    if (run) {
      std::vector<char> mask(static_cast<std::size_t>(complex_.points_size()), 0);
      for (PointId p = 0; p < complex_.points_size(); ++p) {
        const PointKind k = complex_.kind(p);
        const bool held = !options_.post_filter_all_points && state_.is_sharp_point(p);
        mask[static_cast<std::size_t>(p)] = !held && (k == PointKind::Inner || k == PointKind::Common);
      }
      PostFilterOptions pf;
      pf.params = report_.params;
      pf.mollification_passes = options_.post_filter_mollification_passes;
      pf.threads = options_.threads;
      const std::vector<Vec3> before = complex_.positions();
      for (int i = 0; i < options_.post_filter_passes; ++i) {
        const PostFilterReport r = post_filter_pass(complex_, mask, pf);
        report_.post_filter.moved += r.moved;
        report_.post_filter.max_displacement = std::max(report_.post_filter.max_displacement, r.max_displacement);
        report_.post_filter.mean_displacement += r.mean_displacement;
      }
      report_.post_filtered = true;
      // The untangling ran before: pairs the post-filter makes cross would stay.
      if (options_.post_filter_undo_crossings)
        report_.post_filter_crossings_undone = undo_crossing_moves(complex_, before, 4, options_.threads);
    }
    report_.seconds.post_filter = seconds_since(t0);
    checkpoint("post-filter");
  }

  PatchComplex& complex_;
  const RecoverOptions& options_;
  MeshRecoveringState state_;
  RecoverReport report_;
  /// Per point: kept by the region hold (its mask, or the forced hold's points; carried
  /// through compactions and splits) for the keel collapse's side guard (fe13) and the
  /// edge-ring guard (hold13); empty when nothing was held or both guards are off.
  std::vector<char> held_;
  std::vector<char> held_near_;  // ff16: points within keel_collapse_held_rings of held_
  bool side_everywhere_ = false;  ///< the region hold was forced: the side guard at every point
  SliverCleanupOptions sliver_options_;
  std::vector<Vec3> reference_;
  FlatUnits flat_units_;  // the flat units of the field (ca19's cap)
  HermiteCollection input_units_;  // the input's triangles, for the fold repair
  double min_area_ = 0.0;
  int slivers_shared_point_ = -1;  // kw17: the final clean-ups' guard in the retry (-1: the option's)
  double total_steps_ = 1.0;
  double done_steps_ = 0.0;
};

void add_timings(RecoverTimings& to, const RecoverTimings& t) {
  to.slivers += t.slivers;
  to.recognition += t.recognition;
  to.geometry += t.geometry;
  to.relaxation += t.relaxation;
  to.sharpen += t.sharpen;
  to.slicing += t.slicing;
  to.collapse += t.collapse;
  to.compaction += t.compaction;
  to.untangle += t.untangle;
  to.post_filter += t.post_filter;
  to.checks += t.checks;
  to.fold_collapse += t.fold_collapse;
  to.final_steps += t.final_steps;  // rt18
}

// A model whose components differ in scale: each scale group is cut out, recovered with
// parameters from its own mean edge, and the groups are joined back (patch i stays
// patch i). The report is that of the largest group, with the counts, times, sharp points
// and warnings of all groups and the input / output figures of the whole model.
RecoverReport recover_scale_groups(PatchComplex& complex, const RecoverOptions& options,
                                   const ScaleGroups& groups) {
  const auto t_total = Clock::now();
  const std::vector<PatchTopology> input_topology = topology_of(complex);
  std::vector<std::string> warnings;
  for (std::string w : recover_input_warnings(complex, mean_edge_length(complex))) {
    if (w.find("differ by a factor") != std::string::npos) continue;  // handled here
    warnings.push_back(std::move(w));
  }
  const double lo = groups.mean_edge.front(), hi = groups.mean_edge.back();
  warnings.push_back("the connected components' mean edge lengths differ by a factor " +
                     std::to_string(hi / lo) + ": recovered as " + std::to_string(groups.count()) +
                     " groups of similar scale, each with the parameters of its own mean edge (" +
                     std::to_string(lo) + " to " + std::to_string(hi) + ")");
  std::vector<ScaleGroupPart> parts;
  std::vector<RecoverReport> reports;
  std::size_t total_faces = 0, done_faces = 0;
  // If the groups cannot be cut out or joined back (a bug, or a recovered group holding
  // an exactly zero-area triangle that the rebuild drops), the original complex is still
  // untouched: it is recovered with one set of parameters instead.
  auto fallback = [&](const char* what) {
    RecoverReport r = Recoverer(complex, options).run();
    r.warnings.push_back(std::string("scale groups could not be ") + what +
                         ": recovered with the parameters of the global mean edge");
    return r;
  };
  try {
    for (std::int32_t g = 0; g < groups.count(); ++g) {
      parts.push_back(extract_scale_group(complex, groups, g));
      total_faces += static_cast<std::size_t>(parts.back().complex.num_faces());
    }
  } catch (const TopologyError&) {
    return fallback("cut out");
  }
  for (ScaleGroupPart& part : parts) {
    RecoverOptions o = options;
    const auto faces = static_cast<std::size_t>(part.complex.num_faces());
    if (options.progress)
      o.progress = [&, faces](const std::string& step, double f) {
        options.progress(step, (static_cast<double>(done_faces) + f * static_cast<double>(faces)) /
                                   static_cast<double>(total_faces));
      };
    reports.push_back(Recoverer(part.complex, o).run());
    done_faces += faces;
  }
  std::vector<PointId> offset;
  PatchComplex joined;
  try {
    joined = join_scale_groups(complex, parts, &offset);
  } catch (const TopologyError&) {
    return fallback("joined back");
  }
  std::size_t largest = 0;
  for (std::size_t k = 1; k < reports.size(); ++k)
    if (reports[k].input_faces > reports[largest].input_faces) largest = k;
  RecoverReport r = reports[largest];
  r.mean_edge = mean_edge_length(complex);
  r.input_points = static_cast<std::size_t>(complex.num_points());
  r.input_faces = static_cast<std::size_t>(complex.num_faces());
  r.input_sharp_edges = count_sharp_edges(complex, options.recognition.cos_theta);
  r.input_topology = input_topology;
  r.sharp_points = r.sharp_region_edges = r.sharp_region_faces = r.held_near_boundary = r.held_isolated_corners = 0;
  r.seconds = RecoverTimings{};
  r.noisy = false;
  r.sharp_point.assign(static_cast<std::size_t>(joined.points_size()), 0);
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const RecoverReport& q = reports[k];
    r.sharp_points += q.sharp_points;
    r.sharp_region_edges += q.sharp_region_edges;
    r.sharp_region_faces += q.sharp_region_faces;
    r.held_near_boundary += q.held_near_boundary;
    r.held_isolated_corners += q.held_isolated_corners;
    r.noisy = r.noisy || q.noisy;
    r.scale_groups.push_back({q.mean_edge, q.input_faces, q.output_faces, q.sharp_points, q.output_sharp_edges,
                              q.slivers.collapsed + q.final_slivers.collapsed, q.noisy, q.post_filtered});
    r.post_filtered = r.post_filtered || q.post_filtered;
    add_timings(r.seconds, q.seconds);
    for (std::size_t p = 0; p < q.sharp_point.size(); ++p)
      if (q.sharp_point[p]) r.sharp_point[static_cast<std::size_t>(offset[k]) + p] = 1;
    for (const std::string& w : q.warnings) {
      const std::string tagged = "scale group " + std::to_string(k + 1) + ": " + w;
      if (std::find(warnings.begin(), warnings.end(), tagged) == warnings.end()) warnings.push_back(tagged);
    }
  }
  complex = std::move(joined);
  const auto t0 = Clock::now();
  r.warnings = std::move(warnings);
  check_output(complex, options.recognition.cos_theta, r);
  r.seconds.checks += seconds_since(t0);
  r.seconds.total = seconds_since(t_total);
  return r;
}

}  // namespace

RecoverReport recover_sharp_edges(PatchComplex& complex, const RecoverOptions& options) {
  check_options(options);
  if (options.scale_group_ratio > 1.0) {
    const ScaleGroups groups = scale_groups(complex, options.scale_group_ratio);
    if (groups.count() > 1) return recover_scale_groups(complex, options, groups);
  }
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
  // One (edge key, face) record per face side, sorted by key: the faces of an edge are
  // then adjacent (no hash map of vectors; the count is the same).
  std::vector<Vec3> normal;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sides;
  normal.reserve(static_cast<std::size_t>(complex.num_faces()));
  sides.reserve(3 * static_cast<std::size_t>(complex.num_faces()));
  const auto& x = complex.positions();
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      const auto face = static_cast<std::uint32_t>(normal.size());
      normal.push_back(triangle_normal(x[static_cast<std::size_t>(t[0])], x[static_cast<std::size_t>(t[1])],
                                       x[static_cast<std::size_t>(t[2])]));
      for (int k = 0; k < 3; ++k)
        sides.emplace_back(MeshRecoveringState::edge_key(t[static_cast<std::size_t>(k)],
                                                         t[static_cast<std::size_t>((k + 1) % 3)]),
                           face);
    }
  }
  std::sort(sides.begin(), sides.end());
  std::size_t count = 0;
  for (std::size_t b = 0; b < sides.size();) {
    std::size_t e = b + 1;
    while (e < sides.size() && sides[e].first == sides[b].first) ++e;
    if (e - b >= 3) ++count;  // non-manifold
    else if (e - b == 2 && normal[sides[b].second].dot(normal[sides[b + 1].second]) < cos_theta) ++count;
    b = e;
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
