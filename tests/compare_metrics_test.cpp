// The quality figures of `whet compare` on analytic cases, against a brute-force
// reference implementation, and the `whet compare` / `whet features` commands.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "kernel/feature_edges.h"
#include "kernel/measures.h"
#include "kernel/quality_metrics.h"
#include "kernel/triangle_intersection.h"

using whet::MeshSoup;
using whet::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- lattice shapes: points (i/n, j/n, l/n) shared exactly between faces ----
struct Lattice {
  MeshSoup soup;
  std::map<std::tuple<int, int, int>, int> index;
  int n = 1;
  double scale = 1.0, offset = 0.0;  // point = offset + scale * (i/n, j/n, l/n)
  int point(const std::array<int, 3>& p) {
    auto [it, inserted] = index.try_emplace({p[0], p[1], p[2]}, static_cast<int>(soup.positions.size()));
    if (inserted)
      soup.positions.push_back(Vec3(offset + scale * (double(p[0]) / n), offset + scale * (double(p[1]) / n),
                                    offset + scale * (double(p[2]) / n)));
    return it->second;
  }
  void tri(const std::array<int, 3>& a, const std::array<int, 3>& b, const std::array<int, 3>& c) {
    soup.triangles.push_back({point(a), point(b), point(c)});
  }
  static std::array<int, 3> at(int axis, int value, int u, int v) {
    std::array<int, 3> p{};
    p[axis] = value;
    p[(axis + 1) % 3] = u;
    p[(axis + 2) % 3] = v;
    return p;
  }
  // cell (u, v) of the face axis = value; normal along +axis when outward_positive
  void cell(int axis, int value, int u, int v, bool outward_positive) {
    const auto p00 = at(axis, value, u, v), p10 = at(axis, value, u + 1, v),
               p11 = at(axis, value, u + 1, v + 1), p01 = at(axis, value, u, v + 1);
    if (outward_positive) {
      tri(p00, p10, p11);
      tri(p00, p11, p01);
    } else {
      tri(p00, p11, p10);
      tri(p00, p01, p11);
    }
  }
};

/// Cube [offset, offset + scale]^3 with n x n cells per face, outward normals.
MeshSoup lattice_cube(int n, double scale = 1.0, double offset = 0.0) {
  Lattice L;
  L.n = n;
  L.scale = scale;
  L.offset = offset;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) L.cell(axis, side * n, u, v, side == 1);
  return L.soup;
}

/// The unit cube with its edge {x = 1, y = 1} chamfered k cells wide (cut plane
/// x + y = 2 - k/n, a 45-degree face).
MeshSoup chamfered_cube(int n, int k) {
  Lattice L;
  L.n = n;
  const int cut = 2 * n - k;
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v) {
      L.cell(0, 0, u, v, false);
      L.cell(1, 0, u, v, false);
      if (u + 1 <= n - k) L.cell(0, n, u, v, true);  // x = 1: u = y
      if (v + 1 <= n - k) L.cell(1, n, u, v, true);  // y = 1: v = x
    }
  for (int side = 0; side < 2; ++side) {
    const bool pos = side == 1;
    const int z = side * n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i + j + 2 <= cut) {
          L.cell(2, z, i, j, pos);
        } else if (i + j + 1 == cut) {  // keep the half below the cut
          const std::array<int, 3> a{i, j, z}, b{i + 1, j, z}, c{i, j + 1, z};
          if (pos) L.tri(a, b, c);
          else L.tri(a, c, b);
        }
      }
  }
  for (int a = 0; a < k; ++a)
    for (int l = 0; l < n; ++l) {
      const std::array<int, 3> p0{n - a, n - k + a, l}, p1{n - a - 1, n - k + a + 1, l},
          p2{n - a - 1, n - k + a + 1, l + 1}, p3{n - a, n - k + a, l + 1};
      L.tri(p0, p1, p2);
      L.tri(p0, p2, p3);
    }
  return L.soup;
}

whet::QualityOptions fast_options(std::size_t samples = 20000) {
  whet::QualityOptions o;
  o.samples = samples;
  return o;
}

// ---- brute-force reference (O(n * m)); shares only the samplers and the per-triangle
// measures with the library ----
struct Reference {
  double e_mean = 0, e_rms = 0, e_max = 0, e_mean_back = 0, e_max_back = 0;
  double normal_err_deg = 0;
  std::size_t flipped = 0;
  double recall = 0, precision = 0, f1 = 0, len_ratio = 0;
  std::size_t self_intersections = 0, sharp = 0, features = 0;
  double skinny = 0;
  double volume_ratio = 0;
};

const Vec3& P(const MeshSoup& s, int i) { return s.positions[static_cast<std::size_t>(i)]; }

MeshSoup surface(const MeshSoup& s) {
  MeshSoup out = s;
  out.triangles.clear();
  out.triangle_patch.clear();
  for (const auto& t : s.triangles)
    if (whet::triangle_cross(P(s, t[0]), P(s, t[1]), P(s, t[2])).squaredNorm() > 0.0) out.triangles.push_back(t);
  return out;
}

std::pair<double, int> brute_nearest(const MeshSoup& m, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  int face = -1;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    const double d = whet::point_triangle_distance(p, P(m, t[0]), P(m, t[1]), P(m, t[2]));
    if (d < best) {
      best = d;
      face = static_cast<int>(f);
    }
  }
  return {best, face};
}

double seg_dist(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

std::vector<whet::FeatureEdge> brute_edges(const MeshSoup& s, double angle_deg) {
  std::map<std::pair<int, int>, std::vector<int>> faces;
  for (std::size_t f = 0; f < s.triangles.size(); ++f) {
    const auto& t = s.triangles[f];
    if (whet::triangle_cross(P(s, t[0]), P(s, t[1]), P(s, t[2])).squaredNorm() == 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      auto& list = faces[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
      if (list.empty() || list.back() != static_cast<int>(f)) list.push_back(static_cast<int>(f));
    }
  }
  std::vector<whet::FeatureEdge> out;
  for (const auto& [e, fs] : faces) {
    if (fs.size() < 2) continue;
    double turn = 180.0;
    if (fs.size() == 2) {
      const auto &t0 = s.triangles[static_cast<std::size_t>(fs[0])], &t1 = s.triangles[static_cast<std::size_t>(fs[1])];
      const Vec3 n0 = whet::triangle_normal(P(s, t0[0]), P(s, t0[1]), P(s, t0[2]));
      const Vec3 n1 = whet::triangle_normal(P(s, t1[0]), P(s, t1[1]), P(s, t1[2]));
      turn = std::atan2(n0.cross(n1).norm(), n0.dot(n1)) * 180.0 / kPi;
    }
    if (fs.size() >= 3 || turn > angle_deg) out.push_back({e.first, e.second, turn, static_cast<int>(fs.size())});
  }
  return out;
}

Reference reference(const MeshSoup& result_in, const MeshSoup& gt_in, std::size_t samples, std::uint64_t seed) {
  Reference ref;
  const MeshSoup r = whet::weld_exact(result_in), g = whet::weld_exact(gt_in);
  const MeshSoup rs = surface(r), gs = surface(g);
  const double diag = whet::bounding_box(g).diagonal();
  double sum = 0, sum2 = 0, mx = 0;
  const auto fwd = whet::area_samples(rs, samples, seed);
  for (const Vec3& p : fwd) {
    const double d = brute_nearest(gs, p).first;
    sum += d;
    sum2 += d * d;
    mx = std::max(mx, d);
  }
  ref.e_mean = sum / double(fwd.size()) / diag;
  ref.e_rms = std::sqrt(sum2 / double(fwd.size())) / diag;
  for (const Vec3& p : r.positions) mx = std::max(mx, brute_nearest(gs, p).first);
  ref.e_max = mx / diag;
  sum = 0;
  mx = 0;
  const auto back = whet::area_samples(gs, samples, seed ^ whet::kBackSeedXor);
  for (const Vec3& p : back) {
    const double d = brute_nearest(rs, p).first;
    sum += d;
    mx = std::max(mx, d);
  }
  ref.e_mean_back = sum / double(back.size()) / diag;
  ref.e_max_back = mx / diag;
  double wsum = 0, asum = 0;
  for (const auto& t : r.triangles) {
    const Vec3 n = whet::triangle_normal(P(r, t[0]), P(r, t[1]), P(r, t[2]));
    if (n == Vec3::Zero()) continue;
    const int f = brute_nearest(gs, whet::triangle_centroid(P(r, t[0]), P(r, t[1]), P(r, t[2]))).second;
    const auto& u = gs.triangles[static_cast<std::size_t>(f)];
    const Vec3 m = whet::triangle_normal(P(gs, u[0]), P(gs, u[1]), P(gs, u[2]));
    const double angle = std::atan2(n.cross(m).norm(), n.dot(m)) * 180.0 / kPi;
    const double a = whet::triangle_area(P(r, t[0]), P(r, t[1]), P(r, t[2]));
    wsum += a * angle;
    asum += a;
    if (angle > 90.0) ++ref.flipped;
  }
  ref.normal_err_deg = wsum / asum;
  const auto sharp = brute_edges(r, std::acos(0.75) * 180.0 / kPi);
  const auto features = brute_edges(g, 50.0);
  ref.sharp = sharp.size();
  ref.features = features.size();
  const double ebar = whet::mean_edge_length(r);
  const auto gsamp = whet::edge_samples(g, features, 0.1 * ebar);
  std::size_t hit = 0;
  for (const auto& s : gsamp) {
    bool ok = false;
    for (const auto& e : sharp)
      if (e.turn_deg >= 0.75 * features[s.edge].turn_deg && seg_dist(s.point, P(r, e.a), P(r, e.b)) <= 0.5 * ebar)
        ok = true;
    hit += ok;
  }
  ref.recall = gsamp.empty() ? 1.0 : double(hit) / double(gsamp.size());
  const auto rsamp = whet::edge_samples(r, sharp, 0.1 * ebar);
  hit = 0;
  for (const auto& s : rsamp) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& e : features) best = std::min(best, seg_dist(s.point, P(g, e.a), P(g, e.b)));
    hit += best <= ebar;
  }
  ref.precision = rsamp.empty() ? 1.0 : double(hit) / double(rsamp.size());
  ref.f1 = ref.recall + ref.precision > 0 ? 2 * ref.recall * ref.precision / (ref.recall + ref.precision) : 0.0;
  ref.len_ratio = whet::total_length(r, sharp) / whet::total_length(g, features);
  for (std::size_t i = 0; i < r.triangles.size(); ++i)
    for (std::size_t j = i + 1; j < r.triangles.size(); ++j) {
      const auto &a = r.triangles[i], &b = r.triangles[j];
      bool share = false;
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y) share = share || a[x] == b[y];
      if (share || whet::is_degenerate_triangle(P(r, a[0]), P(r, a[1]), P(r, a[2])) ||
          whet::is_degenerate_triangle(P(r, b[0]), P(r, b[1]), P(r, b[2])))
        continue;
      ref.self_intersections += whet::triangles_intersect({P(r, a[0]), P(r, a[1]), P(r, a[2])},
                                                          {P(r, b[0]), P(r, b[1]), P(r, b[2])});
    }
  std::size_t skinny = 0;
  for (const auto& t : r.triangles)
    skinny += whet::triangle_min_angle(P(r, t[0]), P(r, t[1]), P(r, t[2])) < 10.0 * kPi / 180.0;
  ref.skinny = double(skinny) / double(r.triangles.size());
  ref.volume_ratio = whet::signed_volume(r) / whet::signed_volume(g);
  return ref;
}

/// A messy test mesh: chamfered cube with jittered points, a flipped triangle, a
/// triangle piercing a face, and a degenerate triangle.
MeshSoup messy_mesh() {
  MeshSoup m = chamfered_cube(6, 2);
  whet::SampleRng rng(99);
  for (auto& p : m.positions)
    p += 0.01 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
  std::swap(m.triangles[5][1], m.triangles[5][2]);
  const auto base = static_cast<int>(m.positions.size());
  m.positions.push_back(Vec3(0.3, 0.3, -0.2));
  m.positions.push_back(Vec3(0.4, 0.3, 0.2));
  m.positions.push_back(Vec3(0.3, 0.45, 0.2));
  m.positions.push_back(Vec3(2, 2, 2));
  m.positions.push_back(Vec3(2.5, 2.5, 2.5));
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base + 3, base + 4, base + 4});  // degenerate
  return m;
}

}  // namespace

TEST_CASE("compare: a unit cube against itself gives zero distances and f1 = 1") {
  const MeshSoup cube = lattice_cube(4);
  const whet::QualityReport r = whet::compare_quality(cube, cube, fast_options());
  // A sample on a triangle is at distance 0 up to the rounding of the closest point.
  CHECK(r.e_mean < 1e-15);
  CHECK(r.e_rms < 1e-15);
  CHECK(r.e_max < 1e-15);
  CHECK(r.e_mean_back < 1e-15);
  CHECK(r.hausdorff < 1e-15);
  CHECK(r.normal_err_deg == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(r.flipped == 0);
  CHECK(r.result_sharp_edges == 12 * 4);
  CHECK(r.gt_feature_edges == 12 * 4);
  CHECK(r.recall_strict == 1.0);
  CHECK(r.precision_10 == 1.0);
  CHECK(r.f1 == 1.0);
  CHECK(r.sharp_len_ratio == doctest::Approx(1.0));
  CHECK(r.self_intersections == 0);
  REQUIRE(r.volume_ratio.has_value());
  CHECK(*r.volume_ratio == doctest::Approx(1.0));
  CHECK(r.gt_diagonal == doctest::Approx(std::sqrt(3.0)));
  REQUIRE(r.patches.size() == 1);
  CHECK(r.patches[0].euler_characteristic == 2);
  CHECK(r.patches[0].boundary_loops == 0);
  CHECK(r.patches[0].faces == 6 * 4 * 4 * 2);
}

TEST_CASE("compare: a cube offset by d along its normals gives e_mean = d / diagonal") {
  const double d = 1e-3;
  const MeshSoup gt = lattice_cube(4);
  const MeshSoup grown = lattice_cube(8, 1.0 + 2 * d, -d);  // every face moved out by d
  const whet::QualityReport r = whet::compare_quality(grown, gt, fast_options());
  const double diag = std::sqrt(3.0);
  // Only the band within d of the cube's edges is farther than d (at most d*sqrt(3)).
  CHECK(r.e_mean * diag == doctest::Approx(d).epsilon(0.01));
  CHECK(r.e_mean * diag >= d * (1 - 1e-9));
  CHECK(r.e_rms >= r.e_mean);
  CHECK(r.e_max * diag == doctest::Approx(d * std::sqrt(3.0)).epsilon(1e-9));  // the corners
  CHECK(r.e_mean_back * diag == doctest::Approx(d).epsilon(1e-9));
  CHECK(r.e_max_back * diag == doctest::Approx(d).epsilon(1e-9));
  CHECK(r.hausdorff == r.e_max);
  CHECK(r.normal_err_deg == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(r.f1 == 1.0);
  REQUIRE(r.volume_ratio.has_value());
  CHECK(*r.volume_ratio == doctest::Approx(std::pow(1 + 2 * d, 3)));
}

TEST_CASE("compare: a chamfered edge is missed by recall_strict by exactly its share") {
  // n = 32, k = 1: chamfer width w = 1/32 just above 0.5 * mean edge * sqrt(2), so the
  // corners add or lose almost nothing; the chamfer turns 45 < 0.75 * 90 degrees.
  const MeshSoup gt = lattice_cube(4);
  const MeshSoup chamfered = chamfered_cube(32, 1);
  const whet::QualityReport r = whet::compare_quality(chamfered, gt, fast_options());
  const double share = 1.0 / 12.0;  // one of twelve unit edges
  CHECK(1.0 - r.recall_strict == doctest::Approx(share).epsilon(0.05));
  CHECK(r.sharp_len_ratio > 1.0);
  CHECK(r.sharp_len_ratio == doctest::Approx(1.0 + (2.0 - 1.0) / 12.0).epsilon(0.02));
  CHECK(r.flipped == 0);
  CHECK(r.self_intersections == 0);
  REQUIRE(r.patches.size() == 1);
  CHECK(r.patches[0].euler_characteristic == 2);
  CHECK(r.patches[0].boundary_loops == 0);
  REQUIRE(r.volume_ratio.has_value());
  CHECK(*r.volume_ratio == doctest::Approx(1.0 - 0.5 / (32.0 * 32.0)));
}

TEST_CASE("compare: a flipped triangle is counted, and against the input it is new") {
  const MeshSoup cube = lattice_cube(4);
  MeshSoup flipped = cube;
  std::swap(flipped.triangles[7][1], flipped.triangles[7][2]);
  const whet::QualityReport r = whet::compare_quality(flipped, cube, fast_options(), &cube);
  CHECK(r.flipped == 1);
  const double tri_share = 1.0 / double(cube.triangles.size());
  CHECK(r.normal_err_deg == doctest::Approx(180.0 * tri_share));
  REQUIRE(r.input.has_value());
  CHECK(r.input->flipped_input == 0);
  CHECK(r.input->new_flipped == 1);
  CHECK(r.input->flipped_by_correspondence);
  CHECK(r.input->new_self_intersections == 0);
  // The same file against itself: nothing new.
  const whet::QualityReport same = whet::compare_quality(flipped, cube, fast_options(), &flipped);
  CHECK(same.input->new_flipped == 0);
  CHECK(same.input->topology_kept);
}

namespace {

Vec3 centroid_of(const MeshSoup& s, std::size_t f) {
  const whet::Tri t = s.triangles[f];
  return whet::triangle_centroid(P(s, t[0]), P(s, t[1]), P(s, t[2]));
}

/// `soup` with triangle f split into three at its centroid: one point and two triangles more.
MeshSoup split_at_centroid(MeshSoup soup, std::size_t f) {
  const whet::Tri t = soup.triangles[f];
  const Vec3 c = centroid_of(soup, f);
  const whet::PointId m = static_cast<whet::PointId>(soup.positions.size());
  soup.positions.push_back(c);
  soup.triangles[f] = whet::Tri{t[0], t[1], m};
  soup.triangles.push_back(whet::Tri{t[1], t[2], m});
  soup.triangles.push_back(whet::Tri{t[2], t[0], m});
  if (soup.labelled()) {
    soup.triangle_patch.push_back(soup.triangle_patch[f]);
    soup.triangle_patch.push_back(soup.triangle_patch[f]);
  }
  return soup;
}

}  // namespace

TEST_CASE("compare: a flip that moved elsewhere is new by place though the count difference hides it") {
  // Session 26: the sweep's rd64r cylinder had one flipped triangle where the input had none
  // and lost the input's one elsewhere; with the triangle counts changed, new_flipped is a
  // count difference and read 0. flipped_away_from_input counts it.
  const MeshSoup cube = lattice_cube(4);
  const std::size_t here = 7;
  auto from_here = [&](std::size_t f) { return (centroid_of(cube, f) - centroid_of(cube, here)).norm(); };
  std::size_t far = 0;
  for (std::size_t f = 0; f < cube.triangles.size(); ++f)
    if (from_here(f) > from_here(far)) far = f;
  const double e = whet::mean_edge_length(cube);
  REQUIRE(from_here(far) > 3.0 * e);
  MeshSoup input = cube;
  std::swap(input.triangles[here][1], input.triangles[here][2]);
  // The result: the flip moved to `far`, and a third triangle is split so the counts differ.
  MeshSoup moved = cube;
  std::swap(moved.triangles[far][1], moved.triangles[far][2]);
  const std::size_t other = here + 1 == far ? here + 2 : here + 1;
  moved = split_at_centroid(moved, other);
  const whet::QualityReport r = whet::compare_quality(moved, cube, fast_options(), &input);
  REQUIRE(r.input.has_value());
  CHECK(r.flipped == 1);
  CHECK_FALSE(r.input->flipped_by_correspondence);
  CHECK(r.input->new_flipped == 0);
  CHECK(r.input->flipped_away_from_input == 1);
  // The flip kept in place (and the same split): nothing new by place either.
  MeshSoup kept = input;
  kept = split_at_centroid(kept, other);
  const whet::QualityReport k = whet::compare_quality(kept, cube, fast_options(), &input);
  REQUIRE(k.input.has_value());
  CHECK(k.flipped == 1);
  CHECK(k.input->flipped_away_from_input == 0);
  // The JSON and the table carry it.
  CHECK(whet::quality_report_json(r).find("\"flipped_away_from_input\":1") != std::string::npos);
  CHECK(whet::quality_report_table(r).find("flipped_away") != std::string::npos);
  // Its radius is checked.
  whet::QualityOptions bad = fast_options();
  bad.flip_match_edges = 0.0;
  CHECK_THROWS_AS(whet::compare_quality(moved, cube, bad, &input), whet::InvalidInput);
}

/// Appends a small free triangle (own points) with the given centroid and unit normal,
/// `size` across: (b - a) x (c - a) points along `normal`.
void add_free_triangle(MeshSoup& soup, const Vec3& centroid, const Vec3& normal, double size) {
  const Vec3 n = normal.normalized();
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  const auto first = static_cast<std::int32_t>(soup.positions.size());
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * kPi * k / 3.0;
    soup.positions.push_back(centroid + 0.5 * size * (std::cos(a) * u + std::sin(a) * v));
  }
  soup.triangles.push_back(whet::Tri{first, first + 1, first + 2});
}

TEST_CASE("compare: new flips by place beside a true edge are the edge effect, the others are listed") {
  // Session 30: the edge effect of docs/quality.md is a triangle lying within a few degrees
  // of its own true face with its centroid just past the edge, nearer the face across it.
  const MeshSoup cube = lattice_cube(4);
  const double e = whet::mean_edge_length(cube);
  const double deg = kPi / 180.0;
  MeshSoup result = cube;
  // A: 0.05 e past the face x = 1, 0.2 e below the edge {x = 1, z = 1}, tilted 2 degrees
  // off the top face's +z: 92 degrees from its nearest face (x = 1), 2 from the top face.
  add_free_triangle(result, Vec3(1.0 + 0.05 * e, 0.5, 1.0 - 0.2 * e), Vec3(-std::sin(2 * deg), 0, std::cos(2 * deg)),
                    0.1 * e);
  // B: on the top face, 1.4 e from every edge, pointing in: a fold, not the edge effect.
  add_free_triangle(result, Vec3(0.4, 0.6, 1.0), Vec3(0, 0, -1), 0.1 * e);
  // C: at A's place but turned 130 degrees from x = 1 and so 40 from the top face.
  add_free_triangle(result, Vec3(1.0 + 0.05 * e, 0.3, 1.0 - 0.2 * e), Vec3(std::cos(130 * deg), 0, std::sin(130 * deg)),
                    0.1 * e);
  const whet::QualityReport r = whet::compare_quality(result, cube, fast_options(), &cube);
  REQUIRE(r.input.has_value());
  CHECK(r.flipped == 3);
  CHECK(r.input->flipped_away_from_input == 3);
  CHECK(r.input->flipped_away_off_edge == 2);
  const auto& off = r.input->off_edge_flips;
  REQUIRE(off.size() == 2);  // B and C, in triangle order
  CHECK((off[0].centroid - Vec3(0.4, 0.6, 1.0)).norm() < 1e-12);
  CHECK(off[0].nearest_deg == doctest::Approx(180.0).epsilon(1e-9));
  CHECK(off[0].near_deg == doctest::Approx(180.0).epsilon(1e-9));
  CHECK(off[0].feature_edges == doctest::Approx(0.4 / e).epsilon(1e-9));
  CHECK(off[1].nearest_deg == doctest::Approx(130.0).epsilon(1e-9));
  CHECK(off[1].near_deg == doctest::Approx(40.0).epsilon(1e-9));
  CHECK(off[1].feature_edges == doctest::Approx(std::hypot(0.05, 0.2)).epsilon(1e-9));
  // A wider turn makes C the edge effect; a shorter reach makes A a listed one.
  whet::QualityOptions wide = fast_options();
  wide.edge_effect_turn_deg = 45.0;
  CHECK(whet::compare_quality(result, cube, wide, &cube).input->flipped_away_off_edge == 1);
  whet::QualityOptions short_reach = fast_options();
  short_reach.edge_effect_reach_edges = 0.1;
  CHECK(whet::compare_quality(result, cube, short_reach, &cube).input->flipped_away_off_edge == 3);
  // The list is capped, the count is not.
  whet::QualityOptions one = fast_options();
  one.max_listed_flips = 1;
  const whet::QualityReport capped = whet::compare_quality(result, cube, one, &cube);
  CHECK(capped.input->flipped_away_off_edge == 2);
  REQUIRE(capped.input->off_edge_flips.size() == 1);
  CHECK((capped.input->off_edge_flips[0].centroid - off[0].centroid).norm() == 0.0);
  // The JSON carries the count and the places; the table the count.
  const nlohmann::json j = nlohmann::json::parse(whet::quality_report_json(r));
  CHECK(j["input"]["flipped_away_off_edge"] == 2);
  REQUIRE(j["input"]["off_edge_flips"].size() == 2);
  CHECK(j["input"]["off_edge_flips"][1][3].get<double>() == doctest::Approx(130.0).epsilon(1e-9));
  CHECK(whet::quality_report_table(r).find("flipped_off_edge") != std::string::npos);
  // The thresholds are checked.
  for (auto set : {+[](whet::QualityOptions& o) { o.edge_effect_reach_edges = 0.0; },
                   +[](whet::QualityOptions& o) { o.edge_effect_slack_edges = -1.0; },
                   +[](whet::QualityOptions& o) { o.edge_effect_turn_deg = 90.0; }}) {
    whet::QualityOptions bad = fast_options();
    set(bad);
    CHECK_THROWS_AS(whet::compare_quality(result, cube, bad, &cube), whet::InvalidInput);
  }
}

TEST_CASE("compare: a hole changes the topology, a piercing triangle is a new self-intersection") {
  const MeshSoup cube = lattice_cube(4);
  MeshSoup holed = cube;
  holed.triangles.erase(holed.triangles.begin() + 3);
  const whet::QualityReport r = whet::compare_quality(holed, cube, fast_options(5000), &cube);
  REQUIRE(r.input.has_value());
  CHECK_FALSE(r.input->topology_kept);
  CHECK(r.patches[0].boundary_loops == 1);
  CHECK_FALSE(r.input->flipped_by_correspondence);

  MeshSoup pierced = cube;
  const auto base = static_cast<int>(pierced.positions.size());
  pierced.positions.push_back(Vec3(0.3, 0.3, -0.3));
  pierced.positions.push_back(Vec3(0.35, 0.3, 0.3));
  pierced.positions.push_back(Vec3(0.3, 0.35, 0.3));
  pierced.triangles.push_back({base, base + 1, base + 2});
  const whet::QualityReport p = whet::compare_quality(pierced, cube, fast_options(5000), &cube);
  CHECK(p.self_intersections >= 1);
  CHECK(p.input->self_intersections_input == 0);
  CHECK(p.input->new_self_intersections == p.self_intersections);
}

TEST_CASE("compare: self-intersections count crossing pairs and not touching neighbours") {
  MeshSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0),          // t0
                 Vec3(-1, -1, 1), Vec3(-1, 0, 2),                         // t1 shares point 0 with t0
                 Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3(3, 3, 0.2),  // t2 crosses t0
                 Vec3(1, 0, 0), Vec3(3, -1, 0), Vec3(3, 0, 0)};           // t3 coplanar, edge contact
  s.triangles = {{0, 1, 2}, {0, 3, 4}, {5, 6, 7}, {8, 9, 10}};
  std::vector<std::pair<whet::FaceId, whet::FaceId>> pairs;
  CHECK(whet::count_self_intersections(s, 1, &pairs) == 1);
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0] == std::pair<whet::FaceId, whet::FaceId>{0, 2});
  // coplanar overlap is counted
  s.positions.push_back(Vec3(0.2, 0.2, 0));
  s.positions.push_back(Vec3(1.2, 0.2, 0));
  s.positions.push_back(Vec3(0.2, 1.2, 0));
  s.triangles.push_back({11, 12, 13});  // overlaps t0 and is crossed by t2 too
  CHECK(whet::count_self_intersections(s, 2) == 3);
}

TEST_CASE("compare: the figures agree exactly with a brute-force reference") {
  const MeshSoup result = messy_mesh();
  const MeshSoup gt = lattice_cube(3);
  whet::QualityOptions o = fast_options(3000);
  const whet::QualityReport r = whet::compare_quality(result, gt, o);
  const Reference ref = reference(result, gt, o.samples, o.seed);
  CHECK(r.e_mean == ref.e_mean);
  CHECK(r.e_rms == ref.e_rms);
  CHECK(r.e_max == ref.e_max);
  CHECK(r.e_mean_back == ref.e_mean_back);
  CHECK(r.e_max_back == ref.e_max_back);
  CHECK(r.normal_err_deg == ref.normal_err_deg);
  CHECK(r.flipped == ref.flipped);
  CHECK(r.flipped >= 1);
  CHECK(r.result_sharp_edges == ref.sharp);
  CHECK(r.gt_feature_edges == ref.features);
  CHECK(r.recall_strict == ref.recall);
  CHECK(r.precision_10 == ref.precision);
  CHECK(r.f1 == ref.f1);
  CHECK(r.sharp_len_ratio == ref.len_ratio);
  CHECK(r.self_intersections == ref.self_intersections);
  CHECK(r.self_intersections >= 1);
  CHECK(r.degenerate_triangles == 1);
  CHECK(r.skinny_frac == ref.skinny);
  REQUIRE(r.volume_ratio.has_value());
  CHECK(*r.volume_ratio == ref.volume_ratio);
  CHECK(r.recall_strict > 0.0);
  CHECK(r.recall_strict < 1.0);
}

TEST_CASE("compare: results repeat bit for bit for a seed and any thread count") {
  const MeshSoup result = messy_mesh();
  const MeshSoup gt = lattice_cube(3);
  whet::QualityOptions o = fast_options(4000);
  o.threads = 1;
  const std::string one = whet::quality_report_json(whet::compare_quality(result, gt, o));
  o.threads = 2;
  const std::string two = whet::quality_report_json(whet::compare_quality(result, gt, o));
  o.threads = 3;
  const std::string three = whet::quality_report_json(whet::compare_quality(result, gt, o));
  CHECK(one == two);
  CHECK(one == three);
  o.seed = 12345;
  CHECK(whet::quality_report_json(whet::compare_quality(result, gt, o)) != one);
  // area samples: same seed same points; on the surface; spread by area
  const MeshSoup cube = lattice_cube(2);
  const auto a = whet::area_samples(cube, 60000, 5), b = whet::area_samples(cube, 60000, 5);
  CHECK(a == b);
  int on_bottom = 0;
  for (const Vec3& p : a) {
    const double dist_to_surface = std::min({p.x(), p.y(), p.z(), 1 - p.x(), 1 - p.y(), 1 - p.z()});
    CHECK(std::abs(dist_to_surface) < 1e-15);
    on_bottom += p.z() == 0.0;
  }
  CHECK(on_bottom / 60000.0 == doctest::Approx(1.0 / 6.0).epsilon(0.03));
}

TEST_CASE("compare: bad input gives a clear error") {
  const MeshSoup cube = lattice_cube(2);
  MeshSoup bad = cube;
  bad.triangles[3][1] = 999;
  CHECK_THROWS_WITH_AS(whet::compare_quality(bad, cube), doctest::Contains("triangle 3"), whet::InvalidInput);
  MeshSoup nan = cube;
  nan.positions[2].x() = std::nan("");
  CHECK_THROWS_WITH_AS(whet::compare_quality(nan, cube), doctest::Contains("point 2"), whet::InvalidInput);
  CHECK_THROWS_AS(whet::compare_quality(MeshSoup{}, cube), whet::InvalidInput);
  whet::QualityOptions o;
  o.samples = 0;
  CHECK_THROWS_AS(whet::compare_quality(cube, cube, o), whet::InvalidInput);
}

TEST_CASE("compare: weld_exact merges equal coordinates only, -0 == +0") {
  MeshSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-0.0, 0, 0), Vec3(1, 0, 0),
                 Vec3(std::nextafter(0.0, 1.0), 1, 0), Vec3(5, 5, 5)};
  s.triangles = {{0, 1, 2}, {3, 4, 5}};
  const MeshSoup w = whet::weld_exact(s);
  CHECK(w.positions.size() == 4);  // unused (5,5,5) dropped; 3 -> 0, 4 -> 1
  CHECK(w.triangles[1][0] == w.triangles[0][0]);
  CHECK(w.triangles[1][1] == w.triangles[0][1]);
  CHECK(w.triangles[1][2] != w.triangles[0][2]);
}

TEST_CASE("compare: feature edges and polylines of a cube and a non-manifold fin") {
  const MeshSoup cube = whet::weld_exact(lattice_cube(3));
  const auto edges = whet::feature_edges(cube);
  CHECK(edges.size() == 12 * 3);
  for (const auto& e : edges) CHECK(e.turn_deg == doctest::Approx(90.0));
  CHECK(whet::total_length(cube, edges) == doctest::Approx(12.0));
  const auto lines = whet::chain_polylines(edges);
  CHECK(lines.size() == 12);  // corners have three edges: every cube edge is one chain
  std::size_t segments = 0;
  for (const auto& l : lines) segments += l.size() - 1;
  CHECK(segments == edges.size());
  // --angle above 90 finds nothing
  whet::FeatureEdgeOptions o;
  o.angle_deg = 95;
  CHECK(whet::feature_edges(cube, o).empty());
  // A fin glued on an edge: that edge has three faces -> non-manifold, turn 180.
  MeshSoup fin = cube;
  const auto base = static_cast<int>(fin.positions.size());
  fin.positions.push_back(Vec3(0.5, 0.5, 2));
  // any edge of the last triangle (an edge with two faces) gets a third face
  const whet::Tri t = fin.triangles.back();
  fin.triangles.push_back({t[0], t[1], base});
  const auto fin_edges = whet::feature_edges(fin);
  int nonmanifold = 0;
  for (const auto& e : fin_edges) nonmanifold += e.nonmanifold();
  CHECK(nonmanifold == 1);
  // boundary edges are not sharp: a single triangle has none
  MeshSoup one;
  one.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  one.triangles = {{0, 1, 2}};
  CHECK(whet::feature_edges(one).empty());
}

// ---- the commands ----
namespace {
struct Run {
  int code = -1;
  std::string out;
};
Run run(const std::string& args) {
  Run r;
  const std::string cmd = std::string(WHET_BINARY_PATH) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("whet_compare_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
}  // namespace

TEST_CASE("compare: `whet compare` prints the figures and `whet features` writes polylines") {
  const auto dir = temp_dir("cli");
  const auto cube = dir / "cube.obj", chamfer = dir / "chamfer.ply";
  whet::write_mesh(cube, lattice_cube(3));
  whet::write_mesh(chamfer, chamfered_cube(8, 2));

  Run r = run("compare " + cube.string() + " " + cube.string() + " --json --samples 2000");
  CHECK(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("e_mean").get<double>() < 1e-15);
  CHECK(j.at("f1").get<double>() == 1.0);
  CHECK(j.at("samples").get<int>() == 2000);
  CHECK(j.at("patches").size() == 1);

  r = run("compare " + chamfer.string() + " " + cube.string() + " --samples 2000 --input " + cube.string());
  CHECK(r.code == 0);
  CHECK(r.out.find("recall_strict") != std::string::npos);
  CHECK(r.out.find("topology_kept") != std::string::npos);

  const auto edges_path = dir / "edges.obj";
  r = run("features " + chamfer.string() + " -o " + edges_path.string());
  CHECK(r.code == 0);
  std::ifstream in(edges_path);
  std::string line;
  int v = 0, segments = 0, polylines = 0;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("l ", 0) == 0) {
      ++polylines;
      std::istringstream ls(line.substr(2));
      int idx, count = 0;
      while (ls >> idx) {
        CHECK(idx >= 1);
        ++count;
      }
      segments += count - 1;
    }
  }
  // 7 whole edges (8 segments), 4 edges shortened by the chamfer (6), the 2 chamfer edges
  // (45 degrees, 8) and the 2 chamfer caps (90 degrees, 2 segments each)
  CHECK(segments == 7 * 8 + 4 * 6 + 2 * 8 + 2 * 2);
  CHECK(polylines >= 13);
  CHECK(v > 0);

  // errors: missing input (exit 1), wrong output extension (exit 1, no file)
  CHECK(run("compare " + (dir / "missing.obj").string() + " " + cube.string()).code == 1);
  CHECK(run("features " + cube.string() + " -o " + (dir / "edges.txt").string()).code == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "edges.txt"));
  CHECK(run("features " + cube.string()).code == 2);  // -o is required
  std::filesystem::remove_all(dir);
}

namespace {

// Two unit cubes side by side, materials A (x in [0, 1]) and B (x in [1, 2]), as one
// labelled soup: patches outside|A, outside|B and the interface A|B (held once), all
// shifted by `offset`.
MeshSoup two_material_blocks(const Vec3& offset) {
  MeshSoup s;
  s.patches = {{"outside|A", "outside", "A"}, {"outside|B", "outside", "B"}, {"A|B", "A", "B"}};
  // A quad (a, b, c, d counter-clockwise seen from its front) as two triangles.
  auto quad = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int patch) {
    const auto base = static_cast<std::int32_t>(s.positions.size());
    for (const Vec3& p : {a, b, c, d}) s.positions.push_back(p + offset);
    s.triangles.push_back({base, base + 1, base + 2});
    s.triangles.push_back({base, base + 2, base + 3});
    s.triangle_patch.insert(s.triangle_patch.end(), 2, patch);
  };
  for (int m = 0; m < 2; ++m) {
    const double x0 = m, x1 = m + 1.0;
    quad({x0, 0, 0}, {x0, 1, 0}, {x1, 1, 0}, {x1, 0, 0}, m);  // z = 0, outward -z
    quad({x0, 0, 1}, {x1, 0, 1}, {x1, 1, 1}, {x0, 1, 1}, m);  // z = 1
    quad({x0, 0, 0}, {x1, 0, 0}, {x1, 0, 1}, {x0, 0, 1}, m);  // y = 0
    quad({x0, 1, 0}, {x0, 1, 1}, {x1, 1, 1}, {x1, 1, 0}, m);  // y = 1
  }
  quad({0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}, 0);  // x = 0, A's outer end
  quad({2, 0, 0}, {2, 1, 0}, {2, 1, 1}, {2, 0, 1}, 1);  // x = 2, B's outer end
  quad({1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}, 2);  // x = 1, the interface, front = A
  return s;
}

}  // namespace

TEST_CASE("compare: the volume of a multi-material model is that of the union, wherever the origin is") {
  const MeshSoup here = two_material_blocks(Vec3::Zero()), there = two_material_blocks(Vec3(5.0, -3.0, 2.0));
  CHECK(enclosed_volume(here) == doctest::Approx(2.0));
  CHECK(enclosed_volume(there) == doctest::Approx(2.0));
  // Summing every triangle counts the interface once, so the sum moves with the origin.
  CHECK(std::abs(signed_volume(there) - signed_volume(here)) > 1.0);
  const whet::QualityReport r = whet::compare_quality(there, here, fast_options(2000));
  REQUIRE(r.volume_ratio);
  CHECK(*r.volume_ratio == doctest::Approx(1.0));
  // Without labels the soup is one closed surface plus a wall: every triangle counts.
  MeshSoup unlabelled = here;
  unlabelled.triangle_patch.clear();
  unlabelled.patches.clear();
  CHECK(enclosed_volume(unlabelled) == doctest::Approx(signed_volume(unlabelled)));
}
