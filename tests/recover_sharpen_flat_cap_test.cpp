// VertexSharpen's moves capped at the third face of a convex corner (recover/sharpen_flat_cap.h,
// RecoverOptions::sharpen_convex_cap; session 19, ca19): where a short face cuts a convex edge
// short, Eq. 4 at the face's tip follows the two other faces and the point runs on along
// their line past the cut plane; the hausdorff distance came out above the input's. Random
// seed 2 rand_poly_4 at surface nets 64^3 (the quality harness's sn64 of `whet make-models
// --set random --count 12 --seed 2`): hausdorff 0.0074 without the cap, 0.0043 with it
// (input 0.0060) (docs/recover-notes.md "Cut corners ... convex corners only (session 19, ca19)").
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "io/batch_format.h"
#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "kernel/resampling.h"
#include "kernel/shape_generators_random.h"
#include "recover/recover_sharp_edges.h"
#include "recover/sharpen_flat_cap.h"
#include "recover/vertex_sharpen.h"
#include "tests/recovery_case.h"
#include "tests/test_shapes.h"

using namespace whet;

namespace {

const BundledModel& seed2_poly4() {
  static const std::vector<BundledModel> models = random_models(RandomModelOptions{12, 2});
  const auto it = std::find_if(models.begin(), models.end(), [](const BundledModel& m) { return m.name == "rand_poly_4"; });
  REQUIRE(it != models.end());
  return *it;
}

MeshSoup seed2_input() {
  ResamplingOptions r;
  r.extractor = GridExtractor::SurfaceNets;
  return resample_scene(seed2_poly4().scene, 64, r);
}

test::Recovered seed2_recovered(bool cap) {
  RecoverOptions o;
  o.sharpen_convex_cap = cap;
  o.corner_refit_deg = 0.0;  // the corner unit refit (session 20-21) removes the cut corner by itself
  return test::recover_and_compare(seed2_input(), seed2_poly4().ground_truth, o);
}

std::size_t capped(const RecoverReport& r) {
  std::size_t n = r.final_sharpen.flat_capped;
  for (const auto& round : r.rounds) n += round.sharpen.flat_capped;
  return n;
}

// Units of a plane face: a grid of 0.25 x 0.25 cells (two units each, area 1/32) spanning
// [-2, 2] in the plane's two in-plane axes, clipped by `keep` (model units).
template <class Keep>
void add_face(std::vector<HermiteUnit>& out, const Vec3& origin, const Vec3& u, const Vec3& w, Keep keep) {
  const Vec3 n = u.cross(w).normalized();
  for (int i = -8; i < 8; ++i)
    for (int j = -8; j < 8; ++j)
      for (const double d : {0.08, 0.17}) {
        const Vec3 c = origin + (0.25 * i + d) * u + (0.25 * j + (0.25 - d)) * w;
        if (!keep(c)) continue;
        HermiteUnit h;
        h.center = c;
        h.area = 1.0 / 32.0;
        h.normal = n;
        h.patch = 0;
        out.push_back(h);
      }
}

std::vector<std::int32_t> all_within(const HermiteCollection& field, const Vec3& v, double r) {
  std::vector<std::int32_t> ids;
  field.gather_indices(v, r, {}, ids);
  std::erase_if(ids, [&](std::int32_t i) { return !((field.units()[static_cast<std::size_t>(i)].center - v).squaredNorm() < r * r); });
  return ids;
}

// The tip of a cut face (ca19b): x = 0 (+x) and y = 0 (+y) meet on the z axis, which runs into
// the cut face nf . p = 0, nf ~ (1, 1, 0.816), at 30 degrees.
const Vec3 kCutNormal = Vec3(1.0, 1.0, 0.816).normalized();

std::vector<HermiteUnit> cut_tip_units() {
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  const Vec3& nf = kCutNormal;
  const Vec3 fu = Vec3(1.0, -1.0, 0.0).normalized();
  const Vec3 fw = nf.cross(fu);  // fu x fw = nf
  std::vector<HermiteUnit> units;
  add_face(units, Vec3::Zero(), y, z, [&](const Vec3& c) { return c.y() < 0 && nf.dot(c) < 0; });
  add_face(units, Vec3::Zero(), z, x, [&](const Vec3& c) { return c.x() < 0 && nf.dot(c) < 0; });
  add_face(units, Vec3::Zero(), fu, fw, [&](const Vec3& c) { return c.x() < 0 && c.y() < 0; });
  return units;
}

}  // namespace

TEST_CASE("recover: VertexSharpen does not run a cut corner on past the cut face (random seed 2 rand_poly_4, sn64)") {
  const MeshSoup input = seed2_input();
  QualityOptions q;
  q.samples = 20000;
  const double input_hausdorff = compare_quality(input, seed2_poly4().ground_truth, q).hausdorff;
  const test::Recovered off = seed2_recovered(false);
  const test::Recovered on = seed2_recovered(true);
  MESSAGE("hausdorff input / off / on: " << input_hausdorff << " / " << off.quality.hausdorff << " / "
          << on.quality.hausdorff << ", capped moves " << capped(on.report));
  CHECK(!RecoverOptions{}.sharpen_convex_cap);              // off by default (its cost)
  CHECK(off.quality.hausdorff > input_hausdorff);           // 0.0074 against 0.0060 measured
  CHECK(on.quality.hausdorff <= input_hausdorff);           // 0.0043
  CHECK(capped(off.report) == 0);
  CHECK(capped(on.report) > 0);
  CHECK(on.quality.input->new_flipped == 0);
  CHECK(on.quality.input->new_self_intersections == 0);
  CHECK(on.report.topology_unchanged);
  CHECK(on.quality.f1 >= off.quality.f1 - 0.002);
  CHECK(on.quality.normal_err_deg <= off.quality.normal_err_deg + 0.01);
}

TEST_CASE("sharpen_flat_cap: a convex corner's third face caps the move, a concave edge never takes part") {
  SharpenFlatCapOptions o;
  o.mean_edge = 0.25;
  const double radius = 2.0;
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  {
    // the corner of the octant x, y, z <= 0: faces x = 0 (+x), y = 0 (+y), z = 0 (+z)
    std::vector<HermiteUnit> units;
    add_face(units, Vec3::Zero(), y, z, [](const Vec3& c) { return c.y() < 0 && c.z() < 0; });
    add_face(units, Vec3::Zero(), z, x, [](const Vec3& c) { return c.x() < 0 && c.z() < 0; });
    add_face(units, Vec3::Zero(), x, y, [](const Vec3& c) { return c.x() < 0 && c.y() < 0; });
    const HermiteCollection field(units, radius);
    const FlatUnits flat = find_flat_units(field, radius, o);
    const std::vector<char> flags = flat.all();
    CHECK(std::count(flags.begin(), flags.end(), 1) > static_cast<std::ptrdiff_t>(units.size() / 2));
    // on the x = 0 / y = 0 edge line below the corner: z = 0 is the face the line runs past,
    // but it runs into z = 0 at 90 degrees: a box corner, left alone by default (ca19b)
    const Vec3 v(0.0, 0.0, -0.5);
    std::vector<FlatCapPlane> box;
    convex_corner_planes(v, all_within(field, v, radius), field.units(), flat, o, box);
    CHECK(box.empty());
    o.max_cross_deg = 90.0;  // ca19's form: every crossing
    std::vector<FlatCapPlane> planes;
    convex_corner_planes(v, all_within(field, v, radius), field.units(), flat, o, planes);
    REQUIRE(!planes.empty());
    const bool has_top = std::any_of(planes.begin(), planes.end(), [&](const FlatCapPlane& p) { return p.normal.dot(z) > 0.99; });
    CHECK(has_top);
    // a move up the line to z = +0.5 stops tol_rel ||e|| over z = 0
    const Vec3 target(0.0, 0.0, 0.5);
    const double t = flat_cap_fraction(v, v, target, planes, o);
    CHECK(t == doctest::Approx((0.5 + o.tol_rel * o.mean_edge) / 1.0));
    // a move that stays below every plane is not capped
    CHECK(flat_cap_fraction(v, v, Vec3(-0.1, -0.1, -0.2), planes, o) == 1.0);
    // off the x = 0 / y = 0 edge line (0.5 above y = 0's plane): z = 0 is no third face there
    std::vector<FlatCapPlane> off_line;
    convex_corner_planes(Vec3(-0.3, 0.5, -0.5), all_within(field, Vec3(-0.3, 0.5, -0.5), radius), field.units(), flat,
                         o, off_line);
    const bool top_off = std::any_of(off_line.begin(), off_line.end(), [&](const FlatCapPlane& p) { return p.normal.dot(z) > 0.99; });
    CHECK(!top_off);
    o.max_cross_deg = SharpenFlatCapOptions{}.max_cross_deg;
  }
  {
    // the tip of a cut face (ca19b): x = 0 (+x) and y = 0 (+y) meet on the z axis, which runs
    // into the cut face n_F . p = 0, n_F ~ (1, 1, 0.816), at 30 degrees (under max_cross_deg)
    const Vec3& nf = kCutNormal;
    const HermiteCollection field(cut_tip_units(), radius);
    const FlatUnits flat = find_flat_units(field, radius, o);
    const Vec3 v(0.0, 0.0, -0.5);
    std::vector<FlatCapPlane> planes;
    convex_corner_planes(v, all_within(field, v, radius), field.units(), flat, o, planes);
    REQUIRE(!planes.empty());
    const bool has_cut = std::any_of(planes.begin(), planes.end(), [&](const FlatCapPlane& p) { return p.normal.dot(nf) > 0.99; });
    CHECK(has_cut);
    // a move up the line to z = +0.5 (0.25 over the cut plane) stops tol_rel ||e|| over it
    const Vec3 target(0.0, 0.0, 0.5);
    const double t = flat_cap_fraction(v, v, target, planes, o);
    CHECK(t < 1.0);
    CHECK(nf.dot(v + t * (target - v)) == doctest::Approx(o.tol_rel * o.mean_edge).epsilon(1e-9));
    // the same faces with the cut face steeper than max_cross_deg allows: no plane
    o.max_cross_deg = 25.0;
    std::vector<FlatCapPlane> steep;
    convex_corner_planes(v, all_within(field, v, radius), field.units(), flat, o, steep);
    CHECK(steep.empty());
    o.max_cross_deg = SharpenFlatCapOptions{}.max_cross_deg;
  }
  {
    // a groove's corner: the floor z = 0 (+z) for x > 0 meets the wall x = 0 (+x) for z > 0
    // in a concave edge (each one's units stand above the other's plane); the end face
    // y = 0 (-y) closes both
    std::vector<HermiteUnit> units;
    add_face(units, Vec3::Zero(), x, y, [](const Vec3& c) { return c.x() > 0 && c.y() > 0; });
    add_face(units, Vec3::Zero(), y, z, [](const Vec3& c) { return c.y() > 0 && c.z() > 0; });
    add_face(units, Vec3::Zero(), x, z, [](const Vec3& c) { return c.x() > 0 && c.z() > 0; });
    const HermiteCollection field(units, radius);
    const FlatUnits flat = find_flat_units(field, radius, o);
    const std::vector<char> flags = flat.all();
    CHECK(std::count(flags.begin(), flags.end(), 1) > static_cast<std::ptrdiff_t>(units.size() / 2));
    const Vec3 v(0.2, 0.5, 0.2);
    std::vector<FlatCapPlane> planes;
    convex_corner_planes(v, all_within(field, v, radius), field.units(), flat, o, planes);
    CHECK(planes.empty());
  }
}

TEST_CASE("sharpen_flat_cap: a mover's kept corner faces give the planes a fresh grouping gives, rebuilt only when its flat units change") {
  // The cut tip of the case above; the point walks up the x = 0 / y = 0 edge line across the
  // cut face in small steps, as a VertexSharpen mover does pass by pass (session 20: the
  // faces are kept per mover, the cap's cost).
  SharpenFlatCapOptions o;
  o.mean_edge = 0.25;
  const double radius = 2.0;
  const HermiteCollection field(cut_tip_units(), radius);
  const FlatUnits flat = find_flat_units(field, radius, o);
  CHECK(find_flat_units(field, radius, o, 2).all() == flat.all());  // threads do not matter
  ConvexCornerFaces kept;
  int rebuilds = 0, steps = 0, with_planes = 0;
  for (double zv = -1.0; zv <= 0.5; zv += 0.01, ++steps) {
    const Vec3 v(-0.001, -0.001, zv);
    std::vector<std::int32_t> support = all_within(field, v, radius);
    std::vector<FlatCapPlane> fresh;
    convex_corner_planes(v, support, field.units(), flat, o, fresh);
    std::erase_if(support, [&](std::int32_t i) { return !flat.is_flat(i); });
    sort_by_area(flat, support);
    rebuilds += update_convex_corner_faces(support, field.units(), o, kept);
    CHECK_FALSE(update_convex_corner_faces(support, field.units(), o, kept));  // the same list
    std::vector<FlatCapPlane> cached;
    convex_corner_planes(v, kept, field.units(), o, cached);
    REQUIRE(cached.size() == fresh.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      CHECK(cached[i].normal == fresh[i].normal);
      CHECK(cached[i].offset == fresh[i].offset);
    }
    with_planes += !fresh.empty();
  }
  MESSAGE("steps " << steps << ", rebuilds " << rebuilds << ", steps with planes " << with_planes);
  CHECK(with_planes > 0);
  CHECK(rebuilds < steps);
}

TEST_CASE("vertex_sharpen: flat units of another field are refused") {
  PatchComplex c = PatchComplex::from_soup(test::disk_soup(2, 8));
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(c.points_size()), 1);
  state.record_normals(c);
  const HermiteCollection field(encode_hermite_units(c), 1.0);
  VertexSharpenOptions v;
  v.params = {0.5, 0.5};
  v.flat_cap.mean_edge = 0.25;
  const HermiteCollection copy(encode_hermite_units(c), 1.0);  // the same units, another field
  const FlatUnits other(copy, 1.0, v.flat_cap);
  v.flat_units = &other;
  CHECK_THROWS_AS(vertex_sharpen(c, field, state, v), InvalidInput);
  const FlatUnits none;
  v.flat_units = &none;
  CHECK_THROWS_AS(vertex_sharpen(c, field, state, v), InvalidInput);
  const FlatUnits own(field, 1.0, v.flat_cap);
  v.flat_units = &own;
  CHECK_NOTHROW(vertex_sharpen(c, field, state, v));
  v.flat_units = nullptr;  // found in the call
  CHECK_NOTHROW(vertex_sharpen(c, field, state, v));
}

TEST_CASE("whet recover --sharpen-convex-cap: the option, its report and its batch key") {
  const test::Scratch scratch("whet_sharpen_convex_cap");
  const auto in = scratch.dir / "poly.obj", out = scratch.dir / "out.obj", report = scratch.dir / "r.json",
             log = scratch.dir / "log";
  write_mesh(in, seed2_input());
  auto capped_in = [](const nlohmann::json& j) {
    std::size_t n = j.at("final_sharpen").at("flat_capped").get<std::size_t>();
    for (const auto& r : j.at("rounds")) n += r.at("sharpen").at("flat_capped").get<std::size_t>();
    return n;
  };
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --sharpen-convex-cap true --report " +
                             report.string(),
                         log) == 0);
  const auto j = nlohmann::json::parse(test::slurp(report));
  CHECK(j.at("parameters").at("sharpen_convex_cap").get<bool>());
  CHECK(capped_in(j) > 0);
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --sharpen-convex-cap false --report " +
                             report.string(),
                         log) == 0);
  const auto j0 = nlohmann::json::parse(test::slurp(report));
  CHECK(!j0.at("parameters").at("sharpen_convex_cap").get<bool>());
  CHECK(capped_in(j0) == 0);
  REQUIRE(test::run_whet("recover " + in.string() + " -q -o " + out.string() + " --report " + report.string(), log) ==
          0);  // the default: off
  const auto jd = nlohmann::json::parse(test::slurp(report));
  CHECK(!jd.at("parameters").at("sharpen_convex_cap").get<bool>());
  CHECK(capped_in(jd) == 0);
  const nlohmann::json good = {{"recover", {{"sharpen_convex_cap", false}}}};
  CHECK(check_batch_options(good, "/defaults").empty());
  const nlohmann::json bad_key = {{"recover", {{"sharpen_convex_cap", 3.0}}}};
  CHECK(!check_batch_options(bad_key, "/defaults").empty());
}
