// `whet sample MESH|SCENE --res N [--method mc|surface-nets] [--rounded] [--noise S --seed K]
// -o OUT`: feature-insensitive sampling of a model on a regular grid (the inputs of the
// paper's experiments). A scene with an implicit description is sampled into material
// labels and extracted by multi-material marching cubes (or multi-label surface nets); a
// mesh (or a scene of mesh patches) is turned into one signed distance field per material
// and extracted the same way, or by plain marching cubes / surface nets when it has a
// single material. docs/multi-material.md, docs/sampling.md.
#include <chrono>
#include <iostream>
#include <memory>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/implicit_scene.h"
#include "io/model_io.h"
#include "kernel/errors.h"
#include "kernel/implicit.h"
#include "kernel/material_fields.h"
#include "kernel/measures.h"
#include "kernel/noise.h"
#include "kernel/resampling.h"
#include "kernel/signed_distance.h"

namespace {

struct SampleArgs {
  std::string input, output, encoding = "binary";
  std::string method = "mc";  ///< "mc" or "surface-nets"
  int res = 64;
  int margin = 2;
  bool rounded = false;
  double noise = 0.0;
  std::uint64_t seed = 1;
  bool along_normals = false;
  bool quiet = false;
};

const bool registered = whet::app::register_command("sample", [](CLI::App& root) {
  auto args = std::make_shared<SampleArgs>();
  auto* sub = root.add_subcommand(
      "sample", "Sample a mesh or a scene on a regular grid and extract it again (marching cubes or surface nets)");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl) or scene (.json, implicit or mesh patches)")
      ->required();
  sub->add_option("--res", args->res, "Cells along the longest side of the bounding box (paper: 64..256)")
      ->check(CLI::Range(4, 2048));
  sub->add_option("--margin", args->margin, "Empty cells around the model on every side")->check(CLI::Range(1, 64));
  sub->add_option("--method", args->method,
                  "Extractor: mc (marching cubes, default) or surface-nets (dual: one vertex per cell patch)")
      ->check(CLI::IsMember({"mc", "surface-nets"}));
  sub->add_flag("--rounded", args->rounded, "Relax vertices inside their cells (rounded edges, Fig. 1a)");
  sub->add_option("--noise", args->noise, "Gaussian noise sigma relative to the mean edge length (paper: 0.2)")
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--seed", args->seed, "Seed of the noise");
  sub->add_flag("--along-normals", args->along_normals, "Noise along vertex normals instead of isotropic");
  sub->add_flag("-q,--quiet", args->quiet, "No summary line");
  whet::app::add_output_option(sub, args->output);
  whet::app::add_encoding_option(sub, args->encoding);
  sub->callback([args] {
    if (!whet::mesh_format_from_extension(args->output))
      throw whet::IoError(args->output, 0, "unknown output extension (expected .obj, .off, .ply or .stl)");
    const auto t0 = std::chrono::steady_clock::now();
    whet::app::Progress progress;
    progress.status("reading " + args->input);
    std::vector<std::filesystem::path> inputs;
    std::vector<whet::MaterialSpec> materials;
    whet::MeshSoup soup;
    std::string method;
    whet::GridSpec spec;
    std::optional<whet::ImplicitScene> implicit;
    const bool nets = args->method == "surface-nets";
    whet::ResamplingOptions resampling;
    resampling.extractor = nets ? whet::GridExtractor::SurfaceNets : whet::GridExtractor::MarchingCubes;
    resampling.rounded = args->rounded;
    if (whet::is_scene_path(args->input)) {
      const whet::Scene scene = whet::load_scene(args->input);
      materials = scene.materials;
      inputs.push_back(args->input);
      if (!scene.ground_truth.implicit.is_null() && scene.patches.empty()) {
        try {
          implicit = whet::parse_implicit_scene(scene.ground_truth.implicit, "/ground_truth/implicit");
          implicit->check();
        } catch (const whet::InvalidInput& e) {
          throw whet::IoError(args->input, 0, e.what());
        }
      }
    }
    if (implicit) {
      const whet::Bounds b = whet::scene_bounds(*implicit);
      if (b.empty())
        throw whet::InvalidInput(args->input + ": the implicit scene is unbounded (intersect half-spaces with a box)");
      spec = whet::grid_for_bounds(b.min, b.max, args->res, args->margin);
      progress.status("sampling labels and extracting");
      soup = whet::resample_scene(*implicit, args->res, resampling, args->margin);
      method = nets ? "implicit labels + multi-label surface nets" : "implicit labels + multi-material marching cubes";
    } else {
      const whet::LoadedModel model = whet::load_model(args->input);
      if (model.empty()) throw whet::InvalidInput(args->input + ": nothing to sample");
      inputs = model.inputs;
      if (materials.empty()) materials = model.materials;
      whet::app::print_warnings(model.warnings);
      const whet::MeshSoup in = model.complex.to_soup();
      const whet::BoundingBox bb = whet::bounding_box(in);
      spec = whet::grid_for_bounds(bb.min, bb.max, args->res, args->margin);
      const std::vector<std::string> mats = whet::material_priority(in);
      progress.status("signed distance");
      if (mats.empty()) {
        // An unlabelled mesh: every triangle as given, one patch "isosurface".
        whet::MeshSoup all = in;
        all.triangle_patch.clear();
        all.patches.clear();
        soup = whet::extract_field(whet::signed_distance_grid(all, spec), spec,
                                   whet::PatchInfo{"isosurface", "outside", "solid"}, resampling);
        method = nets ? "signed distance + surface nets" : "signed distance + marching cubes";
      } else {
        soup = whet::resample_labelled_mesh(in, spec, resampling);
        method = mats.size() == 1
                     ? (nets ? "signed distance + surface nets" : "signed distance + marching cubes")
                     : (nets ? "per-material signed distance + multi-label surface nets"
                             : "per-material signed distance + multi-material marching cubes");
      }
    }
    if (args->noise > 0.0) {
      whet::NoiseOptions n;
      n.sigma_rel = args->noise;
      n.seed = args->seed;
      n.along_normals = args->along_normals;
      whet::add_gaussian_noise(soup, n);
    }
    if (soup.triangles.empty()) throw whet::InvalidInput(args->input + ": the sampled surface is empty (grid too coarse?)");
    progress.status("building");
    const whet::PatchComplex complex = whet::PatchComplex::from_soup(soup);
    whet::app::check_outputs(args->output, inputs);
    progress.status("writing " + args->output);
    whet::SaveOptions save;
    save.write.encoding = whet::app::parse_encoding(args->encoding);
    save.materials = materials;
    const auto warnings = whet::save_model(args->output, complex, save);
    progress.clear();
    whet::app::print_warnings(warnings);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!args->quiet)
      std::cout << args->output << ": " << complex.num_faces() << " triangles, " << complex.num_patches()
                << " patches; grid " << spec.dims[0] << "x" << spec.dims[1] << "x" << spec.dims[2] << " nodes, spacing "
                << spec.spacing << "; " << method << (args->rounded ? ", rounded" : "")
                << (args->noise > 0.0 ? ", noise " + std::to_string(args->noise) : std::string()) << "; "
                << seconds << " s\n";
  });
});

}  // namespace
