// Where a recovered model's volume goes (session 13, task vol13; docs/recover-notes.md
// "Rounded sampling's volume, measured"): a bundled or unseen model sampled as the quality
// harness samples it, recovered with the default options, and the signed distance of every
// point of the result's outer surface to the ground truth's (positive outside; sign from
// the exact winding number of the truth's outer patches), binned by the point's distance
// from the truth's feature edges (turn > 50 degrees, the outer surface only) in mean edges
// ||e||, and split into the points the recovery moved (sharp points: on a recovered edge,
// i.e. with an incident edge turning more than acos(0.75), or beside one) and the held
// keel. A point's share of the volume is its offset times a third of the area of its outer
// triangles: the shares sum to the difference of the enclosed volumes up to second-order
// terms (printed beside it).
//
//   volume_profile MODEL [--unseen] [--variant rounded64|mc64|sn64|rd48] [--input]
//                  [--rim-far-planes X] [--one-side on|off]
//
// --input profiles the sampled input instead (every point counted as keel). Prints the
// binned table, a POINTS line (first-order shares per class) and a SUMMARY line.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "kernel/bvh.h"
#include "kernel/feature_edges.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"
#include "kernel/shape_generators.h"
#include "kernel/shape_generators_unseen.h"
#include "kernel/signed_distance.h"
#include "recover/recover_sharp_edges.h"

namespace {

using whet::Vec3;

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// The outer surface of a labelled soup (patches between a material and "outside"),
// oriented outwards; an unlabelled soup is taken whole.
whet::MeshSoup outer(const whet::MeshSoup& s) {
  whet::MeshSoup o;
  o.positions = s.positions;
  for (std::size_t f = 0; f < s.triangles.size(); ++f) {
    if (!s.labelled()) {
      o.triangles.push_back(s.triangles[f]);
      continue;
    }
    const whet::PatchInfo& p = s.patches[static_cast<std::size_t>(s.triangle_patch[f])];
    const bool front = p.front_material == "outside", back = p.back_material == "outside";
    if (front == back) continue;
    whet::Tri t = s.triangles[f];
    if (back) std::swap(t[1], t[2]);
    o.triangles.push_back(t);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: volume_profile MODEL [--unseen] [--variant rounded64|mc64|sn64] [--input] "
                 "[--rim-far-planes X] [--one-side on|off]\n";
    return 2;
  }
  const std::string name = argv[1];
  bool unseen = false, profile_input = false;
  std::string variant = "rounded64";
  whet::RecoverOptions options;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() { return std::string(argv[++i]); };
    if (a == "--unseen") unseen = true;
    else if (a == "--input") profile_input = true;
    else if (a == "--variant") variant = value();
    else if (a == "--rim-far-planes") options.rim_far_planes_move_rel = std::stod(value());
    else if (a == "--one-side") options.rim_far_planes_one_side = value() != "off";
    else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  const std::vector<whet::BundledModel> models = unseen ? whet::unseen_models() : whet::bundled_models();
  const whet::BundledModel* model = nullptr;
  for (const auto& m : models)
    if (m.name == name) model = &m;
  if (!model) {
    std::cerr << "no model " << name << "\n";
    return 2;
  }
  whet::ResamplingOptions sampling;
  int cells = 64;
  if (variant == "rounded64") sampling.rounded = true;
  else if (variant == "rd48") sampling.rounded = true, cells = 48;
  else if (variant == "sn64") sampling.extractor = whet::GridExtractor::SurfaceNets;
  else if (variant != "mc64") {
    std::cerr << "unknown variant " << variant << "\n";
    return 2;
  }
  const whet::MeshSoup input = whet::resample_scene(model->scene, cells, sampling);
  whet::PatchComplex complex = whet::PatchComplex::from_soup(input);
  std::vector<char> sharp(static_cast<std::size_t>(complex.points_size()), 0);
  double e = whet::mean_edge_length(complex);
  if (!profile_input) {
    const whet::RecoverReport rep = whet::recover_sharp_edges(complex, options);
    sharp = rep.sharp_point;
    e = rep.mean_edge;
    std::printf("rim_far_planes: edge_points %zu fitted %zu moves %zu clamped %zu blocked %zu mean_move %.3f\n",
                rep.rim_far_planes.edge_points, rep.rim_far_planes.fitted, rep.rim_far_planes.moves,
                rep.rim_far_planes.clamped, rep.rim_far_planes.blocked, rep.rim_far_planes.mean_move);
  }
  const whet::MeshSoup truth = whet::weld_exact(model->ground_truth);
  const whet::MeshSoup truth_outer = outer(truth);
  const whet::MeshSoup result = complex.to_soup();  // same order as PointId for used points
  const double v_truth = whet::enclosed_volume(truth), v_result = whet::enclosed_volume(result);

  // The truth's feature edges (outer surface, 50 degrees, as docs/metrics).
  whet::FeatureEdgeOptions fo;
  fo.angle_deg = 50.0;
  fo.include_nonmanifold = false;
  const std::vector<whet::FeatureEdge> features = whet::feature_edges(whet::weld_exact(truth_outer), fo);
  const whet::MeshSoup welded_outer = whet::weld_exact(truth_outer);
  const whet::TriangleBvh bvh(welded_outer.positions, welded_outer.triangles);

  // Per point: edge point (an incident edge turning > acos 0.75).
  const std::size_t n = static_cast<std::size_t>(complex.points_size());
  std::vector<char> on_edge(n, 0);
  const double cos_theta = 0.75;
  for (whet::PointId p = 0; p < complex.points_size(); ++p) {
    if (complex.kind(p) == whet::PointKind::Unused) continue;
    for (const whet::PointId q : complex.point_neighbours(p)) {
      for (const whet::HalfedgeRef& h : complex.edge_copies(p, q)) {
        const whet::PatchMesh& m = complex.patch(h.patch);
        const whet::FaceId fa = m.face(h.halfedge), fb = m.face(whet::PatchMesh::opposite(h.halfedge));
        if (fa == whet::kInvalid || fb == whet::kInvalid) continue;
        auto nrm = [&](whet::FaceId f) {
          const whet::Tri t = m.face_points(f);
          return whet::triangle_normal(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
        };
        if (nrm(fa).dot(nrm(fb)) < cos_theta) on_edge[static_cast<std::size_t>(p)] = 1;
      }
    }
  }

  const std::vector<double> edges_bins{0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 1e300};
  const int nb = static_cast<int>(edges_bins.size());
  // classes: 0 sharp on a recovered edge, 1 sharp beside, 2 keel. Each outer triangle is
  // cut into k^2 similar ones; at each one's centroid the signed distance times its area
  // is the sample's volume, binned by the sample's distance from the true feature edges
  // and given to the triangle's corners by the centroid's barycentric weights (the share
  // each corner's move along the normal would change).
  std::vector<std::array<double, 3>> vol(nb, {0, 0, 0}), ar(nb, {0, 0, 0});
  double total_area = 0.0;
  const int k = 4;
  auto signed_distance = [&](const Vec3& x) {
    const whet::ClosestPoint cp = bvh.closest(x);
    const whet::Tri& t = welded_outer.triangles[static_cast<std::size_t>(cp.face)];
    const Vec3 a = welded_outer.positions[t[0]], b = welded_outer.positions[t[1]], c = welded_outer.positions[t[2]];
    const Vec3 nn = (b - a).cross(c - a);
    // barycentric of the closest point: inside the face proper -> the face's side decides
    const double area2 = nn.squaredNorm();
    const double wa = (b - cp.point).cross(c - cp.point).dot(nn) / area2;
    const double wb = (c - cp.point).cross(a - cp.point).dot(nn) / area2;
    const double wc = 1.0 - wa - wb;
    if (wa > 1e-6 && wb > 1e-6 && wc > 1e-6) return (x - cp.point).dot(nn) > 0.0 ? cp.distance : -cp.distance;
    return whet::winding_number_exact(truth_outer, x) > 0.5 ? -cp.distance : cp.distance;
  };
  for (whet::PatchId i = 0; i < complex.num_patches(); ++i) {
    const whet::PatchMesh& m = complex.patch(i);
    const bool front = m.front_material == "outside", back = m.back_material == "outside";
    if (front == back) continue;
    for (whet::FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const whet::Tri t = m.face_points(f);
      const Vec3 P[3] = {complex.position(t[0]), complex.position(t[1]), complex.position(t[2])};
      const double a = whet::triangle_area(P[0], P[1], P[2]) / (k * k);
      if (!(a > 0.0)) continue;
      for (int u = 0; u < k; ++u)
        for (int v = 0; u + v < k; ++v)
          for (int up = 0; up < (u + v + 1 < k ? 2 : 1); ++up) {
            // sub-triangle centroid in barycentric coordinates (u, v) grid
            double bu, bv;
            if (up == 0) bu = (u + 1.0 / 3.0) / k, bv = (v + 1.0 / 3.0) / k;
            else bu = (u + 2.0 / 3.0) / k, bv = (v + 2.0 / 3.0) / k;
            const double w[3] = {bu, bv, 1.0 - bu - bv};
            const Vec3 x = w[0] * P[0] + w[1] * P[1] + w[2] * P[2];
            const double d = signed_distance(x);
            double df = 1e300;
            for (const whet::FeatureEdge& fe : features)
              df = std::min(df, segment_distance(x, welded_outer.positions[fe.a], welded_outer.positions[fe.b]));
            int b = 0;
            while (b + 1 < nb && df / e >= edges_bins[b]) ++b;
            for (int c3 = 0; c3 < 3; ++c3) {
              const std::size_t q = static_cast<std::size_t>(t[c3]);
              const int c = sharp[q] ? (on_edge[q] ? 0 : 1) : 2;
              vol[b][c] += w[c3] * d * a;
              ar[b][c] += w[c3] * a;
            }
            total_area += a;
          }
    }
  }
  std::printf("%s %s%s: ||e|| %.5f, volume %.5f (truth %.5f), ratio %.5f; %zu feature edges\n", name.c_str(),
              variant.c_str(), profile_input ? " input" : " recovered", e, v_result, v_truth, v_result / v_truth,
              features.size());
  std::printf("%-10s %8s | %9s %9s %9s | %8s %8s %8s | %7s %7s %7s\n", "bin/||e||", "area%", "vol% edge", "beside",
              "keel", "off edge", "beside", "keel", "a%edge", "beside", "keel");
  std::array<double, 3> tv{0, 0, 0}, ta{0, 0, 0};
  double lo = 0.0;
  for (int b = 0; b < nb; ++b) {
    double a = ar[b][0] + ar[b][1] + ar[b][2];
    char label[32];
    std::snprintf(label, sizeof label, b + 1 < nb ? "%.1f-%.1f" : "%.1f-", lo, edges_bins[b]);
    std::printf("%-10s %8.2f | %9.4f %9.4f %9.4f | %8.3f %8.3f %8.3f | %7.2f %7.2f %7.2f\n", label,
                100.0 * a / total_area, 100.0 * vol[b][0] / v_truth, 100.0 * vol[b][1] / v_truth,
                100.0 * vol[b][2] / v_truth, ar[b][0] > 0 ? vol[b][0] / ar[b][0] / e : 0.0,
                ar[b][1] > 0 ? vol[b][1] / ar[b][1] / e : 0.0, ar[b][2] > 0 ? vol[b][2] / ar[b][2] / e : 0.0,
                100.0 * ar[b][0] / total_area, 100.0 * ar[b][1] / total_area, 100.0 * ar[b][2] / total_area);
    for (int c = 0; c < 3; ++c) tv[c] += vol[b][c], ta[c] += ar[b][c];
    lo = edges_bins[b];
  }
  std::printf("%-10s %8.2f | %9.4f %9.4f %9.4f | sum %.4f %% (enclosed volumes: %.4f %%)\n", "total", 100.0,
              100.0 * tv[0] / v_truth, 100.0 * tv[1] / v_truth, 100.0 * tv[2] / v_truth,
              100.0 * (tv[0] + tv[1] + tv[2]) / v_truth, 100.0 * (v_result / v_truth - 1.0));
  // What moving a class's points onto the truth would give back, to first order: each
  // point's signed distance times a third of its outer triangles' area.
  std::vector<double> third(n, 0.0);
  for (whet::PatchId i = 0; i < complex.num_patches(); ++i) {
    const whet::PatchMesh& m = complex.patch(i);
    if ((m.front_material == "outside") == (m.back_material == "outside")) continue;
    for (whet::FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const whet::Tri t = m.face_points(f);
      const double a = whet::triangle_area(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      for (int c3 = 0; c3 < 3; ++c3) third[static_cast<std::size_t>(t[c3])] += a / 3.0;
    }
  }
  std::array<double, 3> pv{0, 0, 0};
  for (whet::PointId p = 0; p < complex.points_size(); ++p) {
    const std::size_t q = static_cast<std::size_t>(p);
    if (!(third[q] > 0.0)) continue;
    const int c = sharp[q] ? (on_edge[q] ? 0 : 1) : 2;
    pv[c] += signed_distance(complex.position(p)) * third[q];
  }
  std::printf("POINTS %s %s edge %.3f beside %.3f keel %.3f rest %.3f\n", name.c_str(), variant.c_str(),
              100.0 * pv[0] / v_truth, 100.0 * pv[1] / v_truth, 100.0 * pv[2] / v_truth,
              100.0 * (v_result / v_truth - 1.0) - 100.0 * (pv[0] + pv[1] + pv[2]) / v_truth);
  double keel_near = 0.0;
  for (int b = 0; b < nb && edges_bins[b] <= 3.0; ++b) keel_near += vol[b][2];
  // One line for tables: total, the result's sharp points (on edges, beside), the keel
  // within 3 ||e|| of the true edges and beyond, the part the shortest distances miss.
  std::printf("SUMMARY %s %s total %.3f edge %.3f beside %.3f keel<3 %.3f keel>=3 %.3f wedge %.3f\n", name.c_str(),
              variant.c_str(), 100.0 * (v_result / v_truth - 1.0), 100.0 * tv[0] / v_truth, 100.0 * tv[1] / v_truth,
              100.0 * keel_near / v_truth, 100.0 * (tv[2] - keel_near) / v_truth,
              100.0 * (v_result / v_truth - 1.0) - 100.0 * (tv[0] + tv[1] + tv[2]) / v_truth);
  return 0;
}
