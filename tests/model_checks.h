#pragma once
// Checks shared by the tests of generated models (unseen, random): the ground truth is a
// valid, closed patch complex and agrees with the implicit scene it was made with.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "kernel/multi_material.h"
#include "kernel/patch_complex.h"
#include "kernel/shape_generators.h"

namespace whet::test {

/// The ground truth of `m` builds a valid complex without non-manifold vertices, every
/// material is closed, its per-material volumes match a Monte Carlo estimate from the
/// scene, every seventh vertex lies on the scene's boundary, and the scene sampled at 24^3
/// gives closed material regions.
inline void check_model_agrees(const BundledModel& m) {
  CAPTURE(m.name);
  BuildReport br;
  const PatchComplex pc = PatchComplex::from_soup(m.ground_truth, &br);
  CHECK_NOTHROW(pc.validate());
  CHECK(br.nonmanifold_vertices == 0);
  const MaterialClosure closure = material_closure(m.ground_truth);
  CHECK(closure.closed());
  // Per-material volume against a Monte Carlo estimate from the implicit scene.
  const Bounds b = scene_bounds(m.scene);
  REQUIRE(!b.empty());
  const double box = (b.max - b.min).prod();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> hits(m.scene.materials.size() + 1, 0);
  const int n = 4000;
  for (int i = 0; i < n; ++i)
    ++hits[std::size_t(m.scene.label_at(b.min + (b.max - b.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)))))];
  std::map<std::string, double> vol;
  for (std::size_t i = 0; i < closure.materials.size(); ++i) vol[closure.materials[i]] = closure.signed_volumes[i];
  for (std::size_t k = 0; k < m.scene.materials.size(); ++k) {
    CAPTURE(m.scene.materials[k].name);
    const double p = double(hits[k + 1]) / n;
    CHECK(p > 0.02);  // the bounding box fits the model
    const double sigma = box * std::sqrt(p * (1 - p) / n);
    CHECK(std::abs(vol.at(m.scene.materials[k].name) - p * box) < 3.5 * sigma + 1e-3 * box);
  }
  // Every ground-truth vertex lies on the implicit boundary: labels differ within 1e-6.
  const double h = 1e-6 * (b.max - b.min).norm();
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : m.ground_truth.positions) centre += p;
  centre /= double(m.ground_truth.positions.size());
  for (std::size_t v = 0; v < m.ground_truth.positions.size(); v += 7) {
    const Vec3& p = m.ground_truth.positions[v];
    std::set<std::int32_t> labels;
    for (int d = 0; d < 27; ++d) labels.insert(m.scene.label_at(p + h * Vec3(d % 3 - 1, d / 3 % 3 - 1, d / 9 - 1)));
    labels.insert(m.scene.label_at(p + h * (centre - p).normalized()));  // inside an acute tip of a convex part
    CHECK(labels.size() >= 2);
  }
  // Sampled coarsely: closed material regions.
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return m.scene.label_at(p); };
  const MeshSoup s = extract_multi_material(sample_scene_labels(m.scene, grid_for_bounds(b.min, b.max, 24)), opt);
  CHECK(material_closure(s).closed());
}

/// The narrowest planar face of a ground truth made of planar faces (box assemblies), in
/// model units: triangles are grouped into faces by patch, plane and shared edges; from the
/// midpoint of every boundary edge of a face a ray runs into the face, in its plane, to the
/// next boundary edge of the same face; the shortest such run is returned (the width of a
/// strip between a block's side and the base's edge, say). Infinity when there is no face.
inline double narrowest_face_width(const MeshSoup& gt) {
  const std::size_t nt = gt.triangles.size();
  auto pos = [&](std::int32_t v) { return gt.positions[std::size_t(v)]; };
  std::vector<Vec3> normal(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Tri& f = gt.triangles[t];
    normal[t] = (pos(f[1]) - pos(f[0])).cross(pos(f[2]) - pos(f[0])).normalized();
  }
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::size_t>> edge_tris;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = gt.triangles[t][k], b = gt.triangles[t][(k + 1) % 3];
      edge_tris[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  auto patch = [&](std::size_t t) { return gt.labelled() ? gt.triangle_patch[t] : 0; };
  auto coplanar = [&](std::size_t s, std::size_t t) {
    return patch(s) == patch(t) && normal[s].dot(normal[t]) > 1.0 - 1e-9;
  };
  // Faces: flood fill over edges shared by two coplanar triangles of one patch.
  std::vector<int> face(nt, -1);
  int faces = 0;
  for (std::size_t seed = 0; seed < nt; ++seed) {
    if (face[seed] >= 0) continue;
    std::vector<std::size_t> stack{seed};
    face[seed] = faces;
    while (!stack.empty()) {
      const std::size_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const std::int32_t a = gt.triangles[t][k], b = gt.triangles[t][(k + 1) % 3];
        for (std::size_t u : edge_tris[{std::min(a, b), std::max(a, b)}])
          if (face[u] < 0 && coplanar(t, u)) face[u] = faces, stack.push_back(u);
      }
    }
    ++faces;
  }
  // Boundary edges of every face, each with the triangle it bounds.
  struct Edge { Vec3 a, b; std::size_t tri; };
  std::vector<std::vector<Edge>> boundary(static_cast<std::size_t>(faces));
  for (const auto& [e, tris] : edge_tris)
    for (std::size_t t : tris) {
      int same = 0;
      for (std::size_t u : tris) same += (face[u] == face[t]);
      if (same == 1) boundary[std::size_t(face[t])].push_back({pos(e.first), pos(e.second), t});
    }
  double narrowest = std::numeric_limits<double>::infinity();
  for (const std::vector<Edge>& edges : boundary)
    for (const Edge& e : edges) {
      const Vec3 mid = 0.5 * (e.a + e.b), n = normal[e.tri];
      Vec3 into = n.cross(e.b - e.a).normalized();
      const Tri& f = gt.triangles[e.tri];
      const Vec3 c = (pos(f[0]) + pos(f[1]) + pos(f[2])) / 3.0;
      if (into.dot(c - mid) < 0) into = -into;
      for (const Edge& o : edges) {
        // Ray mid + s into against segment o.a + u (o.b - o.a), both in the face's plane.
        const Vec3 d = o.b - o.a, w = o.a - mid;
        const Vec3 dn = d.cross(n);  // perpendicular to o in the plane
        const double den = into.dot(dn);
        if (std::abs(den) < 1e-12 * d.norm()) continue;  // parallel to the ray
        const double s = w.dot(dn) / den;
        const double u = (mid + s * into - o.a).dot(d) / d.squaredNorm();
        if (s > 1e-9 && u >= -1e-9 && u <= 1 + 1e-9) narrowest = std::min(narrowest, s);
      }
    }
  return narrowest;
}

}  // namespace whet::test
