// Inputs from other grid placements, resolutions and extractors, for the sampler sweep
// (bench/other_samplers.sh, docs/quality.md "Other samplers and grid placements").
//
//   sampler_variants GT.obj OUT_STEM [--res N] [--shift fx,fy,fz] [--rotate ax,ay,az,deg]
//                    [--method mc|sn] [--rounded] [--noise S [--seed K]] [--field]
//
// Reads a ground-truth mesh (labelled OBJ of the bundled models), rotates it about the
// centre of its bounding box (--rotate: axis and angle in degrees), samples its signed
// distance on a grid of N cells along the longest side whose origin is moved by
// (fx, fy, fz) cells (--shift, each in [-1, 1]: the bundled inputs put the box centred in
// the grid, a real sampler does not), and extracts it with our marching cubes (mc) or
// surface nets (sn), multi-material when the model has several materials (the same path
// as `whet sample MESH`), optionally relaxed in the cells (--rounded) or with Gaussian
// noise of S mean edges (--noise, isotropic, as `whet sample --noise`). Writes
//   OUT_STEM_gt.obj       the rotated ground truth (what the result is compared with),
//   OUT_STEM.obj          the extracted input,
//   OUT_STEM_field.npy    with --field, single-material models only: the signed distance
//                         (negative inside, a[i,j,k] = node (i,j,k), sidecar .npy.json with
//                         origin and spacing) for an outside extractor such as
//                         bench/skimage_mc.py.
// Exit status 2 on bad arguments, 1 on any error (message on stderr).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "io/model_io.h"
#include "io/volume_io.h"
#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/implicit.h"
#include "kernel/material_fields.h"
#include "kernel/measures.h"
#include "kernel/resampling.h"
#include "kernel/noise.h"
#include "kernel/signed_distance.h"

using namespace whet;

namespace {

struct Args {
  std::string gt, stem, method = "mc";
  int res = 64;
  Vec3 shift = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  double angle_deg = 0.0;
  bool rounded = false, field = false;
  double noise = 0.0;
  std::uint64_t seed = 1;
};

std::vector<double> parse_list(const std::string& s, std::size_t n, const char* what) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  if (out.size() != n) throw InvalidInput(std::string(what) + ": expected " + std::to_string(n) + " comma-separated numbers");
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw InvalidInput(s + ": missing value");
      return argv[++i];
    };
    if (s == "--res") a.res = std::stoi(next());
    else if (s == "--shift") {
      const auto v = parse_list(next(), 3, "--shift");
      a.shift = Vec3(v[0], v[1], v[2]);
      if (a.shift.cwiseAbs().maxCoeff() > 1.0) throw InvalidInput("--shift: each component in [-1, 1] cells");
    } else if (s == "--rotate") {
      const auto v = parse_list(next(), 4, "--rotate");
      a.axis = Vec3(v[0], v[1], v[2]);
      a.angle_deg = v[3];
      if (a.axis.norm() == 0.0) throw InvalidInput("--rotate: zero axis");
    } else if (s == "--method") {
      a.method = next();
      if (a.method != "mc" && a.method != "sn") throw InvalidInput("--method: mc or sn");
    } else if (s == "--rounded") a.rounded = true;
    else if (s == "--field") a.field = true;
    else if (s == "--noise") {
      a.noise = std::stod(next());
      if (!(a.noise >= 0.0 && a.noise <= 10.0)) throw InvalidInput("--noise: between 0 and 10 mean edges");
    } else if (s == "--seed") a.seed = std::stoull(next());
    else if (!s.empty() && s[0] == '-') throw InvalidInput("unknown option " + s);
    else pos.push_back(s);
  }
  if (pos.size() != 2) throw InvalidInput("usage: sampler_variants GT.obj OUT_STEM [options]");
  if (a.res < 4 || a.res > 1024) throw InvalidInput("--res: between 4 and 1024");
  a.gt = pos[0];
  a.stem = pos[1];
  return a;
}

int run(const Args& a) {
  LoadedModel model = load_model(a.gt);
  MeshSoup gt = model.complex.to_soup();
  if (!gt.labelled()) throw InvalidInput(a.gt + ": expected a labelled ground truth (OBJ groups outside|material)");
  const BoundingBox bb0 = bounding_box(gt);
  const Vec3 centre = 0.5 * (bb0.min + bb0.max);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(a.angle_deg * M_PI / 180.0, a.axis.normalized()).toRotationMatrix();
  for (Vec3& p : gt.positions) p = centre + R * (p - centre);
  const BoundingBox bb = bounding_box(gt);
  GridSpec spec = grid_for_bounds(bb.min, bb.max, a.res, 3);
  spec.origin += a.shift * spec.spacing;

  ResamplingOptions resampling;
  resampling.extractor = a.method == "sn" ? GridExtractor::SurfaceNets : GridExtractor::MarchingCubes;
  resampling.rounded = a.rounded;
  const std::vector<std::string> mats = material_priority(gt);
  MeshSoup out;
  if (a.field && mats.size() == 1) {
    // the field is written as well: computed once, extracted as resample_labelled_mesh does
    const ScalarGrid field = signed_distance_grid(material_boundary(gt, mats[0]), spec);
    write_volume(a.stem + "_field.npy", field);
    out = extract_field(field, spec, PatchInfo{"outside|" + mats[0], "outside", mats[0]}, resampling);
  } else {
    if (a.field) std::cerr << a.gt << ": several materials, no field written\n";
    out = resample_labelled_mesh(gt, spec, resampling);
  }
  if (out.triangles.empty()) throw InvalidInput(a.gt + ": the sampled surface is empty");
  if (a.noise > 0.0) add_gaussian_noise(out, NoiseOptions{a.noise, a.seed, false});
  SaveOptions save;
  save.materials = model.materials;
  save_model(a.stem + "_gt.obj", PatchComplex::from_soup(gt), save);
  save_model(a.stem + ".obj", PatchComplex::from_soup(out), save);
  std::printf("%s: %zu triangles, grid %dx%dx%d spacing %.6g, shift (%.3g %.3g %.3g) cells, rotation %.3g deg\n",
              (a.stem + ".obj").c_str(), out.triangles.size(), spec.dims[0], spec.dims[1], spec.dims[2], spec.spacing,
              a.shift.x(), a.shift.y(), a.shift.z(), a.angle_deg);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  try {
    a = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "sampler_variants: " << e.what() << "\n";
    return 2;
  }
  try {
    return run(a);
  } catch (const std::exception& e) {
    std::cerr << "sampler_variants: " << a.gt << ": " << e.what() << "\n";
    return 1;
  }
}
