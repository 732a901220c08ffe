// bench_recover: cost and quality of recover_sharp_edges() on generated models with an
// exact ground truth (tilted cube, hexagonal and triangular prisms, a two-material box),
// sampled by marching cubes (or multi-material extraction), optionally rounded
// (relax_in_cells) or noisy (sigma = 0.2 mean edge). Prints, per model, the quality
// figures of the input and of the result against the ground truth (docs/quality.md) and
// the time of each step.
//
//   bench_recover [--cells N] [--variant mc|rounded|noisy|all] [--model NAME|all]
//                 [--sigma-c R] [--sigma-s R] [--rounds N] [--geometry-passes N]
//                 [--no-intersections] [--repeat N]   (BENCH_FLIPS=1 lists flipped triangles)
#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "kernel/cell_relaxation.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/marching_cubes.h"
#include "kernel/measures.h"
#include "kernel/multi_material.h"
#include "kernel/noise.h"
#include "kernel/patch_complex.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"

using namespace whet;

namespace {

struct Model {
  std::string name;
  ImplicitScene scene;  // one material, or several
  MeshSoup truth;  // exact ground truth
};

Eigen::Matrix3d tilt() {
  return (Eigen::AngleAxisd(0.5, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Vec3::UnitX()))
      .toRotationMatrix();
}

Transform tilt_transform() {
  Transform t;
  t.rotation = tilt();
  return t;
}

// Exact triangulation of a convex polygon extruded over [z0, z1], outward normals.
void add_prism(MeshSoup& s, const std::vector<Vec2>& poly, double z0, double z1, std::int32_t label = -1) {
  const auto base = static_cast<std::int32_t>(s.positions.size());
  const auto n = static_cast<std::int32_t>(poly.size());
  for (const auto& p : poly) s.positions.emplace_back(p.x(), p.y(), z0);
  for (const auto& p : poly) s.positions.emplace_back(p.x(), p.y(), z1);
  auto add = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    s.triangles.push_back({a, b, c});
    if (label >= 0) s.triangle_patch.push_back(label);
  };
  for (std::int32_t i = 1; i + 1 < n; ++i) {
    add(base, base + i + 1, base + i);              // bottom, normal -z (poly CCW)
    add(base + n, base + n + i, base + n + i + 1);  // top
  }
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int32_t j = (i + 1) % n;
    add(base + i, base + j, base + n + j);
    add(base + i, base + n + j, base + n + i);
  }
}

std::vector<Vec2> regular_polygon(int n, double r, double phase) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * 3.14159265358979323846 * i / n;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

Model prism_model(const std::string& name, const std::vector<Vec2>& poly, double z0, double z1) {
  Model m;
  m.name = name;
  m.scene.materials.push_back({"solid", transformed(make_extrusion(poly, z0, z1), tilt_transform())});
  add_prism(m.truth, poly, z0, z1);
  for (auto& p : m.truth.positions) p = tilt() * p;
  return m;
}

// Two boxes side by side, materials A (x < 0) and B (x > 0); truth has the three patches.
Model two_material_model() {
  Model m;
  m.name = "two_material_box";
  const Transform t = tilt_transform();
  m.scene.materials.push_back({"A", transformed(make_box(Vec3(-0.8, -0.4, -0.3), Vec3(0.0, 0.4, 0.3)), t)});
  m.scene.materials.push_back({"B", transformed(make_box(Vec3(0.0, -0.4, -0.3), Vec3(0.8, 0.4, 0.3)), t)});
  const std::vector<Vec2> ya{{-0.4, -0.3}, {0.4, -0.3}, {0.4, 0.3}, {-0.4, 0.3}};
  // Build each box as an x-extrusion: polygon in (y, z), extruded along x, then swap axes.
  MeshSoup s;
  add_prism(s, ya, -0.8, 0.0);
  add_prism(s, ya, 0.0, 0.8);
  for (auto& p : s.positions) p = tilt() * Vec3(p.z(), p.x(), p.y());  // (y,z,x) -> (x,y,z), det +1
  m.truth = s;
  return m;
}

std::vector<Model> models() {
  std::vector<Model> out;
  out.push_back(prism_model("tilted_cube", {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}, -0.5, 0.5));
  out.push_back(prism_model("hex_prism", regular_polygon(6, 0.6, 0.1), -0.35, 0.35));
  out.push_back(prism_model("tri_prism", regular_polygon(3, 0.7, 0.2), -0.3, 0.3));
  out.push_back(two_material_model());
  return out;
}

MeshSoup sample(const Model& m, int cells, const std::string& variant) {
  const Bounds b = scene_bounds(m.scene);
  const GridSpec spec = grid_for_bounds(b.min, b.max, cells, 2);
  MeshSoup soup;
  if (m.scene.materials.size() == 1) {
    ScalarGrid g;
    g.spec = spec;
    g.values.resize(spec.num_nodes());
    for (int k = 0; k < spec.dims[2]; ++k)
      for (int j = 0; j < spec.dims[1]; ++j)
        for (int i = 0; i < spec.dims[0]; ++i)
          g.at(i, j, k) = evaluate(m.scene.materials[0].solid, spec.node(i, j, k));
    soup = marching_cubes(g, 0.0);
    if (variant == "rounded") relax_in_cells(soup, spec, 10);
  } else {
    const LabelGrid labels = sample_scene_labels(m.scene, spec);
    MultiMaterialOptions o;
    o.rounded = variant == "rounded";
    soup = extract_multi_material(labels, sample_scene_fields(m.scene, spec), o);
  }
  if (variant == "noisy") {
    NoiseOptions n;
    n.sigma_rel = 0.2;
    add_gaussian_noise(soup, n);
  }
  return soup;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_quality(const char* what, const QualityReport& q) {
  std::printf("  %-7s f1 %.3f (recall %.3f precision %.3f) len_ratio %.3f normal_err %.3f deg "
              "e_mean %.3e hausdorff %.3e flipped %zu self_int %zu vol_ratio %.5f skinny %.3f tris %zu\n",
              what, q.f1, q.recall_strict, q.precision_10, q.sharp_len_ratio, q.normal_err_deg, q.e_mean,
              q.hausdorff, q.flipped, q.self_intersections, q.volume_ratio.value_or(0.0), q.skinny_frac,
              q.result_triangles);
}

}  // namespace

int main(int argc, char** argv) {
  int cells = 64, repeat = 1;
  std::string variant = "mc", only = "all";
  RecoverOptions opt;
  bool intersections = true;
  for (int i = 1; i < argc; ++i) {
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : ""; };
    if (!std::strcmp(argv[i], "--cells")) cells = std::atoi(next());
    else if (!std::strcmp(argv[i], "--variant")) variant = next();
    else if (!std::strcmp(argv[i], "--model")) only = next();
    else if (!std::strcmp(argv[i], "--sigma-c")) opt.sigma_c_rel = opt.recognition.sigma_c_rel = std::atof(next());
    else if (!std::strcmp(argv[i], "--sigma-s")) opt.sigma_s_rel = opt.recognition.sigma_s_rel = std::atof(next());
    else if (!std::strcmp(argv[i], "--rounds")) opt.rounds = std::atoi(next());
    else if (!std::strcmp(argv[i], "--geometry-passes")) opt.geometry_passes = std::atoi(next());
    else if (!std::strcmp(argv[i], "--min-normal-cos")) opt.min_normal_cos = std::atof(next());
    else if (!std::strcmp(argv[i], "--alpha")) opt.alpha = std::atof(next());
    else if (!std::strcmp(argv[i], "--relaxation-passes")) opt.relaxation_passes = std::atoi(next());
    else if (!std::strcmp(argv[i], "--rec-sigma-c")) opt.recognition.sigma_c_rel = std::atof(next());
    else if (!std::strcmp(argv[i], "--rec-sigma-s")) opt.recognition.sigma_s_rel = std::atof(next());
    else if (!std::strcmp(argv[i], "--rec-passes")) opt.recognition.mollification_passes = std::atoi(next());
    else if (!std::strcmp(argv[i], "--no-intersections")) intersections = false;
    else if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(next());
    else {
      std::fprintf(stderr, "bench_recover: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  const std::vector<std::string> variants =
      variant == "all" ? std::vector<std::string>{"mc", "rounded", "noisy"} : std::vector<std::string>{variant};
  QualityOptions qo;
  qo.samples = 50000;
  qo.count_self_intersections = intersections;
  qo.threads = 1;
  for (const auto& v : variants) {
    double f1_sum = 0.0;
    int n = 0;
    for (const Model& m : models()) {
      if (only != "all" && only != m.name) continue;
      const MeshSoup input = sample(m, cells, v);
      PatchComplex c;
      RecoverReport r;
      double best = 1e300;
      for (int k = 0; k < std::max(1, repeat); ++k) {
        c = PatchComplex::from_soup(input);
        const auto t0 = std::chrono::steady_clock::now();
        r = recover_sharp_edges(c, opt);
        best = std::min(best, seconds_since(t0));
      }
      const MeshSoup out = c.to_soup();
      const QualityReport qi = compare_quality(input, m.truth, qo);
      const QualityReport qr = compare_quality(out, m.truth, qo, &input);
      std::printf("%s %s %d^3: %zu triangles, %zu patches, %.3f s (best of %d)\n", m.name.c_str(), v.c_str(),
                  cells, r.input_faces, static_cast<std::size_t>(c.num_patches()), best, std::max(1, repeat));
      print_quality("input", qi);
      print_quality("result", qr);
      if (qr.input)
        std::printf("  new flipped %zu, new self-intersections %zu, topology kept %d, post-filter %d "
                    "(noise %.2f deg)\n",
                    qr.input->new_flipped, qr.input->new_self_intersections, qr.input->topology_kept ? 1 : 0,
                    r.post_filtered ? 1 : 0, r.noise_deg);
      const auto& s = r.seconds;
      auto pct = [&](double x) { return 100.0 * x / std::max(s.total, 1e-12); };
      std::printf("  steps: recognition %.0f%% geometry %.0f%% relaxation %.0f%% sharpen %.0f%% slicing %.0f%% "
                  "collapse %.0f%% compaction %.0f%% post %.0f%% checks %.0f%% (total %.3f s)\n",
                  pct(s.recognition), pct(s.geometry), pct(s.relaxation), pct(s.sharpen), pct(s.slicing),
                  pct(s.collapse), pct(s.compaction), pct(s.post_filter), pct(s.checks), s.total);
      std::printf("  sharp points %zu, region edges %zu; rounds:", r.sharp_points, r.sharp_region_edges);
      for (const auto& rr : r.rounds)
        std::printf(" [moves %zu clamp %zu block %zu | caps %zu sliced %zu | collapsed %zu/%zu]", rr.sharpen.moves,
                    rr.sharpen.clamped, rr.sharpen.blocked, rr.slicing.caps, rr.slicing.sliced, rr.collapse.collapsed,
                    rr.collapse.candidates);
      std::printf("\n");
      if (std::getenv("BENCH_FLIPS")) {
        const MeshSoup w = weld_exact(out);
        const auto flips = flipped_triangles(w, weld_exact(m.truth), 1);
        const double e2 = r.mean_edge * r.mean_edge;
        for (std::size_t t = 0; t < flips.size(); ++t) {
          if (!flips[t]) continue;
          const auto& tri = w.triangles[t];
          const Vec3 &a = w.positions[static_cast<std::size_t>(tri[0])], &b = w.positions[static_cast<std::size_t>(tri[1])],
                     &cc = w.positions[static_cast<std::size_t>(tri[2])];
          std::printf("    flipped %zu: area/e^2 %.2e min angle %.2f max angle %.2f deg\n", t,
                      triangle_area(a, b, cc) / e2, triangle_min_angle(a, b, cc) * 57.2958,
                      triangle_max_angle(a, b, cc) * 57.2958);
        }
      }
      f1_sum += qr.f1;
      ++n;
    }
    if (n) std::printf("== %s: mean f1 %.3f over %d models\n", v.c_str(), f1_sum / n, n);
  }
  return 0;
}
