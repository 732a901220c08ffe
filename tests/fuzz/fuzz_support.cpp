#include "tests/fuzz/fuzz_support.h"

#include <cmath>
#include <cstdio>

#include "io/weld.h"

namespace whet::fuzz {

void finding(const char* what) {
  if (finding_hook) finding_hook(what);
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

void check_soup_contract(const MeshSoup& soup) {
  for (const auto& p : soup.positions)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      finding("reader returned a non-finite position");
  const auto n = static_cast<std::int64_t>(soup.positions.size());
  for (const auto& t : soup.triangles)
    for (const auto i : t)
      if (i < 0 || i >= n) finding("reader returned an index out of range");
  if (!soup.triangle_patch.empty()) {
    if (soup.triangle_patch.size() != soup.triangles.size()) finding("labels misaligned");
    for (const auto l : soup.triangle_patch)
      if (l < 0 || static_cast<std::size_t>(l) >= soup.patches.size()) finding("label out of range");
  }
}

BuildReport build_and_validate(const MeshSoup& input) {
  MeshSoup soup = input;
  weld(soup);
  BuildReport report;
  PatchComplex complex = PatchComplex::from_soup(soup, &report);
  complex.validate();
  complex.garbage_collection();
  complex.validate();
  (void)complex.to_soup();
  return report;
}

}  // namespace whet::fuzz
