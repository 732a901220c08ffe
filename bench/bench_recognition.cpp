// Recognition quality table (issue 6): coverage and purity of sharp vertices for ours
// (recognize_sharp_features) beside the two Fig. 3 baselines (dihedral angle on the raw
// mesh; the same after 30 bilateral passes), on every bundled model (models/*.json with
// an implicit ground truth, sampled by multi-material marching cubes at 64^3 like the
// quality harness, clean and with Gaussian noise sigma = 0.2 mean edge, seed 1) and on
// two analytic rotated boxes (cube, thin slab). Ground truth: the feature edges (turn >
// 50 degrees, or non-manifold) of models/gt/NAME.obj; the boxes' analytic edges.
//
//   bench_recognition [--models-dir DIR] [--models a,b] [--cells N] [--no-baselines]
//                     [--no-boxes] [--sigma-c X] [--sigma-s X] [--cos-theta X]
//                     [--passes N] [--plain-check N] [--area-ref K] [--stretch T] [--no-sides] [--side-cos X] [--agree K] [--agree-deg D] [--prune M] [--smooth-normals R]
//                     [--threads T] [--degenerate-min DEG] [--degenerate-max DEG]
//
// Run from the repository root. Prints a Markdown table. "joins": for two_grooves, the
// sharp-region edges whose ends lie on different sides of the mid-plane between the two
// close rims (near the top face); for the slab, edges joining its two rims, except along
// the four box edges that run from rim to rim (a real feature).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/implicit_scene.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/feature_edges.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/noise.h"
#include "kernel/quality_metrics.h"
#include "recover/baselines.h"
#include "recover/recognition.h"
#include "tests/recognition_sampled.h"

using namespace whet;
namespace fs = std::filesystem;

namespace {

struct Args {
  fs::path models_dir = "models";
  std::vector<std::string> models;
  int cells = 64;
  bool baselines = true, boxes = true;
  RecognitionOptions options;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// The quality harness's sampling: labels on the grid, multi-material marching cubes with
/// the exact label function, optional noise (seed 1).
MeshSoup sample_scene(const ImplicitScene& scene, int cells, double noise_rel) {
  const Bounds b = scene_bounds(scene);
  if (b.empty()) throw InvalidInput("the implicit scene is unbounded");
  const GridSpec spec = grid_for_bounds(b.min, b.max, cells, 2);
  const LabelGrid labels = sample_scene_labels(scene, spec);
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return scene.label_at(p); };
  MeshSoup soup = extract_multi_material(labels, opt);
  if (noise_rel > 0.0) add_gaussian_noise(soup, NoiseOptions{noise_rel, 1, false});
  return soup;
}

struct Row {
  std::string model, input;
  int tris = 0;
  CoveragePurity ours, dih, filt;
  /// Coverage with every point marked: the ceiling of any vertex-based detector (a
  /// grid-aligned rim sampled as a chamfer has no vertex within 1 ||e|| of the true edge).
  double max_coverage = 0.0;
  long joins = -1;  ///< -1: not applicable
  RecognitionReport rep;
};

/// Joins: sharp-region edges with ends on both sides (by more than a quarter edge) of the
/// plane `side(x) = 0`, counted only when `keep(a, b)` holds for the two ends.
template <class Side, class Keep>
long count_joins(const PatchComplex& c, const SharpRegions& r, double e, Side side, Keep keep) {
  long joins = 0;
  for (const auto& ed : r.sharp_region_edges) {
    const Vec3 a = c.position(ed[0]), b = c.position(ed[1]);
    if (!keep(a, b)) continue;
    const double sa = side(a), sb = side(b);
    if ((sa > 0.25 * e && sb < -0.25 * e) || (sa < -0.25 * e && sb > 0.25 * e)) ++joins;
  }
  return joins;
}

Row measure(const std::string& model, const std::string& input, const MeshSoup& soup,
            const std::vector<FeatureSegment>& segs, const Args& args,
            const std::function<long(const PatchComplex&, const SharpRegions&, double)>& joins) {
  Row row;
  row.model = model;
  row.input = input;
  const PatchComplex c = PatchComplex::from_soup(soup);
  row.tris = c.num_faces();
  const double e = mean_edge_length(c);
  const SharpRegions r = recognize_sharp_features(c, args.options, &row.rep);
  auto cp = [&](const std::vector<char>& mask) { return coverage_purity(c, mask, segs, 0.1 * e, 1.0 * e, 2.0 * e); };
  row.ours = cp(r.sharp_point);
  row.max_coverage = cp(std::vector<char>(static_cast<std::size_t>(c.points_size()), 1)).coverage;
  if (args.baselines) {
    row.dih = cp(dihedral_sharp_points(c));
    FilteredDihedralOptions fo;
    fo.threads = args.options.threads;
    row.filt = cp(filtered_dihedral_sharp_points(c, fo));
  }
  if (joins) row.joins = joins(c, r, e);
  return row;
}

std::string cell(const CoveragePurity& p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f / %.3f", p.coverage, p.purity);
  return buf;
}

void print_row(const Row& r, bool baselines) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "| %s | %s | %d | %s | %.3f | %s | %s | %s | %zu | %zu | %zu | %.2f / %.2f |\n", r.model.c_str(),
                r.input.c_str(), r.tris, cell(r.ours).c_str(), r.max_coverage, baselines ? cell(r.dih).c_str() : "-",
                baselines ? cell(r.filt).c_str() : "-", r.joins < 0 ? "-" : std::to_string(r.joins).c_str(),
                r.rep.sharp_points, r.rep.sharp_region_edges, r.rep.unmarked_by_sides, r.rep.seconds_mollify, r.rep.seconds_tau);
  std::cout << buf << std::flush;
}

int run(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InvalidInput("option " + a + " needs a value");
      return argv[++i];
    };
    if (a == "--models-dir") args.models_dir = value();
    else if (a == "--models") args.models = split_list(value());
    else if (a == "--cells") args.cells = std::stoi(value());
    else if (a == "--no-baselines") args.baselines = false;
    else if (a == "--no-boxes") args.boxes = false;
    else if (a == "--sigma-c") args.options.sigma_c_rel = std::stod(value());
    else if (a == "--sigma-s") args.options.sigma_s_rel = std::stod(value());
    else if (a == "--cos-theta") args.options.cos_theta = std::stod(value());
    else if (a == "--passes") args.options.mollification_passes = std::stoi(value());
    else if (a == "--agree") args.options.tau_min_agreeing = std::stoi(value());
    else if (a == "--agree-deg") args.options.agree_cos = std::cos(std::stod(value()) * M_PI / 180.0);
    else if (a == "--plain-check") args.options.plain_check_passes = std::stoi(value());
    else if (a == "--area-ref") args.options.area_reference_passes = std::stoi(value());
    else if (a == "--stretch") args.options.edge_stretch_tolerance = std::stod(value());
    else if (a == "--no-sides") args.options.split_feature_sides = false;
    else if (a == "--side-cos") args.options.feature_side_cos = std::stod(value());
    else if (a == "--plain-radius") args.options.plain_check_radius_rel = std::stod(value());
    else if (a == "--prune") args.options.min_sharp_neighbours = std::stoi(value());
    else if (a == "--smooth-normals") args.options.normal_smoothing_rel = std::stod(value());
    else if (a == "--threads") args.options.threads = std::stoi(value());
    else if (a == "--degenerate-min") args.options.degenerate_min_angle_deg = std::stod(value());
    else if (a == "--degenerate-max") args.options.degenerate_max_angle_deg = std::stod(value());
    else throw InvalidInput("unknown option " + a);
  }
  std::cout << "| model | input | triangles | ours cov / pur | max cov | dihedral cov / pur | 30-pass cov / pur | "
               "joins | sharp | region edges | side cuts | s mollify / tau |\n|---|---|---:|---|---:|---|---|---:|---:|---:|---:|---|\n";
  const Transform t = Transform::rotation_deg(Vec3(1, 2, 3), 27.0);
  if (args.boxes) {
    struct Box { const char* name; Vec3 lo, hi; };
    const Box boxes[] = {{"box:cube", Vec3(-1, -1, -1), Vec3(1, 1, 1)},
                         {"box:slab", Vec3(-1, -1, -0.1), Vec3(1, 1, 0.1)}};
    for (const auto& m : boxes)
      for (int noisy = 0; noisy < 2; ++noisy) {
        MeshSoup soup = testmesh::sample_solid(transformed(make_box(m.lo, m.hi), t), Vec3::Constant(-1.8),
                                               Vec3::Constant(1.8), args.cells);
        if (noisy) add_gaussian_noise(soup, NoiseOptions{0.2, 7, false});
        std::function<long(const PatchComplex&, const SharpRegions&, double)> joins;
        if (m.lo.z() > -1)
          joins = [&](const PatchComplex& c, const SharpRegions& r, double e) {
            // Edges along the four box edges that run from rim to rim (midpoint within
            // one edge of them) are on a real feature, not joins.
            return count_joins(c, r, e, [&](const Vec3& x) { return t.to_local(x).z(); },
                               [&](const Vec3& a, const Vec3& b) {
                                 const Vec3 mid = 0.5 * (t.to_local(a) + t.to_local(b));
                                 return std::hypot(1.0 - std::abs(mid.x()), 1.0 - std::abs(mid.y())) >= e;
                               });
          };
        print_row(measure(m.name, noisy ? "noisy" : "clean", soup, testmesh::box_edges(m.lo, m.hi, t), args, joins),
                  args.baselines);
      }
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(args.models_dir))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string name = file.stem().string();
    if (!args.models.empty() && std::find(args.models.begin(), args.models.end(), name) == args.models.end())
      continue;
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.contains("ground_truth") || !j["ground_truth"].contains("implicit") ||
        !j["ground_truth"].contains("mesh"))
      continue;
    const ImplicitScene scene = parse_implicit_scene(j["ground_truth"]["implicit"], "/ground_truth/implicit");
    const MeshSoup gt = weld_exact(read_mesh(file.parent_path() / j["ground_truth"]["mesh"].get<std::string>()));
    FeatureEdgeOptions fe;
    fe.angle_deg = 50.0;
    std::vector<FeatureSegment> segs;
    for (const FeatureEdge& ed : feature_edges(gt, fe))
      segs.push_back(FeatureSegment{gt.positions[static_cast<std::size_t>(ed.a)],
                                    gt.positions[static_cast<std::size_t>(ed.b)], 0});
    std::function<long(const PatchComplex&, const SharpRegions&, double)> joins;
    if (name == "two_grooves") {
      // The scene's rotation (9 degrees about z); rims at local x = 0.97 and 1.05, top z = 0.5.
      const Transform rot = Transform::rotation_deg(Vec3(0, 0, 1), 9.0);
      joins = [rot](const PatchComplex& c, const SharpRegions& r, double e) {
        return count_joins(c, r, e, [&](const Vec3& x) { return rot.to_local(x).x() - 1.01; },
                           [&](const Vec3& a, const Vec3& b) { return rot.to_local(a).z() > 0.3 && rot.to_local(b).z() > 0.3; });
      };
    }
    for (int noisy = 0; noisy < 2; ++noisy)
      print_row(measure(name, noisy ? "noisy" : "clean", sample_scene(scene, args.cells, noisy ? 0.2 : 0.0), segs,
                        args, joins),
                args.baselines);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bench_recognition: " << e.what() << "\n";
    return 1;
  }
}
