// libFuzzer target: the batch file loader (io/batch_format.h load_batch: JSON syntax,
// whole-file validation, per-job option checks). It only validates; no job runs.
#include <cstdint>

#include "io/batch_format.h"
#include "kernel/errors.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = whet::fuzz::write_scratch("batch.json", whet::fuzz::as_text(data, size));
  try {
    const whet::BatchFile batch = whet::load_batch(path);
    (void)batch;
  } catch (const whet::IoError&) {
  }
  return 0;
}
