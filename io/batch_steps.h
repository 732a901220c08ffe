#pragma once
// Running one job of a batch file (io/batch_format.h): load the input, run its steps in
// order, write its outputs atomically. Steps are functions looked up by name in a
// StepTable, so this library (whet::io, which depends on the kernel only) provides the
// sampling and comparison steps, and the caller adds the `recover` step from
// whet::recover (the `whet batch` command does; see docs/api.md). Every step gets its
// section of the job's merged options.
//
// A job never throws: any failure (unreadable or malformed file, bad option value, an
// exception of a step, std::bad_alloc, the memory guard) becomes JobStatus::Failed with
// the error text, and no output of the job is written (outputs are kept in memory until
// every step has succeeded, then each file is written to a temporary and renamed).
#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/batch_format.h"
#include "io/scene.h"
#include "kernel/grid.h"
#include "kernel/patch_complex.h"

namespace whet {

/// Thrown (by JobState::check_cancelled) to abandon a job at a safe point after a stop
/// was requested (Ctrl-C). run_job turns it into JobStatus::Interrupted.
class JobCancelled : public std::runtime_error {
 public:
  JobCancelled() : std::runtime_error("interrupted") {}
};

/// Thrown by the memory guard before a step would exceed limits.max_memory_mb or
/// limits.max_triangles. The message says what was estimated.
class MemoryGuardError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the runner gives a job.
struct JobContext {
  /// Threads the job's own parallel parts may use (sampling, compare); >= 1.
  int threads = 1;
  /// When set and true, the job stops at its next safe point (between steps, and at the
  /// progress callbacks of long steps); a job that has started writing its outputs
  /// finishes them.
  const std::atomic<bool>* stop = nullptr;
  /// Memory limit in MiB when the job's options have none (0 = no limit).
  double default_max_memory_mb = 0.0;
};

/// The data a job carries from step to step.
struct JobState {
  const BatchJob* job = nullptr;
  const JobContext* context = nullptr;
  std::optional<ScalarGrid> volume;       ///< a volume input, until `isosurface`
  std::optional<PatchComplex> complex;    ///< the current mesh
  std::vector<MaterialSpec> materials;    ///< for the OBJ .mtl of the outputs
  std::optional<Scene> scene;             ///< a scene input
  std::optional<MeshSoup> input_soup;     ///< the mesh a `sample` step sampled (its ground truth)
  std::optional<PatchComplex> intermediate;  ///< the mesh after isosurface/sample (when written)
  std::vector<std::string> warnings;

  /// Throws JobCancelled when a stop was requested.
  void check_cancelled() const;
  /// The memory limit of the job in bytes (limits.max_memory_mb, else the context's
  /// default; 0 = none).
  double memory_limit_bytes() const;
  /// Throws MemoryGuardError when `bytes` (an estimate of what `what` needs) exceeds the
  /// limit.
  void guard_memory(double bytes, const std::string& what) const;
  /// Throws MemoryGuardError when `triangles` exceeds limits.max_triangles.
  void guard_triangles(std::size_t triangles, const std::string& what) const;
};

/// A step: reads and updates the state; `options` is the job's section for the step
/// (an empty object when absent). Returns figures for the report (an object; may be
/// empty). Throws on failure.
using StepFunction = std::function<nlohmann::json(JobState& state, const nlohmann::json& options)>;
using StepTable = std::map<std::string, StepFunction>;

/// The steps of this library: "isosurface" (marching cubes of a volume input; options
/// iso, inside below|above, close_at_border, method mc|surface-nets), "sample" (signed
/// distance of the mesh on a grid of `cells` cells along the longest side, then marching
/// cubes or surface nets: the feature-insensitive sampling of the paper; options cells,
/// margin_cells, band_cells, iso, method mc|surface-nets) and "compare" (kernel/quality_metrics.h against the ground truth: the job's
/// `ground_truth`, else the scene's ground-truth mesh, else the mesh that `sample`
/// sampled; options samples, seed, self_intersections, feature_angle_deg, sharp_cos).
StepTable standard_steps();

enum class JobStatus {
  Succeeded,    ///< every step ran, every output written
  Failed,       ///< a step or the loading failed; nothing written
  Invalid,      ///< rejected by validation; never ran
  UpToDate,     ///< skipped by --resume: outputs and manifest match
  Interrupted,  ///< abandoned after a stop request; nothing written
  NotRun        ///< not started before a stop request
};
/// "succeeded", "failed", "invalid", "up_to_date", "interrupted", "not_run".
std::string job_status_name(JobStatus status);
/// The inverse; throws InvalidInput for an unknown name.
JobStatus job_status_from_name(const std::string& name);

/// Timing and size of one step ("load", a step name, or "write").
struct StepRecord {
  std::string name;
  double seconds = 0.0;
  std::size_t triangles = 0;  ///< triangles of the mesh after the step (0: none yet)
  nlohmann::json figures = nlohmann::json::object();  ///< what the step returned
};

/// The outcome of one job.
struct JobResult {
  std::size_t index = 0;
  std::string name;
  JobStatus status = JobStatus::NotRun;
  std::string error;  ///< empty unless Failed / Invalid / Interrupted
  std::vector<StepRecord> steps;
  double seconds = 0.0;  ///< wall clock of the whole job
  std::size_t input_triangles = 0, output_triangles = 0;
  /// ru_maxrss of the whole process when the job ended, MiB (a process-wide peak: with
  /// several workers it includes the other jobs running at the same time).
  double peak_rss_mb = 0.0;
  std::vector<std::string> outputs;   ///< files written (or found up to date)
  std::vector<std::string> warnings;
  nlohmann::json compare;  ///< the compare figures (null without a compare step)
};

/// Runs one job: loads the input (record "load"), runs each step from `steps` (a step
/// name missing from the table fails the job), writes the outputs (record "write") and
/// the job's report file when outputs.report is set. Never throws (see the file comment).
/// An invalid job gives JobStatus::Invalid with its validation errors.
JobResult run_job(const BatchJob& job, const StepTable& steps, const JobContext& context);

/// The result as JSON (the per-job entry of the batch report) and back. from_json throws
/// InvalidInput naming the missing/bad member.
nlohmann::json job_result_json(const JobResult& result);
JobResult job_result_from_json(const nlohmann::json& json);

/// Peak resident set size of this process (getrusage ru_maxrss), MiB.
double process_peak_rss_mb();

}  // namespace whet
