// Where a result's e_mean comes from (session 13, fe13; docs/recover-notes.md "Freeform's
// e_mean at mc64"): the forward distances of area samples of a mesh to the ground truth,
// binned by the sample's distance from the GT's feature edges (in mean edges of the
// input) and by the side of the GT it is nearest (a flat face: every edge neighbour
// across a non-feature edge has the same normal; else curved).
//
//   emean_trace MESH GT [--me L] [--samples N]          one mesh
//   emean_trace --trace INPUT GT [--samples N] [--keel-bent X] [--keel X]
//                                                         recover INPUT (default options,
//                                                         or the two keel limits), and the
//                                                         table after every step
//   (trace mode also: --edge-ring N, --held-inward N, --held-rings N, --near-flat DEG (the
//   RecoverOptions of ff16), -o FILE (the result), --full STEP; EMEAN_NORMAL=1 prints the
//   normal error by band and side after every step, EMEAN_WORST=1 the largest distances
//   both ways after every step, which the result always gets)
//
// e_mean here is the same figure as `whet compare` (same sampler, seed, relative to the
// GT diagonal) when N is the harness's 20000; the binned columns are contributions to it
// (sum of distances in the bin / N / diagonal), so they add up to e_mean.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/bvh.h"
#include "kernel/feature_edges.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"

namespace {

using whet::Vec3;

struct Truth {
  whet::MeshSoup soup;
  std::vector<std::array<Vec3, 2>> edges;  // feature edges (turn > 50)
  std::vector<char> flat;                  // per GT face
  std::vector<Vec3> normal;
  double diagonal = 0.0;
  whet::MeshSoup flat_soup, curved_soup;  // the GT's flat faces / the others
};

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

Truth load_truth(const std::string& file) {
  Truth t;
  t.soup = whet::weld_exact(whet::read_mesh(file));
  const whet::BoundingBox bb = whet::bounding_box(t.soup);
  t.diagonal = (bb.max - bb.min).norm();
  whet::FeatureEdgeOptions fo;
  fo.angle_deg = 50.0;
  for (const whet::FeatureEdge& e : whet::feature_edges(t.soup, fo))
    t.edges.push_back({t.soup.positions[static_cast<std::size_t>(e.a)], t.soup.positions[static_cast<std::size_t>(e.b)]});
  const std::size_t nf = t.soup.triangles.size();
  t.normal.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const whet::Tri& x = t.soup.triangles[f];
    t.normal[f] = whet::triangle_normal(t.soup.positions[static_cast<std::size_t>(x[0])],
                                        t.soup.positions[static_cast<std::size_t>(x[1])],
                                        t.soup.positions[static_cast<std::size_t>(x[2])]);
  }
  t.flat.assign(nf, 1);
  for (const whet::EdgeIncidence& e : whet::edge_incidence(t.soup)) {
    if (e.faces.size() != 2) continue;
    const Vec3& n0 = t.normal[static_cast<std::size_t>(e.faces[0])];
    const Vec3& n1 = t.normal[static_cast<std::size_t>(e.faces[1])];
    const double c = n0.dot(n1);
    if (c < std::cos(50.0 * 3.14159265358979 / 180.0)) continue;  // a feature edge
    if (c < std::cos(0.2 * 3.14159265358979 / 180.0)) {
      t.flat[static_cast<std::size_t>(e.faces[0])] = 0;
      t.flat[static_cast<std::size_t>(e.faces[1])] = 0;
    }
  }
  t.flat_soup.positions = t.soup.positions;
  t.curved_soup.positions = t.soup.positions;
  for (std::size_t f = 0; f < nf; ++f) (t.flat[f] ? t.flat_soup : t.curved_soup).triangles.push_back(t.soup.triangles[f]);
  return t;
}

// Signed distance (+ outside) of p to the plane of the nearest triangle of `soup`.
double plane_offset(const whet::MeshSoup& soup, const whet::TriangleBvh& bvh, const Vec3& p) {
  const whet::ClosestPoint cp = bvh.closest(p);
  const whet::Tri& x = soup.triangles[static_cast<std::size_t>(cp.face)];
  const Vec3& a = soup.positions[static_cast<std::size_t>(x[0])];
  const Vec3 n = whet::triangle_normal(a, soup.positions[static_cast<std::size_t>(x[1])], soup.positions[static_cast<std::size_t>(x[2])]);
  return (p - a).dot(n);
}
const whet::TriangleBvh* g_flat = nullptr;
const whet::TriangleBvh* g_curved = nullptr;

constexpr int kBins = 8;
const double kBinEdge[kBins] = {0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 1e30};

void table(const whet::MeshSoup& mesh_in, const Truth& gt, const whet::TriangleBvh& bvh, double me,
           std::size_t samples, const std::string& title, bool full) {
  const whet::MeshSoup mesh = whet::weld_exact(mesh_in);
  whet::QualityOptions qo;
  const std::vector<Vec3> pts = whet::area_samples(mesh, samples, qo.seed);
  // The triangle of each sample (area_samples' rule: one uniform picks the triangle).
  std::vector<Vec3> tri_normal;
  {
    std::vector<double> run;
    double acc = 0.0;
    for (const whet::Tri& t : mesh.triangles) {
      const Vec3& a = mesh.positions[static_cast<std::size_t>(t[0])];
      const Vec3& b = mesh.positions[static_cast<std::size_t>(t[1])];
      const Vec3& c = mesh.positions[static_cast<std::size_t>(t[2])];
      acc += whet::triangle_area(a, b, c);
      run.push_back(acc);
      tri_normal.push_back(whet::triangle_normal(a, b, c));
    }
    whet::SampleRng rng(qo.seed);
    std::vector<Vec3> own;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double u = rng.uniform() * acc;
      rng.uniform();
      rng.uniform();
      const std::size_t f = static_cast<std::size_t>(std::upper_bound(run.begin(), run.end(), u) - run.begin());
      own.push_back(tri_normal[std::min(f, tri_normal.size() - 1)]);
    }
    tri_normal = own;
  }
  double sum[3][kBins] = {}, sgn[3][kBins] = {}, cnt[3][kBins] = {};
  double total = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3& p = pts[i];
    const whet::ClosestPoint cp = bvh.closest(p);
    const double d = cp.distance;
    total += d;
    int side = gt.flat[static_cast<std::size_t>(cp.face)] ? 1 : 0;
    if (tri_normal[i].dot(gt.normal[static_cast<std::size_t>(cp.face)]) < std::cos(20.0 * 3.14159265358979 / 180.0))
      side = 2;  // the sample's triangle turns by more than 20 degrees from the GT face it is nearest
    double de = 1e30;
    for (const auto& e : gt.edges) de = std::min(de, segment_distance(p, e[0], e[1]));
    int b = 0;
    while (de / me > kBinEdge[b]) ++b;
    sum[side][b] += d;
    sgn[side][b] += (p - cp.point).dot(gt.normal[static_cast<std::size_t>(cp.face)]);
    cnt[side][b] += 1.0;
  }
  if (std::getenv("EMEAN_NORMAL")) {  // normal error (the metric's rule) by the centroid's band and GT side
    const double kNb[5] = {0.5, 1.0, 2.0, 5.0, 1e30};
    double wa[2][5] = {}, aa[2][5] = {};
    double wt = 0.0, at = 0.0;
    for (const whet::Tri& t : mesh.triangles) {
      const Vec3& a = mesh.positions[static_cast<std::size_t>(t[0])];
      const Vec3& b = mesh.positions[static_cast<std::size_t>(t[1])];
      const Vec3& c = mesh.positions[static_cast<std::size_t>(t[2])];
      const double ar = whet::triangle_area(a, b, c);
      if (!(ar > 0.0)) continue;
      const Vec3 m = (a + b + c) / 3.0;
      const whet::ClosestPoint cp = bvh.closest(m);
      const double cs = std::clamp(whet::triangle_normal(a, b, c).dot(gt.normal[static_cast<std::size_t>(cp.face)]), -1.0, 1.0);
      const double ang = std::acos(cs) * 180.0 / 3.14159265358979;
      double de = 1e30;
      for (const auto& e : gt.edges) de = std::min(de, segment_distance(m, e[0], e[1]));
      int bb = 0;
      while (de / me > kNb[bb]) ++bb;
      const int sd = gt.flat[static_cast<std::size_t>(cp.face)] ? 1 : 0;
      wa[sd][bb] += ar * ang;
      aa[sd][bb] += ar;
      wt += ar * ang;
      at += ar;
    }
    std::printf("%-34s normal %.4f deg |", title.c_str(), wt / at);
    const char* nm[5] = {"<=.5", ".5-1", "1-2", "2-5", ">5"};
    for (int sd = 0; sd < 2; ++sd)
      for (int bb = 0; bb < 5; ++bb)
        if (aa[sd][bb] > 0) std::printf(" %s%s %.3f", sd ? "F" : "C", nm[bb], wa[sd][bb] / at);
    std::printf("\n");
  }
  const double n = static_cast<double>(pts.size());
  if (full) {  // the mesh's points by their distance from the GT's feature edges
    double vs[kBins] = {}, va[kBins] = {}, vc[kBins] = {}, vf[kBins] = {}, vcu[kBins] = {};
    for (const Vec3& p : mesh.positions) {
      double de = 1e30;
      for (const auto& e : gt.edges) de = std::min(de, segment_distance(p, e[0], e[1]));
      if (de / me > 3.0) continue;
      int b = 0;
      while (de / me > kBinEdge[b]) ++b;
      const whet::ClosestPoint cp = bvh.closest(p);
      vs[b] += (p - cp.point).dot(gt.normal[static_cast<std::size_t>(cp.face)]);
      va[b] += cp.distance;
      vc[b] += 1.0;
      vf[b] += plane_offset(gt.flat_soup, *g_flat, p);
      vcu[b] += plane_offset(gt.curved_soup, *g_curved, p);
    }
    std::printf("  points by |e| from the GT creases (count, mean |d|, mean signed d, to the flat plane, to the curved side's plane, in |e|):\n");
    for (int b = 0; b < 6; ++b)
      if (vc[b] > 0)
        std::printf("    <=%.2g: %g, %.4f, %.4f, %.4f, %.4f\n", kBinEdge[b], vc[b], va[b] / vc[b] / me, vs[b] / vc[b] / me,
                    vf[b] / vc[b] / me, vcu[b] / vc[b] / me);
    std::printf("\n");
  }
  std::printf("%-34s e_mean %.4e", title.c_str(), total / n / gt.diagonal);
  if (!full) {
    std::printf("  curved<=2 %.3e  flat<=2 %.3e  off20<=2 %.3e  >2 %.3e\n",
                [&] { double s = 0; for (int b = 0; b < 5; ++b) s += sum[0][b]; return s / n / gt.diagonal; }(),
                [&] { double s = 0; for (int b = 0; b < 5; ++b) s += sum[1][b]; return s / n / gt.diagonal; }(),
                [&] { double s = 0; for (int b = 0; b < 5; ++b) s += sum[2][b]; return s / n / gt.diagonal; }(),
                [&] { double s = 0; for (int b = 5; b < kBins; ++b) s += sum[0][b] + sum[1][b] + sum[2][b]; return s / n / gt.diagonal; }());
    return;
  }
  std::printf("\n  %-7s %-6s %8s %11s %10s %12s\n", "bin|e|", "side", "share", "contrib", "mean|e|", "signed|e|");
  double lo = 0.0;
  for (int b = 0; b < kBins; ++b) {
    for (int s = 0; s < 3; ++s) {
      if (cnt[s][b] == 0.0) continue;
      char bin[32];
      std::snprintf(bin, sizeof bin, "%.2g-%.2g", lo, kBinEdge[b] > 1e29 ? 99.0 : kBinEdge[b]);
      std::printf("  %-7s %-6s %8.4f %11.3e %10.4f %12.4f\n", bin, s == 2 ? "off20" : s ? "flat" : "curved", cnt[s][b] / n,
                  sum[s][b] / n / gt.diagonal, sum[s][b] / cnt[s][b] / me, sgn[s][b] / cnt[s][b] / me);
    }
    lo = kBinEdge[b];
  }
}

// The GT edge samples recall_strict misses (the metric's rule, brute force): per miss,
// the largest turn of a RESULT sharp edge within the radius, or none.
void recall_misses(const whet::MeshSoup& mesh_in, const whet::MeshSoup& gt_soup) {
  const whet::MeshSoup mesh = whet::weld_exact(mesh_in);
  whet::PatchComplex c = whet::PatchComplex::from_soup(mesh);
  const double ebar = whet::mean_edge_length(c);
  whet::FeatureEdgeOptions so;
  so.angle_deg = std::acos(0.75) * 180.0 / 3.14159265358979;
  whet::FeatureEdgeOptions fo;
  fo.angle_deg = 50.0;
  const auto sharp = whet::feature_edges(mesh, so);
  const auto feat = whet::feature_edges(gt_soup, fo);
  const auto samples = whet::edge_samples(gt_soup, feat, 0.1 * ebar);
  std::size_t miss = 0, none = 0, weak = 0;
  double weak_turn = 0.0;
  for (const auto& s : samples) {
    const double need = 0.75 * feat[s.edge].turn_deg;
    double best = -1.0;
    bool ok = false;
    for (const auto& e : sharp) {
      const double d = segment_distance(s.point, mesh.positions[static_cast<std::size_t>(e.a)],
                                        mesh.positions[static_cast<std::size_t>(e.b)]);
      if (d > 0.5 * ebar) continue;
      best = std::max(best, e.turn_deg);
      if (e.turn_deg >= need) ok = true;
    }
    if (ok) continue;
    ++miss;
    if (std::getenv("EMEAN_MISSES")) {
      double dmin = 1e30;
      for (const auto& e : sharp)
        dmin = std::min(dmin, segment_distance(s.point, mesh.positions[static_cast<std::size_t>(e.a)],
                                               mesh.positions[static_cast<std::size_t>(e.b)]));
      std::printf("  miss edge %zu at (%.4f %.4f %.4f) nearest sharp %.3f ebar\n", s.edge, s.point.x(), s.point.y(),
                  s.point.z(), dmin / ebar);
    }
    if (best < 0) ++none; else { ++weak; weak_turn += best / need; }
  }
  std::printf("recall: ebar %.6g, %zu samples, %zu missed: %zu with no sharp edge within 0.5 ebar, %zu with weaker "
              "ones (mean turn / needed %.3f)\n", ebar, samples.size(), miss, none, weak, weak ? weak_turn / weak : 0.0);
}

}  // namespace

// The largest distances both ways (the hausdorff's places, session 16, ff16): result
// vertices to the GT, and the GT's area samples and vertices to the result, with their
// positions and their distance from the GT feature edges (in ||e||).
void worst(const whet::MeshSoup& mesh_in, const Truth& gt, const whet::TriangleBvh& bvh, double me,
           std::size_t samples, const std::string& title) {
  const whet::MeshSoup mesh = whet::weld_exact(mesh_in);
  const whet::TriangleBvh rb(mesh.positions, mesh.triangles);
  struct Hit {
    double d;
    Vec3 p;
  };
  auto edge_dist = [&](const Vec3& p) {
    double de = 1e30;
    for (const auto& e : gt.edges) de = std::min(de, segment_distance(p, e[0], e[1]));
    return de / me;
  };
  std::vector<Hit> fw, bw;
  for (const Vec3& p : mesh.positions) fw.push_back({bvh.closest(p).distance, p});
  whet::QualityOptions qo;
  std::vector<Vec3> gp = whet::area_samples(gt.soup, samples, qo.seed);
  gp.insert(gp.end(), gt.soup.positions.begin(), gt.soup.positions.end());
  for (const Vec3& p : gp) bw.push_back({rb.closest(p).distance, p});
  auto top = [&](std::vector<Hit>& v, const char* nm) {
    std::sort(v.begin(), v.end(), [](const Hit& a, const Hit& b) { return a.d > b.d; });
    std::printf("%-34s %s:", title.c_str(), nm);
    for (std::size_t i = 0; i < std::min<std::size_t>(6, v.size()); ++i)
      std::printf(" %.3e@(%.3f,%.3f,%.3f;%.1fe)", v[i].d / gt.diagonal, v[i].p.x(), v[i].p.y(), v[i].p.z(),
                  edge_dist(v[i].p));
    std::printf("\n");
  };
  top(fw, "fwd");
  top(bw, "back");
}

int run(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "emean_trace MESH GT [--me L] [--samples N] | emean_trace --trace INPUT GT [--samples N] "
                 "[--keel-bent X] [--keel X]\n";
    return 2;
  }
  const bool trace = std::string(argv[1]) == "--trace";
  const int first = trace ? 2 : 1;
  double me = 0.0;
  std::size_t samples = 20000;
  whet::RecoverOptions o;
  std::string out_file;  // -o FILE: the result (trace mode)
  std::string full_at;  // --full STEP: the whole table after the steps whose name contains STEP
  for (int i = first + 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--me" && i + 1 < argc) me = std::stod(argv[++i]);
    else if (a == "--samples" && i + 1 < argc) samples = std::stoul(argv[++i]);
    else if (a == "--keel-bent" && i + 1 < argc) o.keel_collapse_bent_rel = std::stod(argv[++i]);
    else if (a == "--keel" && i + 1 < argc) o.keel_collapse_rel = std::stod(argv[++i]);
    else if (a == "--edge-ring" && i + 1 < argc) o.edge_ring_passes = std::stoi(argv[++i]);
    else if (a == "--full" && i + 1 < argc) full_at = argv[++i];
    else if (a == "--held-inward" && i + 1 < argc) o.edge_ring_held_inward = std::stoi(argv[++i]);
    else if (a == "--held-rings" && i + 1 < argc) o.keel_collapse_held_rings = std::stoi(argv[++i]);
    else if (a == "--near-flat" && i + 1 < argc) o.keel_collapse_near_flat_deg = std::stod(argv[++i]);
    else if (a == "-o" && i + 1 < argc) out_file = argv[++i];

    else {
      std::cerr << "emean_trace: unknown argument " << a << "\n";
      return 2;
    }
  }
  const Truth gt = load_truth(argv[first + 1]);
  const whet::TriangleBvh bvh(gt.soup.positions, gt.soup.triangles);
  const whet::TriangleBvh flat_bvh(gt.flat_soup.positions, gt.flat_soup.triangles);
  const whet::TriangleBvh curved_bvh(gt.curved_soup.positions, gt.curved_soup.triangles);
  g_flat = &flat_bvh;
  g_curved = &curved_bvh;
  const whet::MeshSoup mesh = whet::weld_exact(whet::read_mesh(argv[first]));
  whet::PatchComplex complex = whet::PatchComplex::from_soup(mesh);
  if (!(me > 0.0)) me = whet::mean_edge_length(complex);
  std::printf("mean edge %.6g, GT diagonal %.6g, %zu GT feature edges\n", me, gt.diagonal, gt.edges.size());
  table(mesh, gt, bvh, me, samples, trace ? "input" : argv[first], true);
  if (!trace) {
    recall_misses(mesh, gt.soup);
    return 0;
  }
  o.progress = [&](const std::string& step, double) {
    const bool full = !full_at.empty() && step.find(full_at) != std::string::npos;
    table(complex.to_soup(), gt, bvh, me, samples, step, full);
    if (std::getenv("EMEAN_WORST")) worst(complex.to_soup(), gt, bvh, me, samples, step);
  };
  const whet::RecoverReport rep = whet::recover_sharp_edges(complex, o);
  std::printf("keel collapse: candidates %zu collapsed %zu bent %zu refused flip %zu fold %zu side %zu\n",
              rep.keel_collapse.candidates, rep.keel_collapse.collapsed, rep.keel_collapse.bent,
              rep.keel_collapse.refused_flip, rep.keel_collapse.refused_fold, rep.keel_collapse.refused_side);
  table(complex.to_soup(), gt, bvh, me, samples, "result", true);
  worst(complex.to_soup(), gt, bvh, me, samples, "result");
  if (!out_file.empty()) whet::write_mesh(out_file, complex.to_soup());
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "emean_trace: " << e.what() << "\n";
    return 1;
  }
}
