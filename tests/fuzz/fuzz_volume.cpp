// libFuzzer target: the volume readers (io/volume_io.h read_volume) for VTK legacy,
// NumPy .npy (with an optional NAME.npy.json sidecar) and raw + JSON sidecar. The first
// byte picks the format; for two-file formats the rest is split at the first "#--#"
// into the JSON sidecar and the binary file. An accepted small grid also goes through
// marching cubes.
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return whet::fuzz::run_volume(data, size);
}
