#pragma once
// The methods the quality harness (bench/quality_harness.cpp) runs on every sampled input.
// A method takes the input as a patch complex and changes it in place; the harness
// measures the result with compare_quality() against the ground truth, beside the input.
//
// To add a method, append one entry to quality_methods() below (keep "input" first: the
// table always shows the starting point). Example:
//
//   {"bilateral30", [](whet::PatchComplex& c) { /* 30 passes of the filter */ }},
//   {"recover",     [](whet::PatchComplex& c) { whet::recover_sharp_edges(c); }},
//
// Names must be unique and contain no '|' (they become Markdown table cells and JSON
// strings). `--methods a,b` on the harness command line selects by name.
#include <functional>
#include <string>
#include <vector>

#include "kernel/patch_complex.h"
#include "recover/bilateral_filter.h"
#include "recover/parameters.h"
#include "recover/recover_sharp_edges.h"

namespace whet::bench {

struct QualityMethod {
  std::string name;
  std::function<void(PatchComplex&)> run;
};

inline std::vector<QualityMethod> quality_methods() {
  return {
      {"input", [](PatchComplex&) {}},  // the sampled mesh itself
      // The paper's Fig. 14e baseline: 30 passes of the bilateral filter on every vertex.
      {"bilateral30",
       [](PatchComplex& c) {
         bilateral_passes(c, absolute_parameters(c, RelativeParameters{}), 30);
       }},
      {"recover", [](PatchComplex& c) { recover_sharp_edges(c); }},  // ours, default options
  };
}

}  // namespace whet::bench
