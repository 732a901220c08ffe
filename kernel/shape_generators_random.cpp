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

// Base slab, a block of a second material on it (partly overhanging its footprint is not
// allowed: it sits inside), optionally a neighbour of a third material against one side
// and a pocket carved from the base's top.
BundledModel random_assembly(Rng& rng, const std::string& name, double min_feature) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double lx = uniform(rng, 0.6, 1.0), ly = uniform(rng, 0.4, 0.8), h = uniform(rng, 0.15, 0.35);
    const double bx0 = uniform(rng, 0.0, 0.4) * lx, bx1 = bx0 + uniform(rng, 0.3, 0.6) * lx;
    const double by0 = uniform(rng, 0.0, 0.4) * ly, by1 = by0 + uniform(rng, 0.3, 0.6) * ly;
    const double bh = uniform(rng, 0.1, 0.3);
    BoxAssembly a;
    a.materials.push_back({"base", {{Vec3(0, 0, 0), Vec3(lx, ly, h)}}});
    a.materials.push_back({"block", {{Vec3(bx0, by0, h), Vec3(std::min(bx1, lx), std::min(by1, ly), h + bh)}}});
    std::ostringstream what;
    what.precision(3);
    what << "Base " << lx << " x " << ly << " x " << h << " with a block " << bh << " high on it";
    if (std::bernoulli_distribution(0.5)(rng)) {
      const double w = uniform(rng, 0.15, 0.3), nh = uniform(rng, 0.5, 1.5) * h;
      a.materials.push_back({"side", {{Vec3(lx, 0, 0), Vec3(lx + w, ly, nh)}}});
      what << ", a neighbour " << w << " wide and " << nh << " high against its +x side";
    }
    if (std::bernoulli_distribution(0.5)(rng)) {
      const double px0 = uniform(rng, 0.05, 0.5) * lx, px1 = px0 + uniform(rng, 0.15, 0.3) * lx;
      const double py0 = uniform(rng, 0.05, 0.5) * ly, py1 = py0 + uniform(rng, 0.15, 0.3) * ly;
      const double d = uniform(rng, 0.3, 0.7) * h;
      // the pocket may not touch the block (a carve under the block would undercut it)
      if (px1 > bx0 && px0 < bx1 && py1 > by0 && py0 < by1) continue;
      a.materials.push_back({"outside", {{Vec3(px0, py0, h - d), Vec3(px1, py1, h + 0.01)}}});
      what << ", a pocket " << d << " deep";
    }
    double deg = 0.0;
    a.placement = random_turn(rng, &deg);
    MeshSoup gt = box_assembly_mesh(a);
    // Smallest box side (the breakpoint grid's cells may be small without being features).
    double smallest = 1e300;
    for (const BoxMaterial& m : a.materials)
      for (const auto& [lo, hi] : m.boxes) smallest = std::min(smallest, (hi - lo).minCoeff());
    Vec3 lo = gt.positions[0], hi = lo;
    for (const Vec3& p : gt.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    if (smallest / (hi - lo).norm() < min_feature) continue;
    what << "; rotated " << deg << " deg.";
    return BundledModel{name, what.str(), box_assembly_scene(a), std::move(gt)};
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
