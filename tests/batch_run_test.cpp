// `whet batch` end to end, as child processes of the test (WHET_BINARY_PATH): a batch of
// ten jobs with two broken ones, resume after SIGINT, shards and their merge.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/batch_runner.h"
#include "io/mesh_io.h"
#include "test_shapes.h"

extern char** environ;

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("whet-batch-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Starts `whet ARGS...` with stdout/stderr to files in `dir`.
pid_t spawn_whet(const std::vector<std::string>& args, const fs::path& dir, const std::string& log) {
  std::vector<std::string> all{WHET_BINARY_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string out = (dir / (log + ".out")).string(), err = (dir / (log + ".err")).string();
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  REQUIRE(rc == 0);
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

int run_whet(const std::vector<std::string>& args, const fs::path& dir, const std::string& log) {
  return wait_exit(spawn_whet(args, dir, log));
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

json read_json(const fs::path& p) { return json::parse(read_text(p)); }

// A box of side lengths (a, b, c), n squares along its longest side, rotated about z.
whet::MeshSoup box(double a, double b, double c, double angle) {
  whet::MeshSoup s = whet::test::cube_soup(1);
  const double ca = std::cos(angle), sa = std::sin(angle);
  for (auto& p : s.positions) {
    const whet::Vec3 q(p.x() * a, p.y() * b, p.z() * c);
    p = whet::Vec3(ca * q.x() - sa * q.y(), sa * q.x() + ca * q.y(), q.z());
  }
  return s;
}

// Input meshes in `dir`/in and the jobs of a batch that samples, recovers and compares
// them; `broken` adds a truncated input and a bad option.
json make_batch(const fs::path& dir, int good_jobs, bool broken) {
  fs::create_directories(dir / "in");
  json jobs = json::array();
  for (int i = 0; i < good_jobs; ++i) {
    const std::string ext = std::vector<std::string>{".ply", ".obj", ".stl", ".off"}[i % 4];
    const fs::path in = dir / "in" / ("box" + std::to_string(i) + ext);
    whet::write_mesh(in, box(1.0 + 0.1 * i, 0.8, 0.6 + 0.05 * i, 0.3 * i));
    jobs.push_back({{"name", "box" + std::to_string(i)},
                    {"input", "in/box" + std::to_string(i) + ext},
                    {"steps", {"sample", "recover", "compare"}},
                    {"outputs", {{"mesh", "out/box" + std::to_string(i) + ".ply"}}}});
  }
  if (broken) {
    // A binary PLY cut in the middle of its faces.
    const fs::path full = dir / "in" / "full.ply";
    whet::write_mesh(full, box(1.0, 1.0, 1.0, 0.0));
    const std::string bytes = read_text(full);
    std::ofstream(dir / "in" / "truncated.ply", std::ios::binary) << bytes.substr(0, bytes.size() - 40);
    jobs.insert(jobs.begin() + 3, json{{"name", "truncated"},
                                       {"input", "in/truncated.ply"},
                                       {"steps", {"recover"}},
                                       {"outputs", {{"mesh", "out/truncated.ply"}}}});
    jobs.insert(jobs.begin() + 6, json{{"name", "bad-option"},
                                       {"input", "in/full.ply"},
                                       {"steps", {"recover"}},
                                       {"options", {{"recover", {{"sigma_c_rel", -1.5}}}}},
                                       {"outputs", {{"mesh", "out/bad-option.ply"}}}});
  }
  return json{{"version", 1},
              {"defaults",
               {{"sample", {{"cells", 14}}},
                {"recover", {{"rounds", 2}}},
                {"compare", {{"samples", 2000}, {"self_intersections", false}}}}},
              {"jobs", jobs}};
}

fs::path write_batch(const fs::path& dir, const json& batch) {
  const fs::path p = dir / "jobs.json";
  std::ofstream(p) << batch.dump(2);
  return p;
}

std::map<std::string, json> jobs_by_name(const json& report) {
  std::map<std::string, json> m;
  for (const auto& j : report.at("jobs")) m[j.at("name").get<std::string>()] = j;
  return m;
}

bool has_temporaries(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find("whet-tmp") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("batch: ten jobs, two broken: the good ones finish, the broken ones report their errors") {
  TempDir tmp("broken");
  json jobs_json = make_batch(tmp.path, 8, true);
  // A density field (1 inside): iso-surface at 0.5, recover, keep the iso-surface too.
  jobs_json["jobs"].push_back({{"name", "bracket"},
                               {"input", std::string(WHET_SOURCE_DIR) + "/tests/data/batch/bracket_density.vtk"},
                               {"steps", {"isosurface", "recover"}},
                               {"options", {{"isosurface", {{"iso", 0.5}, {"inside", "above"}}}}},
                               {"outputs", {{"mesh", "out/bracket.stl"}, {"intermediate", "out/bracket-mc.stl"},
                                            {"report", "out/bracket.json"}}}});
  const fs::path batch = write_batch(tmp.path, jobs_json);
  const fs::path report = tmp.path / "report.json";
  const int code = run_whet({"batch", batch.string(), "--jobs", "2", "--report", report.string()}, tmp.path, "run");
  CHECK(code == 1);  // a job failed
  const json r = read_json(report);
  CHECK(r.at("summary").at("succeeded") == 9);
  CHECK(r.at("summary").at("failed") == 1);
  CHECK(r.at("summary").at("invalid") == 1);
  CHECK(r.at("summary").at("all_ok") == false);
  auto jobs = jobs_by_name(r);
  REQUIRE(jobs.size() == 11);
  const std::string trunc_error = jobs["truncated"].at("error");
  CHECK(jobs["truncated"].at("status") == "failed");
  CHECK(trunc_error.rfind("load: ", 0) == 0);
  CHECK(trunc_error.find("truncated.ply") != std::string::npos);
  CHECK(jobs["bad-option"].at("status") == "invalid");
  CHECK(jobs["bad-option"].at("error") == "/jobs/6/options/recover/sigma_c_rel: must be > 0, got -1.5");
  CHECK_FALSE(fs::exists(tmp.path / "out" / "truncated.ply"));
  CHECK_FALSE(fs::exists(tmp.path / "out" / "bad-option.ply"));
  for (int i = 0; i < 8; ++i) {
    const json& j = jobs["box" + std::to_string(i)];
    CHECK(j.at("status") == "succeeded");
    CHECK(j.at("index") == (i < 3 ? i : i < 5 ? i + 1 : i + 2));
    // Steps in order with their timings and triangle counts.
    std::vector<std::string> names;
    for (const auto& s : j.at("steps")) {
      names.push_back(s.at("name"));
      CHECK(s.at("seconds").get<double>() >= 0.0);
    }
    CHECK(names == std::vector<std::string>{"load", "sample", "recover", "compare", "write"});
    CHECK(j.at("input_triangles") == 12);
    CHECK(j.at("output_triangles").get<int>() > 100);
    CHECK(j.at("peak_rss_mb").get<double>() > 0.0);
    // The compare figures against the sampled box: close to it.
    const json& c = j.at("compare");
    CHECK(c.at("hausdorff").get<double>() < 0.05);
    CHECK(c.at("e_mean").get<double>() < 0.01);
    const whet::MeshSoup out = whet::read_mesh(tmp.path / "out" / ("box" + std::to_string(i) + ".ply"));
    CHECK(out.triangles.size() == j.at("output_triangles").get<std::size_t>());
    CHECK(fs::exists(tmp.path / "out" / ("box" + std::to_string(i) + ".ply.whet-manifest.json")));
  }
  // The volume job: both meshes written, the recovered one no larger than the iso-surface.
  const json& bracket = jobs["bracket"];
  CHECK(bracket.at("status") == "succeeded");
  CHECK(bracket.at("input_triangles") == 0);
  CHECK(bracket.at("steps")[1].at("name") == "isosurface");
  CHECK(bracket.at("steps")[1].at("figures").at("grid_dims") == json::array({26, 18, 14}));
  const whet::MeshSoup mc = whet::read_mesh(tmp.path / "out" / "bracket-mc.stl");
  CHECK(mc.triangles.size() == bracket.at("steps")[1].at("triangles").get<std::size_t>());
  CHECK(whet::read_mesh(tmp.path / "out" / "bracket.stl").triangles.size() ==
        bracket.at("output_triangles").get<std::size_t>());
  CHECK(read_json(tmp.path / "out" / "bracket.json").at("status") == "succeeded");
  CHECK_FALSE(has_temporaries(tmp.path / "out"));
  // The CSV summary: a header and one line per job.
  const std::string csv = read_text(tmp.path / "report.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 12);
  CHECK(csv.rfind("index,name,status,seconds,load_s", 0) == 0);
  CHECK(csv.find(",bad-option,invalid,") != std::string::npos);

  // A file-level error stops everything before any job runs.
  json dup = make_batch(tmp.path, 2, false);
  dup["jobs"][1]["name"] = "box0";
  const fs::path dup_file = tmp.path / "dup.json";
  std::ofstream(dup_file) << dup.dump();
  CHECK(run_whet({"batch", dup_file.string()}, tmp.path, "dup") == 1);
  CHECK(read_text(tmp.path / "dup.err").find("/jobs/1/name: duplicate job name \"box0\"") != std::string::npos);
}

TEST_CASE("batch: --resume after SIGINT finishes only the missing jobs, outputs identical to one run") {
  TempDir ref("ref"), cut("cut");
  const int n = 10;
  const fs::path ref_batch = write_batch(ref.path, make_batch(ref.path, n, false));
  const fs::path cut_batch = write_batch(cut.path, make_batch(cut.path, n, false));
  REQUIRE(run_whet({"batch", ref_batch.string(), "--jobs", "1", "-o", (ref.path / "r.json").string()}, ref.path,
                   "ref") == 0);

  // Interrupt once the first job has written its manifest.
  const pid_t pid = spawn_whet({"batch", cut_batch.string(), "--jobs", "1", "-o", (cut.path / "r1.json").string()},
                               cut.path, "cut");
  const fs::path first = cut.path / "out" / "box0.ply.whet-manifest.json";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(fs::exists(first));
  REQUIRE(kill(pid, SIGINT) == 0);
  CHECK(wait_exit(pid) == 130);
  const json r1 = read_json(cut.path / "r1.json");
  CHECK(r1.at("interrupted") == true);
  const std::size_t done1 = r1.at("summary").at("succeeded");
  CHECK(done1 >= 1);
  CHECK(done1 < std::size_t(n));
  CHECK(r1.at("summary").at("failed") == 0);
  CHECK(done1 + r1.at("summary").at("interrupted").get<std::size_t>() + r1.at("summary").at("not_run").get<std::size_t>() ==
        std::size_t(n));
  CHECK_FALSE(has_temporaries(cut.path / "out"));
  // No partial outputs: a mesh exists exactly for the jobs that succeeded.
  for (const auto& j : r1.at("jobs"))
    CHECK(fs::exists(cut.path / "out" / (j.at("name").get<std::string>() + ".ply")) == (j.at("status") == "succeeded"));

  REQUIRE(run_whet({"batch", cut_batch.string(), "--resume", "--jobs", "2", "-o", (cut.path / "r2.json").string()},
                   cut.path, "resume") == 0);
  const json r2 = read_json(cut.path / "r2.json");
  CHECK(r2.at("summary").at("up_to_date") == done1);
  CHECK(r2.at("summary").at("succeeded") == n - done1);
  auto before = jobs_by_name(r1);
  for (const auto& j : r2.at("jobs")) {
    const std::string name = j.at("name");
    CHECK(j.at("status") == (before[name].at("status") == "succeeded" ? "up_to_date" : "succeeded"));
    // Up-to-date jobs keep the figures of the run that made them.
    CHECK(j.at("compare").at("hausdorff") == jobs_by_name(read_json(ref.path / "r.json"))[name].at("compare").at("hausdorff"));
    CHECK(read_text(cut.path / "out" / (name + ".ply")) == read_text(ref.path / "out" / (name + ".ply")));
  }

  // Changing an input or an option makes a job run again.
  json changed = make_batch(cut.path, n, false);  // rewrites the same inputs
  whet::write_mesh(cut.path / "in" / "box1.obj", box(1.5, 0.8, 0.65, 0.3));
  changed["jobs"][2]["options"] = {{"recover", {{"rounds", 1}}}};
  write_batch(cut.path, changed);
  REQUIRE(run_whet({"batch", cut_batch.string(), "--resume", "-o", (cut.path / "r3.json").string()}, cut.path,
                   "resume2") == 0);
  const json r3 = read_json(cut.path / "r3.json");
  CHECK(r3.at("summary").at("up_to_date") == n - 2);
  CHECK(r3.at("summary").at("succeeded") == 2);
  const auto r3_jobs = jobs_by_name(r3);
  CHECK(r3_jobs.at("box1").at("status") == "succeeded");
  CHECK(r3_jobs.at("box2").at("status") == "succeeded");
}

TEST_CASE("batch: shards 1..3 as separate processes cover each job once and merge into the full report") {
  TempDir tmp("shards");
  const int n = 8;
  const fs::path batch = write_batch(tmp.path, make_batch(tmp.path, n, false));
  std::vector<pid_t> pids;
  std::vector<std::string> reports;
  for (int k = 1; k <= 3; ++k) {
    reports.push_back((tmp.path / ("shard" + std::to_string(k) + ".json")).string());
    pids.push_back(spawn_whet({"batch", batch.string(), "--shard", std::to_string(k) + "/3", "--jobs", "1",
                               "--report", reports.back()},
                              tmp.path, "shard" + std::to_string(k)));
  }
  for (const pid_t p : pids) CHECK(wait_exit(p) == 0);
  std::set<std::size_t> seen;
  for (int k = 1; k <= 3; ++k) {
    const json r = read_json(reports[std::size_t(k - 1)]);
    CHECK(r.at("shards") == json::array({std::to_string(k) + "/3"}));
    for (const auto& j : r.at("jobs")) {
      const std::size_t i = j.at("index");
      CHECK(i % 3 == std::size_t(k - 1));
      CHECK(seen.insert(i).second);
      CHECK(j.at("status") == "succeeded");
    }
  }
  CHECK(seen.size() == std::size_t(n));

  const fs::path all = tmp.path / "all.json";
  std::vector<std::string> args{"batch", "--merge-reports"};
  args.insert(args.end(), reports.begin(), reports.end());
  args.insert(args.end(), {"-o", all.string()});
  REQUIRE(run_whet(args, tmp.path, "merge") == 0);
  const json m = read_json(all);
  CHECK(m.at("summary").at("succeeded") == n);
  CHECK(m.at("summary").at("missing").empty());
  REQUIRE(m.at("jobs").size() == std::size_t(n));
  for (std::size_t i = 0; i < std::size_t(n); ++i) CHECK(m.at("jobs")[i].at("index") == i);
  CHECK(fs::exists(tmp.path / "all.csv"));

  // A missing shard: the merge says which jobs are missing and exits 1.
  CHECK(run_whet({"batch", "--merge-reports", reports[0], reports[2], "-o", (tmp.path / "part.json").string()},
                 tmp.path, "merge2") == 1);
  CHECK(read_json(tmp.path / "part.json").at("summary").at("missing") == json::array({1, 4, 7}));
}
