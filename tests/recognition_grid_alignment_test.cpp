// Recognition on the bundled cylinder (r = 0.4, h = 1.6) sampled as the quality harness
// does, with the grid as `whet sample` places it and shifted by a fraction of a cell.
// The harness's grid puts nodes exactly on the cylinder's top, bottom and side (its
// dimensions are whole cells), and the sampler labels a node on the surface outside:
// where a rim is tangent to a grid plane the whole corner cell is cut off, and no vertex
// lies within 1 ||e|| of the rim there. That is the 0.923 coverage ceiling of
// bench/results/recognition.md; with the grid moved off the surface the same detector
// covers the rims completely (docs/recognition.md).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "recover/recognition.h"
#include "tests/recognition_sampled.h"

namespace {
using namespace whet;

constexpr double kRadius = testmesh::kCylinderRadius, kHalfHeight = testmesh::kCylinderHalfHeight;

PatchComplex cylinder_on_grid(double shift_cells) {
  return PatchComplex::from_soup(testmesh::sample_bundled_cylinder(64, shift_cells));
}

struct RimCoverage {
  double ceiling = 0.0;  ///< rim samples within 1 ||e|| of any vertex
  double covered = 0.0;  ///< ... of a sharp vertex
};

/// The two rims sampled every 0.1 ||e|| (the coverage measure of issue 6).
RimCoverage rim_coverage(const PatchComplex& c, const SharpRegions& r) {
  const double e = mean_edge_length(c);
  std::size_t samples = 0, near_any = 0, near_sharp = 0;
  for (const double z : {-kHalfHeight, kHalfHeight}) {
    const int n = static_cast<int>(std::ceil(2.0 * std::numbers::pi * kRadius / (0.1 * e)));
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      const Vec3 q(kRadius * std::cos(a), kRadius * std::sin(a), z);
      bool any = false, sharp = false;
      for (PointId p = 0; p < c.points_size() && !sharp; ++p)
        if ((c.position(p) - q).norm() <= e) {
          any = true;
          sharp = r.sharp_point[static_cast<std::size_t>(p)] != 0;
        }
      ++samples;
      near_any += any;
      near_sharp += sharp;
    }
  }
  return {static_cast<double>(near_any) / static_cast<double>(samples),
          static_cast<double>(near_sharp) / static_cast<double>(samples)};
}

}  // namespace

TEST_CASE("recognition: a cylinder's rims are covered wherever the grid lets a vertex near them") {
  SUBCASE("grid on the surface (the bundled sampling): the input itself caps the coverage") {
    const PatchComplex c = cylinder_on_grid(0.0);
    const RimCoverage cov = rim_coverage(c, recognize_sharp_features(c));
    CAPTURE(cov.ceiling);
    CHECK(cov.ceiling < 0.95);
    CHECK(cov.covered == doctest::Approx(cov.ceiling).epsilon(0.005));
  }
  SUBCASE("grid off the surface: complete coverage") {
    for (const double shift : {0.1, 0.37}) {
      CAPTURE(shift);
      const PatchComplex c = cylinder_on_grid(shift);
      const RimCoverage cov = rim_coverage(c, recognize_sharp_features(c));
      CHECK(cov.ceiling == 1.0);
      CHECK(cov.covered >= 0.99);
    }
  }
}
