// bench_render: cost of `whet render` on a large mesh (kernel/render_scene.h).
//
//   bench_render [--triangles N] [--size WxH] [--threads T] [--supersample S] [--png OUT.png]
//
// Builds a bumpy UV sphere of about N triangles (default 1,000,000: facets and many
// sharp edges), then times, each on the same input: the material picture with sharp
// edges (flat shading), smooth shading, all edges, the error map (distances to the
// smooth sphere included), and the PNG encoding. Prints one line per case with seconds
// and an FNV-1a hash of the pixels (equal hashes across runs and thread counts show the
// output is deterministic). Wall and process CPU seconds (all threads) are printed:
// on a loaded machine the CPU figure is the meaningful one. Not a test: nothing is asserted.
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/png_write.h"
#include "kernel/render_scene.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

whet::MeshSoup bumpy_sphere(int rings, int segments, double bump) {
  whet::MeshSoup s;
  auto radius = [&](double th, double ph) {
    return 1.0 + bump * std::round(3.0 * std::sin(5.0 * th) * std::cos(7.0 * ph)) / 3.0;
  };
  s.positions.push_back({0, 0, radius(0, 0)});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = kPi * i / rings, ph = 2 * kPi * j / segments, r = radius(th, ph);
      s.positions.push_back(r * whet::Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  s.positions.push_back({0, 0, -radius(kPi, 0)});
  const int south = static_cast<int>(s.positions.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) s.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      s.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      s.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) s.triangles.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
  s.triangle_patch.assign(s.triangles.size(), 0);
  s.patches.push_back(whet::PatchInfo{"sphere", "outside", "steel"});
  return s;
}

std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  long triangles = 1000000;
  int width = 1600, height = 1200, supersample = 2;
  unsigned threads = 0;
  std::string png;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--triangles") triangles = std::atol(v.c_str());
    else if (a == "--size") std::sscanf(v.c_str(), "%dx%d", &width, &height);
    else if (a == "--threads") threads = static_cast<unsigned>(std::atoi(v.c_str()));
    else if (a == "--supersample") supersample = std::atoi(v.c_str());
    else if (a == "--png") png = v;
    else {
      std::fprintf(stderr, "bench_render: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  // 2 (rings - 1) segments triangles with segments = 2 rings.
  const int rings = std::max(4, static_cast<int>(std::sqrt(static_cast<double>(triangles) / 4.0)));
  auto t0 = std::chrono::steady_clock::now();
  const whet::MeshSoup mesh = bumpy_sphere(rings, 2 * rings, 0.08);
  const whet::MeshSoup smooth = bumpy_sphere(rings / 4, rings / 2, 0.0);
  std::printf("mesh: %zu triangles, %zu points (built in %.2f s); image %dx%d, supersample %d, threads %u\n",
              mesh.triangles.size(), mesh.positions.size(), seconds_since(t0), width, height, supersample, threads);

  whet::RenderOptions base;
  base.width_px = width;
  base.height_px = height;
  base.supersample = supersample;
  base.threads = threads;
  whet::RgbImage last;
  auto run = [&](const char* name, whet::RenderOptions o, bool error) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    whet::RenderModel m{&mesh, {}, {}, {}};
    if (error) m.vertex_error = whet::distances_to_mesh(mesh, smooth, threads);
    whet::RenderReport rep;
    last = whet::render({m}, o, &rep);
    const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    std::printf("%-28s %7.2f s wall %7.2f s cpu  %zu sharp edges  hash %016llx\n", name, seconds_since(start), cpu,
                rep.sharp_edges,
                static_cast<unsigned long long>(fnv1a(last.pixels)));
  };
  run("material, sharp edges", base, false);
  whet::RenderOptions o = base;
  o.shading = whet::ShadingMode::Smooth;
  run("smooth shading", o, false);
  o = base;
  o.edges = whet::EdgeMode::None;
  run("no edges", o, false);
  o = base;
  o.color = whet::ColorMode::Error;
  run("error map (with distances)", o, true);
  o = base;
  o.edges = whet::EdgeMode::All;
  run("all edges", o, false);
  const auto start = std::chrono::steady_clock::now();
  const std::string bytes = whet::encode_png(last);
  std::printf("%-28s %7.2f s  %zu bytes\n", "png encoding", seconds_since(start), bytes.size());
  if (!png.empty()) whet::write_png(png, last);
  return 0;
}
