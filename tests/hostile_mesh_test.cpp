// Hostile meshes through recover_sharp_edges and compare (issue 11): for each generated
// input, no crash, validate() on the output, every patch's topology kept, no triangle
// flipped or self-intersecting that was not so before (compare_quality's input
// comparison against the input itself), and a warning where the result cannot be
// trusted. The generators are in tests/hostile_mesh_generators.h.
//
// Flips are counted against the exact surface the hostile soup samples (see run_hostile).
// A case marked may_fail would be an OPEN FINDING (docs/hardening.md, "hostile meshes"):
// it runs and reports every failed check without failing the suite. None is open. The
// last one, the duplicated + inverted box, had two triangles flipped more than its input
// (44 before the split and Eq. 8 fixes, then 38): the corners of the inverted triangles
// that from_soup cuts into patches of their own converged at box corners, and needles
// stayed along the edges next to them; fixed by holding those corners
// (recover/isolated_face_hold.h) and by splitting the caps the final sliver clean-up's
// collapses make. (The open box had one marginal flip, 90.7 degrees, until the boundary
// hold followed the support.) (The 1e-9 crack had one intersecting pair more than its
// input's 38: a sliver collapse on a hole's rim pushed the surface through the
// near-coincident copy floating in the hole; recover/collapse_intersection_guard.h.)
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <tuple>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/patch_orientation.h"
#include "kernel/quality_metrics.h"
#include "recover/recover_sharp_edges.h"
#include "tests/hostile_mesh_generators.h"

using namespace whet;

namespace {

struct HostileResult {
  BuildReport build;
  RecoverReport report;
  MeshSoup input, output;  // the built complex before and after, as soups
  QualityReport quality;   // output against input (ground truth = original = input)
  std::size_t flipped_in = 0, flipped_out = 0;  // against the truth, near-degenerate left out
  std::size_t degenerate_in = 0, degenerate_out = 0;
  std::size_t self_intersections_in = 0, self_intersections_out = 0;
};

bool has_warning(const RecoverReport& r, const std::string& word) {
  return std::any_of(r.warnings.begin(), r.warnings.end(),
                     [&](const std::string& w) { return w.find(word) != std::string::npos; });
}

// A triangle whose area is below 1e-6 of its longest edge squared has no meaningful
// orientation (the 1e-9 slivers turn over when a corner moves by 1e-9): such triangles
// are counted as degenerate, not as flipped. (Shape, not size: a small shell's
// triangles are not degenerate.)
constexpr double kDegenerateAreaRel = 1e-6;

// Triangles flipped (normal more than 90 degrees from the nearest triangle of `truth`)
// and near-degenerate triangles of `mesh`.
std::pair<std::size_t, std::size_t> flips_and_degenerates(const MeshSoup& mesh, const MeshSoup& truth) {
  const auto flags = flipped_triangles(mesh, truth, 1);
  std::size_t flipped = 0, degenerate = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.positions[static_cast<std::size_t>(tri[0])];
    const Vec3& b = mesh.positions[static_cast<std::size_t>(tri[1])];
    const Vec3& c = mesh.positions[static_cast<std::size_t>(tri[2])];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if (triangle_area(a, b, c) < kDegenerateAreaRel * longest * longest) ++degenerate;
    else if (flags[t]) ++flipped;
  }
  return {flipped, degenerate};
}

// Runs the whole check on one hostile soup and returns what happened. `truth` is the
// surface the hostile soup was made from (the exact box a sampled box samples): flips
// are counted against it, for the input and for the output, since the chamfered input
// itself is no reference for a recovered edge (an output triangle on one face of an
// edge is nearest to input triangles of the other face).
RecoverOptions hostile_options() {
  RecoverOptions options;
  options.rounds = 2;
  return options;
}

HostileResult run_hostile(const MeshSoup& soup, const MeshSoup& truth, const RecoverOptions& options = hostile_options()) {
  HostileResult h;
  PatchComplex complex = PatchComplex::from_soup(soup, &h.build);
  complex.validate();
  h.input = complex.to_soup();
  h.report = recover_sharp_edges(complex, options);
  complex.validate();
  CHECK(h.report.valid);
  CHECK(h.report.topology_unchanged);
  h.output = complex.to_soup();
  QualityOptions q;
  q.samples = 2000;
  q.threads = 1;
  h.quality = compare_quality(h.output, h.input, q, &h.input);
  REQUIRE(h.quality.input);
  // (compare's own topology_kept is not checked: it welds coincident points across
  // patches first, which changes an unwelded soup's decomposition; report.topology_unchanged
  // above is the pipeline's own, per-patch check)
  std::tie(h.flipped_in, h.degenerate_in) = flips_and_degenerates(h.input, truth);
  std::tie(h.flipped_out, h.degenerate_out) = flips_and_degenerates(h.output, truth);
  h.self_intersections_in = count_self_intersections(h.input, 1);
  h.self_intersections_out = count_self_intersections(h.output, 1);
  MESSAGE("flipped " << h.flipped_in << " -> " << h.flipped_out << ", degenerate " << h.degenerate_in
                     << " -> " << h.degenerate_out << ", self-intersections " << h.self_intersections_in
                     << " -> " << h.self_intersections_out);
  CHECK(h.flipped_out <= h.flipped_in);
  CHECK(h.degenerate_out <= h.degenerate_in);
  CHECK(h.self_intersections_out <= h.self_intersections_in);
  // compare also takes the raw hostile soup (duplicates, flips, slivers and all).
  const QualityReport raw = compare_quality(soup, h.input, q);
  CHECK(raw.result_triangles == soup.triangles.size());
  return h;
}

// The unit box [0,1]^3 that needle_cap_box samples, two triangles per face.
MeshSoup unit_box() { return weld_exact(hostile::needle_cap_box(1, 1, -1.0)); }

}  // namespace

TEST_CASE("hostile: a clean sampled box gives no warning (the baseline)") {
  const HostileResult h = run_hostile(hostile::sampled_box(), hostile::exact_box());
  CHECK(h.report.warnings.empty());
  CHECK(h.report.sharp_points > 0);
}

TEST_CASE("hostile: cap-heavy and needle-heavy boxes") {
  SUBCASE("caps") {
    MeshSoup s = hostile::needle_cap_box(6, 6, 0.01);
    const HostileResult h = run_hostile(weld_exact(s), unit_box());
    CHECK(has_warning(h.report, "skinny"));
  }
  SUBCASE("needles") {
    MeshSoup s = hostile::needle_cap_box(1, 24, -1.0);
    const HostileResult h = run_hostile(weld_exact(s), unit_box());
    CHECK(has_warning(h.report, "skinny"));
  }
}

TEST_CASE("hostile: holes") {
  const HostileResult h = run_hostile(hostile::with_holes(hostile::sampled_box(), 17), hostile::exact_box());
  CHECK(has_warning(h.report, "single triangle in the whole model"));
  CHECK(h.report.held_near_boundary > 0);
}

TEST_CASE("hostile: an open surface") {
  // With 2 rings held (before the hold followed the support, 2 sigma_c = 3 rings) one
  // triangle next to the open rim turned by 90.7 degrees: the sharp points of the third
  // ring had half a support and put the edge 0.024 outside the true one.
  const HostileResult h = run_hostile(hostile::clipped(hostile::sampled_box(), 0.2), hostile::exact_box());
  CHECK(has_warning(h.report, "single triangle in the whole model"));
  CHECK(h.report.held_near_boundary > 0);
}

TEST_CASE("hostile: the sharp points held next to a boundary are those whose support it cuts") {
  RecoverOptions o;
  CHECK(boundary_hold_rings(o) == 3);  // 2 sigma_c = 3 ||e|| at the default sigma_c
  o.sigma_c_rel = 1.0;
  CHECK(boundary_hold_rings(o) == 2);
  o.sigma_c_rel = 1.1;
  CHECK(boundary_hold_rings(o) == 3);
  o.boundary_hold_rings = 1;
  CHECK(boundary_hold_rings(o) == 1);
  o.boundary_hold_rings = -2;
  PatchComplex c = PatchComplex::from_soup(hostile::sampled_box(6));
  CHECK_THROWS_WITH_AS(recover_sharp_edges(c, o), doctest::Contains("boundary_hold_rings"), InvalidInput);
}

TEST_CASE("hostile: duplicated and inconsistently oriented faces are dropped or cut, not flipped") {
  // Was OPEN (38 flipped against the input's 36 with the paper's filter, 36 -> 35 with the
  // side lock only because 2 inverted triangles had turned over): the corners of the
  // inverted triangles converged at box corners (held now, next test case), and a needle
  // that the final sliver clean-up's collapses made along an edge stayed (caps are now
  // split again after the collapses).
  const MeshSoup s = hostile::duplicated_and_flipped(hostile::sampled_box(), 9, 23);
  SUBCASE("defaults") {
    const HostileResult h = run_hostile(s, hostile::exact_box());
    CHECK(h.build.dropped_duplicate > 0);
    CHECK(h.build.orientation_cuts > 0);
  }
  SUBCASE("the paper's filter (no side lock), where the finding was made") {
    RecoverOptions o = hostile_options();
    o.side_lock_free = 0.0;
    const HostileResult h = run_hostile(s, hostile::exact_box(), o);
    CHECK(h.build.orientation_cuts > 0);
  }
}

namespace {

// The faces whose orientation disagrees with the surface around them across the seams
// where the builder cut them off (kernel/patch_orientation.h: sign -1), as a soup on the
// complex's points.
MeshSoup inverted_faces(const PatchComplex& c) {
  const auto sign = seam_consistent_face_signs(c);
  MeshSoup s;
  s.positions = c.positions();
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f)
      if (!c.patch(i).is_deleted_face(f) && sign[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] < 0) {
        const Tri t = c.patch(i).face_points(f);
        s.triangles.push_back({t[0], t[1], t[2]});
      }
  return s;
}

double shortest_edge(const MeshSoup& s) {
  double shortest = 1e300;
  for (const auto& tri : s.triangles)
    for (std::size_t k = 0; k < 3; ++k)
      shortest = std::min(shortest, (s.positions[static_cast<std::size_t>(tri[k])] -
                                     s.positions[static_cast<std::size_t>(tri[(k + 1) % 3])]).norm());
  return shortest;
}

}  // namespace

TEST_CASE("hostile: the inverted triangles the builder cut off keep their shape and stay inverted") {
  // Regression: their corners are seam points that VertexSharpen moved like any sharp
  // point; at a box corner all three went to the corner, the triangle (which no collapse
  // may remove) shrank to 0.0004 across, some turned over to agree with the box (hiding
  // as many new flips in the count of the case above) and the surface around them ended
  // in needles. Their corners are now held (recover/isolated_face_hold.h).
  const MeshSoup truth = hostile::exact_box();
  for (const auto& [cells, period] : {std::pair{12, 23}, std::pair{10, 17}, std::pair{14, 29}}) {
    CAPTURE(cells);
    CAPTURE(period);
    PatchComplex c = PatchComplex::from_soup(
        hostile::duplicated_and_flipped(hostile::sampled_box(cells), 9, static_cast<std::size_t>(period)));
    const MeshSoup in = inverted_faces(c);
    RecoverOptions o;
    o.rounds = 2;
    recover_sharp_edges(c, o);
    const MeshSoup out = inverted_faces(c);
    const auto fi = flipped_triangles(in, truth, 1), fo = flipped_triangles(out, truth, 1);
    const auto flipped_in = std::count(fi.begin(), fi.end(), 1), flipped_out = std::count(fo.begin(), fo.end(), 1);
    MESSAGE("inverted " << in.triangles.size() << " -> " << out.triangles.size() << ", against the box "
                        << flipped_in << " -> " << flipped_out << ", shortest edge " << shortest_edge(in)
                        << " -> " << shortest_edge(out));
    REQUIRE(!in.triangles.empty());
    CHECK(flipped_in == static_cast<std::ptrdiff_t>(in.triangles.size()));
    CHECK(flipped_out == static_cast<std::ptrdiff_t>(out.triangles.size()));  // none turned to agree
    CHECK(shortest_edge(out) >= 0.5 * shortest_edge(in));
  }
}

TEST_CASE("hostile: coincident points") {
  SUBCASE("an unwelded soup is warned about") {
    const HostileResult h = run_hostile(hostile::unwelded(hostile::sampled_box(8)), hostile::exact_box());
    CHECK(has_warning(h.report, "unwelded"));
  }
}

TEST_CASE("hostile: near-coincident points (a crack of 1e-9)") {
  {
    const HostileResult h = run_hostile(hostile::near_coincident(hostile::sampled_box(), 1e-9, 7), hostile::exact_box());
    CHECK(has_warning(h.report, "single triangle in the whole model"));
  }
}

TEST_CASE("hostile: zero-area and near-zero-area triangles") {
  SUBCASE("exactly zero: dropped at build") {
    const HostileResult h = run_hostile(hostile::with_zero_area(hostile::sampled_box(), 5, false), hostile::exact_box());
    CHECK(h.build.dropped_degenerate > 0);
  }
  SUBCASE("1e-9 of an edge high: kept, and nothing flips") {
    const HostileResult h = run_hostile(hostile::with_zero_area(hostile::sampled_box(), 5, true), hostile::exact_box());
    CHECK(h.input.triangles.size() > hostile::sampled_box().triangles.size());
  }
}

TEST_CASE("hostile: disconnected shells of very different sizes are recovered at their own scales, with a note") {
  MeshSoup big = hostile::sampled_box(12);
  MeshSoup small = hostile::sampled_box(8, 1e-3, Vec3(3, 0, 0));
  for (auto& p : small.patches) p.name += "_small";
  const HostileResult h = run_hostile(hostile::concatenated(big, small),
                                        hostile::concatenated(hostile::exact_box(), hostile::exact_box(1e-3, Vec3(3, 0, 0))));
  CHECK(has_warning(h.report, "differ by a factor"));
}

TEST_CASE("hostile: offsets and scales") {
  SUBCASE("offset 1e6") {
    const HostileResult h = run_hostile(hostile::sampled_box(12, 1.0, Vec3(1e6, -1e6, 1e6)), hostile::exact_box(1.0, Vec3(1e6, -1e6, 1e6)));
    CHECK(h.report.warnings.empty());
    CHECK(h.report.sharp_points > 0);
  }
  SUBCASE("scale 1e-6") {
    const HostileResult h = run_hostile(hostile::sampled_box(12, 1e-6), hostile::exact_box(1e-6));
    CHECK(h.report.warnings.empty());
    CHECK(h.report.sharp_points > 0);
  }
  SUBCASE("scale 1e6") {
    const HostileResult h = run_hostile(hostile::sampled_box(12, 1e6), hostile::exact_box(1e6));
    CHECK(h.report.warnings.empty());
    CHECK(h.report.sharp_points > 0);
  }
  SUBCASE("scale 1e-6 at offset 1e6: rounding dominates, warned") {
    const HostileResult h = run_hostile(hostile::sampled_box(12, 1e-6, Vec3(1e6, 1e6, 1e6)),
                                        hostile::exact_box(1e-6, Vec3(1e6, 1e6, 1e6)));
    CHECK(has_warning(h.report, "coordinates are large"));
  }
}

TEST_CASE("hostile: a single triangle is left alone with a warning") {
  const HostileResult h = run_hostile(hostile::single_triangle(), hostile::single_triangle());
  CHECK(has_warning(h.report, "only 1 triangles"));
  CHECK(h.output.triangles.size() == 1);
}

TEST_CASE("hostile: an empty mesh is a clear InvalidInput, and so is comparing it") {
  const MeshSoup empty;
  PatchComplex complex = PatchComplex::from_soup(empty);
  complex.validate();
  CHECK_THROWS_WITH_AS(recover_sharp_edges(complex), doctest::Contains("no edges"), InvalidInput);
  CHECK_THROWS_AS(compare_quality(empty, hostile::single_triangle()), InvalidInput);
  CHECK_THROWS_AS(compare_quality(hostile::single_triangle(), empty), InvalidInput);
}

TEST_CASE("hostile: Laplacian relaxation never turns a triangle over its normal before the relaxation") {
  // Regression: each pass was checked against the normals at the start of THAT pass, so
  // a triangle could turn a little less than 90 degrees per pass and be upside down
  // after three (seen next to the near-zero-area slivers of this mesh).
  PatchComplex c = PatchComplex::from_soup(hostile::with_zero_area(hostile::sampled_box(), 5, true));
  std::vector<Vec3> before;
  std::vector<FaceRef> faces;
  for (PatchId i = 0; i < c.num_patches(); ++i)
    for (FaceId f = 0; f < c.patch(i).faces_size(); ++f) {
      const Tri t = c.face_points({i, f});
      faces.push_back({i, f});
      before.push_back(triangle_cross(c.position(t[0]), c.position(t[1]), c.position(t[2])));
    }
  const std::vector<char> all(static_cast<std::size_t>(c.points_size()), 1);
  LaplacianRelaxationOptions o;
  o.passes = 6;
  o.lambda = 1.0;
  const auto rep = relax_sharp_points(c, all, o);
  CHECK(rep.moves > 0);
  std::size_t flipped = 0;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const Tri t = c.face_points(faces[k]);
    if (triangle_cross(c.position(t[0]), c.position(t[1]), c.position(t[2])).dot(before[k]) <= 0.0) ++flipped;
  }
  CHECK(flipped == 0);
  c.validate();
}

TEST_CASE("hostile: relaxation leaves the corners of a triangle cut off into a patch of its own") {
  // Regression: the three corners of an inverted triangle are common points whose junction
  // "curve" is the triangle's own three edges; relaxing them along it shrank the triangle
  // and dragged the surface around it over.
  const MeshSoup s = hostile::duplicated_and_flipped(hostile::sampled_box(), 1000000, 23);
  PatchComplex c = PatchComplex::from_soup(s);
  std::vector<PointId> corners;  // the corners of the one-triangle pieces
  for (PatchId i = 0; i < c.num_patches(); ++i) {
    const PatchMesh& m = c.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f) && is_isolated_face(m, f))
        for (const PointId p : m.face_points(f)) corners.push_back(p);
  }
  REQUIRE(corners.size() > 30);
  std::vector<Vec3> before;
  for (const PointId p : corners) before.push_back(c.position(p));
  const std::vector<char> all(static_cast<std::size_t>(c.points_size()), 1);
  relax_sharp_points(c, all, {});
  std::size_t moved = 0;
  for (std::size_t k = 0; k < corners.size(); ++k) moved += c.position(corners[k]) != before[k];
  CHECK(moved == 0);
}
