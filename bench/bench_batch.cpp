// bench_batch [DIR] [CELLS]: a 20-job batch (sample -> recover -> compare on boxes and
// L-shaped parts, CELLS cells along the longest side, default 40) run in process by
// whet::run_batch with 1 and then 2 workers; prints the wall-clock time of each run and
// the per-step sums. DIR (default: a temporary folder) receives the inputs, jobs.json
// (also usable as `whet batch DIR/jobs.json --jobs N`) and the outputs.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <thread>
#include <string>

#include "io/batch_runner.h"
#include "io/mesh_io.h"
#include "recover/recover_sharp_edges.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// An axis-aligned box [lo, hi] as 12 outward triangles appended to `s`.
void add_box(whet::MeshSoup& s, const whet::Vec3& lo, const whet::Vec3& hi) {
  const auto base = static_cast<std::int32_t>(s.positions.size());
  for (int i = 0; i < 8; ++i)
    s.positions.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    s.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

json recover_figures(const whet::RecoverReport& r) {
  return json{{"output_faces", r.output_faces}, {"output_sharp_edges", r.output_sharp_edges},
              {"seconds", r.seconds.total}};
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "whet-bench-batch";
  const int cells = argc > 2 ? std::stoi(argv[2]) : 40;
  fs::create_directories(dir / "in");
  json jobs = json::array();
  for (int i = 0; i < 20; ++i) {
    whet::MeshSoup s;
    const double a = 1.0 + 0.05 * i;
    add_box(s, {0, 0, 0}, {a, 0.7, 0.5});
    if (i % 2) add_box(s, {0, 0, 0.5 - 1e-9}, {0.3, 0.7, 1.0});  // overlapping: an L (sampled as a union)
    const std::string name = "part" + std::to_string(i);
    whet::write_mesh(dir / "in" / (name + ".ply"), s);
    jobs.push_back({{"name", name},
                    {"input", "in/" + name + ".ply"},
                    {"steps", {"sample", "recover", "compare"}},
                    {"outputs", {{"mesh", "out/" + name + ".ply"}}}});
  }
  const json batch_json{{"version", 1},
                        {"defaults", {{"sample", {{"cells", cells}}}, {"compare", {{"samples", 20000}}}}},
                        {"jobs", jobs}};
  std::ofstream(dir / "jobs.json") << batch_json.dump(2) << '\n';
  const whet::BatchFile batch = whet::load_batch(dir / "jobs.json");

  whet::StepTable steps = whet::standard_steps();
  steps["recover"] = [](whet::JobState& s, const json&) {
    whet::RecoverOptions o;
    o.recognition.threads = s.context->threads;
    o.progress = [&s](const std::string&, double) { s.check_cancelled(); };
    return recover_figures(whet::recover_sharp_edges(*s.complex, o));
  };
  std::printf("20 jobs (sample at %d cells, recover, compare 20k samples), %u hardware threads\n", cells,
              std::thread::hardware_concurrency());
  for (int workers : {1, 2}) {
    fs::remove_all(dir / "out");
    whet::BatchRunOptions opts;
    opts.workers = workers;
    const auto t0 = std::chrono::steady_clock::now();
    const whet::BatchReport r = whet::run_batch(batch, steps, opts);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::map<std::string, double> per_step;
    std::size_t tris = 0;
    for (const auto& j : r.jobs) {
      for (const auto& s : j.steps) per_step[s.name] += s.seconds;
      tris += j.output_triangles;
    }
    std::printf("workers %d (threads/job %d): wall %.2f s, %zu/%zu ok, %zu output triangles; step sums:", workers,
                r.threads_per_job, wall, r.count(whet::JobStatus::Succeeded), r.jobs.size(), tris);
    for (const auto& [name, sec] : per_step) std::printf(" %s %.2f", name.c_str(), sec);
    double peak = 0;
    for (const auto& j : r.jobs) peak = std::max(peak, j.peak_rss_mb);
    std::printf(" ; peak RSS %.0f MiB\n", peak);
    whet::write_batch_report(dir / ("report-" + std::to_string(workers) + ".json"), r);
  }
  return 0;
}
