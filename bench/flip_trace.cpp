// Stage-by-stage trace of the triangles flipped against the ground truth during
// recover_sharp_edges (issue 7's no-new-flip guarantee; docs/recover-notes.md, session 10).
//
//   flip_trace INPUT GT [--at x,y,z,r] [--si] [--corners on|off] [--set KEY=VALUE ...]
//
// Runs recover_sharp_edges with the default options on INPUT (a mesh file, welded on
// exact coordinates as the harness does) and, after every step of the pipeline (the
// progress callback; the complex is changed in place), prints the number of triangles
// flipped against GT (the harness's rule, kernel/quality_metrics.h flipped_triangles)
// and, with --si, of self-intersecting pairs (slow on large meshes). With --at, also
// every triangle whose centroid lies within r (model units) of (x, y, z): its angle to
// the nearest GT triangle, centroid, distance from GT and edge lengths in mean edges,
// area in mean edges squared, and the points there. --corners on|off sets
// RecoverOptions::collapse_keeps_corners (session 11; default: the option's default). At
// the end, the flipped triangles of the result with the same details and whether their
// corners are sharp points; --set KEY=VALUE sets any option of the option table by its
// JSON key (recover/recover_option_table.cpp; booleans as true/false), repeatable; with --si, also the result's self-intersecting pairs (with
// --at, after every step, the pairs with a triangle near the place).
// Session 10 (docs/recover-notes.md, "Session 10: new flips outside the bundled harness").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/bvh.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_option_table.h"
#include "recover/recover_sharp_edges.h"

namespace {

using whet::Vec3;

struct Gt {
  whet::MeshSoup soup;
  whet::TriangleBvh* bvh = nullptr;
};

double angle_to_gt(const Gt& gt, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* gt_normal = nullptr) {
  const Vec3 n = whet::triangle_normal(a, b, c);
  if (n.squaredNorm() == 0.0) return -1.0;
  const whet::ClosestPoint cp = gt.bvh->closest(whet::triangle_centroid(a, b, c));
  const whet::Tri t = gt.soup.triangles[static_cast<std::size_t>(cp.face)];
  const Vec3 m = whet::triangle_normal(gt.soup.positions[static_cast<std::size_t>(t[0])],
                                       gt.soup.positions[static_cast<std::size_t>(t[1])],
                                       gt.soup.positions[static_cast<std::size_t>(t[2])]);
  if (gt_normal) *gt_normal = m;
  return std::acos(std::clamp(n.dot(m), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

int run(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "flip_trace INPUT GT [--at x,y,z,r] [--si] [--corners on|off] [--set KEY=VALUE ...]\n";
    return 2;
  }
  bool at = false;
  Vec3 at_p = Vec3::Zero();
  double at_r = 0.0;
  bool with_si = false;
  int corners = -1;  // --corners on|off: RecoverOptions::collapse_keeps_corners (default: the default)
  std::vector<std::pair<std::string, std::string>> sets;  // --set KEY=VALUE
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--at" && i + 1 < argc) {
      at = true;
      std::sscanf(argv[++i], "%lf,%lf,%lf,%lf", &at_p.x(), &at_p.y(), &at_p.z(), &at_r);
    } else if (a == "--si") {
      with_si = true;
    } else if (a == "--corners" && i + 1 < argc) {
      corners = std::string(argv[++i]) == "on" ? 1 : 0;
    } else if (a == "--set" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos) {
        std::cerr << "flip_trace: --set wants KEY=VALUE, got " << kv << "\n";
        return 2;
      }
      sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else {
      std::cerr << "flip_trace: unknown argument " << a << "\n";
      return 2;
    }
  }
  const whet::MeshSoup input = whet::weld_exact(whet::read_mesh(argv[1]));
  Gt gt;
  gt.soup = whet::weld_exact(whet::read_mesh(argv[2]));
  whet::TriangleBvh bvh(gt.soup.positions, gt.soup.triangles);
  gt.bvh = &bvh;
  whet::PatchComplex complex = whet::PatchComplex::from_soup(input);
  const double me = whet::mean_edge_length(complex);
  auto count = [&]() {
    const whet::MeshSoup s = whet::weld_exact(complex.to_soup());
    const std::vector<char> f = whet::flipped_triangles(s, gt.soup);
    std::size_t n = 0;
    for (char c : f) n += c ? 1 : 0;
    return n;
  };
  std::printf("mean edge %.6g, input flipped %zu\n", me, count());
  whet::RecoverOptions o;
  if (corners >= 0) o.collapse_keeps_corners = corners == 1;
  for (const auto& [key, value] : sets) {
    bool found = false;
    for (const whet::RecoverOptionSpec& spec : whet::recover_option_table()) {
      if (spec.key != key) continue;
      found = true;
      whet::visit_option(o, spec, [&](auto& field) {
        using T = std::remove_reference_t<decltype(field)>;
        if constexpr (std::is_same_v<T, bool>)
          field = value == "true" || value == "1";
        else
          field = static_cast<T>(std::stod(value));
      });
    }
    if (!found) {
      std::cerr << "flip_trace: no option " << key << "\n";
      return 2;
    }
  }
  auto describe = [&](whet::PatchId i, whet::FaceId f) {
    const whet::PatchMesh& m = complex.patch(i);
    const whet::Tri t = m.face_points(f);
    const Vec3 &a = complex.position(t[0]), &b = complex.position(t[1]), &c = complex.position(t[2]);
    Vec3 gn = Vec3::Zero();
    const double ang = angle_to_gt(gt, a, b, c, &gn);
    const Vec3 cen = whet::triangle_centroid(a, b, c);
    const double dist = gt.bvh->distance(cen);
    std::printf("  p%d f%d pts %d %d %d ang %.2f cen (%.5f %.5f %.5f) d %.3f|e| gtn (%.2f %.2f %.2f) "
                "n (%.3f %.3f %.3f) edges %.2f %.2f %.2f area %.3g\n",
                i, f, t[0], t[1], t[2], ang, cen.x(), cen.y(), cen.z(), dist / me, gn.x(), gn.y(), gn.z(),
                whet::triangle_normal(a, b, c).x(), whet::triangle_normal(a, b, c).y(),
                whet::triangle_normal(a, b, c).z(), (b - a).norm() / me, (c - b).norm() / me,
                (a - c).norm() / me, whet::triangle_area(a, b, c) / (me * me));
  };
  auto local = [&]() {
    for (whet::PatchId i = 0; i < complex.num_patches(); ++i) {
      const whet::PatchMesh& m = complex.patch(i);
      for (whet::FaceId f = 0; f < m.faces_size(); ++f) {
        if (m.is_deleted_face(f)) continue;
        const whet::Tri t = m.face_points(f);
        const Vec3 cen =
            whet::triangle_centroid(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
        if ((cen - at_p).norm() <= at_r) describe(i, f);
      }
    }
    for (whet::PointId p = 0; p < complex.points_size(); ++p) {
      if (complex.users(p).empty()) continue;
      if ((complex.position(p) - at_p).norm() <= at_r) {
        const Vec3& x = complex.position(p);
        std::printf("  pt %d (%.5f %.5f %.5f) d %.3f|e|\n", p, x.x(), x.y(), x.z(), gt.bvh->distance(x) / me);
      }
    }
  };
  // The self-intersecting pairs now, each triangle described; with --at only the pairs
  // with a centroid within r of the place.
  auto print_pairs = [&](const std::vector<std::pair<whet::FaceId, whet::FaceId>>& pairs) {
    std::vector<std::pair<whet::PatchId, whet::FaceId>> order;  // soup face order
    for (whet::PatchId i = 0; i < complex.num_patches(); ++i) {
      const whet::PatchMesh& m = complex.patch(i);
      for (whet::FaceId f = 0; f < m.faces_size(); ++f)
        if (!m.is_deleted_face(f)) order.emplace_back(i, f);
    }
    auto near = [&](const std::pair<whet::PatchId, whet::FaceId>& pf) {
      const whet::Tri t = complex.patch(pf.first).face_points(pf.second);
      const Vec3 cen =
          whet::triangle_centroid(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
      return !at || (cen - at_p).norm() <= at_r;
    };
    for (const auto& [a, b] : pairs) {
      const auto& pa = order[static_cast<std::size_t>(a)];
      const auto& pb = order[static_cast<std::size_t>(b)];
      if (!near(pa) && !near(pb)) continue;
      std::printf("  self-intersecting pair\n");
      describe(pa.first, pa.second);
      describe(pb.first, pb.second);
    }
  };
  o.progress = [&](const std::string& step, double) {
    std::size_t si = 0;
    std::vector<std::pair<whet::FaceId, whet::FaceId>> pairs;
    if (with_si) si = whet::count_self_intersections(whet::weld_exact(complex.to_soup()), 0, &pairs);
    std::printf("%-40s flipped %zu si %zu\n", step.c_str(), count(), si);
    if (at) local();
    if (at && with_si) print_pairs(pairs);
  };
  const whet::RecoverReport r = whet::recover_sharp_edges(complex, o);
  std::printf("done; final flipped %zu\n", count());
  const whet::MeshSoup s = complex.to_soup();
  // flipped list (soup order == patch order of non-deleted faces)
  const std::vector<char> fl = whet::flipped_triangles(whet::weld_exact(s), gt.soup);
  std::size_t k = 0;
  for (whet::PatchId i = 0; i < complex.num_patches(); ++i) {
    const whet::PatchMesh& m = complex.patch(i);
    for (whet::FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      if (fl[k++]) {
        describe(i, f);
        const whet::Tri t = m.face_points(f);
        for (int j = 0; j < 3; ++j)
          std::printf("    corner %d sharp %d\n", t[j],
                      static_cast<std::size_t>(t[j]) < r.sharp_point.size() ? int(r.sharp_point[t[j]]) : -1);
      }
    }
  }
  if (with_si) {  // the result's self-intersecting pairs (all of them, or those at --at)
    std::vector<std::pair<whet::FaceId, whet::FaceId>> pairs;
    whet::count_self_intersections(whet::weld_exact(s), 0, &pairs);
    std::printf("self-intersecting pairs %zu\n", pairs.size());
    print_pairs(pairs);
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "flip_trace: " << e.what() << "\n";
    return 1;
  }
}
