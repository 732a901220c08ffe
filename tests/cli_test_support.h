#pragma once
// Helpers for tests that run the `whet` binary (WHET_BINARY_PATH) as a subprocess.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace whet::test {

/// A scratch folder under the system temp dir, unique per process and tag, removed at exit.
struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& tag)
      : dir(std::filesystem::temp_directory_path() / (tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
};

/// Runs `whet ARGS`, stdout and stderr into `log`; returns the exit code (-1 if killed).
inline int run_whet(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = std::string(WHET_BINARY_PATH) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The whole content of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace whet::test
