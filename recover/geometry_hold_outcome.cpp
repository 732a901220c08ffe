#include "recover/geometry_hold_outcome.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "recover/geometry_recovering.h"
#include "recover/sharp_region_profile.h"
#include "recover/edge_collapse.h"
#include "recover/far_keel_gate.h"
#include "recover/laplacian_relaxation.h"
#include "recover/mesh_slicing.h"

namespace whet {

namespace {

/// The sharp-edge length per region after the rounds on a copy against `field`.
std::vector<double> formed_length(const PatchComplex& input, const MeshRecoveringState& input_state,
                                  std::span<const std::int32_t> region_of, std::size_t num_regions,
                                  const HermiteCollection& field, const HoldOutcomeOptions& o) {
  PatchComplex complex = input;
  MeshRecoveringState state;
  const std::size_t np = static_cast<std::size_t>(complex.points_size());
  state.sharp_point.assign(np, 0);
  for (std::size_t p = 0; p < np; ++p) state.sharp_point[p] = region_of[p] >= 0 && input_state.sharp_point[p];
  for (const std::uint64_t k : input_state.sharp_edges) {
    const std::size_t a = static_cast<std::size_t>(k >> 32), b = static_cast<std::size_t>(k & 0xffffffffu);
    if (a < np && b < np && state.sharp_point[a] && state.sharp_point[b]) state.sharp_edges.insert(k);
  }
  std::vector<std::int32_t> label(region_of.begin(), region_of.end());
  state.record_input_normals(complex);
  LaplacianRelaxationOptions l;
  l.passes = o.relaxation_passes;
  l.lambda = o.relaxation_lambda;
  l.bisection_steps = o.bisection_steps;
  l.min_area = o.min_area;
  relax_sharp_points(complex, state.sharp_point, l);
  state.record_normals(complex);
  state.min_normal_cos = o.min_normal_cos;
  for (int r = 0; r < o.rounds; ++r) {
    VertexSharpenOptions v;
    v.params = o.params;
    v.passes = o.sharpen_passes;
    v.bisection_steps = o.bisection_steps;
    v.min_area = o.min_area;
    vertex_sharpen(complex, field, state, v);
    MeshSlicingOptions s;
    s.cap_min_angle_deg = o.cap_min_angle_deg;
    slice_caps(complex, state, s);
    EdgeCollapseOptions c;
    c.max_length = o.alpha * o.params.sigma_c;
    c.min_area = o.min_area;
    collapse_short_edges(complex, state, c);
    label.resize(static_cast<std::size_t>(complex.points_size()), -1);
    if (complex.has_garbage()) {
      const CompactionMaps maps = complex.garbage_collection();
      state.compact(maps);
      label = compact_by_map(label, maps.point_map, std::int32_t{-1});
    }
  }
  label.resize(static_cast<std::size_t>(complex.points_size()), -1);
  std::vector<double> out(2 * num_regions, 0.0);
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    std::unordered_map<std::uint64_t, Vec3> open;
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = complex.face_points(FaceRef{i, f});
      std::int32_t r = -1;
      for (const PointId q : t) r = std::max(r, label[static_cast<std::size_t>(q)]);
      if (r < 0) continue;
      const Vec3 n = triangle_normal(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      for (int k = 0; k < 3; ++k) {
        const PointId a = t[k], b = t[(k + 1) % 3];
        const std::uint64_t key = MeshRecoveringState::edge_key(a, b);
        const auto it = open.find(key);
        if (it == open.end()) {
          open.emplace(key, n);
          continue;
        }
        const std::int32_t ra = label[static_cast<std::size_t>(a)], rb = label[static_cast<std::size_t>(b)];
        const std::int32_t re = std::max(ra, rb);
        if (re >= 0 && n.dot(it->second) < o.cos_theta) {
          const double len = (complex.position(a) - complex.position(b)).norm();
          out[2 * static_cast<std::size_t>(re)] += len;
          out[2 * static_cast<std::size_t>(re) + 1] += len * std::acos(std::clamp(n.dot(it->second), -1.0, 1.0));
        }
        open.erase(it);
      }
    }
  }
  return out;
}

}  // namespace

std::vector<HoldOutcomeRegion> hold_outcome(const PatchComplex& complex, const MeshRecoveringState& state,
                                            std::span<const std::int32_t> region_of, std::size_t num_regions,
                                            const HermiteCollection& held, const HermiteCollection& filtered,
                                            const HoldOutcomeOptions& options) {
  std::vector<HoldOutcomeRegion> out(num_regions);
  if (num_regions == 0) return out;
  const std::vector<double> h = formed_length(complex, state, region_of, num_regions, held, options);
  const std::vector<double> f = formed_length(complex, state, region_of, num_regions, filtered, options);
  for (std::size_t r = 0; r < num_regions; ++r) out[r] = HoldOutcomeRegion{h[2 * r], f[2 * r], h[2 * r + 1], f[2 * r + 1]};
  return out;
}

std::vector<char> hold_check_mask(const PatchComplex& complex, const MeshRecoveringState& state,
                                  const HermiteCollection& filtered, const HoldOutcomeOptions& options,
                                  HoldCheckReport* report) {
  HoldCheckReport rep;
  const std::vector<char> move = movable_sharp_points(complex, state.sharp_point);
  const SharpRegionProfile prof = sharp_region_profile(complex, move, options.params.sigma_c);
  std::vector<std::int32_t> cand(prof.regions.size(), -1);
  for (std::size_t r = 0; r < prof.regions.size(); ++r)
    if (prof.regions[r].turn_deg <= options.candidate_turn_deg) cand[r] = static_cast<std::int32_t>(rep.candidate_regions++);
  if (rep.candidate_regions == 0) {
    if (report) *report = rep;
    return {};
  }
  std::vector<std::int32_t> region_of(move.size(), -1);
  for (std::size_t p = 0; p < move.size(); ++p)
    if (move[p] && prof.region_of[p] >= 0) region_of[p] = cand[static_cast<std::size_t>(prof.region_of[p])];
  // kgt12: the far-keel gate, in the region and pooled over the candidates' points. It is
  // cheap against the probe (two runs of the rounds), so it goes first: when the pooled
  // share already refuses every candidate the probe is not run.
  std::vector<FarKeelRegion> keel;
  bool pooled_right = false;
  if (options.gate_right_deg > 0.0) {
    FarKeelGateOptions g;
    g.mean_edge = options.mean_edge;
    g.near_radius = 2.0 * options.params.sigma_c;
    g.right_deg = options.gate_right_deg;
    keel = far_keel_right_share(complex, state.sharp_point, region_of, rep.candidate_regions, g);
    std::size_t points = 0, right = 0;
    for (const FarKeelRegion& k : keel) {
      points += k.points;
      right += k.right_points;
    }
    rep.right_share = points > 0 ? static_cast<double>(right) / static_cast<double>(points) : 0.0;
    pooled_right = rep.right_share >= options.gate_max_share;
  }
  if (pooled_right) {
    rep.gated_regions = rep.rejected_regions = rep.candidate_regions;
    if (report) *report = rep;
    return std::vector<char>(move.size(), 0);
  }
  // the held units: the input faces with a corner in a candidate region, the filtered
  // units elsewhere (units are in face order, one per live face)
  std::vector<HermiteUnit> units(filtered.units().begin(), filtered.units().end());
  std::size_t k = 0;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      if (k >= units.size()) throw InvalidInput("hold_check_mask: fewer filtered units than faces");
      const Tri t = complex.face_points(FaceRef{i, f});
      bool in = false;
      for (const PointId q : t) in = in || region_of[static_cast<std::size_t>(q)] >= 0;
      if (in) units[k] = make_hermite_unit(complex, FaceRef{i, f});
      ++k;
    }
  }
  const HermiteCollection held(std::move(units), 2.0 * options.params.sigma_c);
  const std::vector<HoldOutcomeRegion> out =
      hold_outcome(complex, state, region_of, rep.candidate_regions, held, filtered, options);
  // hold13: the regions of fewer than pool_min_points points (all of them when every
  // candidate is that small) do not pool and follow the pooled decision
  std::vector<char> small(out.size(), 0);
  for (std::size_t r = 0; r < prof.regions.size(); ++r)
    if (cand[r] >= 0) small[static_cast<std::size_t>(cand[r])] = prof.regions[r].points < options.pool_min_points;
  const bool all_small = std::all_of(small.begin(), small.end(), [](char s) { return s != 0; });
  double sum_held = 0.0, sum_filtered = 0.0;
  for (std::size_t r = 0; r < out.size(); ++r) {
    if (small[r] && !all_small) continue;
    sum_held += out[r].held_length;
    sum_filtered += out[r].filtered_length;
  }
  rep.pooled_ratio = sum_filtered > 0.0 ? sum_held / sum_filtered : 0.0;
  const bool pooled_ok = sum_held > 0.0 && sum_held >= options.min_ratio * sum_filtered;
  std::vector<char> take(out.size(), 0);
  for (std::size_t r = 0; r < out.size(); ++r) {
    take[r] = pooled_ok && (small[r] || (out[r].held_length > 0.0 &&
                                         out[r].held_length >= options.min_ratio * out[r].filtered_length));
  }
  for (std::size_t r = 0; r < out.size() && !keel.empty(); ++r)
    if (take[r] && keel[r].share() >= options.gate_max_share) {
      take[r] = 0;
      ++rep.gated_regions;
    }
  for (std::size_t r = 0; r < out.size(); ++r) ++(take[r] ? rep.held_regions : rep.rejected_regions);
  std::vector<char> mask(move.size(), 0);
  for (std::size_t p = 0; p < move.size(); ++p) {
    mask[p] = region_of[p] >= 0 && take[static_cast<std::size_t>(region_of[p])];
    rep.held_points += mask[p] ? 1u : 0u;
  }
  if (report) *report = rep;
  return mask;
}

}  // namespace whet
