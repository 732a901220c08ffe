// Measurement tool (session 12, task icf12; docs/recover-notes.md "A GT-free proxy for the
// flipped test"): GT-free proxies for the harness's flipped test, with the INPUT surface
// as the stand-in for the ground truth.
//
//   orientation_proxy INPUT GT RESULT [--list] [--th A,B,C]
//
// For every RESULT triangle: the harness's angle (its normal against the GT triangle
// nearest its centroid, kernel/quality_metrics.h flipped_triangles) and the angle of its
// normal against
//   near  the INPUT triangle nearest its centroid,
//   m05   the area-weighted mean normal of the INPUT triangles within 0.5 ||e|| of it,
//   m10   the same within 1.0 ||e|| (||e|| = the input's mean edge; the nearest triangle
//         when none lies within r),
//   ray   the INPUT triangle hit first along the line through the centroid in the
//         direction of the triangle's normal (either way, |t| <= 3 ||e||; the nearest
//         triangle when none is hit);
//   nears m05s m10s  near / m05 / m10 over the input triangles of the result triangle's
//         own patch (patches matched by name; all triangles when unlabelled).
// Prints one line: counts of GT-flipped triangles and, per proxy and threshold (90, 100,
// 110 degrees, or --th), "hits/false" (flagged and GT-flipped / flagged and not GT-flipped). With
// --list, every flagged or GT-flipped triangle (angles, centroid, distance to the input).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/bvh.h"
#include "kernel/measures.h"
#include "kernel/quality_metrics.h"

namespace {
using whet::Vec3;

double angle_deg(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (na == 0.0 || nb == 0.0) return -1.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// Moller-Trumbore; returns t (along d) or NaN.
double ray_tri(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return std::nan("");
  const double inv = 1.0 / det;
  const Vec3 s = o - a;
  const double u = s.dot(p) * inv;
  if (u < -1e-12 || u > 1 + 1e-12) return std::nan("");
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < -1e-12 || u + v > 1 + 1e-12) return std::nan("");
  return e2.dot(q) * inv;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "orientation_proxy INPUT GT RESULT [--list]\n";
    return 2;
  }
  bool list = false;
  std::array<double, 3> th = {90.0, 100.0, 110.0};
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") list = true;
    else if (a == "--th" && i + 1 < argc) std::sscanf(argv[++i], "%lf,%lf,%lf", &th[0], &th[1], &th[2]);
  }
  const whet::MeshSoup in_all = whet::weld_exact(whet::read_mesh(argv[1]));
  const whet::MeshSoup gt = whet::weld_exact(whet::read_mesh(argv[2]));
  const whet::MeshSoup rec = whet::weld_exact(whet::read_mesh(argv[3]));
  const std::vector<char> gflip = whet::flipped_triangles(rec, gt, 1);
  const double me = whet::mean_edge_length(in_all);
  // input surface without zero-area triangles
  std::vector<whet::Tri> itris;
  std::vector<Vec3> inormal;
  std::vector<double> iarea;
  std::vector<int> ipatch;
  // result patch -> input patch by name
  std::vector<int> rmap(rec.patches.size(), -1);
  for (std::size_t i = 0; i < rec.patches.size(); ++i)
    for (std::size_t j = 0; j < in_all.patches.size(); ++j)
      if (rec.patches[i].name == in_all.patches[j].name) rmap[i] = static_cast<int>(j);
  for (std::size_t fi = 0; fi < in_all.triangles.size(); ++fi) {
    const whet::Tri& t = in_all.triangles[fi];
    const Vec3& a = in_all.positions[t[0]];
    const Vec3& b = in_all.positions[t[1]];
    const Vec3& c = in_all.positions[t[2]];
    const Vec3 n = whet::triangle_normal(a, b, c);
    if (n.squaredNorm() == 0.0) continue;
    itris.push_back(t);
    inormal.push_back(n);
    iarea.push_back(whet::triangle_area(a, b, c));
    ipatch.push_back(in_all.labelled() ? in_all.triangle_patch[fi] : -1);
  }
  const whet::TriangleBvh bvh(in_all.positions, itris);
  const auto& P = in_all.positions;
  constexpr int NP = 7;
  const char* names[NP] = {"near", "m05", "m10", "ray", "nears", "m05s", "m10s"};
  int hits[NP][3] = {}, fals[NP][3] = {};
  int ngflip = 0;
  int proj_n = 0, proj_gt_before = 0, proj_gt_after = 0, proj_still = 0;
  std::vector<whet::Tri> gtris;
  for (const whet::Tri& t : gt.triangles)
    if (whet::triangle_normal(gt.positions[t[0]], gt.positions[t[1]], gt.positions[t[2]]).squaredNorm() > 0) gtris.push_back(t);
  const whet::TriangleBvh gbvh(gt.positions, gtris);
  auto gt_angle = [&](const Vec3& n, const Vec3& c) {
    const whet::Tri u = gtris[gbvh.closest(c).face];
    return angle_deg(n, whet::triangle_normal(gt.positions[u[0]], gt.positions[u[1]], gt.positions[u[2]]));
  };
  std::size_t n_tri = 0;
  for (std::size_t f = 0; f < rec.triangles.size(); ++f) {
    const whet::Tri t = rec.triangles[f];
    const Vec3 &a = rec.positions[t[0]], &b = rec.positions[t[1]], &c = rec.positions[t[2]];
    const Vec3 n = whet::triangle_normal(a, b, c);
    if (n.squaredNorm() == 0.0) continue;
    ++n_tri;
    const Vec3 g = whet::triangle_centroid(a, b, c);
    const whet::ClosestPoint cp = bvh.closest(g);
    double ang[NP];
    ang[0] = angle_deg(n, inormal[cp.face]);
    const int mypatch = rec.labelled() ? rmap[rec.triangle_patch[f]] : -1;
    {
      // same-patch nearest: grow a box until a same-patch triangle is found
      double best = 1e300;
      std::int32_t bi = -1;
      for (double R = me; bi < 0 && R < 64 * me; R *= 2) {
        whet::Aabb q;
        q.extend(g - Vec3::Constant(R));
        q.extend(g + Vec3::Constant(R));
        bvh.tree().for_each_overlap(q, [&](std::int32_t i) {
          if (ipatch[i] != mypatch) return;
          const whet::Tri& u = itris[i];
          const double d = whet::point_triangle_distance(g, P[u[0]], P[u[1]], P[u[2]]);
          if (d <= R && (d < best || (d == best && i < bi))) { best = d; bi = i; }
        });
      }
      ang[4] = bi >= 0 ? angle_deg(n, inormal[bi]) : ang[0];
    }
    for (int k = 0; k < 2; ++k) {
      const double r = (k == 0 ? 0.5 : 1.0) * me;
      whet::Aabb q;
      q.extend(g - Vec3::Constant(r));
      q.extend(g + Vec3::Constant(r));
      Vec3 sum = Vec3::Zero();
      bvh.tree().for_each_overlap(q, [&](std::int32_t i) {
        if (ipatch[i] != mypatch) return;
        const whet::Tri& u = itris[i];
        if (whet::point_triangle_distance(g, P[u[0]], P[u[1]], P[u[2]]) <= r) sum += iarea[i] * inormal[i];
      });
      ang[5 + k] = sum.squaredNorm() > 0.0 ? angle_deg(n, sum) : ang[4];
    }
    for (int k = 0; k < 2; ++k) {
      const double r = (k == 0 ? 0.5 : 1.0) * me;
      whet::Aabb q;
      q.extend(g - Vec3::Constant(r));
      q.extend(g + Vec3::Constant(r));
      Vec3 sum = Vec3::Zero();
      bvh.tree().for_each_overlap(q, [&](std::int32_t i) {
        const whet::Tri& u = itris[i];
        if (whet::point_triangle_distance(g, P[u[0]], P[u[1]], P[u[2]]) <= r) sum += iarea[i] * inormal[i];
      });
      ang[1 + k] = sum.squaredNorm() > 0.0 ? angle_deg(n, sum) : ang[0];
    }
    {
      const double R = 3.0 * me;
      whet::Aabb q;
      q.extend(g - Vec3::Constant(R));
      q.extend(g + Vec3::Constant(R));
      double best = R;
      std::int32_t bi = -1;
      bvh.tree().for_each_overlap(q, [&](std::int32_t i) {
        const whet::Tri& u = itris[i];
        const double s = ray_tri(g, n, P[u[0]], P[u[1]], P[u[2]]);
        if (std::isfinite(s) && std::abs(s) <= best) {
          if (std::abs(s) < best || bi < 0 || i < bi) bi = i;
          best = std::abs(s);
        }
      });
      ang[3] = bi >= 0 ? angle_deg(n, inormal[bi]) : ang[0];
    }
    const bool gf = gflip[f] != 0;
    ngflip += gf;
    bool any = gf;
    for (int p = 0; p < NP; ++p)
      for (int k = 0; k < 3; ++k)
        if (ang[p] > th[k]) {
          (gf ? hits : fals)[p][k]++;
          any = true;
        }
    // upper bound of a repair: the flagged triangle's corners projected on the input
    // surface (neighbours ignored); is it still flagged / GT-flipped?
    if (ang[5] > 100.0) {
      Vec3 pc[3];
      for (int k = 0; k < 3; ++k) pc[k] = bvh.closest(rec.positions[t[k]]).point;
      const Vec3 n2 = whet::triangle_normal(pc[0], pc[1], pc[2]);
      const whet::ClosestPoint cq = bvh.closest(whet::triangle_centroid(pc[0], pc[1], pc[2]));
      const double a_in = n2.squaredNorm() > 0 ? angle_deg(n2, inormal[cq.face]) : -1.0;
      const double a_gt = n2.squaredNorm() > 0 ? gt_angle(n2, whet::triangle_centroid(pc[0], pc[1], pc[2])) : -1.0;
      ++proj_n;
      proj_gt_before += gf;
      proj_gt_after += a_gt > 90.0;
      proj_still += a_in > 100.0;
      if (list)
        std::printf("  proj tri %zu gt_flip %d -> proj: input angle %.1f gt angle %.1f\n", f, gf ? 1 : 0, a_in, a_gt);
    }
    if (list && any)
      std::printf("  tri %zu gt_flip %d near %.1f m05 %.1f m10 %.1f ray %.1f nears %.1f m05s %.1f m10s %.1f at %.5f,%.5f,%.5f d_in %.3f||e||\n", f,
                  gf ? 1 : 0, ang[0], ang[1], ang[2], ang[3], ang[4], ang[5], ang[6], g.x(), g.y(), g.z(), cp.distance / me);
  }
  std::printf("tris %zu gtflip %d", n_tri, ngflip);
  for (int p = 0; p < NP; ++p)
    for (int k = 0; k < 3; ++k) std::printf(" %s%d %d/%d", names[p], static_cast<int>(th[k]), hits[p][k], fals[p][k]);
  std::printf(" proj %d gtflip_before %d gtflip_after %d still_flagged %d\n", proj_n, proj_gt_before, proj_gt_after, proj_still);
  return 0;
}
