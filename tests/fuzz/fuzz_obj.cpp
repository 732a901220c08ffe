// libFuzzer target: the OBJ reader (io/mesh_io.h parse_obj) on arbitrary bytes, then
// welding, PatchComplex::from_soup and validate() on whatever it accepted.
#include <cstdint>

#include "io/mesh_io.h"
#include "kernel/errors.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = whet::fuzz::as_text(data, size);
  whet::ReadInfo info;
  whet::MeshSoup soup;
  try {
    soup = whet::parse_obj(text, "fuzz.obj", {}, &info);
  } catch (const whet::IoError&) {
    return 0;  // a clear, documented rejection
  }
  (void)info;
  whet::fuzz::check_soup_contract(soup);
  whet::fuzz::build_and_validate(soup);
  return 0;
}
