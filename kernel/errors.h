#pragma once
// The exception hierarchy of whetstone. Every error a user can cause derives from
// std::runtime_error so callers can catch one type; the subclasses say whose fault it is.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace whet {

/// Input that cannot be processed (empty mesh, NaN coordinate, out-of-range index,
/// bad option value). The message names the offending item.
class InvalidInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A broken invariant of the patch complex (found by validate(), or an operator asked
/// to do something that would break one). The message names the patch and element.
class TopologyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that cannot be read or written. `file()` is the path, `line()` the 1-based
/// line for text formats (0 when unknown), `byte_offset()` the offset for binary formats
/// (-1 when not applicable). what() is "FILE:LINE: message" or "FILE: byte N: message".
class IoError : public std::runtime_error {
 public:
  IoError(const std::string& file, std::int64_t line, const std::string& message,
          std::int64_t byte_offset = -1)
      : std::runtime_error(format(file, line, message, byte_offset)),
        file_(file), line_(line), byte_offset_(byte_offset), message_(message) {}

  const std::string& file() const { return file_; }
  std::int64_t line() const { return line_; }
  std::int64_t byte_offset() const { return byte_offset_; }
  /// The message without the file/line prefix.
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, std::int64_t line,
                            const std::string& message, std::int64_t byte_offset) {
    if (byte_offset >= 0) return file + ": byte " + std::to_string(byte_offset) + ": " + message;
    if (line > 0) return file + ":" + std::to_string(line) + ": " + message;
    return file + ": " + message;
  }
  std::string file_;
  std::int64_t line_;
  std::int64_t byte_offset_;
  std::string message_;
};

}  // namespace whet
