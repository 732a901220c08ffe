#include "io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/signal_cleanup.h"
#include "kernel/errors.h"

namespace whet {

namespace {
std::atomic<unsigned> temp_counter{0};
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw IoError(target_.string(), 0, "output folder '" + dir.string() + "' does not exist");
  if (std::filesystem::is_directory(target_, ec))
    throw IoError(target_.string(), 0, "output path is a directory");
  const std::string name = "." + target_.filename().string() + ".whet-tmp-" +
                           std::to_string(::getpid()) + "-" + std::to_string(temp_counter++);
  temp_ = dir / name;
  signal_slot_ = register_temporary(temp_.c_str());
  file_ = std::fopen(temp_.c_str(), "wbx");
  if (!file_) unregister_temporary(signal_slot_);
  if (!file_)
    throw IoError(target_.string(), 0,
                  std::string("cannot create temporary output file: ") + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
  unregister_temporary(signal_slot_);
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) throw IoError(target_.string(), 0, "write after commit");
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw IoError(target_.string(), 0, std::string("write failed: ") + std::strerror(errno));
}

void AtomicFile::commit() {
  if (!file_) throw IoError(target_.string(), 0, "commit called twice");
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed)
    throw IoError(target_.string(), 0, std::string("write failed: ") + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw IoError(target_.string(), 0, "cannot rename temporary file: " + ec.message());
  committed_ = true;
  unregister_temporary(signal_slot_);
  signal_slot_ = -1;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  AtomicFile f(target);
  f.write(bytes);
  f.commit();
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (!std::filesystem::exists(a, ec) || !std::filesystem::exists(b, ec)) return false;
  const bool eq = std::filesystem::equivalent(a, b, ec);
  return !ec && eq;
}

void check_not_overwriting_input(const std::filesystem::path& output,
                                 const std::vector<std::filesystem::path>& inputs,
                                 bool named_explicitly) {
  if (named_explicitly) return;
  for (const auto& in : inputs)
    if (same_file(output, in))
      throw IoError(output.string(), 0,
                    "refusing to overwrite input file '" + in.string() +
                        "' that was not named as output explicitly");
}

}  // namespace whet
