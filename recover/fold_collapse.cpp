#include "recover/fold_collapse.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "recover/collapse_intersection_guard.h"

namespace whet {
namespace {

struct LocalFace {
  PatchId patch;
  Tri t;
};

Vec3 normal_of(const PatchComplex& c, const Tri& t) {
  return triangle_normal(c.position(t[0]), c.position(t[1]), c.position(t[2]));
}

// Fold pairs among `faces` (pairs of one patch sharing an edge), and per face whether it
// is in one. Faces with a repeated point (collapsed away) are skipped.
std::size_t folds_among(const PatchComplex& c, const std::vector<LocalFace>& faces, double max_dot,
                        std::vector<char>* in_fold = nullptr) {
  std::map<std::tuple<PatchId, PointId, PointId>, std::vector<std::size_t>> by_edge;
  std::vector<Vec3> n(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Tri& t = faces[i].t;
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    n[i] = normal_of(c, t);
    for (int k = 0; k < 3; ++k) {
      const PointId a = t[k], b = t[(k + 1) % 3];
      by_edge[{faces[i].patch, std::min(a, b), std::max(a, b)}].push_back(i);
    }
  }
  if (in_fold) in_fold->assign(faces.size(), 0);
  std::size_t folds = 0;
  for (const auto& [key, list] : by_edge) {
    for (std::size_t x = 0; x < list.size(); ++x)
      for (std::size_t y = x + 1; y < list.size(); ++y) {
        const Vec3& p = n[list[x]];
        const Vec3& q = n[list[y]];
        if (p.squaredNorm() == 0.0 || q.squaredNorm() == 0.0) continue;
        if (p.dot(q) < max_dot) {
          ++folds;
          if (in_fold) (*in_fold)[list[x]] = (*in_fold)[list[y]] = 1;
        }
      }
  }
  return folds;
}

void add_faces_around(const PatchComplex& c, PointId p, std::set<std::pair<PatchId, FaceId>>& seen,
                      std::vector<LocalFace>& out) {
  for_each_face_around(c, p, [&](FaceRef f, const Tri& t) {
    if (seen.insert({f.patch, f.face}).second) out.push_back({f.patch, t});
  });
}

// The faces within two rings of the edge {a, b}.
std::vector<LocalFace> faces_near(const PatchComplex& c, PointId a, PointId b) {
  std::set<PointId> pts{a, b};
  for (const PointId p : {a, b})
    for (const PointId q : c.point_neighbours(p)) pts.insert(q);
  std::set<std::pair<PatchId, FaceId>> seen;
  std::vector<LocalFace> out;
  for (const PointId p : pts) add_faces_around(c, p, seen, out);
  return out;
}

bool on_open_boundary(const PatchComplex& c, PointId p) {
  for (const VertexRef& r : c.users(p))
    if (c.patch(r.patch).is_boundary_vertex(r.vertex)) return true;
  return false;
}

// Would collapsing `from` into `to` (to keeps its position) be taken?
bool collapse_acceptable(const PatchComplex& c, PointId from, PointId to, double max_dot, double min_area,
                         CollapseIntersectionGuard& guard) {
  if (!c.is_collapse_ok(from, to)) return false;
  std::vector<LocalFace> before = faces_near(c, from, to);
  std::vector<char> folded_before;
  const std::size_t n_before = folds_among(c, before, max_dot, &folded_before);
  if (n_before == 0) return false;
  std::vector<LocalFace> after;
  after.reserve(before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    LocalFace f = before[i];
    const bool has_from = std::find(f.t.begin(), f.t.end(), from) != f.t.end();
    const bool has_to = std::find(f.t.begin(), f.t.end(), to) != f.t.end();
    if (has_from && has_to) continue;  // removed with the edge
    if (has_from) {
      const Vec3 n_old = normal_of(c, f.t);
      for (PointId& p : f.t)
        if (p == from) p = to;
      const Vec3& x = c.position(f.t[0]);
      const Vec3& y = c.position(f.t[1]);
      const Vec3& z = c.position(f.t[2]);
      if (triangle_area(x, y, z) < min_area) return false;
      if (!folded_before[i] && triangle_normal(x, y, z).dot(n_old) <= 0.0) return false;
    }
    after.push_back(f);
  }
  std::vector<char> folded_after;
  const std::size_t n_after = folds_among(c, after, max_dot, &folded_after);
  if (n_after >= n_before) return false;
  // no new fold: every face folded after was folded before (faces keep their order,
  // modified ones included, and a modified face that was not folded must stay so)
  std::size_t j = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    const bool has_from = std::find(before[i].t.begin(), before[i].t.end(), from) != before[i].t.end();
    const bool has_to = std::find(before[i].t.begin(), before[i].t.end(), to) != before[i].t.end();
    if (has_from && has_to) continue;
    if (folded_after[j] && !folded_before[i]) return false;
    ++j;
  }
  return !guard.creates_intersection(c, from, to);
}

struct Fold {
  PatchId patch;
  FaceId f1, f2;
};

std::vector<Fold> find_folds(const PatchComplex& c, double max_dot) {
  std::vector<Fold> out;
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    const PatchMesh& m = c.patch(i);
    for (EdgeId e = 0; e < m.edges_size(); ++e) {
      if (m.is_deleted_edge(e) || m.is_boundary_edge(e)) continue;
      const FaceId f1 = m.face(PatchMesh::edge_halfedge(e, 0));
      const FaceId f2 = m.face(PatchMesh::edge_halfedge(e, 1));
      const Vec3 p = normal_of(c, m.face_points(f1));
      const Vec3 q = normal_of(c, m.face_points(f2));
      if (p.squaredNorm() == 0.0 || q.squaredNorm() == 0.0) continue;
      if (p.dot(q) < max_dot) out.push_back({i, f1, f2});
    }
  }
  return out;
}

}  // namespace

std::size_t count_edge_folds(const PatchComplex& complex, double fold_wedge_deg) {
  const double max_dot = -std::cos(fold_wedge_deg * std::numbers::pi / 180.0);
  return find_folds(complex, max_dot).size();
}

FoldCollapseReport collapse_edge_folds(PatchComplex& complex, double mean_edge, const FoldCollapseOptions& options,
                                       std::span<const char> protected_points) {
  if (!(mean_edge > 0.0) || !std::isfinite(mean_edge))
    throw InvalidInput("collapse_edge_folds: mean_edge must be finite and > 0");
  if (!(options.fold_wedge_deg > 0.0 && options.fold_wedge_deg < 90.0))
    throw InvalidInput("FoldCollapseOptions.fold_wedge_deg must be in (0, 90)");
  if (!(options.max_edge_rel > 0.0) || !std::isfinite(options.max_edge_rel))
    throw InvalidInput("FoldCollapseOptions.max_edge_rel must be finite and > 0");
  if (!(options.min_area_rel >= 0.0) || options.rounds < 0)
    throw InvalidInput("FoldCollapseOptions: min_area_rel >= 0 and rounds >= 0 required");
  const double max_dot = -std::cos(options.fold_wedge_deg * std::numbers::pi / 180.0);
  const double max_len = options.max_edge_rel * mean_edge;
  const double min_area = options.min_area_rel * mean_edge * mean_edge;
  FoldCollapseReport report;
  std::vector<Fold> folds = find_folds(complex, max_dot);
  report.folds_before = folds.size();
  if (folds.empty()) return report;
  auto is_protected = [&](PointId p) {
    return static_cast<std::size_t>(p) < protected_points.size() && protected_points[p] != 0;
  };
  CollapseIntersectionGuard guard(complex, mean_edge);
  for (int round = 0; round < options.rounds && !folds.empty(); ++round) {
    std::size_t collapsed_this_round = 0;
    for (const Fold& fold : folds) {
      const PatchMesh& m = complex.patch(fold.patch);
      if (m.is_deleted_face(fold.f1) || m.is_deleted_face(fold.f2)) continue;
      const Tri t1 = m.face_points(fold.f1);
      const Tri t2 = m.face_points(fold.f2);
      {
        const Vec3 p = normal_of(complex, t1), q = normal_of(complex, t2);
        if (p.squaredNorm() == 0.0 || q.squaredNorm() == 0.0 || p.dot(q) >= max_dot) continue;
      }
      std::vector<std::pair<PointId, PointId>> edges;
      for (const Tri& t : {t1, t2})
        for (int k = 0; k < 3; ++k) {
          const PointId a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
          if (std::find(edges.begin(), edges.end(), std::make_pair(a, b)) == edges.end()) edges.push_back({a, b});
        }
      std::vector<std::tuple<double, PointId, PointId>> tries;
      for (const auto& [a, b] : edges) {
        const double len = (complex.position(a) - complex.position(b)).norm();
        if (len > max_len) continue;
        tries.push_back({len, a, b});
        tries.push_back({len, b, a});
      }
      std::sort(tries.begin(), tries.end());
      for (const auto& [len, from, to] : tries) {
        if (is_protected(from) || on_open_boundary(complex, from)) continue;
        if (!collapse_acceptable(complex, from, to, max_dot, min_area, guard)) continue;
        complex.collapse(from, to, complex.position(to));
        guard.after_collapse(complex, to);
        ++report.collapsed;
        ++collapsed_this_round;
        break;
      }
    }
    if (collapsed_this_round == 0) break;  // nothing changed: `folds` is still current
    folds = find_folds(complex, max_dot);
  }
  report.folds_after = folds.size();  // found after the last round that collapsed
  return report;
}

}  // namespace whet
