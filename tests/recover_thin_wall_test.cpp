// Geometry recovering's thin-wall lock (GeometryRecoveringOptions::thin_wall_lock): a slab
// thinner than the 2 sigma_c support has no keel on its walls, and the passes let the
// chamfers of its two edges push the walls outwards; the rims rebuilt there put triangles
// of the top beside a wall that has moved out (new flipped triangles on forming_plate's
// slab at surface nets and rounded 64^3, docs/recover-notes.md).
#include <doctest/doctest.h>

#include <numbers>
#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/grid.h"
#include "kernel/quality_metrics.h"
#include "kernel/surface_nets.h"
#include "recover/geometry_recovering.h"
#include "recover/recover_sharp_edges.h"
#include "sampled_fields.h"
#include "tests/recovery_case.h"

namespace {
using namespace whet;

/// forming_plate as the quality harness's sn64 (surface nets) or rounded64 variant samples
/// it, recovered with and without the thin-wall lock.
test::Recovered recovered(bool surface_nets_sampling, double thin_wall_lock) {
  ResamplingOptions sampling;
  sampling.extractor = surface_nets_sampling ? GridExtractor::SurfaceNets : GridExtractor::MarchingCubes;
  sampling.rounded = !surface_nets_sampling;
  RecoverOptions o;
  o.thin_wall_lock = thin_wall_lock;
  return test::recover_and_compare(test::harness_input("forming_plate", sampling), test::bundled_truth("forming_plate"),
                                   o);
}

void check_slab(bool surface_nets_sampling) {
  const test::Recovered with_run = recovered(surface_nets_sampling, 0.25);
  const test::Recovered without_run = recovered(surface_nets_sampling, 0.0);
  const QualityReport& with = with_run.quality;
  const QualityReport& without = without_run.quality;
  const RecoverReport& with_rep = with_run.report;
  const RecoverReport& without_rep = without_run.report;
  MESSAGE("new flipped without / with: " << without.input->new_flipped << " / " << with.input->new_flipped
          << ", f1 " << without.f1 << " / " << with.f1 << ", normal error " << without.normal_err_deg << " / "
          << with.normal_err_deg);
  CHECK(with_rep.geometry.locked_points > without_rep.geometry.locked_points);
  CHECK(without.input->new_flipped > 0);  // the miss of issue 7 (5 at sn64, 8 at rounded64)
  CHECK(with.input->new_flipped == 0);
  CHECK(with.input->new_self_intersections == 0);
  CHECK(with_rep.topology_unchanged);
  CHECK(with.f1 >= without.f1 - 0.005);
  CHECK(with.normal_err_deg <= without.normal_err_deg);
}

}  // namespace

TEST_CASE("recover: forming_plate's thin slab gets no new flipped triangle at surface nets 64^3 (thin-wall lock)") {
  check_slab(true);
}

TEST_CASE("recover: forming_plate's thin slab gets no new flipped triangle at rounded 64^3 (thin-wall lock)") {
  check_slab(false);
}

namespace {

/// Surface nets at 32 cells of a 1 x 1 block, turned by 20 degrees about a tilted axis:
/// a slab 0.1 thick (2 ||e||), or a block 0.5 thick with a slot 0.1 wide and 0.3 deep
/// cut into its top. Returns how many filtered points geometry recovering locked.
std::size_t locked_points(bool slab, double thin_wall_lock) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(20.0 * std::numbers::pi / 180.0, Vec3(0.1, 0.2, 1.0).normalized()).toRotationMatrix();
  const GridSpec spec = grid_for_bounds(Vec3::Constant(-0.8), Vec3::Constant(0.8), 32, 2);
  const ScalarGrid g = test::sample_field(spec, [&](const Vec3& p) {
    if (slab) return test::sd_box(p, Vec3::Zero(), R, Vec3(0.5, 0.5, 0.05));
    const double block = test::sd_box(p, Vec3::Zero(), R, Vec3(0.5, 0.5, 0.25));
    const double slot = test::sd_box(p, R * Vec3(0.0, 0.0, 0.25), R, Vec3(0.05, 0.7, 0.15));
    return std::max(block, -slot);
  });
  PatchComplex c = PatchComplex::from_soup(surface_nets(g, 0.0));
  RecoverOptions o;
  o.thin_wall_lock = thin_wall_lock;
  const RecoverReport rep = recover_sharp_edges(c, o);
  REQUIRE(!rep.noisy);
  CHECK(rep.topology_unchanged);
  return rep.geometry.locked_points;
}

}  // namespace

TEST_CASE("recover: the thin-wall lock takes a slab's walls, not a slot's floor") {
  // Measured: slab 60 -> 196 locked points, slot 180 -> 180 (its walls face each other).
  CHECK(locked_points(true, 0.25) > locked_points(true, 0.0) + 50);
  CHECK(locked_points(false, 0.25) == locked_points(false, 0.0));
}

TEST_CASE("recover: thin_wall_lock outside [0, 1] is refused") {
  GeometryRecoveringOptions g;
  g.side_lock_full = 0.25;
  g.side_lock_free = 0.5;
  g.thin_wall_lock = 1.5;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.thin_wall_lock = -0.1;
  CHECK_THROWS_AS(check_side_lock(g, "test"), InvalidInput);
  g.thin_wall_lock = 0.25;
  CHECK_NOTHROW(check_side_lock(g, "test"));
}
