// The convex-corner cap's flat units decided as they are asked (recover/sharpen_flat_cap.h,
// FlatUnits; session 21, docs/recover-notes.md "Cut corners ..., sixth part"): the Recoverer
// keeps one FlatUnits for all its VertexSharpen calls. It only saves work: the flags and the
// positions must be the same bit for bit as flags decided all at once, or in each call.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "kernel/measures.h"
#include "kernel/patch_complex.h"
#include "kernel/resampling.h"
#include "kernel/shape_generators_random.h"
#include "recover/hermite.h"
#include "recover/sharpen_flat_cap.h"
#include "recover/vertex_sharpen.h"
#include "tests/recovery_case.h"

using namespace whet;

namespace {

// The bundled multi-material L bracket, marching cubes at 24^3: chamfered edges, corners of
// three faces and a junction between patches.
PatchComplex bracket() { return PatchComplex::from_soup(test::harness_input("mm_l_bracket", {}, 24)); }

// Random seed 2 rand_poly_4 at surface nets 48^3: cut corners, where the cap acts
// (tests/recover_sharpen_flat_cap_test.cpp has it at 64^3).
PatchComplex cut_corners() {
  static const BundledModel model = test::random_model(2, "rand_poly_4");
  ResamplingOptions r;
  r.extractor = GridExtractor::SurfaceNets;
  return PatchComplex::from_soup(resample_scene(model.scene, 48, r));
}

// Moves every third point by a fixed pseudo-random offset of up to `size` (model units), as
// the operators between two VertexSharpen calls move points (the collapse's midpoints).
void jolt(PatchComplex& c, double size, unsigned salt) {
  for (PointId p = 0; p < c.points_size(); ++p) {
    if ((static_cast<unsigned>(p) + salt) % 3 != 0 || c.kind(p) == PointKind::Unused) continue;
    const double a = std::sin(12.9898 * p + salt), b = std::sin(78.233 * p + 2 * salt), d = std::sin(37.719 * p + 3 * salt);
    c.set_position(p, c.position(p) + size * Vec3(a, b, d));
  }
}

}  // namespace

TEST_CASE("vertex_sharpen: flat units kept between calls give the positions of flat units made in each call") {
  const PatchComplex input = cut_corners();
  const double e = mean_edge_length(input);
  const HermiteCollection field(encode_hermite_units(input), e);
  MeshRecoveringState state;
  state.sharp_point.assign(static_cast<std::size_t>(input.points_size()), 1);
  state.record_input_normals(input);
  state.record_normals(input);
  VertexSharpenOptions v;
  v.params = BilateralParams{1.5 * e, 0.5 * e};
  v.passes = 4;
  v.threads = 2;
  v.flat_cap.mean_edge = e;
  const FlatUnits kept_flags(field, 2.0 * v.params.sigma_c, v.flat_cap);
  PatchComplex kept = input, fresh = input;
  std::size_t capped = 0;
  for (int call = 0; call < 4; ++call) {
    CAPTURE(call);
    VertexSharpenOptions with = v;
    with.flat_units = &kept_flags;  // decided as asked, kept between calls
    const VertexSharpenReport a = vertex_sharpen(kept, field, state, with);
    const VertexSharpenReport b = vertex_sharpen(fresh, field, state, v);  // made in the call
    CHECK(kept.positions() == fresh.positions());
    CHECK(a.moves == b.moves);
    CHECK(a.clamped == b.clamped);
    CHECK(a.flat_capped == b.flat_capped);
    capped += a.flat_capped;
    // the operators between two calls move points (small moves, then moves past the slack)
    const double size = call % 2 == 0 ? 0.02 * e : 0.6 * e;
    jolt(kept, size, static_cast<unsigned>(call));
    jolt(fresh, size, static_cast<unsigned>(call));
  }
  CHECK(capped > 0);
}

TEST_CASE("sharpen_flat_cap: flat units decided as asked, in any order and from several threads, are the eager ones") {
  const PatchComplex input = bracket();
  const double e = mean_edge_length(input);
  const HermiteCollection field(encode_hermite_units(input), e);
  SharpenFlatCapOptions o;
  o.mean_edge = e;
  const double radius = 3.0 * e;
  const std::vector<char> eager = find_flat_units(field, radius, o).all();
  REQUIRE(eager.size() == field.units().size());
  const auto flat = static_cast<std::size_t>(std::count(eager.begin(), eager.end(), 1));
  CHECK(flat > eager.size() / 4);  // the bracket's faces are mostly flat ...
  CHECK(flat < eager.size());      // ... but not its chamfers
  const FlatUnits lazy(field, radius, o);
  std::vector<char> asked(eager.size(), 0);
  // two threads ask the same units in opposite orders, a stride apart
  auto ask = [&](bool backwards) {
    for (std::size_t k = 0; k < eager.size(); ++k) {
      const std::size_t i = backwards ? eager.size() - 1 - k : k;
      if (i % 3 == 0) {
        const bool f = lazy.is_flat(static_cast<std::int32_t>(i));
        if (!backwards) asked[i] = f ? 1 : 0;
      }
    }
  };
  std::thread other(ask, true);
  ask(false);
  other.join();
  for (std::size_t i = 0; i < eager.size(); i += 3) REQUIRE(asked[i] == eager[i]);
  CHECK(lazy.all() == eager);  // the rest decided now
  CHECK(lazy.rank() == find_flat_units(field, radius, o).rank());
}
