// The batch scheduler, manifests, shards, reports and the stop signal (io/batch_runner.h).
#include "io/batch_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "io/atomic_file.h"
#include "io/scene.h"
#include "kernel/errors.h"

namespace whet {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

// The files a volume input reads besides itself (io/volume_io.h conventions).
std::vector<fs::path> volume_companions(const fs::path& input) {
  std::vector<fs::path> out;
  const std::string ext = lower_extension(input);
  std::error_code ec;
  if (ext == ".npy") {
    fs::path side = input;
    side += ".json";
    if (fs::exists(side, ec)) out.push_back(side);
  } else if (ext == ".raw") {
    fs::path side = input;
    side.replace_extension(".json");
    if (fs::exists(side, ec)) out.push_back(side);
  } else if (ext == ".json") {
    fs::path raw = input;
    raw.replace_extension(".raw");
    try {
      std::ifstream in(input);
      const json j = json::parse(in);
      if (j.is_object() && j.contains("file") && j.at("file").is_string())
        raw = input.parent_path() / j.at("file").get<std::string>();
    } catch (const std::exception&) {
      // The reader reports the malformed sidecar when the job runs.
    }
    out.push_back(raw);
  }
  return out;
}

// A scene's mesh files (and its ground-truth mesh).
std::vector<fs::path> scene_files(const fs::path& scene_path) {
  std::vector<fs::path> out;
  const Scene scene = load_scene(scene_path);
  for (const auto& p : scene.patches) out.push_back(p.file);
  if (scene.ground_truth.mesh) out.push_back(*scene.ground_truth.mesh);
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double physical_memory_mb() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return 0.0;
  return static_cast<double>(pages) * static_cast<double>(size) / 1048576.0;
}

std::string shard_text(const Shard& s) { return std::to_string(s.k) + "/" + std::to_string(s.n); }

// ---- signals ----
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
std::atomic<int> g_installed{0};
struct sigaction g_old_int {}, g_old_term {};

extern "C" void on_stop_signal(int sig) {
  g_stop.store(true);
  g_signal = sig;
  // A second signal goes to the handler that was there before (whet's temporary-file
  // cleanup, io/signal_cleanup.h, or the default action). SA_RESETHAND reset it to the
  // default instead, so a second Ctrl-C left the temporaries of the running jobs behind.
  sigaction(sig, sig == SIGINT ? &g_old_int : &g_old_term, nullptr);
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&] { return InvalidInput("--shard: expected K/N with 1 <= K <= N, got \"" + text + "\""); };
  if (slash == std::string::npos) throw bad();
  Shard s;
  try {
    std::size_t a = 0, b = 0;
    const std::string ks = text.substr(0, slash), ns = text.substr(slash + 1);
    s.k = std::stoi(ks, &a);
    s.n = std::stoi(ns, &b);
    if (a != ks.size() || b != ns.size()) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  if (s.n < 1 || s.k < 1 || s.k > s.n) throw bad();
  return s;
}

fs::path manifest_path(const BatchJob& job) {
  fs::path p = job.output_mesh;
  p += ".whet-manifest.json";
  return p;
}

nlohmann::json JobFingerprint::to_json() const {
  json in = json::array();
  for (const auto& [path, hash] : inputs) in.push_back({{"path", path}, {"fnv1a64", hash}});
  return json{{"inputs", in}, {"definition_fnv1a64", definition}};
}

JobFingerprint job_fingerprint(const BatchJob& job) {
  std::vector<fs::path> files{job.input};
  if (job.input_kind == BatchInputKind::Volume) {
    const auto more = volume_companions(job.input);
    files.insert(files.end(), more.begin(), more.end());
  } else if (job.input_kind == BatchInputKind::Scene) {
    const auto more = scene_files(job.input);
    files.insert(files.end(), more.begin(), more.end());
  }
  if (job.ground_truth) {
    files.push_back(*job.ground_truth);
    if (is_scene_path(*job.ground_truth)) {
      const auto more = scene_files(*job.ground_truth);
      files.insert(files.end(), more.begin(), more.end());
    }
  }
  JobFingerprint f;
  for (const auto& p : files) f.inputs.emplace_back(p.string(), hex64(hash_file(p)));
  json outputs = json::array();
  for (const auto& p : job.outputs()) outputs.push_back(p.string());
  const json def{{"name", job.name},
                 {"input_kind", batch_input_kind_name(job.input_kind)},
                 {"input", job.input.string()},
                 {"ground_truth", job.ground_truth ? json(job.ground_truth->string()) : json()},
                 {"steps", job.steps},
                 {"options", job.options},
                 {"outputs", outputs}};
  f.definition = hex64(fnv1a64(def.dump()));
  return f;
}

bool job_up_to_date(const BatchJob& job, const JobFingerprint& fingerprint, JobResult* previous) {
  try {
    const fs::path mp = manifest_path(job);
    std::ifstream in(mp, std::ios::binary);
    if (!in) return false;
    const json m = json::parse(in);
    if (m.at("fingerprint") != fingerprint.to_json()) return false;
    for (const auto& o : m.at("outputs")) {
      const fs::path p = o.at("path").get<std::string>();
      if (!fs::exists(p) || hex64(hash_file(p)) != o.at("fnv1a64").get<std::string>()) return false;
    }
    if (previous) *previous = job_result_from_json(m.at("result"));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

void write_manifest(const BatchJob& job, const JobFingerprint& fingerprint, const JobResult& result) {
  json outputs = json::array();
  for (const auto& p : result.outputs) outputs.push_back({{"path", p}, {"fnv1a64", hex64(hash_file(p))}});
  const json m{{"whet_manifest", 1},
               {"job", job.name},
               {"fingerprint", fingerprint.to_json()},
               {"outputs", outputs},
               {"result", job_result_json(result)}};
  write_file_atomically(manifest_path(job), m.dump(2) + "\n");
}

}  // namespace

std::size_t BatchReport::count(JobStatus status) const {
  return static_cast<std::size_t>(
      std::count_if(jobs.begin(), jobs.end(), [&](const JobResult& r) { return r.status == status; }));
}

bool BatchReport::all_ok() const {
  return missing.empty() && std::all_of(jobs.begin(), jobs.end(), [](const JobResult& r) {
           return r.status == JobStatus::Succeeded || r.status == JobStatus::UpToDate;
         });
}

BatchReport run_batch(const BatchFile& batch, const StepTable& steps, const BatchRunOptions& options) {
  if (options.workers < 0) throw InvalidInput("workers must be >= 0, got " + std::to_string(options.workers));
  if (options.threads_per_job < 0)
    throw InvalidInput("threads per job must be >= 0, got " + std::to_string(options.threads_per_job));
  if (options.shard.n < 1 || options.shard.k < 1 || options.shard.k > options.shard.n)
    throw InvalidInput("bad shard " + shard_text(options.shard));
  const auto t0 = Clock::now();
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  std::vector<const BatchJob*> selected;
  for (const auto& j : batch.jobs)
    if (options.shard.contains(j.index)) selected.push_back(&j);

  BatchReport report;
  report.batch_file = batch.file.string();
  report.batch_hash = hex64(batch.content_hash);
  report.total_jobs = batch.jobs.size();
  report.shards = {shard_text(options.shard)};
  const int workers = std::max(1, std::min<int>(options.workers > 0 ? options.workers : cores,
                                                static_cast<int>(std::max<std::size_t>(1, selected.size()))));
  report.workers = workers;
  report.threads_per_job = options.threads_per_job > 0 ? options.threads_per_job : std::max(1, cores / workers);

  JobContext context;
  context.threads = report.threads_per_job;
  context.stop = options.stop;
  context.default_max_memory_mb =
      options.default_max_memory_mb > 0   ? options.default_max_memory_mb
      : options.default_max_memory_mb < 0 ? 0.0
                                          : 0.8 * physical_memory_mb() / workers;

  std::vector<JobResult> results(selected.size());
  std::vector<char> started(selected.size(), 0);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::size_t done = 0, failed = 0, running = 0;
  double ran_seconds = 0.0;
  std::size_t ran = 0;
  auto stopping = [&] { return options.stop && options.stop->load(); };

  auto emit = [&](BatchEvent::Kind kind, const BatchJob* job, const JobResult* result) {
    // Caller holds the mutex.
    if (!options.on_event) return;
    BatchEvent e;
    e.kind = kind;
    e.job = job;
    e.result = result;
    e.done = done;
    e.failed = failed;
    e.running = running;
    e.total = selected.size();
    e.elapsed_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (ran > 0) e.eta_seconds = ran_seconds / double(ran) * double(selected.size() - done) / double(workers);
    options.on_event(e);
  };

  auto worker = [&] {
    for (;;) {
      if (stopping()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= selected.size()) return;
      const BatchJob& job = *selected[i];
      {
        std::lock_guard<std::mutex> lock(mutex);
        started[i] = 1;
        ++running;
        emit(BatchEvent::Kind::Started, &job, nullptr);
      }
      JobResult result;
      bool skipped = false;
      std::optional<JobFingerprint> fingerprint;
      if (job.valid()) {
        try {
          fingerprint = job_fingerprint(job);
        } catch (const std::exception&) {
          // An unreadable input: run_job reports it with the reader's message.
        }
      }
      if (options.resume && fingerprint && job_up_to_date(job, *fingerprint, &result)) {
        result.index = job.index;
        result.name = job.name;
        result.status = JobStatus::UpToDate;
        skipped = true;
      } else {
        result = run_job(job, steps, context);
        if (result.status == JobStatus::Succeeded && fingerprint) {
          try {
            write_manifest(job, *fingerprint, result);
          } catch (const std::exception& e) {
            result.warnings.push_back(std::string("no resume manifest: ") + e.what());
          }
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      --running;
      ++done;
      if (result.status == JobStatus::Failed || result.status == JobStatus::Invalid) ++failed;
      if (!skipped && result.status == JobStatus::Succeeded) {
        ran_seconds += result.seconds;
        ++ran;
      }
      results[i] = std::move(result);
      emit(BatchEvent::Kind::Finished, &job, &results[i]);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  for (std::size_t i = 0; i < selected.size(); ++i)
    if (!started[i]) {
      results[i].index = selected[i]->index;
      results[i].name = selected[i]->name;
      results[i].status = selected[i]->valid() ? JobStatus::NotRun : JobStatus::Invalid;
      if (!selected[i]->valid())
        for (const auto& e : selected[i]->errors) results[i].error += (results[i].error.empty() ? "" : "; ") + e;
      else
        results[i].error = "not started: stopped before it ran";
    }
  report.jobs = std::move(results);
  report.interrupted = stopping();
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return report;
}

nlohmann::json batch_report_json(const BatchReport& r) {
  json jobs = json::array();
  double peak = 0.0;
  for (const auto& j : r.jobs) {
    jobs.push_back(job_result_json(j));
    peak = std::max(peak, j.peak_rss_mb);
  }
  json summary{{"jobs", r.jobs.size()}, {"peak_rss_mb", peak}, {"missing", r.missing}};
  for (JobStatus s : {JobStatus::Succeeded, JobStatus::Failed, JobStatus::Invalid, JobStatus::UpToDate,
                      JobStatus::Interrupted, JobStatus::NotRun})
    summary[job_status_name(s)] = r.count(s);
  summary["all_ok"] = r.all_ok();
  return json{{"whet_batch_report", 1},
              {"batch", {{"file", r.batch_file}, {"fnv1a64", r.batch_hash}, {"total_jobs", r.total_jobs}}},
              {"shards", r.shards},
              {"workers", r.workers},
              {"threads_per_job", r.threads_per_job},
              {"interrupted", r.interrupted},
              {"seconds", r.seconds},
              {"peak_memory", "ru_maxrss of the whole process at the end of each job (MiB)"},
              {"summary", summary},
              {"jobs", jobs}};
}

BatchReport batch_report_from_json(const nlohmann::json& j) {
  BatchReport r;
  try {
    if (!j.is_object() || j.value("whet_batch_report", 0) != 1)
      throw InvalidInput("not a whet batch report (no \"whet_batch_report\": 1)");
    const json& b = j.at("batch");
    r.batch_file = b.at("file").get<std::string>();
    r.batch_hash = b.at("fnv1a64").get<std::string>();
    r.total_jobs = b.at("total_jobs").get<std::size_t>();
    r.shards = j.at("shards").get<std::vector<std::string>>();
    r.workers = j.value("workers", 0);
    r.threads_per_job = j.value("threads_per_job", 0);
    r.interrupted = j.value("interrupted", false);
    r.seconds = j.value("seconds", 0.0);
    if (j.contains("summary")) r.missing = j.at("summary").value("missing", std::vector<std::size_t>{});
    for (const auto& job : j.at("jobs")) r.jobs.push_back(job_result_from_json(job));
  } catch (const json::exception& e) {
    throw InvalidInput(std::string("batch report: ") + e.what());
  }
  return r;
}

std::string batch_report_csv(const BatchReport& r) {
  static const std::vector<std::string> step_cols = {"load", "isosurface", "sample", "recover", "compare", "write"};
  static const std::vector<std::string> figures = {"e_mean", "hausdorff", "normal_err_deg", "recall_strict",
                                                   "precision_10", "f1"};
  std::ostringstream out;
  out << "index,name,status,seconds";
  for (const auto& s : step_cols) out << ',' << s << "_s";
  out << ",input_triangles,output_triangles,peak_rss_mb";
  for (const auto& f : figures) out << ',' << f;
  out << ",error\n";
  for (const auto& j : r.jobs) {
    out << j.index << ',' << csv_field(j.name) << ',' << job_status_name(j.status) << ',' << csv_number(j.seconds);
    for (const auto& s : step_cols) {
      out << ',';
      for (const auto& rec : j.steps)
        if (rec.name == s) out << csv_number(rec.seconds);
    }
    out << ',' << j.input_triangles << ',' << j.output_triangles << ',' << csv_number(j.peak_rss_mb);
    for (const auto& f : figures) {
      out << ',';
      if (j.compare.is_object() && j.compare.contains(f) && j.compare.at(f).is_number())
        out << csv_number(j.compare.at(f).get<double>());
    }
    out << ',' << csv_field(j.error) << '\n';
  }
  return out.str();
}

void write_batch_report(const std::filesystem::path& path, const BatchReport& report) {
  fs::path csv = path;
  if (lower_extension(path) == ".json")
    csv.replace_extension(".csv");
  else
    csv += ".csv";
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  write_file_atomically(path, batch_report_json(report).dump(2) + "\n");
  write_file_atomically(csv, batch_report_csv(report));
}

BatchReport read_batch_report(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), 0, "cannot open the batch report");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 2e4444
    throw IoError(path.string(), 0, std::string("invalid JSON: ") + e.what());
  }
  try {
    return batch_report_from_json(j);
  } catch (const InvalidInput& e) {
    throw IoError(path.string(), 0, e.what());
  }
}

BatchReport merge_batch_reports(const std::vector<BatchReport>& reports) {
  if (reports.empty()) throw InvalidInput("merge: no reports given");
  BatchReport m;
  m.batch_file = reports.front().batch_file;
  m.batch_hash = reports.front().batch_hash;
  m.total_jobs = reports.front().total_jobs;
  m.workers = reports.front().workers;
  m.threads_per_job = reports.front().threads_per_job;
  std::map<std::size_t, std::size_t> owner;  // job index -> report position
  for (std::size_t r = 0; r < reports.size(); ++r) {
    const auto& rep = reports[r];
    if (rep.batch_hash != m.batch_hash || rep.total_jobs != m.total_jobs)
      throw InvalidInput("merge: report " + std::to_string(r + 1) + " is of another batch file (" + rep.batch_file +
                         ", hash " + rep.batch_hash + ") than report 1 (" + m.batch_file + ", hash " + m.batch_hash + ")");
    m.shards.insert(m.shards.end(), rep.shards.begin(), rep.shards.end());
    m.interrupted = m.interrupted || rep.interrupted;
    m.seconds = std::max(m.seconds, rep.seconds);
    for (const auto& j : rep.jobs) {
      if (j.index >= m.total_jobs)
        throw InvalidInput("merge: report " + std::to_string(r + 1) + " has job index " + std::to_string(j.index) +
                           " beyond the batch's " + std::to_string(m.total_jobs) + " jobs");
      const auto [it, fresh] = owner.emplace(j.index, r);
      if (!fresh)
        throw InvalidInput("merge: job " + std::to_string(j.index) + " (\"" + j.name + "\") is in reports " +
                           std::to_string(it->second + 1) + " and " + std::to_string(r + 1) +
                           ": the shards overlap");
      m.jobs.push_back(j);
    }
  }
  std::sort(m.jobs.begin(), m.jobs.end(), [](const JobResult& a, const JobResult& b) { return a.index < b.index; });
  for (std::size_t i = 0; i < m.total_jobs; ++i)
    if (!owner.count(i)) m.missing.push_back(i);
  return m;
}

StopOnSignals::StopOnSignals() {
  if (g_installed.fetch_add(1) != 0) {
    g_installed.fetch_sub(1);
    throw std::logic_error("StopOnSignals: already installed");
  }
  g_stop.store(false);
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // the handler itself hands a second signal to the previous handler
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  g_installed.fetch_sub(1);
}

const std::atomic<bool>* StopOnSignals::flag() const { return &g_stop; }
int StopOnSignals::signal_number() const { return static_cast<int>(g_signal); }

}  // namespace whet
