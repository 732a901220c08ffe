// Recovery of an input whose marching cubes put corners exactly on grid nodes (other
// samplers: scikit-image's Lewiner marching cubes on the bundled cylinder's distance
// field, whose rims lie on grid nodes at 64^3, bench/other_samplers.sh sk64). Such an
// extractor leaves zero-area triangles of three collinear points that close T-junctions;
// dropping them (as from_soup did) cut slits into the surface, the slits' points became
// open-boundary points that recovery holds, and the rims next to them stayed chamfered
// (sk64 cylinder: f1 0.90 and 4 new flipped). kernel/collinear_split.h.
#include <doctest/doctest.h>

#include <cmath>

#include "io/mesh_io.h"
#include "kernel/feature_edges.h"
#include "kernel/measures.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"
#include "tests/recognition_sampled.h"

namespace {
using namespace whet;

// Inserts a T-junction closed by a collinear triangle on every edge of a triangle whose
// centroid is within `band` of a rim circle (r = 0.4, z = +-0.8): the edge (a, b) of
// (a, b, x) gets its midpoint m, (a, b, x) becomes (a, m, x) + (m, b, x), and (a, b, m)
// is added (what Lewiner's marching cubes makes where a corner lands on a node). Only
// one edge per triangle and no edge twice. Returns the soup; `added` counts them.
MeshSoup with_collinear_junctions(MeshSoup s, double band, int& added) {
  added = 0;
  std::vector<std::uint64_t> used;
  auto key = [](std::int32_t a, std::int32_t b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  };
  const std::size_t n = s.triangles.size();
  for (std::size_t t = 0; t < n; t += 3) {
    const Tri f = s.triangles[t];
    const Vec3 c = (s.positions[f[0]] + s.positions[f[1]] + s.positions[f[2]]) / 3.0;
    const double dr = std::hypot(c.x(), c.y()) - testmesh::kCylinderRadius;
    const double dz = std::abs(c.z()) - testmesh::kCylinderHalfHeight;
    if (std::hypot(dr, dz) > band) continue;
    bool clash = false;
    for (int k = 0; k < 3; ++k)
      clash = clash || std::find(used.begin(), used.end(), key(f[k], f[(k + 1) % 3])) != used.end();
    if (clash) continue;
    for (int k = 0; k < 3; ++k) used.push_back(key(f[k], f[(k + 1) % 3]));
    const std::int32_t a = f[0], b = f[1], x = f[2];
    s.positions.push_back(0.5 * (s.positions[a] + s.positions[b]));
    const auto m = static_cast<std::int32_t>(s.positions.size() - 1);
    s.triangles[t] = Tri{a, m, x};
    s.triangles.push_back(Tri{m, b, x});
    s.triangles.push_back(Tri{a, b, m});
    if (s.labelled()) s.triangle_patch.insert(s.triangle_patch.end(), 2, s.triangle_patch[t]);
    ++added;
  }
  return s;
}

// The soup without its zero-area triangles of distinct corners (the old from_soup).
MeshSoup without_collinear(MeshSoup s) {
  MeshSoup out = s;
  out.triangles.clear();
  out.triangle_patch.clear();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const Tri& f = s.triangles[t];
    if ((s.positions[f[1]] - s.positions[f[0]]).cross(s.positions[f[2]] - s.positions[f[0]]).squaredNorm() == 0.0)
      continue;
    out.triangles.push_back(f);
    if (s.labelled()) out.triangle_patch.push_back(s.triangle_patch[t]);
  }
  return out;
}

QualityReport against_truth(const PatchComplex& c, const MeshSoup& input) {
  static const MeshSoup truth = read_mesh(std::string(WHET_SOURCE_DIR) + "/models/gt/cylinder.obj");
  QualityOptions q;
  q.samples = 20000;
  return compare_quality(c.to_soup(), truth, q, &input);
}

}  // namespace

TEST_CASE("recover: collinear T-junction triangles of another marching cubes keep the surface closed and the rims sharp") {
  const MeshSoup clean = testmesh::sample_bundled_cylinder(40);
  const double h = 1.6 / 40.0;  // grid spacing: the cylinder's longest side / cells
  int added = 0;
  const MeshSoup junctions = with_collinear_junctions(clean, 1.5 * h, added);
  // midpoints of arbitrary coordinates are collinear only up to rounding: those stay as
  // slivers (kept before too); the exactly collinear ones are the case
  const std::size_t exact = junctions.triangles.size() - without_collinear(junctions).triangles.size();
  CAPTURE(added);
  REQUIRE(exact > 50);

  BuildReport build;
  PatchComplex fixed = PatchComplex::from_soup(junctions, &build);
  CHECK(build.split_collinear == exact);
  REQUIRE(fixed.num_patches() == 1);
  CHECK(patch_topology(fixed, 0).closed());
  CHECK(patch_topology(fixed, 0).euler_characteristic == 2);
  const MeshSoup fixed_in = fixed.to_soup();
  const RecoverReport r = recover_sharp_edges(fixed);
  fixed.validate();
  CHECK(r.topology_unchanged);
  const QualityReport q = against_truth(fixed, fixed_in);

  // the same input with the collinear triangles dropped: slits, held open boundaries
  const MeshSoup slit_soup = without_collinear(junctions);
  PatchComplex slit = PatchComplex::from_soup(slit_soup);
  const MeshSoup slit_in = slit.to_soup();
  recover_sharp_edges(slit);
  const QualityReport q_slit = against_truth(slit, slit_in);

  PatchComplex plain = PatchComplex::from_soup(clean);
  const MeshSoup plain_in = plain.to_soup();
  recover_sharp_edges(plain);
  const QualityReport q_plain = against_truth(plain, plain_in);
  CAPTURE(q.f1);
  CAPTURE(q_slit.f1);
  CAPTURE(q_plain.f1);
  CAPTURE(q.recall_strict);
  CAPTURE(q_slit.recall_strict);
  REQUIRE(q.input);
  CHECK(q.f1 >= q_plain.f1 - 0.02);       // as good as the input without the junctions
  CHECK(q.f1 > q_slit.f1 + 0.05);         // and clearly better than with the slits
  CHECK(q.input->new_flipped == 0);
  CHECK(q.input->topology_kept);
}
