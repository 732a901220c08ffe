#include "recover/laplacian_relaxation.h"

#include <string>

#include "kernel/errors.h"
#include "recover/vertex_sharpen.h"

namespace whet {

LaplacianRelaxationReport relax_sharp_points(PatchComplex& complex,
                                             std::span<const char> sharp_point,
                                             const LaplacianRelaxationOptions& options) {
  if (sharp_point.size() != static_cast<std::size_t>(complex.points_size()))
    throw InvalidInput("relax_sharp_points: sharp_point has " + std::to_string(sharp_point.size()) +
                       " entries for " + std::to_string(complex.points_size()) + " points");
  if (!(options.min_normal_cos >= 0.0 && options.min_normal_cos < 1.0))
    throw InvalidInput("relax_sharp_points: min_normal_cos must be in [0, 1), got " +
                       std::to_string(options.min_normal_cos));
  if (!(options.lambda > 0.0 && options.lambda <= 1.0))
    throw InvalidInput("relax_sharp_points: lambda must be in (0, 1], got " +
                       std::to_string(options.lambda));
  LaplacianRelaxationReport rep;
  // The neighbours each mover averages (fixed for the whole relaxation: no topology change).
  std::vector<PointId> movers;
  std::vector<std::vector<PointId>> ring;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!sharp_point[static_cast<std::size_t>(p)]) continue;
    const PointKind k = complex.kind(p);
    if (k == PointKind::Inner) {
      movers.push_back(p);
      ring.push_back(complex.point_neighbours(p));
    } else if (k == PointKind::Common) {
      const auto mine = complex.patches_around(p);
      std::vector<PointId> along;
      for (const PointId q : complex.point_neighbours(p))
        if (complex.is_common(q) && complex.patches_around(q) == mine) along.push_back(q);
      // A junction of three edges around one triangle (an inverted or glued-on triangle
      // that the builder cut into a patch of its own) is no curve to smooth along:
      // relaxing it only shrinks that triangle.
      const bool loop_of_three = along.size() == 2 && !complex.edge_copies(along[0], along[1]).empty();
      if (along.size() == 2 && !loop_of_three) {
        movers.push_back(p);
        ring.push_back(std::move(along));
      }
    }
  }
  // Every pass is checked against the normals the triangles had BEFORE the relaxation:
  // checking each pass against its own start let a triangle turn by up to 90 degrees per
  // pass, i.e. flip over three passes (found by the hostile-mesh tests: a box with holes).
  MeshRecoveringState guard;
  guard.record_normals(complex);
  guard.min_normal_cos = options.min_normal_cos;
  std::vector<Vec3> target(movers.size());
  for (int pass = 0; pass < options.passes; ++pass) {
    for (std::size_t k = 0; k < movers.size(); ++k) {
      Vec3 c = Vec3::Zero();
      for (const PointId q : ring[k]) c += complex.position(q);
      c /= static_cast<double>(ring[k].size());
      const Vec3& v = complex.position(movers[k]);
      target[k] = v + options.lambda * (c - v);
    }
    // Gauss-Seidel application of the Jacobi targets, each move checked against the
    // normals at the start of the pass.
    for (std::size_t k = 0; k < movers.size(); ++k) {
      const PointId p = movers[k];
      const Vec3 x = flip_safe_position(complex, guard, p, target[k], options.min_area,
                                        options.bisection_steps);
      if (x != target[k]) ++rep.clamped;
      if (x != complex.position(p)) ++rep.moves;
      complex.set_position(p, x);
    }
    ++rep.passes;
  }
  return rep;
}

}  // namespace whet
