// libFuzzer target: the OFF reader (io/mesh_io.h parse_off) on arbitrary bytes, then
// welding, PatchComplex::from_soup and validate() on whatever it accepted.
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return whet::fuzz::run_off(data, size);
}
