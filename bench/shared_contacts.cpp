// Counts the contacts between triangles that share points (kernel/shared_point_crossings.h,
// task si14) and the self-intersecting pairs of mesh files, without a ground truth: for
// outputs already on disk (the other-samplers sweep's *_rec.obj).
//
//   build/bench/shared_contacts [--fold-wedge DEG] [--list] MESH...
//
// One line per mesh: path, triangles, self_intersections, shared_point_crossings,
// edge_folds. --list also prints every pair: kind, the two triangles (welded order), their
// patch labels and the centroid of the first.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/quality_metrics.h"
#include "kernel/shared_point_crossings.h"

int main(int argc, char** argv) {
  double wedge = 10.0;
  bool list = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fold-wedge" && i + 1 < argc) wedge = std::atof(argv[++i]);
    else if (a == "--list") list = true;
    else files.push_back(a);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: shared_contacts [--fold-wedge DEG] [--list] MESH...\n");
    return 2;
  }
  try {
    for (const std::string& f : files) {
      const whet::MeshSoup s = whet::weld_exact(whet::read_mesh(f));
      const std::size_t si = whet::count_self_intersections(s, 0);
      const whet::SharedContacts c = whet::find_shared_contacts(s, wedge, 0);
      std::printf("%s triangles %zu self_intersections %zu shared_point_crossings %zu edge_folds %zu\n", f.c_str(),
                  s.triangles.size(), si, c.point_crossings.size(), c.edge_folds.size());
      if (!list) continue;
      const auto label = [&](whet::FaceId t) {
        return s.labelled() ? s.patches[static_cast<std::size_t>(s.triangle_patch[static_cast<std::size_t>(t)])].name
                            : std::string("-");
      };
      const auto show = [&](const char* kind, const std::pair<whet::FaceId, whet::FaceId>& p) {
        const whet::Tri& t = s.triangles[static_cast<std::size_t>(p.first)];
        const whet::Vec3 c3 = (s.positions[static_cast<std::size_t>(t[0])] + s.positions[static_cast<std::size_t>(t[1])] +
                               s.positions[static_cast<std::size_t>(t[2])]) / 3.0;
        std::printf("  %s %d %d  %s | %s  at %.4f,%.4f,%.4f\n", kind, p.first, p.second, label(p.first).c_str(),
                    label(p.second).c_str(), c3.x(), c3.y(), c3.z());
      };
      for (const auto& p : c.point_crossings) show("point", p);
      for (const auto& p : c.edge_folds) show("fold", p);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shared_contacts: %s\n", e.what());
    return 1;
  }
  return 0;
}
