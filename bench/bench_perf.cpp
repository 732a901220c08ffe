// bench_perf: timing harness of issue 9 (docs/performance.md). Medians of repeated runs of
// recover_sharp_edges() (the whole pipeline, default options) on the default bundled model
// sampled by scaling_model() to a triangle count, plus the peak resident memory.
//
//   bench_perf table1   [--repeats N] [--threads T]   Table 1 sizes, our time beside the paper's
//   bench_perf size N   [--repeats N] [--threads T]   one size; one TSV line (run it in a child
//                                                      process per size for a clean peak memory)
//   bench_perf bundled  [--repeats N] [--threads T]   every bundled model at its sampling size
//
// T = 0 means all cores. Times are wall-clock seconds (steady_clock); the model is sampled
// before the clock starts. Output is Markdown (table1, bundled) or TSV (size).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/multi_material.h"
#include "kernel/noise.h"
#include "kernel/patch_complex.h"
#include "kernel/shape_generators.h"
#include "recover/recover_sharp_edges.h"

using namespace whet;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

struct Timed {
  std::size_t triangles = 0;
  double total = 0.0;          // median wall seconds
  RecoverTimings steps;        // medians per step
};

/// Medians over `repeats` runs of the pipeline on a fresh copy of `soup` each time.
Timed time_recover(const MeshSoup& soup, int repeats, int threads) {
  std::vector<double> total, rec, geo, rel, sha, sli, col, cmp, post, chk;
  for (int r = 0; r < repeats; ++r) {
    PatchComplex c = PatchComplex::from_soup(soup);
    RecoverOptions o;
    o.threads = threads;
    const auto t0 = std::chrono::steady_clock::now();
    const RecoverReport rep = recover_sharp_edges(c, o);
    total.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    rec.push_back(rep.seconds.recognition);
    geo.push_back(rep.seconds.geometry);
    rel.push_back(rep.seconds.relaxation);
    sha.push_back(rep.seconds.sharpen);
    sli.push_back(rep.seconds.slicing);
    col.push_back(rep.seconds.collapse);
    cmp.push_back(rep.seconds.compaction);
    post.push_back(rep.seconds.post_filter);
    chk.push_back(rep.seconds.checks);
  }
  Timed t;
  t.triangles = soup.triangles.size();
  t.total = median(total);
  t.steps.recognition = median(rec);
  t.steps.geometry = median(geo);
  t.steps.relaxation = median(rel);
  t.steps.sharpen = median(sha);
  t.steps.slicing = median(sli);
  t.steps.collapse = median(col);
  t.steps.compaction = median(cmp);
  t.steps.post_filter = median(post);
  t.steps.checks = median(chk);
  t.steps.total = t.total;
  return t;
}

std::string shares(const RecoverTimings& s) {
  const double t = s.total > 0.0 ? s.total : 1.0;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.0f | %.0f | %.0f | %.0f | %.0f | %.0f",
                100.0 * s.recognition / t, 100.0 * s.geometry / t, 100.0 * s.sharpen / t,
                100.0 * (s.slicing + s.collapse + s.compaction) / t,
                100.0 * (s.relaxation + s.post_filter) / t, 100.0 * s.checks / t);
  return buf;
}

const char* kShareHeader =
    "recognition % | geometry % | VertexSharpen % | slicing+collapse % | relax+post % | checks %";

MeshSoup default_model(std::size_t triangles, int* res = nullptr) {
  return scaling_model(bundled_models().front().scene, triangles, res);
}

int table1(int repeats, int threads) {
  struct Row {
    const char* paper_model;
    std::size_t triangles;
    double paper_seconds;
    bool noisy;
  };
  // Table 1 of the paper (PIV 2.6 GHz, 512 MB): the rows of the four sizes the issue asks for.
  const Row rows[] = {{"III - noise free", 7200, 25.7, false},
                      {"I - noisy", 12800, 79.3, true},
                      {"I - noise free", 25100, 99.2, false},
                      {"VII - head", 34700, 238.5, false}};
  std::printf("| paper model | paper triangles | paper s | our model | our triangles | our s | "
              "paper / ours | %s |\n",
              kShareHeader);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    MeshSoup soup = default_model(r.triangles);
    if (r.noisy) {
      NoiseOptions n;
      n.sigma_rel = 0.2;
      add_gaussian_noise(soup, n);
    }
    const Timed t = time_recover(soup, repeats, threads);
    std::printf("| %s | %.1fk | %.1f | default%s | %.1fk | %.3f | %.0fx | %s |\n", r.paper_model,
                r.triangles / 1000.0, r.paper_seconds, r.noisy ? " + noise 0.2" : "",
                t.triangles / 1000.0, t.total, r.paper_seconds / t.total, shares(t.steps).c_str());
    std::fflush(stdout);
  }
  return 0;
}

int one_size(std::size_t target, int repeats, int threads) {
  int res = 0;
  const MeshSoup soup = default_model(target, &res);
  const Timed t = time_recover(soup, repeats, threads);
  // target triangles res threads repeats median_s us_per_triangle peak_mb bytes_per_triangle steps...
  std::printf("%zu\t%zu\t%d\t%d\t%d\t%.4f\t%.3f\t%.1f\t%.0f\t%.4f\t%.4f\t%.4f\t%.4f\n", target,
              t.triangles, res, threads, repeats, t.total, 1e6 * t.total / static_cast<double>(t.triangles),
              peak_rss_mb(), peak_rss_mb() * 1048576.0 / static_cast<double>(t.triangles),
              t.steps.recognition, t.steps.geometry, t.steps.sharpen,
              t.steps.slicing + t.steps.collapse + t.steps.compaction);
  return 0;
}

int bundled(int repeats, int threads) {
  std::printf("| model | triangles | s (median of %d, %d threads) | us / triangle | %s |\n", repeats,
              threads, kShareHeader);
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  double sum = 0.0;
  for (const BundledModel& m : bundled_models()) {
    // The bundled inputs are sampled at 64 cells along the longest side (models/inputs).
    const Bounds b = scene_bounds(m.scene);
    const GridSpec spec = grid_for_bounds(b.min, b.max, 64);
    MultiMaterialOptions opt;
    opt.label_function = [&](const Vec3& p) { return m.scene.label_at(p); };
    const MeshSoup soup = extract_multi_material(sample_scene_labels(m.scene, spec), opt);
    const Timed t = time_recover(soup, repeats, threads);
    sum += t.total;
    std::printf("| %s | %zu | %.3f | %.1f | %s |\n", m.name.c_str(), t.triangles, t.total,
                1e6 * t.total / static_cast<double>(t.triangles), shares(t.steps).c_str());
    std::fflush(stdout);
  }
  std::printf("\nwhole batch (sum of medians): %.3f s\n", sum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_perf table1|size N|bundled [--repeats N] [--threads T]\n");
    return 2;
  }
  const std::string mode = argv[1];
  int a = 2;
  std::size_t size = 0;
  if (mode == "size") {
    if (argc < 3) return 2;
    size = static_cast<std::size_t>(std::atoll(argv[2]));
    a = 3;
  }
  int repeats = 5, threads = 0;
  for (; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--repeats")) repeats = std::max(1, std::atoi(argv[a + 1]));
    else if (!std::strcmp(argv[a], "--threads")) threads = std::atoi(argv[a + 1]);
    else {
      std::fprintf(stderr, "bench_perf: unknown option %s\n", argv[a]);
      return 2;
    }
  }
  if (mode == "table1") return table1(repeats, threads);
  if (mode == "size") return one_size(size, repeats, threads);
  if (mode == "bundled") return bundled(repeats, threads);
  std::fprintf(stderr, "bench_perf: unknown mode %s\n", mode.c_str());
  return 2;
}
