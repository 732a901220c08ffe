// Recognition quality table (issue 6): coverage and purity of sharp vertices for ours
// (recognize_sharp_features, default options) beside the two Fig. 3 baselines (dihedral
// angle on the raw mesh; the same after 30 bilateral passes), on marching-cubes samples
// (64^3) of rotated boxes, clean and with Gaussian noise sigma = 0.2 mean edge.
// Usage: bench_recognition [cells=64]. Prints one row per model and input.
// TODO(lead): switch to the scenes in models/ once they land (ground truth from their
// feature edges); today the ground truth is the analytic box edges.
#include <cstdio>
#include <cstdlib>

#include "kernel/measures.h"
#include "kernel/noise.h"
#include "recover/baselines.h"
#include "recover/recognition.h"
#include "tests/recognition_sampled.h"

using namespace whet;

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 64;
  struct Model { const char* name; Vec3 lo, hi; };
  const Model models[] = {{"cube", Vec3(-1, -1, -1), Vec3(1, 1, 1)},
                          {"slab", Vec3(-1, -1, -0.1), Vec3(1, 1, 0.1)}};
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  std::printf("%-5s %-5s %7s | %-17s | %-17s | %-17s | %5s | %s\n", "model", "input", "tris",
              "ours cov/pur", "dihedral cov/pur", "30-pass cov/pur", "joins", "seconds (mollify tau regions)");
  for (const auto& m : models)
    for (int noisy = 0; noisy < 2; ++noisy) {
      MeshSoup soup = testmesh::sample_solid(transformed(make_box(m.lo, m.hi), t),
                                             Vec3::Constant(-1.8), Vec3::Constant(1.8), cells);
      if (noisy) add_gaussian_noise(soup, NoiseOptions{0.2, 7, false});
      const PatchComplex c = PatchComplex::from_soup(soup);
      const double e = mean_edge_length(c);
      const auto segs = testmesh::box_edges(m.lo, m.hi, t);
      RecognitionReport rep;
      const SharpRegions r = recognize_sharp_features(c, {}, &rep);
      auto cp = [&](const std::vector<char>& mask) {
        return coverage_purity(c, mask, segs, 0.1 * e, 1.0 * e, 2.0 * e);
      };
      const auto ours = cp(r.sharp_point);
      const auto dih = cp(dihedral_sharp_points(c));
      const auto filt = cp(filtered_dihedral_sharp_points(c));
      // Separation of the slab's two rims (local z > 0 vs < 0).
      std::size_t joins = 0;
      for (const auto& ed : r.sharp_region_edges) {
        const Vec3 a = t.to_local(c.position(ed[0])), b = t.to_local(c.position(ed[1]));
        if ((a.z() > 0.25 * e && b.z() < -0.25 * e) || (a.z() < -0.25 * e && b.z() > 0.25 * e)) ++joins;
      }
      std::printf("%-5s %-5s %7d | %.3f / %.3f     | %.3f / %.3f     | %.3f / %.3f     | %5zu | %.2f %.2f %.2f\n",
                  m.name, noisy ? "noisy" : "clean", c.num_faces(), ours.coverage, ours.purity,
                  dih.coverage, dih.purity, filt.coverage, filt.purity, m.lo.z() > -1 ? joins : 0,
                  rep.seconds_mollify, rep.seconds_tau, rep.seconds_regions);
    }
}
