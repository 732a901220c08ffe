// The quality harness (docs/quality.md): for every bundled model (models/*.json with an
// implicit description and a ground-truth mesh) and every sampling variant, run every
// registered method (bench/quality_methods.h), measure its result against the ground truth
// with compare_quality(), and write one table (Markdown) and JSON lines.
//
//   quality_harness [--models-dir DIR] [--models a,b] [--variants mc64,mc128,rounded64,noise64,sn64]
//                   [--methods input,...] [--samples N] [--seed K] [--threads T]
//                   [--out PREFIX] [--no-self-intersections] [--list]
//
// Writes PREFIX.md and PREFIX.jsonl (default bench/results/quality) atomically and prints
// the Markdown table on stdout. Exit 0 when every run finished, 1 on an error.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/quality_methods.h"
#include "io/atomic_file.h"
#include "io/implicit_scene.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/implicit.h"
#include "kernel/measures.h"
#include "kernel/noise.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"

namespace fs = std::filesystem;

namespace {

/// A sampling variant of the issue: grid resolution, rounded sampling, noise.
struct Variant {
  std::string name;
  int resolution = 64;
  bool rounded = false;
  double noise_sigma_rel = 0.0;  ///< relative to the mean edge length
  bool surface_nets = false;     ///< multi-label surface nets instead of marching cubes
};

const std::vector<Variant>& all_variants() {
  static const std::vector<Variant> v{{"mc64", 64, false, 0.0},
                                      {"mc128", 128, false, 0.0},
                                      {"rounded64", 64, true, 0.0},
                                      {"noise64", 64, false, 0.2},
                                      {"sn64", 64, false, 0.0, true}};
  return v;
}

struct Model {
  std::string name;
  fs::path file;
  whet::ImplicitScene implicit;
  whet::MeshSoup ground_truth;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// Reads models/NAME.json: ground_truth.implicit (sampled) and ground_truth.mesh (truth).
/// Returns false (with a reason) for a scene the harness cannot use.
bool load_model(const fs::path& file, Model& m, std::string& why) {
  std::ifstream in(file);
  if (!in) throw whet::IoError(file.string(), 0, "cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw whet::IoError(file.string(), 0, std::string("not JSON: ") + e.what());
  }
  const auto gt = j.find("ground_truth");
  if (gt == j.end() || !gt->is_object()) {
    why = "no ground_truth";
    return false;
  }
  if (!gt->contains("implicit") || !gt->contains("mesh")) {
    why = "ground_truth needs both implicit and mesh";
    return false;
  }
  m.name = file.stem().string();
  m.file = file;
  try {
    m.implicit = whet::parse_implicit_scene(gt->at("implicit"), "/ground_truth/implicit");
    m.implicit.check();
  } catch (const whet::InvalidInput& e) {
    throw whet::IoError(file.string(), 0, e.what());
  }
  m.ground_truth = whet::read_mesh(file.parent_path() / gt->at("mesh").get<std::string>());
  return true;
}

/// The `whet sample` logic for an implicit scene (resample_scene: labels on the grid,
/// multi-material marching cubes or, variant sn64, multi-label surface nets, with the exact
/// label function), optional rounding and noise.
whet::MeshSoup sample(const Model& m, const Variant& v) {
  if (whet::scene_bounds(m.implicit).empty())
    throw whet::InvalidInput(m.file.string() + ": the implicit scene is unbounded");
  whet::ResamplingOptions opt;
  opt.rounded = v.rounded;
  opt.extractor = v.surface_nets ? whet::GridExtractor::SurfaceNets : whet::GridExtractor::MarchingCubes;
  whet::MeshSoup soup = whet::resample_scene(m.implicit, v.resolution, opt);
  if (v.noise_sigma_rel > 0.0) {
    whet::NoiseOptions n;
    n.sigma_rel = v.noise_sigma_rel;
    n.seed = 1;
    whet::add_gaussian_noise(soup, n);
  }
  return soup;
}

struct Row {
  std::string model, variant, method;
  whet::QualityReport report;
  double method_seconds = 0.0, measure_seconds = 0.0;
};

std::string fmt(double x, const char* f = "%.3g") {
  if (!std::isfinite(x)) return "n/a";
  char buf[40];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string markdown(const std::vector<Row>& rows, const std::string& header) {
  std::ostringstream o;
  o << header;
  o << "| model | variant | method | triangles | e_mean | e_max | hausdorff | normal_err_deg | recall_strict | "
       "precision_10 | f1 | sharp_len_ratio | flipped | self_int | volume_ratio | skinny_frac | topology | s |\n";
  o << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
  for (const Row& r : rows) {
    const auto& q = r.report;
    std::string topo = "n/a";
    if (q.input) topo = q.input->topology_kept ? "kept" : "CHANGED";
    std::string flipped = std::to_string(q.flipped), si = std::to_string(q.self_intersections);
    if (q.input && r.method != "input") {
      // "away": new by place; "off edge": of those, not the edge effect (docs/quality.md).
      flipped += " (+" + std::to_string(q.input->new_flipped) + ", " + std::to_string(q.input->flipped_away_from_input) +
                 " away";
      if (q.input->flipped_away_from_input > 0)
        flipped += ", " + std::to_string(q.input->flipped_away_off_edge) + " off edge";
      flipped += ")";
      si += " (+" + std::to_string(q.input->new_self_intersections) + ")";
    }
    o << "| " << r.model << " | " << r.variant << " | " << r.method << " | " << q.result_triangles << " | "
      << fmt(q.e_mean) << " | " << fmt(q.e_max) << " | " << fmt(q.hausdorff) << " | " << fmt(q.normal_err_deg)
      << " | " << fmt(q.recall_strict) << " | " << fmt(q.precision_10) << " | " << fmt(q.f1) << " | "
      << fmt(q.sharp_len_ratio) << " | " << flipped << " | " << si << " | "
      << (q.volume_ratio ? fmt(*q.volume_ratio, "%.4f") : "n/a") << " | " << fmt(q.skinny_frac) << " | " << topo
      << " | " << fmt(r.method_seconds + r.measure_seconds, "%.1f") << " |\n";
  }
  return o.str();
}

std::string json_line(const Row& r) {
  nlohmann::json j = nlohmann::json::parse(whet::quality_report_json(r.report));
  nlohmann::json line;
  line["model"] = r.model;
  line["variant"] = r.variant;
  line["method"] = r.method;
  line["method_seconds"] = r.method_seconds;
  line["measure_seconds"] = r.measure_seconds;
  line["figures"] = j;
  return line.dump();
}

int run(int argc, char** argv) {
  fs::path models_dir = "models";  // relative to the working folder: run from the repo root
  std::string models_arg, variants_arg, methods_arg;
  std::string out = "bench/results/quality";
  whet::QualityOptions qopt;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw whet::InvalidInput("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--models-dir") models_dir = value();
    else if (a == "--models" || a == "--subset") models_arg = value();
    else if (a == "--variants") variants_arg = value();
    else if (a == "--methods") methods_arg = value();
    else if (a == "--samples") qopt.samples = std::stoul(value());
    else if (a == "--seed") qopt.seed = std::stoull(value());
    else if (a == "--threads") qopt.threads = static_cast<unsigned>(std::stoul(value()));
    else if (a == "--out") out = value();
    else if (a == "--no-self-intersections") qopt.count_self_intersections = false;
    else if (a == "--list") list = true;
    else if (a == "-h" || a == "--help") {
      std::cout << "quality_harness [--models-dir DIR] [--models a,b] [--variants mc64,mc128,rounded64,noise64,sn64]\n"
                   "                [--methods input,...] [--samples N] [--seed K] [--threads T] [--out PREFIX]\n"
                   "                [--no-self-intersections] [--list]\n";
      return 0;
    } else {
      throw whet::InvalidInput("unknown option " + a + " (see --help)");
    }
  }
  // models
  std::vector<fs::path> files;
  if (!fs::is_directory(models_dir)) throw whet::IoError(models_dir.string(), 0, "not a folder");
  for (const auto& e : fs::directory_iterator(models_dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const auto wanted_models = split_list(models_arg);
  for (const auto& w : wanted_models)
    if (std::none_of(files.begin(), files.end(), [&](const fs::path& f) { return f.stem() == w; }))
      throw whet::InvalidInput("no model '" + w + "' in " + models_dir.string());
  // variants
  std::vector<Variant> variants;
  const auto wanted_variants = split_list(variants_arg);
  for (const auto& v : all_variants())
    if (wanted_variants.empty() || std::count(wanted_variants.begin(), wanted_variants.end(), v.name))
      variants.push_back(v);
  for (const auto& w : wanted_variants)
    if (std::none_of(all_variants().begin(), all_variants().end(), [&](const Variant& v) { return v.name == w; }))
      throw whet::InvalidInput("unknown variant '" + w + "' (mc64, mc128, rounded64, noise64, sn64)");
  // methods
  std::vector<whet::bench::QualityMethod> methods;
  const auto all_methods = whet::bench::quality_methods();
  const auto wanted_methods = split_list(methods_arg);
  for (const auto& m : all_methods)
    if (wanted_methods.empty() || std::count(wanted_methods.begin(), wanted_methods.end(), m.name))
      methods.push_back(m);
  for (const auto& w : wanted_methods)
    if (std::none_of(all_methods.begin(), all_methods.end(), [&](const auto& m) { return m.name == w; }))
      throw whet::InvalidInput("unknown method '" + w + "'");
  if (list) {
    for (const auto& f : files) std::cout << "model   " << f.stem().string() << "\n";
    for (const auto& v : all_variants()) std::cout << "variant " << v.name << "\n";
    for (const auto& m : all_methods) std::cout << "method  " << m.name << "\n";
    return 0;
  }

  std::vector<Row> rows;
  std::string skipped;
  for (const auto& f : files) {
    if (!wanted_models.empty() && !std::count(wanted_models.begin(), wanted_models.end(), f.stem().string())) continue;
    Model model;
    std::string why;
    if (!load_model(f, model, why)) {
      skipped += "- `" + f.stem().string() + "`: skipped (" + why + ")\n";
      std::cerr << "quality_harness: " << f.stem().string() << ": skipped (" << why << ")\n";
      continue;
    }
    for (const Variant& v : variants) {
      std::cerr << "quality_harness: " << model.name << " / " << v.name << ": sampling\n";
      const whet::MeshSoup input_soup = sample(model, v);
      const whet::PatchComplex input = whet::PatchComplex::from_soup(input_soup);
      const whet::MeshSoup input_as_soup = input.to_soup();
      for (const auto& method : methods) {
        Row row{model.name, v.name, method.name, {}, 0.0, 0.0};
        whet::PatchComplex work = input;
        const auto t0 = std::chrono::steady_clock::now();
        method.run(work);
        const auto t1 = std::chrono::steady_clock::now();
        row.report = whet::compare_quality(work.to_soup(), model.ground_truth, qopt, &input_as_soup);
        const auto t2 = std::chrono::steady_clock::now();
        row.method_seconds = std::chrono::duration<double>(t1 - t0).count();
        row.measure_seconds = std::chrono::duration<double>(t2 - t1).count();
        std::cerr << "quality_harness: " << model.name << " / " << v.name << " / " << method.name
                  << ": f1 " << row.report.f1 << ", e_mean " << row.report.e_mean << " ("
                  << row.method_seconds + row.measure_seconds << " s)\n";
        rows.push_back(std::move(row));
      }
    }
  }
  const std::string header = "Quality harness: " + std::to_string(qopt.samples) + " samples, seed " +
                             std::to_string(qopt.seed) + (qopt.count_self_intersections ? "" : ", no self-intersection count") +
                             ". Lengths relative to the GT bounding-box diagonal; flipped/self_int: " +
                             "total (+ new against the input).\n\n" + skipped + (skipped.empty() ? "" : "\n");
  const std::string md = markdown(rows, header);
  std::string jl;
  for (const Row& r : rows) jl += json_line(r) + "\n";
  const fs::path prefix(out);
  if (!prefix.parent_path().empty()) fs::create_directories(prefix.parent_path());
  whet::write_file_atomically(prefix.string() + ".md", md);
  whet::write_file_atomically(prefix.string() + ".jsonl", jl);
  std::cout << md;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "quality_harness: error: " << e.what() << "\n";
    return 1;
  }
}
