// libFuzzer target: the batch file loader (io/batch_format.h load_batch: JSON syntax,
// whole-file validation, per-job option checks). It only validates; no job runs.
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return whet::fuzz::run_batch(data, size);
}
