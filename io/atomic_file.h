#pragma once
// Atomic output files: everything is written to a temporary file in the target's folder
// and renamed over the target only when the writer commits, so a failed or interrupted
// write never leaves a partial file behind. Plus the same-file test the CLI uses to keep
// an input from being overwritten by accident.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace whet {

/// RAII temporary file. Construct, write bytes with write(), then commit(): the data is
/// flushed and the temporary is renamed to the target. If commit() is never reached
/// (exception, early return) the destructor removes the temporary; if the process is
/// killed by SIGINT/SIGTERM, the handler of io/signal_cleanup.h removes it.
class AtomicFile {
 public:
  /// Creates `.NAME.whet-tmp-PID-N` next to `target`. Throws IoError(target) when the
  /// folder does not exist or is not writable.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends bytes. Throws IoError(target) on a write error.
  void write(std::string_view bytes);
  /// Flushes, closes and renames the temporary over the target. Throws IoError on
  /// failure (the temporary is removed then). Calling it twice is an error.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temp_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
  int signal_slot_ = -1;  ///< io/signal_cleanup.h registration of temp_
};

/// Writes `bytes` to `target` atomically (AtomicFile in one call).
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

/// True when both paths exist and name the same file (std::filesystem::equivalent);
/// false when either does not exist. Never throws.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// Throws IoError(output) when `output` is one of `inputs` (same_file) and was not named
/// as output explicitly by the user (`named_explicitly` false: sidecar files such as an
/// OBJ's .mtl, or paths taken from a scene's output block).
void check_not_overwriting_input(const std::filesystem::path& output,
                                 const std::vector<std::filesystem::path>& inputs,
                                 bool named_explicitly);

}  // namespace whet
