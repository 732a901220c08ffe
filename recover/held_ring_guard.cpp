#include "recover/held_ring_guard.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "recover/geometry_recovering.h"
#include "recover/sharp_region_profile.h"

namespace whet {

namespace {

std::uint64_t edge_key(PointId a, PointId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

Vec3 normal_at(const std::vector<Vec3>& x, const Tri& t) {
  return triangle_normal(x[static_cast<std::size_t>(t[0])], x[static_cast<std::size_t>(t[1])],
                         x[static_cast<std::size_t>(t[2])]);
}

/// Whether an edge of a face around p is sharp at `now` and was not at `was`: the faces
/// around p and, for the edges opposite p, the faces of p's neighbours across them.
bool makes_new_sharp_edge(const PatchComplex& complex, PointId p, const std::vector<Vec3>& now,
                          const std::vector<Vec3>& was, double cos_theta) {
  std::vector<Tri> faces;
  for_each_face_around(complex, p, [&](FaceRef, const Tri& t) { faces.push_back(t); });
  const std::size_t own = faces.size();
  for (const PointId q : complex.point_neighbours(p))
    for_each_face_around(complex, q, [&](FaceRef, const Tri& t) {
      if (std::find(t.begin(), t.end(), p) == t.end()) faces.push_back(t);
    });
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> edges;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) edges[edge_key(faces[i][k], faces[i][(k + 1) % 3])].push_back(i);
  for (std::size_t i = 0; i < own; ++i)
    for (int k = 0; k < 3; ++k)
      for (const std::size_t j : edges[edge_key(faces[i][k], faces[i][(k + 1) % 3])]) {
        if (j == i) continue;
        if (normal_at(now, faces[i]).dot(normal_at(now, faces[j])) >= cos_theta) continue;
        if (normal_at(was, faces[i]).dot(normal_at(was, faces[j])) >= cos_theta) return true;
      }
  return false;
}

}  // namespace

std::vector<char> points_within_rings(const PatchComplex& complex, std::span<const char> seed, int rings) {
  if (rings < 0) throw InvalidInput("points_within_rings: rings must be >= 0");
  const std::size_t np = static_cast<std::size_t>(complex.points_size());
  std::vector<char> out(np, 0);
  for (std::size_t p = 0; p < np && p < seed.size(); ++p) out[p] = seed[p] ? 1 : 0;
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<char> next = out;
    for (PointId p = 0; p < complex.points_size(); ++p)
      if (out[static_cast<std::size_t>(p)])
        for (const PointId q : complex.point_neighbours(p)) next[static_cast<std::size_t>(q)] = 1;
    out.swap(next);
  }
  return out;
}

std::size_t undo_new_sharp_edges(PatchComplex& complex, const std::vector<Vec3>& before, double cos_theta,
                                 std::span<const char> only, int max_rounds) {
  if (before.size() != static_cast<std::size_t>(complex.points_size()))
    throw InvalidInput("undo_new_sharp_edges: before must have one position per point");
  if (max_rounds < 1) throw InvalidInput("undo_new_sharp_edges: max_rounds must be >= 1");
  std::size_t undone = 0;
  for (int r = 0; r < max_rounds; ++r) {
    std::vector<PointId> back;
    for (PointId p = 0; p < complex.points_size(); ++p) {
      const std::size_t i = static_cast<std::size_t>(p);
      if (i >= only.size() || !only[i] || complex.users(p).empty() || complex.position(p) == before[i]) continue;
      if (makes_new_sharp_edge(complex, p, complex.positions(), before, cos_theta)) back.push_back(p);
    }
    if (back.empty()) break;
    for (const PointId p : back) complex.set_position(p, before[static_cast<std::size_t>(p)]);
    undone += back.size();
  }
  return undone;
}

std::vector<char> forced_hold_points(const PatchComplex& complex, std::span<const char> sharp_point, double sigma_c,
                                     int passes, double hold_full_deg, double hold_free_deg) {
  std::vector<char> out(static_cast<std::size_t>(complex.points_size()), 0);
  if (!(hold_full_deg > 0.0) || passes <= 0) return out;
  const std::vector<char> move = movable_sharp_points(complex, sharp_point);
  const SharpRegionProfile prof = sharp_region_profile(complex, move, sigma_c);
  std::vector<char> held(prof.regions.size(), 0);
  for (std::size_t r = 0; r < held.size(); ++r) {
    const double t = prof.regions[r].turn_deg;
    const double h = t <= hold_full_deg   ? 1.0
                     : t >= hold_free_deg ? 0.0
                                          : (hold_free_deg - t) / (hold_free_deg - hold_full_deg);
    held[r] = std::lround(passes * (1.0 - h)) < passes;
  }
  for (std::size_t p = 0; p < out.size() && p < move.size(); ++p)
    out[p] = move[p] && prof.region_of[p] >= 0 && held[static_cast<std::size_t>(prof.region_of[p])];
  return out;
}

}  // namespace whet
