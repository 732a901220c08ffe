// Mean-edge-relative parameters. See recover/parameters.h.
#include "recover/parameters.h"

#include <cmath>
#include <string>

#include "kernel/errors.h"
#include "kernel/measures.h"

namespace whet {
namespace {
void check_positive(double x, const char* field) {
  if (!std::isfinite(x) || x <= 0.0)
    throw InvalidInput(std::string(field) + " must be finite and > 0, got " + std::to_string(x));
}
}  // namespace

BilateralParams absolute_parameters(double mean_edge, const RelativeParameters& rel) {
  check_positive(mean_edge, "mean edge length");
  check_positive(rel.sigma_c_rel, "sigma_c_rel");
  check_positive(rel.sigma_s_rel, "sigma_s_rel");
  return BilateralParams{rel.sigma_c_rel * mean_edge, rel.sigma_s_rel * mean_edge};
}

BilateralParams absolute_parameters(const PatchComplex& complex, const RelativeParameters& rel) {
  const double e = mean_edge_length(complex);
  if (!(e > 0.0)) throw InvalidInput("the mesh has no edges (mean edge length is 0)");
  return absolute_parameters(e, rel);
}

}  // namespace whet
