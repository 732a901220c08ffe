#pragma once
// The JSON batch format of `whet batch` (docs/batch-format.md, schema
// docs/batch.schema.json): a version, default options and a list of jobs; each job names
// its input (mesh, scene or volume), its steps (`isosurface` or `sample`, `recover`,
// `compare`), options that override the defaults, and its outputs. Paths are relative to
// the batch file's folder.
//
// Validation covers the whole file before any job runs. Errors that concern the file as
// a whole (JSON syntax, version, defaults, duplicate job names or output paths) throw;
// errors inside one job are collected on that job (BatchJob::errors), every one with the
// JSON pointer of the offending value: `/jobs/3/steps/1: unknown step "recovr"`. Such a
// job is reported as invalid and never runs; the other jobs are not affected.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace whet {

/// The only batch format version this build reads.
inline constexpr int kBatchVersion = 1;

/// What a job's input file is. Inferred from the extension (.obj .off .ply .stl: mesh;
/// .json: scene; .vtk .npy .raw: volume) or given explicitly ({"volume": "f.json"}).
enum class BatchInputKind { Mesh, Scene, Volume };

/// "mesh", "scene", "volume".
std::string batch_input_kind_name(BatchInputKind kind);

/// One job of a batch file, validated, with its effective options.
struct BatchJob {
  std::size_t index = 0;  ///< 0-based position in `jobs` (the shard key)
  std::string pointer;    ///< "/jobs/INDEX"
  std::string name;       ///< unique in the file
  BatchInputKind input_kind = BatchInputKind::Mesh;
  std::filesystem::path input;  ///< resolved against the batch file's folder
  /// Mesh (or scene) to compare against; resolved. Absent: see the `compare` step.
  std::optional<std::filesystem::path> ground_truth;
  std::vector<std::string> steps;  ///< in order, each one of batch_step_names()
  /// The defaults merged with the job's options (RFC 7386 merge patch): an object whose
  /// members are option sections ("load", "isosurface", "sample", "recover", "compare",
  /// "write", "limits"); each section is an object (possibly empty).
  nlohmann::json options = nlohmann::json::object();
  std::filesystem::path output_mesh;  ///< outputs.mesh, resolved
  std::optional<std::filesystem::path> output_intermediate;  ///< outputs.intermediate
  std::optional<std::filesystem::path> output_report;        ///< outputs.report (JSON)
  /// Validation errors, each "/json/pointer: message". Empty for a valid job.
  std::vector<std::string> errors;

  bool valid() const { return errors.empty(); }
  bool has_step(std::string_view step) const;
  /// The options of one section (an empty object when absent).
  const nlohmann::json& section(const std::string& name) const;
  /// Every file the job writes (mesh, intermediate, report), in that order.
  std::vector<std::filesystem::path> outputs() const;
};

/// A parsed, validated batch file.
struct BatchFile {
  std::filesystem::path file;  ///< the batch file (empty when parsed from memory)
  int version = kBatchVersion;
  nlohmann::json defaults = nlohmann::json::object();
  std::vector<BatchJob> jobs;
  std::uint64_t content_hash = 0;  ///< FNV-1a 64 of the file's bytes (0 from memory)

  /// Every job's errors, in job order.
  std::vector<std::string> errors() const;
  std::size_t num_invalid() const;
};

/// The step names a batch file may use, in canonical order: "isosurface", "sample",
/// "recover", "compare".
const std::vector<std::string>& batch_step_names();

/// Reads and validates a batch file. Throws IoError(file, line, ...) for a JSON syntax
/// error, IoError(file, 0, "/pointer: message") for a file-level error (not an object,
/// unknown top-level key, version, defaults, jobs not a non-empty array, a job that is
/// not an object or has no valid name, duplicate names, two jobs writing one file), and
/// IoError when the file cannot be read. Errors inside a job are kept on the job.
BatchFile load_batch(const std::filesystem::path& path);

/// Validates parsed JSON; `batch_file` names the file in errors and its folder is the
/// base of relative paths. Throws like load_batch().
BatchFile parse_batch(const nlohmann::json& json, const std::filesystem::path& batch_file);

/// Checks one options object (the `defaults` or a job's `options`) against the option
/// table; `pointer` prefixes the messages ("/defaults"). Returns the errors (empty when
/// fine): unknown section or key, wrong type, value out of range, unknown choice.
std::vector<std::string> check_batch_options(const nlohmann::json& options, const std::string& pointer);

// ---- content hashes (resume manifests, report identity) ----

inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

/// FNV-1a 64 of `bytes`, continuing from `hash` (pass the previous result to chain).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = kFnvOffset);
/// FNV-1a 64 of a file's bytes, read in chunks. Throws IoError when it cannot be read.
std::uint64_t hash_file(const std::filesystem::path& path);
/// 16 lower-case hex digits.
std::string hex64(std::uint64_t value);

}  // namespace whet
