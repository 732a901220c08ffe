// Random models (kernel/shape_generators_random.h).
#include "kernel/shape_generators_random.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "kernel/errors.h"
#include "kernel/shape_generators_unseen.h"

namespace whet {

namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

Vec3 unit_vector(Rng& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3 v(g(rng), g(rng), g(rng));
    if (v.norm() > 1e-3) return v.normalized();
  }
}

Transform random_turn(Rng& rng, double* deg) {
  *deg = uniform(rng, 10.0, 50.0);
  return Transform::rotation_deg(unit_vector(rng), *deg);
}

// Smallest edge of the ground truth's triangles against its bounding-box diagonal.
double min_edge_rel(const MeshSoup& soup) {
  Vec3 lo = soup.positions[0], hi = lo;
  for (const Vec3& p : soup.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double m = 1e300;
  for (const Tri& t : soup.triangles)
    for (int k = 0; k < 3; ++k)
      m = std::min(m, (soup.positions[std::size_t(t[k])] - soup.positions[std::size_t(t[(k + 1) % 3])]).norm());
  return m / (hi - lo).norm();
}

// A box with half extents in [0.25, 0.5] whose corners and edges 1-3 random planes cut off.
BundledModel random_polyhedron(Rng& rng, const std::string& name, double min_feature) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec3 half(uniform(rng, 0.25, 0.5), uniform(rng, 0.25, 0.5), uniform(rng, 0.25, 0.5));
    std::vector<UnseenHalfSpace> planes;
    for (int a = 0; a < 3; ++a)
      for (double s : {1.0, -1.0}) {
        Vec3 n = Vec3::Zero();
        n[a] = s;
        planes.push_back({n, half[a]});
      }
    const int cuts = std::uniform_int_distribution<int>(1, 3)(rng);
    std::ostringstream what;
    what.precision(3);
    what << "Box " << 2 * half.x() << " x " << 2 * half.y() << " x " << 2 * half.z() << " cut by " << cuts
         << " random plane(s) (offsets ";
    for (int c = 0; c < cuts; ++c) {
      const Vec3 n = unit_vector(rng);
      const double support = std::abs(n.x()) * half.x() + std::abs(n.y()) * half.y() + std::abs(n.z()) * half.z();
      const double t = uniform(rng, 0.55, 0.85);
      planes.push_back({n, t * support});
      what << (c ? ", " : "") << t;
    }
    double deg = 0.0;
    const Transform place = random_turn(rng, &deg);
    try {
      MeshSoup gt = convex_polyhedron_mesh(planes, "steel", place);
      if (min_edge_rel(gt) < min_feature) continue;
      what << " of the support); rotated " << deg << " deg.";
      ImplicitScene scene;
      scene.materials.push_back({"steel", convex_polyhedron_solid(planes, place)});
      return BundledModel{name, what.str(), scene, std::move(gt)};
    } catch (const InvalidInput&) {
      continue;  // a plane carries no face (cut away by another): draw again
    }
  }
  throw InvalidInput("random_models: no valid polyhedron in 1000 draws");
}

// The drawn dimensions of one assembly, in its own frame (the base's corner at the origin).
struct AssemblyDraw {
  double lx, ly, h;            // base
  double bx0, bx1, by0, by1;   // block footprint (inside the base's top)
  double bh;                   // block height
  bool side = false;
  double w = 0, nh = 0;        // neighbour against the base's +x side
  bool pocket = false;
  double px0 = 0, px1 = 0, py0 = 0, py1 = 0, d = 0;  // pocket in the base's top
};

// A gap narrower than `f` closed (below f/2) or opened to f: a strip of a face that thin
// is below what a sampler at the intended resolution resolves (session 13: seed 3's
// rand_mm_0 had a strip of the base's top 0.7 cells wide). No random number is drawn, so
// every other model of a seed stays as it was.
double legal_gap(double gap, double f) {
  if (gap <= 0.0 || gap >= f) return gap;
  return gap < 0.5 * f ? 0.0 : f;
}

// Moves `lo`..`hi` (a pocket's range) inside [f, extent - f], keeping its size.
void keep_inside(double& lo, double& hi, double extent, double f) {
  if (lo < f) hi += f - lo, lo = f;
  if (hi > extent - f) lo -= hi - (extent - f), hi = extent - f;
}

// Every face of the assembly at least `f` wide: the block's insets from the base's sides,
// the step between the neighbour's top and the base's top, the pocket's depth and its
// distances from the base's sides and from the block. A pocket that cannot be placed so is
// left out (drawing again would change every later model of the seed).
void legalise(AssemblyDraw& a, double f) {
  const double x1 = std::min(a.bx1, a.lx), y1 = std::min(a.by1, a.ly);
  a.bx0 = legal_gap(a.bx0, f), a.by0 = legal_gap(a.by0, f);
  a.bx1 = a.lx - legal_gap(a.lx - x1, f), a.by1 = a.ly - legal_gap(a.ly - y1, f);
  if (a.side) {
    const double step = legal_gap(std::abs(a.nh - a.h), f);
    a.nh = a.nh >= a.h ? a.h + step : a.h - step;
  }
  if (!a.pocket) return;
  a.d = std::max(a.d, f);
  // Away from the block along the axis where they face each other, then inside the base.
  auto away = [f](double& lo, double& hi, double block_lo, double block_hi) {
    if (hi <= block_lo && block_lo - hi < f) lo -= f - (block_lo - hi), hi = block_lo - f;
    if (lo >= block_hi && lo - block_hi < f) hi += f - (lo - block_hi), lo = block_hi + f;
  };
  if (a.py1 > a.by0 && a.py0 < a.by1) away(a.px0, a.px1, a.bx0, a.bx1);
  if (a.px1 > a.bx0 && a.px0 < a.bx1) away(a.py0, a.py1, a.by0, a.by1);
  keep_inside(a.px0, a.px1, a.lx, f);
  keep_inside(a.py0, a.py1, a.ly, f);
  // The base's top between the pocket and the block, where their ranges overlap.
  const bool over_x = a.px1 > a.bx0 && a.px0 < a.bx1, over_y = a.py1 > a.by0 && a.py0 < a.by1;
  const double gap_x = std::max(a.bx0 - a.px1, a.px0 - a.bx1), gap_y = std::max(a.by0 - a.py1, a.py0 - a.by1);
  const bool placed = !(over_x && over_y) && !(over_y && gap_x < f) && !(over_x && gap_y < f) && a.px0 >= f &&
                      a.py0 >= f && a.px1 <= a.lx - f && a.py1 <= a.ly - f;
  if (!placed) a.pocket = false;
}

// Base slab, a block of a second material on it (partly overhanging its footprint is not
// allowed: it sits inside), optionally a neighbour of a third material against one side
// and a pocket carved from the base's top.
BundledModel random_assembly(Rng& rng, const std::string& name, double min_feature) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    AssemblyDraw a;
    a.lx = uniform(rng, 0.6, 1.0), a.ly = uniform(rng, 0.4, 0.8), a.h = uniform(rng, 0.15, 0.35);
    a.bx0 = uniform(rng, 0.0, 0.4) * a.lx, a.bx1 = a.bx0 + uniform(rng, 0.3, 0.6) * a.lx;
    a.by0 = uniform(rng, 0.0, 0.4) * a.ly, a.by1 = a.by0 + uniform(rng, 0.3, 0.6) * a.ly;
    a.bh = uniform(rng, 0.1, 0.3);
    if (std::bernoulli_distribution(0.5)(rng)) {
      a.side = true;
      a.w = uniform(rng, 0.15, 0.3), a.nh = uniform(rng, 0.5, 1.5) * a.h;
    }
    if (std::bernoulli_distribution(0.5)(rng)) {
      a.pocket = true;
      a.px0 = uniform(rng, 0.05, 0.5) * a.lx, a.px1 = a.px0 + uniform(rng, 0.15, 0.3) * a.lx;
      a.py0 = uniform(rng, 0.05, 0.5) * a.ly, a.py1 = a.py0 + uniform(rng, 0.15, 0.3) * a.ly;
      a.d = uniform(rng, 0.3, 0.7) * a.h;
      // the pocket may not touch the block (a carve under the block would undercut it)
      if (a.px1 > a.bx0 && a.px0 < a.bx1 && a.py1 > a.by0 && a.py0 < a.by1) continue;
    }
    double deg = 0.0;
    const Transform placement = random_turn(rng, &deg);
    // The feature size against the diagonal of the assembly's own bounding box (rotation
    // does not change it; the block's place on the base does not either).
    const double top = std::max(a.h + a.bh, a.side ? a.nh : 0.0);
    legalise(a, min_feature * Vec3(a.lx + a.w, a.ly, top).norm());
    BoxAssembly box;
    box.materials.push_back({"base", {{Vec3(0, 0, 0), Vec3(a.lx, a.ly, a.h)}}});
    box.materials.push_back({"block", {{Vec3(a.bx0, a.by0, a.h), Vec3(a.bx1, a.by1, a.h + a.bh)}}});
    std::ostringstream what;
    what.precision(3);
    what << "Base " << a.lx << " x " << a.ly << " x " << a.h << " with a block " << a.bh << " high on it";
    if (a.side) {
      box.materials.push_back({"side", {{Vec3(a.lx, 0, 0), Vec3(a.lx + a.w, a.ly, a.nh)}}});
      what << ", a neighbour " << a.w << " wide and " << a.nh << " high against its +x side";
    }
    if (a.pocket) {
      box.materials.push_back({"outside", {{Vec3(a.px0, a.py0, a.h - a.d), Vec3(a.px1, a.py1, a.h + 0.01)}}});
      what << ", a pocket " << a.d << " deep";
    }
    box.placement = placement;
    MeshSoup gt = box_assembly_mesh(box);
    // Smallest box side (the breakpoint grid's cells may be small without being features).
    double smallest = 1e300;
    for (const BoxMaterial& m : box.materials)
      for (const auto& [lo, hi] : m.boxes) smallest = std::min(smallest, (hi - lo).minCoeff());
    Vec3 lo = gt.positions[0], hi = lo;
    for (const Vec3& p : gt.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    if (smallest / (hi - lo).norm() < min_feature) continue;
    what << "; rotated " << deg << " deg.";
    return BundledModel{name, what.str(), box_assembly_scene(box), std::move(gt)};
  }
  throw InvalidInput("random_models: no valid assembly in 1000 draws");
}

}  // namespace

std::vector<BundledModel> random_models(const RandomModelOptions& options) {
  if (options.count < 1) throw InvalidInput("random_models: count must be at least 1");
  if (!(options.min_feature_rel > 0.0 && options.min_feature_rel < 0.3))
    throw InvalidInput("random_models: min_feature_rel must be in (0, 0.3)");
  Rng rng(options.seed);
  std::vector<BundledModel> out;
  for (int k = 0; k < options.count; ++k) {
    const std::string id = std::to_string(k / 2);
    out.push_back(k % 2 == 0 ? random_polyhedron(rng, "rand_poly_" + id, options.min_feature_rel)
                             : random_assembly(rng, "rand_mm_" + id, options.min_feature_rel));
  }
  return out;
}

}  // namespace whet
