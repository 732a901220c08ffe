#pragma once
// Filter parameters relative to the mean edge length ||e|| (the unit of every parameter
// of the paper, Sec. 5.1) and their conversion to absolute lengths. See
// docs/recognition.md for the defaults and the measurements behind them.
#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"

namespace whet {

/// Default sigma_c / ||e||: Fig. 3 of the paper uses 1.5 (Table 1's sigma headers are
/// read swapped; see docs/recognition.md).
inline constexpr double kDefaultSigmaCRel = 1.5;
/// Default sigma_c / ||e|| of recognition (Sec. 3: the mollifier and the support of tau in
/// Eq. 8). Smaller than the recovering filter's: measured on the bundled models at 64^3
/// (docs/decisions.md), 1.0 tells a chamfered crease from a tight fillet that 1.5 marks
/// too, and gives better edges on every variant (mean f1 0.91 -> 0.97 clean).
inline constexpr double kDefaultRecognitionSigmaCRel = 1.0;
/// Default sigma_s / ||e||.
inline constexpr double kDefaultSigmaSRel = 0.5;

/// Mean-edge-relative filter parameters.
struct RelativeParameters {
  double sigma_c_rel = kDefaultSigmaCRel;
  double sigma_s_rel = kDefaultSigmaSRel;
};

/// sigma = rel * mean_edge. Throws InvalidInput when mean_edge or a rel value is not
/// finite and > 0 (the message names the field).
BilateralParams absolute_parameters(double mean_edge, const RelativeParameters& rel);

/// Same with ||e|| = mean_edge_length(complex); throws InvalidInput for a complex
/// without edges.
BilateralParams absolute_parameters(const PatchComplex& complex, const RelativeParameters& rel);

}  // namespace whet
