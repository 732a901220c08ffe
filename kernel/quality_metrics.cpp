// The quality figures (docs/quality.md, ../shared/metrics.md).
#include "kernel/quality_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <exception>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>
#include <unordered_map>

#include "kernel/bvh.h"
#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/parallel.h"
#include "kernel/patch_complex.h"
#include "kernel/shared_point_crossings.h"
#include "kernel/triangle_intersection.h"

namespace whet {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Calls fn(begin, end) on sub-ranges of [0, n) (kernel/parallel.h, TBB) from up to
/// `threads` threads (0 = all cores). Callers write results per index, so the outcome
/// does not depend on the thread count; an exception thrown by fn reaches the caller.
void run_parallel(std::size_t n, unsigned threads, const std::function<void(std::size_t, std::size_t)>& fn) {
  whet::parallel_for(n, static_cast<int>(threads), fn, 256);
}

const Vec3& pos(const MeshSoup& s, std::int32_t i) { return s.positions[static_cast<std::size_t>(i)]; }

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

/// The soup without zero-area triangles (no surface, no normal).
MeshSoup surface_only(const MeshSoup& s) {
  MeshSoup out;
  out.positions = s.positions;
  for (std::size_t f = 0; f < s.triangles.size(); ++f) {
    const Tri& t = s.triangles[f];
    if (triangle_cross(pos(s, t[0]), pos(s, t[1]), pos(s, t[2])).squaredNorm() > 0.0)
      out.triangles.push_back(t);
  }
  return out;
}

double face_area(const MeshSoup& s, std::size_t f) {
  const Tri& t = s.triangles[f];
  return triangle_area(pos(s, t[0]), pos(s, t[1]), pos(s, t[2]));
}
Vec3 face_normal(const MeshSoup& s, std::size_t f) {
  const Tri& t = s.triangles[f];
  return triangle_normal(pos(s, t[0]), pos(s, t[1]), pos(s, t[2]));
}
Vec3 face_centroid(const MeshSoup& s, std::size_t f) {
  const Tri& t = s.triangles[f];
  return triangle_centroid(pos(s, t[0]), pos(s, t[1]), pos(s, t[2]));
}

/// The angle between two vectors, degrees (atan2: accurate near 0 and 180).
double angle_deg(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / kPi; }

/// Angle (degrees) between each triangle's normal and the normal of the nearest GT
/// triangle to its centroid; NaN for degenerate triangles. `gt_surface` has no degenerate
/// triangles.
std::vector<double> normal_angles_deg(const MeshSoup& mesh, const MeshSoup& gt_surface,
                                      const TriangleBvh& gt_bvh, unsigned threads) {
  std::vector<double> out(mesh.triangles.size(), std::nan(""));
  run_parallel(mesh.triangles.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t f = b; f < e; ++f) {
      const Vec3 n = face_normal(mesh, f);
      if (n == Vec3::Zero()) continue;
      const ClosestPoint c = gt_bvh.closest(face_centroid(mesh, f));
      if (c.face == kInvalid) continue;
      const Vec3 g = face_normal(gt_surface, static_cast<std::size_t>(c.face));
      out[f] = angle_deg(n, g);
    }
  });
  return out;
}

std::vector<char> flags_from_angles(const std::vector<double>& angles) {
  std::vector<char> flags(angles.size(), 0);
  for (std::size_t f = 0; f < angles.size(); ++f) flags[f] = angles[f] > 90.0 ? 1 : 0;
  return flags;
}

/// RESULT's flipped triangles whose centroid has no ORIGINAL flipped triangle's centroid
/// within `radius` (model units), in triangle order. Flipped triangles are few (at most
/// hundreds), so the pairs are compared directly.
std::vector<std::size_t> flipped_away(const MeshSoup& result, const std::vector<char>& result_flips,
                                      const MeshSoup& original, const std::vector<char>& original_flips,
                                      double radius) {
  std::vector<Vec3> near;
  for (std::size_t f = 0; f < original_flips.size(); ++f)
    if (original_flips[f]) near.push_back(face_centroid(original, f));
  std::vector<std::size_t> away;
  for (std::size_t f = 0; f < result_flips.size(); ++f) {
    if (!result_flips[f]) continue;
    const Vec3 c = face_centroid(result, f);
    const bool matched = std::any_of(near.begin(), near.end(), [&](const Vec3& p) { return (p - c).norm() <= radius; });
    if (!matched) away.push_back(f);
  }
  return away;
}

/// The ground truth's surface and feature edges, as the edge-effect test reads them.
struct GroundTruthView {
  const MeshSoup& gt;  ///< welded; `features` index its points
  const MeshSoup& surface;
  const TriangleBvh& bvh;
  const std::vector<FeatureEdge>& features;
  const AabbTree& feature_tree;
};

/// Where the flipped RESULT triangle f lies against the truth: the angle to the nearest GT
/// triangle, the smallest angle to a GT triangle at most `slack` farther, and the distance
/// from its centroid to the nearest GT feature edge (model units).
InputComparison::FlipPlace place_of_flip(const MeshSoup& result, std::size_t f, const GroundTruthView& v,
                                         double slack) {
  InputComparison::FlipPlace place;
  place.centroid = face_centroid(result, f);
  const Vec3 n = face_normal(result, f);
  const ClosestPoint nearest = v.bvh.closest(place.centroid);
  place.nearest_deg = angle_deg(n, face_normal(v.surface, static_cast<std::size_t>(nearest.face)));
  place.near_deg = place.nearest_deg;
  const double reach = nearest.distance + slack;
  Aabb box;
  box.extend(place.centroid - Vec3::Constant(reach));
  box.extend(place.centroid + Vec3::Constant(reach));
  v.bvh.tree().for_each_overlap(box, [&](std::int32_t k) {
    const Tri& t = v.surface.triangles[static_cast<std::size_t>(k)];
    if (point_triangle_distance(place.centroid, pos(v.surface, t[0]), pos(v.surface, t[1]), pos(v.surface, t[2])) <=
        reach)
      place.near_deg = std::min(place.near_deg, angle_deg(n, face_normal(v.surface, static_cast<std::size_t>(k))));
  });
  const Nearest edge = v.feature_tree.nearest(place.centroid, [&](std::int32_t k) {
    const FeatureEdge& fe = v.features[static_cast<std::size_t>(k)];
    return point_segment_distance(place.centroid, pos(v.gt, fe.a), pos(v.gt, fe.b));
  });
  place.feature_edges = edge.index == kInvalid ? std::numeric_limits<double>::infinity() : edge.distance;
  return place;
}

/// The triangles of `away` that are not the edge effect (QualityOptions::edge_effect_*);
/// `ebar` is the mean ORIGINAL edge. Their feature distances are returned in mean edges.
std::vector<InputComparison::FlipPlace> flips_off_edge(const MeshSoup& result, const std::vector<std::size_t>& away,
                                                       const GroundTruthView& v, double ebar,
                                                       const QualityOptions& o) {
  std::vector<InputComparison::FlipPlace> out;
  for (const std::size_t f : away) {
    InputComparison::FlipPlace p = place_of_flip(result, f, v, o.edge_effect_slack_edges * ebar);
    const bool edge_effect =
        p.feature_edges <= o.edge_effect_reach_edges * ebar && p.near_deg <= o.edge_effect_turn_deg;
    p.feature_edges /= ebar;
    if (!edge_effect) out.push_back(p);
  }
  return out;
}

void check_options(const QualityOptions& o) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (o.samples == 0) throw InvalidInput("quality options: samples must be > 0");
  if (!(o.sharp_cos >= -1.0 && o.sharp_cos <= 1.0))
    throw InvalidInput("quality options: sharp_cos must be in [-1, 1]");
  if (!(o.feature_angle_deg >= 0.0 && o.feature_angle_deg <= 180.0))
    throw InvalidInput("quality options: feature_angle_deg must be in [0, 180]");
  if (!positive(o.edge_sample_spacing_rel) || !positive(o.recall_radius_rel) ||
      !positive(o.precision_radius_rel) || !positive(o.recall_turn_fraction))
    throw InvalidInput("quality options: spacing, radii and turn fraction must be > 0");
  if (!positive(o.flip_match_edges)) throw InvalidInput("quality options: flip_match_edges must be > 0");
  if (!positive(o.edge_effect_reach_edges) || !positive(o.edge_effect_slack_edges) ||
      !(o.edge_effect_turn_deg > 0.0 && o.edge_effect_turn_deg < 90.0))
    throw InvalidInput("quality options: edge_effect reach and slack must be > 0, the turn in (0, 90) degrees");
}

AabbTree segment_tree(const MeshSoup& s, const std::vector<FeatureEdge>& edges) {
  std::vector<Aabb> boxes(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    boxes[i].extend(pos(s, edges[i].a));
    boxes[i].extend(pos(s, edges[i].b));
  }
  return AabbTree(std::move(boxes));
}

struct Distances {
  double mean = 0.0, rms = 0.0, max = 0.0;
};

/// Distances from `points` to the mesh of `bvh`, reduced in index order.
Distances distances_to(const std::vector<Vec3>& points, const TriangleBvh& bvh, unsigned threads) {
  std::vector<double> d(points.size());
  run_parallel(points.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) d[i] = bvh.distance(points[i]);
  });
  Distances out;
  if (d.empty()) return out;
  double sum = 0.0, sum2 = 0.0;
  for (double x : d) {
    sum += x;
    sum2 += x * x;
    out.max = std::max(out.max, x);
  }
  out.mean = sum / static_cast<double>(d.size());
  out.rms = std::sqrt(sum2 / static_cast<double>(d.size()));
  return out;
}

}  // namespace

MeshSoup weld_exact(const MeshSoup& soup) {
  struct Key {
    double x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      auto h = [](double v) { return std::hash<double>{}(v == 0.0 ? 0.0 : v); };
      std::size_t s = h(k.x);
      s ^= h(k.y) + 0x9e3779b97f4a7c15ull + (s << 6) + (s >> 2);
      s ^= h(k.z) + 0x9e3779b97f4a7c15ull + (s << 6) + (s >> 2);
      return s;
    }
  };
  const auto n = static_cast<std::int64_t>(soup.positions.size());
  if (soup.labelled() && soup.triangle_patch.size() != soup.triangles.size())
    throw InvalidInput("mesh: " + std::to_string(soup.triangle_patch.size()) +
                       " patch labels for " + std::to_string(soup.triangles.size()) + " triangles");
  std::vector<char> used(soup.positions.size(), 0);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const auto v = soup.triangles[f][k];
      if (v < 0 || v >= n)
        throw InvalidInput("triangle " + std::to_string(f) + ": vertex index " + std::to_string(v) +
                           " out of range (" + std::to_string(n) + " points)");
      used[static_cast<std::size_t>(v)] = 1;
    }
    if (soup.labelled()) {
      const auto l = soup.triangle_patch[f];
      if (l < 0 || static_cast<std::size_t>(l) >= soup.patches.size())
        throw InvalidInput("triangle " + std::to_string(f) + ": patch label " + std::to_string(l) +
                           " out of range (" + std::to_string(soup.patches.size()) + " patches)");
    }
  }
  MeshSoup out;
  out.patches = soup.patches;
  out.triangle_patch = soup.triangle_patch;
  std::unordered_map<Key, PointId, Hash> index;
  std::vector<PointId> map(soup.positions.size(), kInvalid);
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    if (!used[i]) continue;
    const Vec3& p = soup.positions[i];
    if (!p.allFinite())
      throw InvalidInput("point " + std::to_string(i) + ": coordinate is not finite");
    const Key key{p.x() == 0.0 ? 0.0 : p.x(), p.y() == 0.0 ? 0.0 : p.y(), p.z() == 0.0 ? 0.0 : p.z()};
    auto [it, inserted] = index.try_emplace(key, static_cast<PointId>(out.positions.size()));
    if (inserted) out.positions.push_back(p);
    map[i] = it->second;
  }
  out.triangles.reserve(soup.triangles.size());
  for (const Tri& t : soup.triangles)
    out.triangles.push_back({map[static_cast<std::size_t>(t[0])], map[static_cast<std::size_t>(t[1])],
                             map[static_cast<std::size_t>(t[2])]});
  return out;
}

std::vector<Vec3> area_samples(const MeshSoup& soup, std::size_t count, std::uint64_t seed) {
  std::vector<double> cumulative(soup.triangles.size());
  double total = 0.0;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    total += face_area(soup, f);
    cumulative[f] = total;
  }
  std::vector<Vec3> out;
  if (!(total > 0.0)) return out;
  out.reserve(count);
  SampleRng rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    const double target = rng.uniform() * total;
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
    if (it == cumulative.end()) --it;
    const auto f = static_cast<std::size_t>(it - cumulative.begin());
    const double r = std::sqrt(rng.uniform());
    const double u = rng.uniform();
    const Tri& t = soup.triangles[f];
    out.push_back((1.0 - r) * pos(soup, t[0]) + (r * (1.0 - u)) * pos(soup, t[1]) +
                  (r * u) * pos(soup, t[2]));
  }
  return out;
}

std::vector<EdgeSample> edge_samples(const MeshSoup& soup, const std::vector<FeatureEdge>& edges,
                                     double spacing) {
  if (!(spacing > 0.0)) throw InvalidInput("edge_samples: spacing must be > 0");
  std::vector<EdgeSample> out;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Vec3& a = pos(soup, edges[i].a);
    const Vec3& b = pos(soup, edges[i].b);
    const double len = (b - a).norm();
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(len / spacing)));
    for (std::size_t k = 0; k < n; ++k) {
      const double t = (static_cast<double>(k) + 0.5) / static_cast<double>(n);
      out.push_back({a + t * (b - a), i});
    }
  }
  return out;
}

std::size_t count_self_intersections(const MeshSoup& soup, unsigned threads,
                                     std::vector<std::pair<FaceId, FaceId>>* pairs) {
  const std::size_t n = soup.triangles.size();
  std::vector<char> degenerate(n, 0);
  std::vector<Aabb> boxes(n);
  for (std::size_t f = 0; f < n; ++f) {
    const Tri& t = soup.triangles[f];
    degenerate[f] = is_degenerate_triangle(pos(soup, t[0]), pos(soup, t[1]), pos(soup, t[2])) ? 1 : 0;
    if (degenerate[f]) continue;  // empty box: never a candidate
    for (int k = 0; k < 3; ++k) boxes[f].extend(pos(soup, t[k]));
  }
  const AabbTree tree(boxes);
  std::vector<std::vector<FaceId>> hits(n);
  run_parallel(n, threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (degenerate[i]) continue;
      const Tri& ti = soup.triangles[i];
      const std::array<Vec3, 3> a{pos(soup, ti[0]), pos(soup, ti[1]), pos(soup, ti[2])};
      tree.for_each_overlap(boxes[i], [&](std::int32_t j) {
        if (static_cast<std::size_t>(j) <= i || degenerate[static_cast<std::size_t>(j)]) return;
        const Tri& tj = soup.triangles[static_cast<std::size_t>(j)];
        for (int x = 0; x < 3; ++x)
          for (int y = 0; y < 3; ++y)
            if (ti[x] == tj[y]) return;  // sharing a vertex: never counted
        const std::array<Vec3, 3> c{pos(soup, tj[0]), pos(soup, tj[1]), pos(soup, tj[2])};
        if (triangles_intersect(a, c)) hits[i].push_back(j);
      });
    }
  });
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(hits[i].begin(), hits[i].end());
    count += hits[i].size();
    if (pairs)
      for (FaceId j : hits[i]) pairs->push_back({static_cast<FaceId>(i), j});
  }
  return count;
}

namespace {

// Triangle pairs of the result that the input did not have: by triangle index when the two
// triangle lists correspond (same count), else the count difference (at least 0). Both
// lists sorted.
std::size_t pairs_not_in_input(const std::vector<std::pair<FaceId, FaceId>>& result,
                               const std::vector<std::pair<FaceId, FaceId>>& input, bool corresponding) {
  if (!corresponding) return result.size() > input.size() ? result.size() - input.size() : 0;
  std::vector<std::pair<FaceId, FaceId>> fresh;
  std::set_difference(result.begin(), result.end(), input.begin(), input.end(), std::back_inserter(fresh));
  return fresh.size();
}

}  // namespace

std::vector<char> flipped_triangles(const MeshSoup& mesh, const MeshSoup& gt, unsigned threads) {
  const MeshSoup gt_surface = surface_only(gt);
  const TriangleBvh bvh(gt_surface.positions, gt_surface.triangles);
  return flags_from_angles(normal_angles_deg(mesh, gt_surface, bvh, threads));
}

std::vector<PatchSummary> patch_summaries(const MeshSoup& soup) {
  const PatchComplex complex = PatchComplex::from_soup(soup);
  std::vector<PatchSummary> out;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchTopology t = patch_topology(complex, i);
    out.push_back({complex.patch(i).name, t.faces, t.euler_characteristic, t.boundary_loops,
                   t.components});
  }
  return out;
}

QualityReport compare_quality(const MeshSoup& result_in, const MeshSoup& gt_in,
                              const QualityOptions& options, const MeshSoup* original_in) {
  check_options(options);
  const MeshSoup result = weld_exact(result_in);
  const MeshSoup gt = weld_exact(gt_in);
  if (result.triangles.empty()) throw InvalidInput("result mesh has no triangles");
  if (gt.triangles.empty()) throw InvalidInput("ground-truth mesh has no triangles");
  const MeshSoup result_surface = surface_only(result);
  const MeshSoup gt_surface = surface_only(gt);
  if (gt_surface.triangles.empty()) throw InvalidInput("ground-truth mesh has zero area");
  if (result_surface.triangles.empty()) throw InvalidInput("result mesh has zero area");

  QualityReport r;
  r.result_triangles = result.triangles.size();
  r.result_points = result.positions.size();
  r.gt_triangles = gt.triangles.size();
  r.gt_points = gt.positions.size();
  r.gt_diagonal = bounding_box(gt).diagonal();
  if (!(r.gt_diagonal > 0.0)) throw InvalidInput("ground-truth bounding box has zero diagonal");
  r.mean_edge_result = mean_edge_length(result);
  r.samples = options.samples;
  r.seed = options.seed;
  const unsigned threads = options.threads;
  const double diag = r.gt_diagonal;

  // ---- distances (Metro) ----
  const TriangleBvh gt_bvh(gt_surface.positions, gt_surface.triangles);
  const TriangleBvh result_bvh(result_surface.positions, result_surface.triangles);
  const std::vector<Vec3> fwd = area_samples(result_surface, options.samples, options.seed);
  const Distances df = distances_to(fwd, gt_bvh, threads);
  const Distances dv = distances_to(result.positions, gt_bvh, threads);
  r.e_mean = df.mean / diag;
  r.e_rms = df.rms / diag;
  r.e_max = std::max(df.max, dv.max) / diag;
  const std::vector<Vec3> back = area_samples(gt_surface, options.samples, options.seed ^ kBackSeedXor);
  const Distances db = distances_to(back, result_bvh, threads);
  r.e_mean_back = db.mean / diag;
  r.e_max_back = db.max / diag;
  r.hausdorff = std::max(r.e_max, r.e_max_back);

  // ---- normals ----
  const std::vector<double> angles = normal_angles_deg(result, gt_surface, gt_bvh, threads);
  double wsum = 0.0, asum = 0.0;
  for (std::size_t f = 0; f < angles.size(); ++f) {
    if (std::isnan(angles[f])) continue;
    const double a = face_area(result, f);
    wsum += a * angles[f];
    asum += a;
    if (angles[f] > 90.0) ++r.flipped;
  }
  r.normal_err_deg = asum > 0.0 ? wsum / asum : 0.0;

  // ---- sharp edges ----
  FeatureEdgeOptions sharp_opt;
  sharp_opt.angle_deg = std::acos(options.sharp_cos) * 180.0 / kPi;
  FeatureEdgeOptions feature_opt;
  feature_opt.angle_deg = options.feature_angle_deg;
  const std::vector<FeatureEdge> sharp = feature_edges(result, sharp_opt);
  const std::vector<FeatureEdge> features = feature_edges(gt, feature_opt);
  r.result_sharp_edges = sharp.size();
  r.gt_feature_edges = features.size();
  r.result_sharp_length = total_length(result, sharp);
  r.gt_feature_length = total_length(gt, features);
  const double ebar = r.mean_edge_result;
  const double spacing = options.edge_sample_spacing_rel * ebar;
  const double recall_r = options.recall_radius_rel * ebar;
  const double precision_r = options.precision_radius_rel * ebar;

  const AabbTree sharp_tree = segment_tree(result, sharp);
  const std::vector<EdgeSample> gt_samples = edge_samples(gt, features, spacing);
  std::vector<char> recalled(gt_samples.size(), 0);
  run_parallel(gt_samples.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const EdgeSample& s = gt_samples[i];
      const double need = options.recall_turn_fraction * features[s.edge].turn_deg;
      Aabb q;
      q.extend(s.point - Vec3::Constant(recall_r));
      q.extend(s.point + Vec3::Constant(recall_r));
      bool ok = false;
      sharp_tree.for_each_overlap(q, [&](std::int32_t k) {
        if (ok) return;
        const FeatureEdge& se = sharp[static_cast<std::size_t>(k)];
        if (se.turn_deg >= need &&
            point_segment_distance(s.point, pos(result, se.a), pos(result, se.b)) <= recall_r)
          ok = true;
      });
      recalled[i] = ok ? 1 : 0;
    }
  });
  const AabbTree feature_tree = segment_tree(gt, features);
  const std::vector<EdgeSample> r_samples = edge_samples(result, sharp, spacing);
  std::vector<char> precise(r_samples.size(), 0);
  run_parallel(r_samples.size(), threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const Vec3& p = r_samples[i].point;
      const Nearest nn = feature_tree.nearest(p, [&](std::int32_t k) {
        const FeatureEdge& fe = features[static_cast<std::size_t>(k)];
        return point_segment_distance(p, pos(gt, fe.a), pos(gt, fe.b));
      });
      precise[i] = nn.index != kInvalid && nn.distance <= precision_r ? 1 : 0;
    }
  });
  r.recall_samples = gt_samples.size();
  r.precision_samples = r_samples.size();
  const auto count = [](const std::vector<char>& v) {
    return static_cast<double>(std::count(v.begin(), v.end(), 1));
  };
  // Vacuous cases: nothing to find -> recall 1; nothing claimed -> precision 1.
  r.recall_strict = gt_samples.empty() ? 1.0 : count(recalled) / static_cast<double>(gt_samples.size());
  r.precision_10 = r_samples.empty() ? 1.0 : count(precise) / static_cast<double>(r_samples.size());
  r.f1 = r.recall_strict + r.precision_10 > 0.0
             ? 2.0 * r.recall_strict * r.precision_10 / (r.recall_strict + r.precision_10)
             : 0.0;
  r.sharp_len_ratio = r.gt_feature_length > 0.0 ? r.result_sharp_length / r.gt_feature_length
                                                : std::nan("");

  // ---- mesh quality ----
  std::vector<std::pair<FaceId, FaceId>> result_pairs;
  if (options.count_self_intersections)
    r.self_intersections = count_self_intersections(result, threads, original_in ? &result_pairs : nullptr);
  SharedContacts result_contacts;  // si14
  if (options.count_self_intersections) {
    result_contacts = find_shared_contacts(result, options.fold_wedge_deg, threads);
    r.shared_point_crossings = result_contacts.point_crossings.size();
    r.edge_folds = result_contacts.edge_folds.size();
  }
  std::size_t skinny = 0;
  const double skinny_rad = options.skinny_angle_deg * kPi / 180.0;
  for (std::size_t f = 0; f < result.triangles.size(); ++f) {
    const Tri& t = result.triangles[f];
    if (is_degenerate_triangle(pos(result, t[0]), pos(result, t[1]), pos(result, t[2])))
      ++r.degenerate_triangles;
    if (triangle_min_angle(pos(result, t[0]), pos(result, t[1]), pos(result, t[2])) < skinny_rad)
      ++skinny;
  }
  r.skinny_frac = static_cast<double>(skinny) / static_cast<double>(result.triangles.size());
  const double gt_volume = enclosed_volume(gt);
  if (gt_volume != 0.0) r.volume_ratio = enclosed_volume(result) / gt_volume;

  // ---- topology ----
  r.patches = patch_summaries(result);

  if (original_in) {
    const MeshSoup original = weld_exact(*original_in);
    InputComparison in;
    in.input_patches = patch_summaries(original);
    in.topology_kept = in.input_patches.size() == r.patches.size();
    for (std::size_t i = 0; in.topology_kept && i < r.patches.size(); ++i) {
      const PatchSummary &a = r.patches[i], &b = in.input_patches[i];
      in.topology_kept = a.euler_characteristic == b.euler_characteristic &&
                         a.boundary_loops == b.boundary_loops && a.components == b.components;
    }
    const std::vector<char> result_flips = flags_from_angles(angles);
    const std::vector<char> input_flips =
        flags_from_angles(normal_angles_deg(original, gt_surface, gt_bvh, threads));
    in.flipped_input = static_cast<std::size_t>(std::count(input_flips.begin(), input_flips.end(), 1));
    in.flipped_by_correspondence = input_flips.size() == result_flips.size();
    if (in.flipped_by_correspondence) {
      for (std::size_t f = 0; f < result_flips.size(); ++f)
        if (result_flips[f] && !input_flips[f]) ++in.new_flipped;
    } else {
      in.new_flipped = r.flipped > in.flipped_input ? r.flipped - in.flipped_input : 0;
    }
    in.flip_match_edges = options.flip_match_edges;
    const double input_edge = mean_edge_length(original);
    const std::vector<std::size_t> away =
        flipped_away(result, result_flips, original, input_flips, options.flip_match_edges * input_edge);
    in.flipped_away_from_input = away.size();
    const GroundTruthView truth{gt, gt_surface, gt_bvh, features, feature_tree};
    in.off_edge_flips = flips_off_edge(result, away, truth, input_edge, options);
    in.flipped_away_off_edge = in.off_edge_flips.size();
    if (in.off_edge_flips.size() > options.max_listed_flips) in.off_edge_flips.resize(options.max_listed_flips);
    if (options.count_self_intersections) {
      std::vector<std::pair<FaceId, FaceId>> input_pairs;
      in.self_intersections_input = count_self_intersections(original, threads, &input_pairs);
      const bool corresponding = original.triangles.size() == result.triangles.size();
      in.new_self_intersections = pairs_not_in_input(result_pairs, input_pairs, corresponding);
      // si14: the same for the contacts between triangles that share points.
      const SharedContacts input_contacts = find_shared_contacts(original, options.fold_wedge_deg, threads);
      in.shared_point_crossings_input = input_contacts.point_crossings.size();
      in.edge_folds_input = input_contacts.edge_folds.size();
      in.new_shared_point_crossings =
          pairs_not_in_input(result_contacts.point_crossings, input_contacts.point_crossings, corresponding);
      in.new_edge_folds = pairs_not_in_input(result_contacts.edge_folds, input_contacts.edge_folds, corresponding);
    }
    r.input = std::move(in);
  }
  return r;
}

// ---- formatting ----
namespace {

std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string patches_json(const std::vector<PatchSummary>& ps) {
  std::string out = "[";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (i) out += ",";
    out += "{\"name\":" + quoted(ps[i].name) + ",\"faces\":" + std::to_string(ps[i].faces) +
           ",\"euler_characteristic\":" + std::to_string(ps[i].euler_characteristic) +
           ",\"boundary_loops\":" + std::to_string(ps[i].boundary_loops) +
           ",\"components\":" + std::to_string(ps[i].components) + "}";
  }
  return out + "]";
}

std::string fixed(double x, const char* fmt = "%.6g") {
  if (!std::isfinite(x)) return "n/a";
  char buf[40];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

}  // namespace

std::string quality_report_json(const QualityReport& r) {
  std::ostringstream o;
  o << "{\"e_mean\":" << num(r.e_mean) << ",\"e_rms\":" << num(r.e_rms)
    << ",\"e_max\":" << num(r.e_max) << ",\"e_mean_back\":" << num(r.e_mean_back)
    << ",\"e_max_back\":" << num(r.e_max_back) << ",\"hausdorff\":" << num(r.hausdorff)
    << ",\"normal_err_deg\":" << num(r.normal_err_deg) << ",\"flipped\":" << r.flipped
    << ",\"recall_strict\":" << num(r.recall_strict) << ",\"precision_10\":" << num(r.precision_10)
    << ",\"f1\":" << num(r.f1) << ",\"sharp_len_ratio\":" << num(r.sharp_len_ratio)
    << ",\"self_intersections\":" << r.self_intersections
    << ",\"volume_ratio\":" << (r.volume_ratio ? num(*r.volume_ratio) : "null")
    << ",\"skinny_frac\":" << num(r.skinny_frac)
    << ",\"result_triangles\":" << r.result_triangles << ",\"result_points\":" << r.result_points
    << ",\"gt_triangles\":" << r.gt_triangles << ",\"gt_points\":" << r.gt_points
    << ",\"gt_diagonal\":" << num(r.gt_diagonal) << ",\"mean_edge_result\":" << num(r.mean_edge_result)
    << ",\"samples\":" << r.samples << ",\"seed\":" << r.seed
    << ",\"result_sharp_edges\":" << r.result_sharp_edges << ",\"gt_feature_edges\":" << r.gt_feature_edges
    << ",\"result_sharp_length\":" << num(r.result_sharp_length)
    << ",\"gt_feature_length\":" << num(r.gt_feature_length)
    << ",\"recall_samples\":" << r.recall_samples << ",\"precision_samples\":" << r.precision_samples
    << ",\"degenerate_triangles\":" << r.degenerate_triangles
    << ",\"patches\":" << patches_json(r.patches)
    << ",\"shared_point_crossings\":" << r.shared_point_crossings << ",\"edge_folds\":" << r.edge_folds;
  if (r.input) {
    const InputComparison& in = *r.input;
    o << ",\"input\":{\"topology_kept\":" << (in.topology_kept ? "true" : "false")
      << ",\"flipped_input\":" << in.flipped_input << ",\"new_flipped\":" << in.new_flipped
      << ",\"flipped_by_correspondence\":" << (in.flipped_by_correspondence ? "true" : "false")
      << ",\"flipped_away_from_input\":" << in.flipped_away_from_input
      << ",\"flipped_away_off_edge\":" << in.flipped_away_off_edge << ",\"off_edge_flips\":[";
    for (std::size_t i = 0; i < in.off_edge_flips.size(); ++i) {
      const InputComparison::FlipPlace& p = in.off_edge_flips[i];
      o << (i ? "," : "") << "[" << num(p.centroid.x()) << "," << num(p.centroid.y()) << "," << num(p.centroid.z())
        << "," << num(p.nearest_deg) << "," << num(p.near_deg) << "," << num(p.feature_edges) << "]";
    }
    o << "]"
      << ",\"self_intersections_input\":" << in.self_intersections_input
      << ",\"new_self_intersections\":" << in.new_self_intersections
      << ",\"shared_point_crossings_input\":" << in.shared_point_crossings_input
      << ",\"new_shared_point_crossings\":" << in.new_shared_point_crossings
      << ",\"edge_folds_input\":" << in.edge_folds_input << ",\"new_edge_folds\":" << in.new_edge_folds
      << ",\"patches\":" << patches_json(in.input_patches) << "}";
  }
  o << "}";
  return o.str();
}

std::string quality_report_table(const QualityReport& r) {
  std::ostringstream o;
  auto row = [&](const std::string& name, const std::string& value, const std::string& note = "") {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%-22s %-14s %s", name.c_str(), value.c_str(), note.c_str());
    std::string line = buf;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    o << line << '\n';
  };
  row("figure", "value", "");
  row("e_mean", fixed(r.e_mean), "rel. to GT diagonal " + fixed(r.gt_diagonal));
  row("e_rms", fixed(r.e_rms));
  row("e_max", fixed(r.e_max));
  row("e_mean_back", fixed(r.e_mean_back));
  row("e_max_back", fixed(r.e_max_back));
  row("hausdorff", fixed(r.hausdorff));
  row("normal_err_deg", fixed(r.normal_err_deg));
  row("flipped", std::to_string(r.flipped));
  row("recall_strict", fixed(r.recall_strict), std::to_string(r.gt_feature_edges) + " GT feature edges");
  row("precision_10", fixed(r.precision_10), std::to_string(r.result_sharp_edges) + " RESULT sharp edges");
  row("f1", fixed(r.f1));
  row("sharp_len_ratio", fixed(r.sharp_len_ratio));
  row("self_intersections", std::to_string(r.self_intersections),
      r.degenerate_triangles ? std::to_string(r.degenerate_triangles) + " degenerate triangles not tested" : "");
  row("shared_pt_crossings", std::to_string(r.shared_point_crossings), "pairs sharing one point");
  row("edge_folds", std::to_string(r.edge_folds), "pairs sharing an edge, folded");
  row("volume_ratio", r.volume_ratio ? fixed(*r.volume_ratio) : "n/a");
  row("skinny_frac", fixed(r.skinny_frac));
  row("triangles", std::to_string(r.result_triangles), "GT " + std::to_string(r.gt_triangles));
  row("mean_edge", fixed(r.mean_edge_result), "RESULT, model units");
  row("samples", std::to_string(r.samples), "seed " + std::to_string(r.seed));
  o << "\npatch                  faces      chi  boundary_loops  components\n";
  for (const PatchSummary& p : r.patches) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%-22s %-10d %-4d %-15d %d\n", p.name.c_str(), p.faces,
                  p.euler_characteristic, p.boundary_loops, p.components);
    o << buf;
  }
  if (r.input) {
    const InputComparison& in = *r.input;
    o << "\nagainst the input:\n";
    row("topology_kept", in.topology_kept ? "yes" : "NO");
    row("new_flipped", std::to_string(in.new_flipped),
        "input had " + std::to_string(in.flipped_input) +
            (in.flipped_by_correspondence ? " (by triangle order)" : " (by count difference)"));
    char near[96];
    std::snprintf(near, sizeof near, "flipped, no input flip within %g mean input edges", in.flip_match_edges);
    row("flipped_away", std::to_string(in.flipped_away_from_input), near);
    row("flipped_off_edge", std::to_string(in.flipped_away_off_edge),
        "of those, not the edge effect (docs/quality.md)");
    row("new_self_intersect", std::to_string(in.new_self_intersections),
        "input had " + std::to_string(in.self_intersections_input));
    row("new_shared_pt_cross", std::to_string(in.new_shared_point_crossings),
        "input had " + std::to_string(in.shared_point_crossings_input));
    row("new_edge_folds", std::to_string(in.new_edge_folds), "input had " + std::to_string(in.edge_folds_input));
  }
  return o.str();
}

}  // namespace whet
