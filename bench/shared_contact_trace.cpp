// Step-by-step trace of the contacts between triangles that share points (kernel/
// shared_point_crossings.h, task si14) during recover_sharp_edges.
//
//   shared_contact_trace INPUT [--keel-shared-point 0|1|2] [--untangle-shared-point 0|1] [--final-slivers-shared-point 0|1|2] [--fold-wedge DEG] [--list STEP]
//
// Runs recover_sharp_edges (default options; --keel-shared-point sets
// RecoverOptions::keel_collapse_shared_point) on INPUT (welded on exact coordinates, as
// the harness does) and after every step of the pipeline (the progress callback) prints
// the self-intersecting pairs (count_self_intersections), the shared-point crossings and
// the edge folds. With --list STEP, the pairs of both kinds after every step whose name
// contains STEP, or every step for "*" (triangle numbers of that step's soup, patch names, first centroid).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "io/mesh_io.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/shared_point_crossings.h"
#include "recover/recover_sharp_edges.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: shared_contact_trace INPUT [--keel-shared-point 0|1|2] [--untangle-shared-point 0|1] [--final-slivers-shared-point 0|1|2] [--fold-wedge DEG] [--list STEP]\n");
    return 2;
  }
  try {
    whet::RecoverOptions o;
    double wedge = 10.0;
    std::string list;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--keel-shared-point" && i + 1 < argc) o.keel_collapse_shared_point = std::atoi(argv[++i]);
      else if (a == "--untangle-shared-point" && i + 1 < argc) o.untangle_shared_point = std::atoi(argv[++i]) != 0;
      else if (a == "--fold-wedge" && i + 1 < argc) wedge = std::atof(argv[++i]);
      else if (a == "--final-slivers-shared-point" && i + 1 < argc) o.final_slivers_shared_point = std::atoi(argv[++i]);
      else if (a == "--list" && i + 1 < argc) list = argv[++i];
      else throw std::runtime_error("unknown argument " + a);
    }
    whet::PatchComplex complex = whet::PatchComplex::from_soup(whet::weld_exact(whet::read_mesh(argv[1])));
    int n = 0;
    const auto report = [&](const std::string& step) {
      const whet::MeshSoup s = whet::weld_exact(complex.to_soup());
      const whet::SharedContacts c = whet::find_shared_contacts(s, wedge, 0);
      std::printf("%3d %-40s triangles %7zu si %4zu shared_point %4zu folds %4zu\n", n++, step.c_str(),
                  s.triangles.size(), whet::count_self_intersections(s, 0), c.point_crossings.size(),
                  c.edge_folds.size());
      if (list.empty() || (list != "*" && step.find(list) == std::string::npos)) return;
      const auto show = [&](const char* kind, const std::pair<whet::FaceId, whet::FaceId>& p) {
        const auto name = [&](whet::FaceId t) {
          return s.labelled() ? s.patches[static_cast<std::size_t>(s.triangle_patch[static_cast<std::size_t>(t)])].name
                              : std::string("-");
        };
        const whet::Tri& t = s.triangles[static_cast<std::size_t>(p.first)];
        const whet::Vec3 m = (s.positions[static_cast<std::size_t>(t[0])] + s.positions[static_cast<std::size_t>(t[1])] +
                              s.positions[static_cast<std::size_t>(t[2])]) / 3.0;
        std::printf("      %s %d %d  %s | %s  at %.4f,%.4f,%.4f\n", kind, p.first, p.second, name(p.first).c_str(),
                    name(p.second).c_str(), m.x(), m.y(), m.z());
      };
      for (const auto& p : c.point_crossings) show("point", p);
      for (const auto& p : c.edge_folds) show("fold", p);
    };
    report("input");
    o.progress = [&](const std::string& step, double) { report(step); };
    whet::recover_sharp_edges(complex, o);
    report("result");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shared_contact_trace: %s\n", e.what());
    return 1;
  }
  return 0;
}
