// One job of a batch: load, steps, atomic outputs (io/batch_steps.h).
#include "io/batch_steps.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <new>

#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "io/model_io.h"
#include "io/volume_io.h"
#include "kernel/errors.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/quality_metrics.h"
#include "kernel/signed_distance.h"
#include "kernel/surface_nets.h"

namespace whet {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::size_t face_count(const JobState& s) {
  return s.complex ? static_cast<std::size_t>(s.complex->num_faces()) : 0;
}

Encoding encoding_from_option(const json& write) {
  const std::string e = write.value("encoding", std::string("binary"));
  if (e == "ascii") return Encoding::Ascii;
  if (e == "binary-be") return Encoding::BinaryBigEndian;
  return Encoding::BinaryLittleEndian;
}

void load_input(JobState& s) {
  const BatchJob& job = *s.job;
  if (job.input_kind == BatchInputKind::Volume) {
    std::error_code ec;
    const auto bytes = fs::file_size(job.input, ec);
    // A volume of 1-byte values becomes 8-byte doubles: the worst-case expansion.
    if (!ec) s.guard_memory(8.0 * static_cast<double>(bytes), "reading volume " + job.input.string());
    s.volume = read_volume(job.input);
    s.guard_memory(8.0 * static_cast<double>(s.volume->spec.num_nodes()), "the volume's values");
    return;
  }
  LoadOptions lo;
  const json& load = job.section("load");
  if (load.contains("weld_tolerance_rel")) lo.weld_tolerance_rel = load.at("weld_tolerance_rel").get<double>();
  LoadedModel model = load_model(job.input, lo);
  if (model.empty())
    throw InvalidInput(job.input.string() + ": the scene has no mesh (implicit-only); it cannot be loaded as a mesh");
  s.guard_triangles(static_cast<std::size_t>(model.complex.num_faces()), "the input");
  s.complex = std::move(model.complex);
  s.materials = std::move(model.materials);
  s.scene = std::move(model.scene);
  s.warnings.insert(s.warnings.end(), model.warnings.begin(), model.warnings.end());
}

// Marching cubes (or surface nets, `method` "surface-nets") of a grid and the new current
// mesh; returns the extractor's report as JSON.
json extract(JobState& s, const ScalarGrid& grid, double iso, bool close_at_border, const std::string& method) {
  // Edge-id maps and the output soup: a few words per node at most.
  s.guard_memory(24.0 * static_cast<double>(grid.spec.num_nodes()), method == "surface-nets" ? "surface nets" : "marching cubes");
  json figures;
  MeshSoup soup;
  if (method == "surface-nets") {
    SurfaceNetsOptions so;
    so.close_at_border = close_at_border;
    SurfaceNetsReport r;
    soup = surface_nets(grid, iso, so, &r);
    figures = json{{"crossed_edges", r.crossed_edges},
                   {"ambiguous_faces", r.ambiguous_faces},
                   {"split_cells", r.split_cells},
                   {"doubled_links", r.doubled_links},
                   {"triangles", r.triangles}};
  } else {
    MarchingCubesOptions mo;
    mo.close_at_border = close_at_border;
    MarchingCubesReport r;
    soup = marching_cubes(grid, iso, mo, &r);
    figures = json{{"crossed_edges", r.crossed_edges}, {"ambiguous_faces", r.ambiguous_faces}, {"triangles", r.triangles}};
  }
  if (soup.triangles.empty())
    throw InvalidInput("no surface at iso-value " + json(iso).dump() + ": every node is on the same side");
  s.guard_triangles(soup.triangles.size(), "the iso-surface");
  s.check_cancelled();
  PatchComplex c = PatchComplex::from_soup(soup);
  if (s.job->output_intermediate) s.intermediate = c;
  s.complex = std::move(c);
  figures["grid_dims"] = grid.spec.dims;
  figures["spacing"] = grid.spec.spacing;
  figures["method"] = method;
  return figures;
}

json isosurface_step(JobState& s, const json& o) {
  if (!s.volume) throw InvalidInput("\"isosurface\" needs a volume input");
  double iso = o.value("iso", 0.0);
  ScalarGrid grid = std::move(*s.volume);
  s.volume.reset();
  if (o.value("inside", std::string("below")) == "above") {
    // Density fields are inside where the value is high; marching_cubes is inside below.
    for (double& v : grid.values) v = -v;
    iso = -iso;
  }
  json out = extract(s, grid, iso, o.value("close_at_border", true), o.value("method", std::string("mc")));
  out["iso"] = o.value("iso", 0.0);
  return out;
}

json sample_step(JobState& s, const json& o) {
  if (!s.complex) throw InvalidInput("\"sample\" needs a mesh");
  MeshSoup soup = s.complex->to_soup();
  const BoundingBox box = bounding_box(soup);
  const GridSpec spec = grid_for_bounds(box.min, box.max, o.value("cells", 64), o.value("margin_cells", 2));
  // Distances, closest-triangle ids, signs and the propagation queues.
  s.guard_memory(40.0 * static_cast<double>(spec.num_nodes()), "sampling on a grid of " +
                                                                   std::to_string(spec.num_nodes()) + " nodes");
  SignedDistanceOptions so;
  so.band_cells = o.value("band_cells", 3.0);
  so.sign_band_cells = std::min(so.sign_band_cells, so.band_cells);
  so.threads = s.context->threads;
  SignedDistanceReport sr;
  ScalarGrid grid = signed_distance_grid(soup, spec, so, &sr);
  s.check_cancelled();
  s.input_soup = std::move(soup);
  const double iso = o.value("iso", 0.0);
  json out = extract(s, grid, iso, true, o.value("method", std::string("mc")));
  out["iso"] = iso;
  out["sdf_seconds"] = sr.seconds;
  return out;
}

MeshSoup read_ground_truth(const fs::path& path) {
  if (is_scene_path(path)) {
    LoadedModel m = load_model(path);
    if (m.empty()) throw InvalidInput(path.string() + ": the ground-truth scene has no mesh");
    return m.complex.to_soup();
  }
  return read_mesh(path);
}

json compare_step(JobState& s, const json& o) {
  if (!s.complex) throw InvalidInput("\"compare\" needs a mesh");
  MeshSoup gt;
  std::string source;
  if (s.job->ground_truth) {
    gt = read_ground_truth(*s.job->ground_truth);
    source = s.job->ground_truth->string();
  } else if (s.scene && s.scene->ground_truth.mesh) {
    gt = read_mesh(*s.scene->ground_truth.mesh);
    source = s.scene->ground_truth.mesh->string();
  } else if (s.input_soup) {
    gt = *s.input_soup;
    source = "input";
  } else {
    throw InvalidInput("\"compare\" has no ground truth: give the job a \"ground_truth\"");
  }
  s.check_cancelled();
  QualityOptions q;
  q.samples = o.value("samples", std::size_t{100000});
  q.seed = o.value("seed", q.seed);
  q.count_self_intersections = o.value("self_intersections", true);
  q.feature_angle_deg = o.value("feature_angle_deg", q.feature_angle_deg);
  q.sharp_cos = o.value("sharp_cos", q.sharp_cos);
  q.threads = static_cast<unsigned>(std::max(1, s.context->threads));
  const QualityReport r = compare_quality(s.complex->to_soup(), gt, q);
  json out = json::parse(quality_report_json(r));
  out["ground_truth"] = source;
  return out;
}

// Writes a mesh output atomically; records every file it created in `written`.
void write_mesh_output(const fs::path& path, const PatchComplex& c, const JobState& s, std::vector<fs::path>& written,
                       std::vector<std::string>& warnings) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  SaveOptions so;
  so.write.encoding = encoding_from_option(s.job->section("write"));
  so.materials = s.materials;
  const auto w = save_model(path, c, so);
  written.push_back(path);
  for (const auto& side : sidecar_outputs(path)) written.push_back(side);
  warnings.insert(warnings.end(), w.begin(), w.end());
}

}  // namespace

void JobState::check_cancelled() const {
  if (context && context->stop && context->stop->load(std::memory_order_relaxed)) throw JobCancelled();
}

double JobState::memory_limit_bytes() const {
  const json& limits = job ? job->section("limits") : json::object();
  const double mb = limits.contains("max_memory_mb") ? limits.at("max_memory_mb").get<double>()
                                                     : (context ? context->default_max_memory_mb : 0.0);
  return mb > 0 ? mb * 1024.0 * 1024.0 : 0.0;
}

void JobState::guard_memory(double bytes, const std::string& what) const {
  const double limit = memory_limit_bytes();
  if (limit > 0 && bytes > limit) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " needs about %.0f MiB, above the limit of %.0f MiB (limits.max_memory_mb)",
                  bytes / 1048576.0, limit / 1048576.0);
    throw MemoryGuardError(what + buf);
  }
}

void JobState::guard_triangles(std::size_t triangles, const std::string& what) const {
  const json& limits = job ? job->section("limits") : json::object();
  if (!limits.contains("max_triangles")) return;
  const auto max = limits.at("max_triangles").get<std::size_t>();
  if (triangles > max)
    throw MemoryGuardError(what + " has " + std::to_string(triangles) + " triangles, above limits.max_triangles = " +
                           std::to_string(max));
}

StepTable standard_steps() {
  StepTable t;
  t["isosurface"] = isosurface_step;
  t["sample"] = sample_step;
  t["compare"] = compare_step;
  return t;
}

std::string job_status_name(JobStatus status) {
  switch (status) {
    case JobStatus::Succeeded: return "succeeded";
    case JobStatus::Failed: return "failed";
    case JobStatus::Invalid: return "invalid";
    case JobStatus::UpToDate: return "up_to_date";
    case JobStatus::Interrupted: return "interrupted";
    case JobStatus::NotRun: return "not_run";
  }
  return "not_run";
}

JobStatus job_status_from_name(const std::string& name) {
  for (JobStatus s : {JobStatus::Succeeded, JobStatus::Failed, JobStatus::Invalid, JobStatus::UpToDate,
                      JobStatus::Interrupted, JobStatus::NotRun})
    if (job_status_name(s) == name) return s;
  throw InvalidInput("unknown job status \"" + name + "\"");
}

double process_peak_rss_mb() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: KiB
}

JobResult run_job(const BatchJob& job, const StepTable& steps, const JobContext& context) {
  JobResult res;
  res.index = job.index;
  res.name = job.name;
  if (!job.valid()) {
    res.status = JobStatus::Invalid;
    for (const auto& e : job.errors) res.error += (res.error.empty() ? "" : "; ") + e;
    return res;
  }
  const auto t_job = Clock::now();
  JobState s;
  s.job = &job;
  s.context = &context;
  std::string current = "load";
  std::vector<fs::path> written;
  try {
    s.check_cancelled();
    auto t = Clock::now();
    load_input(s);
    res.steps.push_back({"load", seconds_since(t), face_count(s), json::object()});
    res.input_triangles = face_count(s);
    for (const auto& name : job.steps) {
      current = name;
      s.check_cancelled();
      const auto it = steps.find(name);
      if (it == steps.end()) throw InvalidInput("this program has no step \"" + name + "\"");
      t = Clock::now();
      json figures = it->second(s, job.section(name));
      if (!figures.is_object()) figures = json::object();
      res.steps.push_back({name, seconds_since(t), face_count(s), figures});
      if (name == "compare") res.compare = figures;
    }
    current = "write";
    if (!s.complex) throw InvalidInput("the job produced no mesh to write");
    // Last safe point: once writing starts the job finishes it.
    s.check_cancelled();
    t = Clock::now();
    if (job.output_intermediate && s.intermediate)
      write_mesh_output(*job.output_intermediate, *s.intermediate, s, written, res.warnings);
    write_mesh_output(job.output_mesh, *s.complex, s, written, res.warnings);
    res.output_triangles = face_count(s);
    res.steps.push_back({"write", seconds_since(t), face_count(s), json::object()});
    res.status = JobStatus::Succeeded;
    res.warnings.insert(res.warnings.begin(), s.warnings.begin(), s.warnings.end());
    for (const auto& p : written) res.outputs.push_back(p.string());
    res.seconds = seconds_since(t_job);
    res.peak_rss_mb = process_peak_rss_mb();
    if (job.output_report) {
      res.outputs.push_back(job.output_report->string());
      std::error_code ec;
      if (job.output_report->has_parent_path()) fs::create_directories(job.output_report->parent_path(), ec);
      write_file_atomically(*job.output_report, job_result_json(res).dump(2) + "\n");
      written.push_back(*job.output_report);
    }
    return res;
  } catch (const JobCancelled&) {
    res.status = JobStatus::Interrupted;
    res.error = current + ": interrupted by a stop request";
  } catch (const MemoryGuardError& e) {
    res.status = JobStatus::Failed;
    res.error = current + ": memory guard: " + e.what();
  } catch (const std::bad_alloc&) {
    res.status = JobStatus::Failed;
    res.error = current + ": out of memory";
  } catch (const std::exception& e) {
    res.status = JobStatus::Failed;
    res.error = current + ": " + e.what();
  }
  // A job that failed while writing leaves none of its outputs behind.
  for (const auto& p : written) {
    std::error_code ec;
    fs::remove(p, ec);
  }
  res.outputs.clear();
  res.seconds = seconds_since(t_job);
  res.peak_rss_mb = process_peak_rss_mb();
  res.warnings.insert(res.warnings.begin(), s.warnings.begin(), s.warnings.end());
  return res;
}

nlohmann::json job_result_json(const JobResult& r) {
  json steps = json::array();
  for (const auto& s : r.steps)
    steps.push_back({{"name", s.name}, {"seconds", s.seconds}, {"triangles", s.triangles}, {"figures", s.figures}});
  return json{{"index", r.index},
              {"name", r.name},
              {"status", job_status_name(r.status)},
              {"error", r.error},
              {"seconds", r.seconds},
              {"input_triangles", r.input_triangles},
              {"output_triangles", r.output_triangles},
              {"peak_rss_mb", r.peak_rss_mb},
              {"steps", steps},
              {"outputs", r.outputs},
              {"warnings", r.warnings},
              {"compare", r.compare}};
}

JobResult job_result_from_json(const nlohmann::json& j) {
  auto need = [&](const char* key) -> const json& {
    if (!j.is_object() || !j.contains(key)) throw InvalidInput(std::string("job result: missing member \"") + key + "\"");
    return j.at(key);
  };
  JobResult r;
  try {
    r.index = need("index").get<std::size_t>();
    r.name = need("name").get<std::string>();
    r.status = job_status_from_name(need("status").get<std::string>());
    r.error = j.value("error", std::string());
    r.seconds = j.value("seconds", 0.0);
    r.input_triangles = j.value("input_triangles", std::size_t{0});
    r.output_triangles = j.value("output_triangles", std::size_t{0});
    r.peak_rss_mb = j.value("peak_rss_mb", 0.0);
    if (j.contains("steps"))
      for (const auto& s : j.at("steps"))
        r.steps.push_back({s.at("name").get<std::string>(), s.value("seconds", 0.0), s.value("triangles", std::size_t{0}),
                           s.value("figures", json::object())});
    r.outputs = j.value("outputs", std::vector<std::string>{});
    r.warnings = j.value("warnings", std::vector<std::string>{});
    r.compare = j.value("compare", json());
  } catch (const json::exception& e) {
    throw InvalidInput(std::string("job result: ") + e.what());
  }
  return r;
}

}  // namespace whet
