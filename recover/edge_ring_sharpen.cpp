#include "recover/edge_ring_sharpen.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "recover/edge_collapse_keel.h"
#include "recover/geometry_recovering.h"

namespace whet {

namespace {

void check_options(const EdgeRingSharpenOptions& o) {
  check_bilateral_params(o.params);
  auto fail = [](const std::string& what) { throw InvalidInput("sharpen_edge_ring: " + what); };
  if (o.passes < 0) fail("passes must be >= 0, got " + std::to_string(o.passes));
  if (o.rings < 1) fail("rings must be >= 1, got " + std::to_string(o.rings));
  if (o.bisection_steps < 0) fail("bisection_steps must be >= 0, got " + std::to_string(o.bisection_steps));
  if (!(o.min_area >= 0.0) || !std::isfinite(o.min_area)) fail("min_area must be >= 0");
  if (!(o.curved_full >= 0.0) || !(o.curved_free > o.curved_full) || !std::isfinite(o.curved_free))
    fail("curved_full and curved_free must satisfy 0 <= full < free, got " + std::to_string(o.curved_full) +
         " and " + std::to_string(o.curved_free));
  if (o.inward_mode < 0 || o.inward_mode > 2)
    fail("inward_mode must be 0, 1 or 2, got " + std::to_string(o.inward_mode));
  if (!(o.cone_deg > 0.0 && o.cone_deg <= 180.0))
    fail("cone_deg must be in (0, 180], got " + std::to_string(o.cone_deg));
}

}  // namespace

double edge_ring_curvature_weight(const HermiteCollection& input_units, const Vec3& v, const Vec3& n,
                                  std::span<const PatchId> patches, const EdgeRingSharpenOptions& options) {
  const double cone = std::cos(options.cone_deg * std::numbers::pi / 180.0);
  const double kappa = one_sided_curvature(input_units, v, n, options.params.sigma_c, patches, cone);
  if (kappa < 0.0) return 0.0;
  const double turn = kappa * 2.0 * options.params.sigma_c;  // radians across 2 sigma_c
  if (turn <= options.curved_full) return 0.0;
  if (turn >= options.curved_free) return 1.0;
  return (turn - options.curved_full) / (options.curved_free - options.curved_full);
}

namespace {

// p's input normal: the area-weighted input normals of its faces (zero when none).
Vec3 input_normal_at(const PatchComplex& complex, const MeshRecoveringState& state, PointId p) {
  Vec3 sum = Vec3::Zero();
  for_each_face_around(complex, p, [&](FaceRef f, const Tri& t) {
    const Vec3 n = state.input_normal_of(f);
    sum += n * triangle_area(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
  });
  return sum;
}

}  // namespace

double edge_ring_point_weight(const PatchComplex& complex, const MeshRecoveringState& state,
                              const HermiteCollection& input_units, PointId p,
                              const EdgeRingSharpenOptions& options) {
  const Vec3 sum = input_normal_at(complex, state, p);
  if (!(sum.norm() > 0.0)) return 0.0;
  const std::vector<PatchId> patches = support_patches(complex, p);
  return edge_ring_curvature_weight(input_units, complex.position(p), sum.normalized(), patches, options);
}

EdgeRingSharpenReport sharpen_edge_ring(PatchComplex& complex, const HermiteCollection& field,
                                        const MeshRecoveringState& state,
                                        const HermiteCollection& input_units,
                                        const EdgeRingSharpenOptions& options) {
  check_options(options);
  EdgeRingSharpenReport rep;
  const std::size_t n_points = static_cast<std::size_t>(complex.points_size());
  // Points of a recovered sharp edge (between two sharp points), judged once: nothing
  // below moves a sharp point.
  std::vector<char> edge_point(n_points, 0);
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (complex.kind(p) != PointKind::Unused)
      edge_point[static_cast<std::size_t>(p)] = on_recovered_sharp_edge(complex, state, p, options.cos_theta);
  struct Mover {
    PointId point;
    Vec3 normal;    // input normal (area-weighted input normals of its faces)
    double weight;  // curvature weight
    std::vector<PatchId> patches;
  };
  // The keel points a move may reach: inner, not sharp.
  auto keel = [&](PointId p) { return complex.kind(p) == PointKind::Inner && !state.is_sharp_point(p); };
  // Ring 1: the apex of a triangle whose other two corners are edge points; ring k: a
  // keel point next to ring k - 1.
  std::vector<char> ring(n_points, 0);
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!keel(p)) continue;
    bool beside = false;
    for_each_face_around(complex, p, [&](FaceRef, const Tri& t) {
      int on_edge = 0;
      for (const PointId r : t) on_edge += r != p && edge_point[static_cast<std::size_t>(r)];
      beside = beside || on_edge == 2;
    });
    ring[static_cast<std::size_t>(p)] = beside;
  }
  for (int k = 1; k < options.rings; ++k) {
    std::vector<char> next = ring;
    for (PointId p = 0; p < complex.points_size(); ++p) {
      if (!keel(p) || ring[static_cast<std::size_t>(p)]) continue;
      for (const PointId r : complex.point_neighbours(p))
        if (ring[static_cast<std::size_t>(r)]) next[static_cast<std::size_t>(p)] = 1;
    }
    ring.swap(next);
  }
  std::vector<Mover> movers;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!ring[static_cast<std::size_t>(p)]) continue;
    const Vec3 sum = input_normal_at(complex, state, p);
    ++rep.candidates;
    if (!(sum.norm() > 0.0)) continue;
    const Vec3 n = sum.normalized();
    std::vector<PatchId> patches = support_patches(complex, p);
    const double w = edge_ring_curvature_weight(input_units, complex.position(p), n, patches, options);
    if (!(w > 0.0)) continue;
    movers.push_back(Mover{p, n, w, std::move(patches)});
  }
  rep.curved = movers.size();
  const double radius = 2.0 * options.params.sigma_c;
  const double cone = std::cos(options.cone_deg * std::numbers::pi / 180.0);
  const std::span<const HermiteUnit> units = field.units();
  std::vector<std::int32_t> near;
  std::vector<HermiteUnit> own;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (const Mover& m : movers) {
      const Vec3 v = complex.position(m.point);
      near.clear();
      field.gather_indices(v, radius, m.patches, near);
      own.clear();
      for (const std::int32_t i : near) {
        const HermiteUnit& u = units[static_cast<std::size_t>(i)];
        if (u.normal.dot(m.normal) >= cone) own.push_back(u);
      }
      if (own.empty()) continue;
      const Vec3 predicted = bilateral_predict(v, own, options.params);
      if (!predicted.allFinite() || predicted == v) continue;
      Vec3 target = v + m.weight * (predicted - v);
      if (options.inward_mode != 0 && static_cast<std::size_t>(m.point) < options.inward_points.size() &&
          options.inward_points[static_cast<std::size_t>(m.point)]) {
        const double out = (target - v).dot(m.normal);
        if (out > 0.0) {
          if (options.inward_mode == 2) {
            ++rep.inward_held;
            continue;
          }
          target -= out * m.normal;
          ++rep.inward_held;
        }
      }
      const Vec3 x = flip_safe_position(complex, state, m.point, target, options.min_area, options.bisection_steps);
      if (x == target)
        ++rep.moves;
      else if (x == v)
        ++rep.blocked;
      else
        ++rep.clamped;
      complex.set_position(m.point, x);
    }
  }
  return rep;
}

}  // namespace whet
