// libFuzzer target: recover_sharp_edges on small complexes built from the input bytes.
// Byte 0 picks the construction:
//   even: a lattice box (1..4 cells per side) whose points are jittered by the next
//         bytes (up to +-0.45 cell, so needles, caps and near-coincident points occur),
//         with some triangles dropped, flipped or duplicated and two labels;
//   odd:  a free soup: up to 20 points on a 4^3 lattice and up to 40 triangles.
// The pipeline runs with validate_each_step on. It may throw InvalidInput (e.g. no
// edges); any other exception, a failed validate(), a changed topology or a flipped
// triangle is a finding.
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return whet::fuzz::run_recover(data, size);
}
