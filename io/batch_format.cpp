// Parsing and whole-file validation of batch files (io/batch_format.h).
#include "io/batch_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "kernel/errors.h"

namespace whet {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// ---- the option table ----

enum class OptType { Number, Integer, Boolean, Choice };

struct OptionRule {
  OptType type = OptType::Number;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;  // exclusive bounds
  std::vector<std::string> choices;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

OptionRule number(double min = -kInf, double max = kInf, bool min_open = false, bool max_open = false) {
  return {OptType::Number, min, max, min_open, max_open, {}};
}
OptionRule integer(double min, double max = 1e9) { return {OptType::Integer, min, max, false, false, {}}; }
OptionRule boolean() { return {OptType::Boolean, -kInf, kInf, false, false, {}}; }
OptionRule choice(std::vector<std::string> c) { return {OptType::Choice, -kInf, kInf, false, false, std::move(c)}; }

using Section = std::map<std::string, OptionRule>;

const std::map<std::string, Section>& option_table() {
  static const std::map<std::string, Section> table = [] {
    std::map<std::string, Section> t;
    t["load"] = {{"weld_tolerance_rel", number(0.0, 1.0)}};
    t["isosurface"] = {{"iso", number()},
                       {"inside", choice({"below", "above"})},
                       {"close_at_border", boolean()},
                       {"method", choice({"mc", "surface-nets"})}};
    t["sample"] = {{"cells", integer(4, 2048)},
                   {"margin_cells", integer(0, 64)},
                   {"band_cells", number(1.0, 64.0)},
                   {"iso", number()},
                   {"method", choice({"mc", "surface-nets"})}};
    t["recover"] = {{"sigma_c_rel", number(0.0, kInf, true)},
                    {"sigma_s_rel", number(0.0, kInf, true)},
                    {"geometry_passes", integer(0)},
                    {"relaxation_passes", integer(0)},
                    {"relaxation_lambda", number(0.0, 1.0, true)},
                    {"rounds", integer(0)},
                    {"sharpen_passes", integer(0)},
                    {"final_sharpen_passes", integer(0)},
                    {"alpha", number(0.0, kInf, true)},
                    {"cap_min_angle_deg", number(90.0, 180.0, true, true)},
                    {"bisection_steps", integer(0, 64)},
                    {"min_area_rel", number(0.0)},
                    {"post_filter", choice({"automatic", "always", "never"})},
                    {"noise_threshold_deg", number(0.0)},
                    {"validate_each_step", boolean()},
                    {"plain_check_on_noisy_input", boolean()},
                    {"side_lock_full", number(0.0)},
                    {"side_lock_free", number(0.0)},
                    {"side_lock_cone_deg", number(0.0, 90.0, true)},
                    {"thin_wall_lock", number(0.0, 1.0)},
                    {"geometry_slide_cone_deg", number(0.0, 180.0, false, true)},
                    {"geometry_slide_keel_full_deg", number(0.0, 180.0)},
                    {"geometry_slide_keel_free_deg", number(0.0, 180.0)},
                    {"geometry_straddle_slide_deg", number(0.0, 41.0)},
                    {"geometry_straddle_wide_deg", number(0.0, 179.0)},
                    {"geometry_hold_turn_full_deg", number(0.0, 180.0)},
                    {"geometry_hold_turn_free_deg", number(0.0, 180.0)},
                    {"geometry_hold_check_deg", number(0.0, 180.0)},
                    {"geometry_hold_check_ratio", number(0.0)},
                    {"geometry_hold_gate_deg", number(0.0, 180.0)},
                    {"geometry_hold_gate_share", number(0.0, 1.0)},
                    {"keel_collapse_rel", number()},
                    {"keel_collapse_bent_rel", number(0.0)},
                    {"keel_collapse_fold_turn_deg", number(0.0, 180.0)},
                    {"keel_collapse_fold_recorded_deg", number(0.0, 180.0)},
                    {"keel_collapse_side_flat_deg", number(0.0, 90.0)},
                    {"edge_ring_passes", integer(-1e9)},
                    {"edge_ring_rings", integer(1)},
                    {"edge_ring_curved_full", number(0.0)},
                    {"edge_ring_curved_free", number(0.0)},
                    {"edge_ring_cone_deg", number(0.0, 180.0, true)},
                    {"rim_far_planes_move_rel", number(0.0)},
                    {"rim_far_planes_one_side", boolean()},
                    {"collapse_keeps_corners", boolean()},
                    {"collapse_pseudo_sharp_rel", number(0.0)},
                    {"collapse_corner_share", number(0.0, 1.0)},
                    {"collapse_needle_rel", number(0.0)},
                    {"sharpen_undo_junction_crossings", boolean()},
                    {"edge_ring_held_guard", boolean()},
                    {"geometry_hold_pool_min_points", integer(0)},
                    {"sharpen_held_own_side_deg", number(0.0, 180.0)},
                    {"sharpen_held_flat_deg", number(0.0, 180.0)},
                    {"keel_collapse_held_bent", boolean()},
                    {"keel_collapse_shared_point", integer(0, 2)},
                    {"slot_hold_share", number(0.0, 1.0)},
                    {"untangle_shared_point", boolean()},
                    {"fold_collapse_rel", number(0.0)},  // sf16
                    {"fold_collapse_wedge_deg", number(0.0, 90.0, true, true)},
                    {"edge_ring_held_inward", integer(0, 2)},  // ff16
                    {"keel_collapse_held_rings", integer(0, 16)},
                    {"keel_collapse_near_flat_deg", number(0.0, 90.0)},
                    {"final_slivers_shared_point", integer(0, 2)},  // sp16
                    {"final_collapse_shared_point", integer(0, 2)},
                    {"final_slivers_retry", boolean()},  // kw17
                    {"rim_cut_guard", boolean()},  // ca17
                    {"final_slivers_apex_rel", number(0.0)}};  // tg18
    t["recognition"] = {{"sigma_c_rel", number(0.0, kInf, true)},
                        {"sigma_s_rel", number(0.0, kInf, true)},
                        {"cos_theta", number(-1.0, 1.0, true, true)},
                        {"mollification_passes", integer(0)},
                        {"degenerate_min_angle_deg", number(0.0, 60.0)},
                        {"degenerate_max_angle_deg", number(60.0, 180.0)},
                        {"area_growth_tolerance", number(0.0)},
                        {"plain_check_passes", integer(0)},
                        {"split_feature_sides", boolean()},
                        {"feature_side_cos", number(-1.0, 1.0, true, true)}};
    t["compare"] = {{"samples", integer(1, 1e8)},
                    {"seed", integer(0, 9.007199254740992e15)},
                    {"self_intersections", boolean()},
                    {"feature_angle_deg", number(0.0, 180.0, true, true)},
                    {"sharp_cos", number(-1.0, 1.0, true, true)}};
    t["write"] = {{"encoding", choice({"ascii", "binary", "binary-be"})}};
    t["limits"] = {{"max_memory_mb", number(0.0, kInf, true)},
                   {"max_triangles", integer(1, 2e9)}};
    return t;
  }();
  return table;
}

std::string type_name(const json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return "integer";
  if (v.is_number_float()) return "number";
  return v.type_name();
}

std::string quote_json(const std::string& s) { return json(s).dump(); }

std::string join_keys(const std::map<std::string, OptionRule>& m) {
  std::string out;
  for (const auto& [k, r] : m) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string format_bound(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void check_value(const json& v, const OptionRule& rule, const std::string& ptr, std::vector<std::string>& errors) {
  switch (rule.type) {
    case OptType::Boolean:
      if (!v.is_boolean()) errors.push_back(ptr + ": expected a boolean, got " + type_name(v));
      return;
    case OptType::Choice: {
      if (!v.is_string()) {
        errors.push_back(ptr + ": expected a string, got " + type_name(v));
        return;
      }
      const auto s = v.get<std::string>();
      if (std::find(rule.choices.begin(), rule.choices.end(), s) == rule.choices.end()) {
        std::string list;
        for (const auto& c : rule.choices) list += (list.empty() ? "" : ", ") + quote_json(c);
        errors.push_back(ptr + ": unknown value " + quote_json(s) + " (expected one of " + list + ")");
      }
      return;
    }
    case OptType::Integer:
      if (!v.is_number_integer() && !v.is_number_unsigned()) {
        errors.push_back(ptr + ": expected an integer, got " + type_name(v));
        return;
      }
      break;
    case OptType::Number:
      if (!v.is_number()) {
        errors.push_back(ptr + ": expected a number, got " + type_name(v));
        return;
      }
      break;
  }
  const double x = v.get<double>();
  const bool low = rule.min_open ? !(x > rule.min) : !(x >= rule.min);
  const bool high = rule.max_open ? !(x < rule.max) : !(x <= rule.max);
  if (!std::isfinite(x) || low || high) {
    std::string range;
    if (std::isfinite(rule.min)) range += (rule.min_open ? "> " : ">= ") + format_bound(rule.min);
    if (std::isfinite(rule.max))
      range += (range.empty() ? "" : " and ") + std::string(rule.max_open ? "< " : "<= ") + format_bound(rule.max);
    errors.push_back(ptr + ": must be " + (range.empty() ? "finite" : range) + ", got " + v.dump());
  }
}

void check_section(const json& sec, const std::string& name, const std::string& ptr,
                   std::vector<std::string>& errors) {
  if (!sec.is_object()) {
    errors.push_back(ptr + ": expected an object, got " + type_name(sec));
    return;
  }
  const Section& rules = option_table().at(name);
  for (const auto& [key, value] : sec.items()) {
    const std::string kp = ptr + "/" + key;
    if (name == "recover" && key == "recognition") {
      check_section(value, "recognition", kp, errors);
      continue;
    }
    const auto it = rules.find(key);
    if (it == rules.end()) {
      errors.push_back(kp + ": unknown option " + quote_json(key) + " of " + quote_json(name) + " (known: " +
                       join_keys(rules) + (name == "recover" ? ", recognition" : "") + ")");
      continue;
    }
    check_value(value, it->second, kp, errors);
  }
}

// ---- job fields ----

std::optional<BatchInputKind> kind_from_extension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl") return BatchInputKind::Mesh;
  if (ext == ".json") return BatchInputKind::Scene;
  if (ext == ".vtk" || ext == ".npy" || ext == ".raw") return BatchInputKind::Volume;
  return std::nullopt;
}

bool is_mesh_extension(const fs::path& p) {
  const auto k = kind_from_extension(p);
  return k && *k == BatchInputKind::Mesh;
}

fs::path resolve(const fs::path& base, const std::string& s) {
  const fs::path p(s);
  return (p.is_absolute() ? p : base / p).lexically_normal();
}

// A non-empty string at obj[key] or an error.
std::optional<std::string> get_path_string(const json& obj, const std::string& key, const std::string& ptr,
                                           std::vector<std::string>& errors, bool required) {
  const auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) errors.push_back(ptr + ": missing required member " + quote_json(key));
    return std::nullopt;
  }
  if (!it->is_string()) {
    errors.push_back(ptr + "/" + key + ": expected a string, got " + type_name(*it));
    return std::nullopt;
  }
  auto s = it->get<std::string>();
  if (s.empty()) {
    errors.push_back(ptr + "/" + key + ": must not be empty");
    return std::nullopt;
  }
  return s;
}

void parse_input(const json& j, BatchJob& job, const fs::path& base) {
  const std::string ptr = job.pointer + "/input";
  const auto it = j.find("input");
  if (it == j.end()) {
    job.errors.push_back(job.pointer + ": missing required member \"input\"");
    return;
  }
  if (it->is_string()) {
    const auto s = it->get<std::string>();
    if (s.empty()) {
      job.errors.push_back(ptr + ": must not be empty");
      return;
    }
    job.input = resolve(base, s);
    const auto kind = kind_from_extension(job.input);
    if (!kind) {
      job.errors.push_back(ptr + ": cannot tell the kind of " + quote_json(s) +
                           " from its extension (mesh: .obj .off .ply .stl, scene: .json, volume: .vtk "
                           ".npy .raw; or write {\"volume\": PATH})");
      return;
    }
    job.input_kind = *kind;
    return;
  }
  if (!it->is_object()) {
    job.errors.push_back(ptr + ": expected a string or an object, got " + type_name(*it));
    return;
  }
  if (it->size() != 1) {
    job.errors.push_back(ptr + ": expected exactly one of \"mesh\", \"scene\", \"volume\"");
    return;
  }
  const auto first = it->begin();
  const std::string key = first.key();
  const json& value = first.value();
  static const std::map<std::string, BatchInputKind> kinds = {
      {"mesh", BatchInputKind::Mesh}, {"scene", BatchInputKind::Scene}, {"volume", BatchInputKind::Volume}};
  const auto k = kinds.find(key);
  if (k == kinds.end()) {
    job.errors.push_back(ptr + "/" + key + ": unknown input kind " + quote_json(key) +
                         " (expected \"mesh\", \"scene\" or \"volume\")");
    return;
  }
  if (!value.is_string() || value.get<std::string>().empty()) {
    job.errors.push_back(ptr + "/" + key + ": expected a non-empty string");
    return;
  }
  job.input_kind = k->second;
  job.input = resolve(base, value.get<std::string>());
}

void parse_steps(const json& j, BatchJob& job) {
  const std::string ptr = job.pointer + "/steps";
  const auto it = j.find("steps");
  if (it == j.end()) {
    job.errors.push_back(job.pointer + ": missing required member \"steps\"");
    return;
  }
  if (!it->is_array()) {
    job.errors.push_back(ptr + ": expected an array, got " + type_name(*it));
    return;
  }
  const auto& names = batch_step_names();
  std::set<std::string> seen;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& s = (*it)[i];
    const std::string sp = ptr + "/" + std::to_string(i);
    if (!s.is_string()) {
      job.errors.push_back(sp + ": expected a string, got " + type_name(s));
      continue;
    }
    const auto name = s.get<std::string>();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      job.errors.push_back(sp + ": unknown step " + quote_json(name) +
                           " (expected \"isosurface\", \"sample\", \"recover\" or \"compare\")");
      continue;
    }
    if (!seen.insert(name).second) {
      job.errors.push_back(sp + ": step " + quote_json(name) + " appears twice");
      continue;
    }
    job.steps.push_back(name);
  }
  if (job.steps.empty() && it->empty()) job.errors.push_back(ptr + ": must name at least one step");
}

// Order and input rules of the steps (after input and steps parsed without error).
void check_step_rules(BatchJob& job) {
  const std::string ptr = job.pointer + "/steps";
  auto pos = [&](const std::string& n) -> std::ptrdiff_t {
    const auto it = std::find(job.steps.begin(), job.steps.end(), n);
    return it == job.steps.end() ? -1 : it - job.steps.begin();
  };
  const auto iso = pos("isosurface"), smp = pos("sample"), rec = pos("recover"), cmp = pos("compare");
  const std::string kind = batch_input_kind_name(job.input_kind);
  if (job.input_kind == BatchInputKind::Volume && iso != 0)
    job.errors.push_back(ptr + ": a volume input needs \"isosurface\" as its first step");
  if (iso >= 0 && job.input_kind != BatchInputKind::Volume)
    job.errors.push_back(ptr + "/" + std::to_string(iso) + ": \"isosurface\" needs a volume input, the input is a " + kind);
  if (smp >= 0 && job.input_kind == BatchInputKind::Volume)
    job.errors.push_back(ptr + "/" + std::to_string(smp) + ": \"sample\" needs a mesh or scene input (use \"isosurface\" for a volume)");
  if (smp > 0) job.errors.push_back(ptr + "/" + std::to_string(smp) + ": \"sample\" must be the first step");
  if (rec >= 0 && cmp >= 0 && cmp < rec)
    job.errors.push_back(ptr + "/" + std::to_string(cmp) + ": \"compare\" must come after \"recover\"");
  if (cmp >= 0 && !job.ground_truth && smp < 0 && job.input_kind != BatchInputKind::Scene)
    job.errors.push_back(job.pointer + ": step \"compare\" needs \"ground_truth\" (or a \"sample\" step, which "
                         "compares against the input, or a scene input with a ground truth)");
}

void parse_outputs(const json& j, BatchJob& job, const fs::path& base) {
  const std::string ptr = job.pointer + "/outputs";
  const auto it = j.find("outputs");
  if (it == j.end()) {
    job.errors.push_back(job.pointer + ": missing required member \"outputs\"");
    return;
  }
  if (!it->is_object()) {
    job.errors.push_back(ptr + ": expected an object, got " + type_name(*it));
    return;
  }
  for (const auto& [key, value] : it->items())
    if (key != "mesh" && key != "intermediate" && key != "report")
      job.errors.push_back(ptr + "/" + key + ": unknown output " + quote_json(key) +
                           " (expected \"mesh\", \"intermediate\" or \"report\")");
  if (auto s = get_path_string(*it, "mesh", ptr, job.errors, true)) {
    job.output_mesh = resolve(base, *s);
    if (!is_mesh_extension(job.output_mesh))
      job.errors.push_back(ptr + "/mesh: unknown mesh extension of " + quote_json(*s) + " (expected .obj, .off, .ply or .stl)");
  }
  if (auto s = get_path_string(*it, "intermediate", ptr, job.errors, false)) {
    job.output_intermediate = resolve(base, *s);
    if (!is_mesh_extension(*job.output_intermediate))
      job.errors.push_back(ptr + "/intermediate: unknown mesh extension of " + quote_json(*s) +
                           " (expected .obj, .off, .ply or .stl)");
    if (!job.has_step("isosurface") && !job.has_step("sample"))
      job.errors.push_back(ptr + "/intermediate: only a job with \"isosurface\" or \"sample\" has an intermediate mesh");
  }
  if (auto s = get_path_string(*it, "report", ptr, job.errors, false)) {
    job.output_report = resolve(base, *s);
    if (job.output_report->extension() != ".json")
      job.errors.push_back(ptr + "/report: the job report is JSON: expected a .json path, got " + quote_json(*s));
  }
}

void check_no_input_overwrite(BatchJob& job) {
  std::vector<fs::path> ins{job.input};
  if (job.ground_truth) ins.push_back(*job.ground_truth);
  for (const auto& out : job.outputs())
    for (const auto& in : ins)
      if (out == in) job.errors.push_back(job.pointer + "/outputs: " + quote_json(out.string()) + " is also an input of the job");
}

[[noreturn]] void fail(const fs::path& file, const std::vector<std::string>& errors) {
  std::string msg = errors.front();
  if (errors.size() > 1) msg += " (and " + std::to_string(errors.size() - 1) + " more errors)";
  throw IoError(file.string(), 0, msg);
}

}  // namespace

std::string batch_input_kind_name(BatchInputKind kind) {
  switch (kind) {
    case BatchInputKind::Mesh: return "mesh";
    case BatchInputKind::Scene: return "scene";
    case BatchInputKind::Volume: return "volume";
  }
  return "mesh";
}

bool BatchJob::has_step(std::string_view step) const {
  return std::find(steps.begin(), steps.end(), step) != steps.end();
}

const nlohmann::json& BatchJob::section(const std::string& name) const {
  static const json empty = json::object();
  const auto it = options.find(name);
  return it == options.end() ? empty : *it;
}

std::vector<std::filesystem::path> BatchJob::outputs() const {
  std::vector<fs::path> out;
  if (!output_mesh.empty()) out.push_back(output_mesh);
  if (output_intermediate) out.push_back(*output_intermediate);
  if (output_report) out.push_back(*output_report);
  return out;
}

std::vector<std::string> BatchFile::errors() const {
  std::vector<std::string> all;
  for (const auto& j : jobs) all.insert(all.end(), j.errors.begin(), j.errors.end());
  return all;
}

std::size_t BatchFile::num_invalid() const {
  return static_cast<std::size_t>(std::count_if(jobs.begin(), jobs.end(), [](const BatchJob& j) { return !j.valid(); }));
}

const std::vector<std::string>& batch_step_names() {
  static const std::vector<std::string> names = {"isosurface", "sample", "recover", "compare"};
  return names;
}

std::vector<std::string> check_batch_options(const nlohmann::json& options, const std::string& pointer) {
  std::vector<std::string> errors;
  if (!options.is_object()) {
    errors.push_back(pointer + ": expected an object, got " + type_name(options));
    return errors;
  }
  const auto& table = option_table();
  for (const auto& [name, sec] : options.items()) {
    if (name == "recognition" || table.find(name) == table.end()) {
      errors.push_back(pointer + "/" + name + ": unknown option section " + quote_json(name) +
                       " (expected \"load\", \"isosurface\", \"sample\", \"recover\", \"compare\", \"write\" or "
                       "\"limits\")");
      continue;
    }
    check_section(sec, name, pointer + "/" + name, errors);
  }
  return errors;
}

BatchFile parse_batch(const nlohmann::json& root, const std::filesystem::path& batch_file) {
  BatchFile batch;
  batch.file = batch_file;
  const fs::path base = batch_file.has_parent_path() ? batch_file.parent_path() : fs::path(".");
  std::vector<std::string> file_errors;
  if (!root.is_object()) fail(batch_file, {"/: expected an object, got " + type_name(root)});
  for (const auto& [key, value] : root.items())
    if (key != "version" && key != "defaults" && key != "jobs" && key != "description" && key != "user")
      file_errors.push_back("/" + key + ": unknown member " + quote_json(key) +
                            " (expected \"version\", \"defaults\", \"jobs\", \"description\" or \"user\")");
  const auto v = root.find("version");
  if (v == root.end()) {
    file_errors.push_back("/: missing required member \"version\"");
  } else if (!v->is_number_integer()) {
    file_errors.push_back("/version: expected an integer, got " + type_name(*v));
  } else if (v->get<long long>() != kBatchVersion) {
    file_errors.push_back("/version: unsupported version " + v->dump() + " (this build reads version " +
                          std::to_string(kBatchVersion) + ")");
  }
  if (const auto d = root.find("defaults"); d != root.end()) {
    auto errs = check_batch_options(*d, "/defaults");
    file_errors.insert(file_errors.end(), errs.begin(), errs.end());
    if (errs.empty()) batch.defaults = *d;
  }
  const auto jobs = root.find("jobs");
  if (jobs == root.end()) {
    file_errors.push_back("/: missing required member \"jobs\"");
  } else if (!jobs->is_array()) {
    file_errors.push_back("/jobs: expected an array, got " + type_name(*jobs));
  } else if (jobs->empty()) {
    file_errors.push_back("/jobs: must hold at least one job");
  }
  if (!file_errors.empty()) fail(batch_file, file_errors);

  std::map<std::string, std::size_t> names;
  std::map<fs::path, std::string> outputs;  // path -> pointer of the job writing it
  for (std::size_t i = 0; i < jobs->size(); ++i) {
    const json& j = (*jobs)[i];
    BatchJob job;
    job.index = i;
    job.pointer = "/jobs/" + std::to_string(i);
    if (!j.is_object()) {
      file_errors.push_back(job.pointer + ": expected an object, got " + type_name(j));
      continue;
    }
    // The name identifies the job in reports, shards and manifests: file-level.
    const auto n = j.find("name");
    if (n == j.end()) {
      file_errors.push_back(job.pointer + ": missing required member \"name\"");
    } else if (!n->is_string() || n->get<std::string>().empty()) {
      file_errors.push_back(job.pointer + "/name: expected a non-empty string");
    } else {
      job.name = n->get<std::string>();
      if (const auto [it, fresh] = names.emplace(job.name, i); !fresh)
        file_errors.push_back(job.pointer + "/name: duplicate job name " + quote_json(job.name) + " (also /jobs/" +
                              std::to_string(it->second) + ")");
    }
    for (const auto& [key, value] : j.items())
      if (key != "name" && key != "input" && key != "steps" && key != "options" && key != "outputs" &&
          key != "ground_truth" && key != "user")
        job.errors.push_back(job.pointer + "/" + key + ": unknown member " + quote_json(key) +
                             " (expected \"name\", \"input\", \"steps\", \"options\", \"outputs\", "
                             "\"ground_truth\" or \"user\")");
    parse_input(j, job, base);
    if (auto s = get_path_string(j, "ground_truth", job.pointer, job.errors, false)) {
      job.ground_truth = resolve(base, *s);
      const auto k = kind_from_extension(*job.ground_truth);
      if (!k || *k == BatchInputKind::Volume)
        job.errors.push_back(job.pointer + "/ground_truth: expected a mesh (.obj .off .ply .stl) or scene (.json), got " +
                             quote_json(*s));
    }
    const std::size_t errors_before_steps = job.errors.size();
    parse_steps(j, job);
    if (job.errors.size() == errors_before_steps && !job.input.empty()) check_step_rules(job);
    json options = json::object();
    if (const auto o = j.find("options"); o != j.end()) {
      auto errs = check_batch_options(*o, job.pointer + "/options");
      job.errors.insert(job.errors.end(), errs.begin(), errs.end());
      if (errs.empty()) options = *o;
    }
    job.options = batch.defaults;
    job.options.merge_patch(options);
    if (!job.options.is_object()) job.options = json::object();
    parse_outputs(j, job, base);
    check_no_input_overwrite(job);
    // Two jobs writing one file would corrupt each other: file-level.
    for (const auto& out : job.outputs()) {
      const auto [it, fresh] = outputs.emplace(out, job.pointer);
      if (!fresh)
        file_errors.push_back(job.pointer + "/outputs: " + quote_json(out.string()) + " is also written by " + it->second);
    }
    batch.jobs.push_back(std::move(job));
  }
  if (!file_errors.empty()) fail(batch_file, file_errors);
  return batch;
}

BatchFile load_batch(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), 0, "cannot open the batch file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path.string(), 0, "read error");
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t byte = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n');
    std::string msg = e.what();
    if (const auto p = msg.find("parse error"); p != std::string::npos) msg = msg.substr(p);
    throw IoError(path.string(), line, "invalid JSON: " + msg);
  } catch (const json::exception& e) {  // out_of_range for a number like 2e4444
    throw IoError(path.string(), 0, std::string("invalid JSON: ") + e.what());
  }
  BatchFile batch = parse_batch(root, path);
  batch.content_hash = fnv1a64(text);
  return batch;
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnvPrime;
  }
  return hash;
}

std::uint64_t hash_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), 0, "cannot open the file to hash it");
  std::uint64_t h = kFnvOffset;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a64(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())), h);
  }
  if (in.bad()) throw IoError(path.string(), 0, "read error while hashing");
  return h;
}

std::string hex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

}  // namespace whet
