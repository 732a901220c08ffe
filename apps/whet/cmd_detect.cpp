// `whet detect IN [options] -o OUT.ply [--sharp-vertices FILE.xyz]`: bilateral
// sharp-feature recognition (Sec. 3 of the paper, recover/recognition.h) on a mesh or a
// scene. Writes the mesh as PLY with a per-vertex `sharp` and a per-face `sharp_region`
// int property and matching colours (for MeshLab / ParaView), and optionally the sharp
// vertices one `x y z` line each. Both files are written atomically.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/whet/cli_common.h"
#include "apps/whet/command_registry.h"
#include "io/atomic_file.h"
#include "io/mesh_io.h"
#include "io/model_io.h"
#include "kernel/errors.h"
#include "recover/recognition.h"

namespace {

struct DetectArgs {
  std::string input, output, sharp_vertices, encoding = "binary";
  std::optional<double> weld;
  whet::RecognitionOptions options;
};

/// Colours of the PLY: sharp vertices / sharp-region faces red, others light grey.
constexpr std::array<std::uint8_t, 3> kSharpRgb{220, 40, 30};
constexpr std::array<std::uint8_t, 3> kPlainRgb{200, 200, 200};

/// The complex as a soup (PatchComplex::to_soup order: live points ascending, faces per
/// patch in id order) with the recognition flags as PLY extras aligned with it.
whet::MeshSoup soup_with_flags(const whet::PatchComplex& c, const whet::SharpRegions& r,
                               whet::PlyExtras& extras) {
  whet::MeshSoup soup = c.to_soup();
  std::vector<int> vsharp, fsharp;
  vsharp.reserve(soup.positions.size());
  for (whet::PointId p = 0; p < c.points_size(); ++p)
    if (!c.users(p).empty()) vsharp.push_back(r.sharp_point[static_cast<std::size_t>(p)] ? 1 : 0);
  fsharp.reserve(soup.triangles.size());
  for (whet::PatchId i = 0; i < c.num_patches(); ++i) {
    const whet::PatchMesh& m = c.patch(i);
    for (whet::FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f))
        fsharp.push_back(r.sharp_region_face[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] ? 1 : 0);
  }
  if (vsharp.size() != soup.positions.size() || fsharp.size() != soup.triangles.size())
    throw whet::TopologyError("whet detect: the complex's soup is not aligned with its points and faces");
  for (int v : vsharp) extras.vertex_rgb.push_back(v ? kSharpRgb : kPlainRgb);
  for (int f : fsharp) extras.face_rgb.push_back(f ? kSharpRgb : kPlainRgb);
  extras.vertex_int.emplace_back("sharp", std::move(vsharp));
  extras.face_int.emplace_back("sharp_region", std::move(fsharp));
  return soup;
}

std::string sharp_xyz(const whet::PatchComplex& c, const whet::SharpRegions& r) {
  std::string out;
  char buf[96];
  for (whet::PointId p = 0; p < c.points_size(); ++p) {
    if (c.users(p).empty() || !r.sharp_point[static_cast<std::size_t>(p)]) continue;
    const whet::Vec3& x = c.position(p);
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", x.x(), x.y(), x.z());
    out += buf;
  }
  return out;
}

const bool registered = whet::app::register_command("detect", [](CLI::App& root) {
  auto args = std::make_shared<DetectArgs>();
  auto* sub = root.add_subcommand("detect", "Recognise the sharp-feature regions of a sampled mesh (Sec. 3)");
  sub->add_option("input", args->input, "Mesh (.obj .off .ply .stl) or scene (.json)")->required();
  sub->add_option("--sigma-c", args->options.sigma_c_rel, "Spatial support sigma_c, in mean edge lengths")
      ->check(whet::app::kPositive);
  sub->add_option("--sigma-s", args->options.sigma_s_rel, "Influence sigma_s, in mean edge lengths")
      ->check(whet::app::kPositive);
  sub->add_option("--cos-theta", args->options.cos_theta, "Sharp when tau(v) < cos theta (Eq. 8)")
      ->check(CLI::Range(-1.0, 1.0));
  sub->add_option("--passes", args->options.mollification_passes, "Bilateral mollification passes")
      ->check(whet::app::kNonNegative);
  sub->add_option("--tau-agree", args->options.tau_min_agreeing,
                  "Robust Eq. 8: a normal counts when this many others agree within 20 deg (0 = paper's plain min)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--smooth-normals", args->options.normal_smoothing_rel,
                  "Mollify face normals over this radius x mean edge before Eq. 8 (default 1.0, 0 = "
                  "the paper's raw normals)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--plain-check", args->options.plain_check_passes,
                  "Keep a sharp point only when a point within --plain-radius is also sharp after this "
                  "many plain (umbrella) smoothing passes: small blends are not creases (0 = off)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--plain-radius", args->options.plain_check_radius_rel,
                  "Radius of the plain-smoothing check, in mean edge lengths")
      ->check(whet::app::kNonNegative);
  sub->add_option("--area-ref", args->options.area_reference_passes,
                  "The area test compares with the area after this many passes (0 = the input's, as the paper)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--stretch", args->options.edge_stretch_tolerance,
                  "A pseudo-sharp edge stretched by more than this fraction is not a sharp-region edge "
                  "(negative = off)");
  sub->add_option("--feature-side-cos", args->options.feature_side_cos,
                  "Feature-side test: a sharp-region edge is dropped when each end has a side no "
                  "normal of the other end's support comes within acos(this) of (default 0.8)")
      ->check(CLI::Range(-0.999, 0.999));
  sub->add_flag("!--no-feature-sides", args->options.split_feature_sides,
                "Keep the edges the feature-side test would drop (the paper's regions)");
  sub->add_option("--threads", args->options.threads, "Worker threads (0 = all cores)")
      ->check(whet::app::kNonNegative);
  sub->add_option("--sharp-vertices", args->sharp_vertices, "Also write the sharp vertices, one `x y z` line each");
  whet::app::add_weld_option(sub, args->weld);
  whet::app::add_encoding_option(sub, args->encoding);
  whet::app::add_output_option(sub, args->output);
  sub->callback([args] {
    const std::filesystem::path out_path(args->output);
    if (whet::mesh_format_from_extension(out_path) != whet::MeshFormat::Ply)
      throw whet::IoError(args->output, 0, "the output of `whet detect` is a PLY file (.ply)");
    whet::LoadOptions lo;
    lo.weld_tolerance_rel = args->weld;
    const whet::LoadedModel model = whet::load_model(args->input, lo);
    if (model.empty())
      throw whet::IoError(args->input, 0, "no mesh to detect on (an implicit-only scene: sample it first)");
    whet::app::check_outputs(args->output, model.inputs);
    if (!args->sharp_vertices.empty()) whet::app::check_outputs(args->sharp_vertices, model.inputs);
    whet::app::print_warnings(model.warnings);

    whet::RecognitionReport rep;
    const whet::SharpRegions regions = whet::recognize_sharp_features(model.complex, args->options, &rep);

    whet::MeshWriteOptions wo;
    wo.encoding = whet::app::parse_encoding(args->encoding);
    const whet::MeshSoup soup = soup_with_flags(model.complex, regions, wo.ply_extras);
    // Both outputs are built in memory first; the PLY is committed before the .xyz.
    const std::string xyz = args->sharp_vertices.empty() ? std::string() : sharp_xyz(model.complex, regions);
    whet::app::print_warnings(whet::write_mesh(out_path, soup, wo));
    if (!args->sharp_vertices.empty()) whet::write_file_atomically(args->sharp_vertices, xyz);

    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%d points, %d faces, mean edge %.6g, sigma_c %.6g, sigma_s %.6g\n"
                  "%zu sharp vertices, %zu sharp-region edges, %zu sharp-region faces "
                  "(%zu pseudo-sharp faces, %zu unmarked by the area test)\n",
                  model.complex.num_points(), model.complex.num_faces(), rep.mean_edge, rep.sigma_c,
                  rep.sigma_s, rep.sharp_points, rep.sharp_region_edges, rep.sharp_region_faces,
                  rep.pseudo_sharp_faces, rep.unmarked_by_area);
    std::cout << buf;
    std::snprintf(buf, sizeof buf, "seconds: mollify %.2f, tau %.2f, regions %.2f\n", rep.seconds_mollify,
                  rep.seconds_tau, rep.seconds_regions);
    std::cout << buf;
  });
});

}  // namespace
