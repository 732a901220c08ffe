#pragma once
// The scheduler of `whet batch`: runs the jobs of a batch file (io/batch_format.h) on N
// worker threads, each job through run_job (io/batch_steps.h); a job's own parallel parts
// get cores / N threads so the machine is not oversubscribed. Also: deterministic shards
// (--shard K/N), resume manifests (--resume), a clean stop on SIGINT/SIGTERM, progress
// output, and the batch report (JSON + CSV) with its merge. Format: docs/batch-format.md.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/batch_format.h"
#include "io/batch_steps.h"

namespace whet {

/// Shard K of N (1 <= K <= N): the jobs whose 0-based index i has i % N == K - 1.
struct Shard {
  int k = 1, n = 1;
  bool contains(std::size_t index) const { return static_cast<int>(index % static_cast<std::size_t>(n)) == k - 1; }
  bool whole() const { return n == 1; }
};

/// Parses "K/N" (both positive integers, K <= N). Throws InvalidInput naming the text.
Shard parse_shard(const std::string& text);

/// The manifest written next to a job's mesh output once every output is written:
/// `MESH.whet-manifest.json` (e.g. `out/part.ply.whet-manifest.json`).
std::filesystem::path manifest_path(const BatchJob& job);

/// What a job's result depends on: FNV-1a 64 hashes of every input file (the input, a
/// volume's sidecar/raw file, a scene's mesh files, the ground truth) and of the job's
/// definition (input kind and path, steps, merged options, outputs). Throws IoError when
/// an input cannot be read.
struct JobFingerprint {
  std::vector<std::pair<std::string, std::string>> inputs;  ///< (path, hex hash)
  std::string definition;                                   ///< hex hash
  nlohmann::json to_json() const;
  friend bool operator==(const JobFingerprint&, const JobFingerprint&) = default;
};
JobFingerprint job_fingerprint(const BatchJob& job);

/// True when the job's manifest exists, records `fingerprint` and every output it lists
/// exists with the recorded hash; then `previous` (may be null) receives the result the
/// manifest recorded. Never throws (a broken manifest is "not up to date").
bool job_up_to_date(const BatchJob& job, const JobFingerprint& fingerprint, JobResult* previous);

/// Events for progress output; called from worker threads under a lock (one at a time).
struct BatchEvent {
  enum class Kind { Started, Finished } kind = Kind::Started;
  const JobResult* result = nullptr;  ///< Finished only
  const BatchJob* job = nullptr;
  std::size_t done = 0, failed = 0, running = 0, total = 0;  ///< counts after the event
  double elapsed_seconds = 0.0;
  double eta_seconds = -1.0;  ///< < 0 when unknown
};

struct BatchRunOptions {
  /// Worker threads running jobs at the same time; 0 = std::thread::hardware_concurrency().
  int workers = 0;
  /// Threads per job (sampling, compare, recognition); 0 = max(1, cores / workers).
  int threads_per_job = 0;
  Shard shard;
  bool resume = false;
  /// Default memory limit per job, MiB, for jobs without limits.max_memory_mb; 0 = 80 %
  /// of physical memory divided by the workers; < 0 = none.
  double default_max_memory_mb = 0.0;
  /// Set to true (e.g. from a signal handler, see StopOnSignals) to stop: jobs not
  /// started are NotRun, running jobs stop at their next safe point. May be null.
  const std::atomic<bool>* stop = nullptr;
  /// Progress callback; may be empty.
  std::function<void(const BatchEvent&)> on_event;
};

/// The report of a run (or of merged shard runs).
struct BatchReport {
  std::string batch_file;
  std::string batch_hash;  ///< hex FNV-1a 64 of the batch file
  std::size_t total_jobs = 0;  ///< jobs in the batch file (all shards)
  std::vector<std::string> shards;  ///< "K/N" of each run merged here
  int workers = 0, threads_per_job = 0;
  bool interrupted = false;
  double seconds = 0.0;
  std::vector<JobResult> jobs;  ///< the jobs of the shard(s), by index
  /// Merged reports only: indices of jobs no merged report covers.
  std::vector<std::size_t> missing;

  std::size_t count(JobStatus status) const;
  /// Every job ok (Succeeded or UpToDate) and none missing.
  bool all_ok() const;
};

/// Runs the jobs of `batch` in `options.shard` on a pool of workers and returns the
/// report (jobs in index order). Never throws for a job's failure; throws InvalidInput
/// for bad options (workers < 0, a bad shard).
BatchReport run_batch(const BatchFile& batch, const StepTable& steps, const BatchRunOptions& options = {});

/// The report as JSON (`{"batch": ..., "summary": {...}, "jobs": [...]}`) and back
/// (throws InvalidInput naming the bad member).
nlohmann::json batch_report_json(const BatchReport& report);
BatchReport batch_report_from_json(const nlohmann::json& json);
/// One line per job: index,name,status,seconds,per-step seconds,triangles,peak memory,
/// main compare figures,error (RFC 4180 quoting).
std::string batch_report_csv(const BatchReport& report);

/// Writes `path` (JSON) and the CSV summary beside it (same name, .csv), atomically.
/// Throws IoError.
void write_batch_report(const std::filesystem::path& path, const BatchReport& report);
/// Reads a report written by write_batch_report. Throws IoError naming the file.
BatchReport read_batch_report(const std::filesystem::path& path);

/// Merges shard reports of one batch file: every report must have the same batch hash
/// and total, and no job may appear twice (the shards are disjoint). Jobs come out in
/// index order; report.missing lists the indices no report covers. Throws InvalidInput
/// naming the conflicting reports (by position, 1-based) for an empty list, different
/// batch files, or a job in two reports.
BatchReport merge_batch_reports(const std::vector<BatchReport>& reports);

/// While alive, SIGINT and SIGTERM set `flag()` instead of killing the process (a second
/// signal kills it as usual). Restores the previous handlers on destruction. One at a
/// time per process.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
  const std::atomic<bool>* flag() const;
  /// The signal that set the flag (0 when none).
  int signal_number() const;
};

}  // namespace whet
