#include "recover/geometry_recovering.h"

#include <string>

#include "kernel/errors.h"

namespace whet {

std::vector<char> movable_sharp_points(const PatchComplex& complex,
                                       std::span<const char> sharp_point) {
  std::vector<char> move(static_cast<std::size_t>(complex.points_size()), 0);
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (static_cast<std::size_t>(p) >= sharp_point.size() || !sharp_point[static_cast<std::size_t>(p)])
      continue;
    const PointKind k = complex.kind(p);
    move[static_cast<std::size_t>(p)] = k == PointKind::Inner || k == PointKind::Common;
  }
  return move;
}

HermiteCollection recover_geometry(PatchComplex& complex, std::span<const char> sharp_point,
                                   const BilateralParams& params,
                                   const GeometryRecoveringOptions& options,
                                   GeometryRecoveringReport* report) {
  if (sharp_point.size() != static_cast<std::size_t>(complex.points_size()))
    throw InvalidInput("recover_geometry: sharp_point has " + std::to_string(sharp_point.size()) +
                       " entries for " + std::to_string(complex.points_size()) + " points");
  check_bilateral_params(params);
  if (options.passes < 0)
    throw InvalidInput("recover_geometry: passes must be >= 0, got " +
                       std::to_string(options.passes));
  const std::vector<Vec3> saved = complex.positions();
  const std::vector<char> move = movable_sharp_points(complex, sharp_point);
  GeometryRecoveringReport rep;
  for (const char m : move) rep.filtered_points += m ? 1u : 0u;
  if (options.passes > 0 && rep.filtered_points > 0) {
    FilterPassOptions pass;
    pass.move_mask = move;
    pass.threads = options.threads;
    bilateral_passes(complex, params, options.passes, pass);
    rep.passes = options.passes;
  }
  double sum = 0.0;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!move[static_cast<std::size_t>(p)]) continue;
    const double d = (complex.position(p) - saved[static_cast<std::size_t>(p)]).norm();
    rep.max_displacement = std::max(rep.max_displacement, d);
    sum += d;
  }
  if (rep.filtered_points > 0) rep.mean_displacement = sum / static_cast<double>(rep.filtered_points);
  HermiteCollection field(encode_hermite_units(complex), 2.0 * params.sigma_c);
  complex.positions() = saved;
  if (report) *report = rep;
  return field;
}

}  // namespace whet
