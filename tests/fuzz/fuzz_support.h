#pragma once
// Shared helpers of the libFuzzer targets (tests/fuzz/*.cpp, built with -DWHET_FUZZ=ON).
// The policy every target follows: a reader may return a result or throw the documented
// error type (whet::IoError for files, whet::InvalidInput for rejected values); anything
// else -- another exception, a crash, a sanitizer report, a hang -- is a bug that
// libFuzzer reports (an escaping exception calls std::terminate, i.e. abort).
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "kernel/mesh_soup.h"
#include "kernel/patch_complex.h"

namespace whet::fuzz {

/// The fuzz input as a string view.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A private scratch folder for targets whose reader takes a path (removed at exit).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    auto d = std::filesystem::path(base && *base ? base : "/tmp") /
             ("whet_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(), ec);
    });
    return d;
  }();
  return dir;
}

/// Writes `bytes` to scratch_dir()/name and returns the path.
inline std::filesystem::path write_scratch(const std::string& name, std::string_view bytes) {
  const auto path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();  // the harness itself failed, not the code under test
  return path;
}

/// Reports a finding: by default prints it and aborts (libFuzzer saves the input); the
/// doctest replay (tests/fuzz_regressions_test.cpp) sets finding_hook to throw instead.
[[noreturn]] void finding(const char* what);
inline void (*finding_hook)(const char* what) = nullptr;

/// What every reader promises about a soup it returns: finite positions, indices in
/// range, one valid label per triangle when labelled. Aborts (a finding) otherwise.
void check_soup_contract(const MeshSoup& soup);

/// Builds the patch complex of a soup that satisfies the reader contract and checks it:
/// from_soup must not throw on such a soup and validate() must hold.
BuildReport build_and_validate(const MeshSoup& soup);

}  // namespace whet::fuzz
