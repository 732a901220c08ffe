// Benchmark of the sampling pipeline: mesh -> signed distance grid -> marching cubes, at
// the paper's resolutions (64, 128, 192, 256 cells along the longest side), median of N
// runs. The input is a ~35k-triangle mesh (marching cubes of an analytic part: a rotated
// box with a torus handle and a spherical bump, the largest input size of Table 1).
//
//   bench_sampling [--repeats N] [--max-res R] [--threads T]
//
// Prints one line per resolution: nodes, exact (band) nodes, winding-number nodes, the
// median SDF wall-clock and CPU (all threads) seconds, the SDF phases (band distances,
// winding numbers, propagation; wall-clock), marching cubes seconds and triangles.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "kernel/grid.h"
#include "kernel/marching_cubes.h"
#include "kernel/signed_distance.h"

using namespace whet;

namespace {

double part_field(const Vec3& p) {
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.3, Vec3::UnitY())).toRotationMatrix();
  const Vec3 q = (R.transpose() * p).cwiseAbs() - Vec3(1.0, 0.6, 0.4);
  const double box = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  const Vec3 t = p - Vec3(1.1, 0.0, 0.0);
  const double torus = std::hypot(std::hypot(t.x(), t.z()) - 0.6, t.y()) - 0.15;
  const double sphere = (p - Vec3(-0.5, 0.0, 0.55)).norm() - 0.4;
  return std::min({box, torus, sphere});
}

MeshSoup make_input(int res) {
  const GridSpec spec = grid_for_bounds(Vec3(-1.5, -1.2, -1.0), Vec3(1.9, 1.2, 1.1), res);
  ScalarGrid g;
  g.spec = spec;
  g.values.resize(spec.num_nodes());
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) g.at(i, j, k) = part_field(spec.node(i, j, k));
  return marching_cubes(g, 0.0);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5, max_res = 256, threads = 0;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--repeats")) repeats = std::max(1, std::atoi(argv[a + 1]));
    else if (!std::strcmp(argv[a], "--max-res")) max_res = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--threads")) threads = std::atoi(argv[a + 1]);
    else {
      std::fprintf(stderr, "usage: bench_sampling [--repeats N] [--max-res R] [--threads T]\n");
      return 2;
    }
  }
  const MeshSoup input = make_input(106);  // ~35k triangles (96 gave 28.5k)
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (const Vec3& p : input.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::printf("input: %zu triangles, %zu vertices; threads %d (0 = all); median of %d\n",
              input.triangles.size(), input.positions.size(), threads, repeats);
  std::printf("%5s %10s %9s %9s %8s %8s %7s %7s %7s %7s %9s\n", "res", "nodes", "band", "winding", "sdf_s",
              "sdf_cpu", "band_s", "wind_s", "prop_s", "mc_s", "mc_tris");
  for (int res : {64, 128, 192, 256}) {
    if (res > max_res) break;
    const GridSpec spec = grid_for_bounds(lo, hi, res);
    std::vector<double> t_sdf, t_mc, t_cpu, t_band, t_wind, t_prop;
    SignedDistanceReport rep;
    std::size_t tris = 0;
    for (int r = 0; r < repeats; ++r) {
      SignedDistanceOptions o;
      o.threads = threads;
      const std::clock_t c0 = std::clock();
      const ScalarGrid g = signed_distance_grid(input, spec, o, &rep);
      t_cpu.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
      t_sdf.push_back(rep.seconds);
      t_band.push_back(rep.band_seconds);
      t_wind.push_back(rep.winding_seconds);
      t_prop.push_back(rep.propagate_seconds);
      const auto t0 = std::chrono::steady_clock::now();
      const MeshSoup m = marching_cubes(g, 0.0);
      t_mc.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      tris = m.triangles.size();
    }
    std::printf("%5d %10zu %9zu %9zu %8.3f %8.3f %7.3f %7.3f %7.3f %7.3f %9zu\n", res, spec.num_nodes(),
                rep.exact_nodes, rep.winding_nodes, median(t_sdf), median(t_cpu), median(t_band), median(t_wind),
                median(t_prop), median(t_mc), tris);
    std::fflush(stdout);
  }
  return 0;
}
