#pragma once
// Internal helpers of the text readers: whole-file loading, line splitting with 1-based
// line numbers, whitespace tokenising and strict number parsing (std::from_chars, so
// "1.5x", "", "nan" and "inf" are told apart from numbers). Not part of the public API.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace whet::io_detail {

/// Reads a whole file as bytes. Throws IoError(file, 0, "cannot open ...") when it cannot.
std::string read_file_bytes(const std::filesystem::path& path);

/// Splits `line` at blanks (space, tab, CR, vertical tab, form feed) into `out` (cleared).
void split_tokens(std::string_view line, std::vector<std::string_view>& out);

/// Iterates the lines of a buffer; `number()` is the 1-based line number of the line
/// last returned by next(). A trailing CR is removed.
class LineCursor {
 public:
  explicit LineCursor(std::string_view data, std::size_t start = 0) : data_(data), pos_(start) {}
  bool next(std::string_view& line);
  std::int64_t number() const { return line_; }
  std::size_t offset() const { return pos_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 0;
};

/// Parses a whole token as a double (a leading '+' allowed). False if it is not one
/// number. Non-finite values ("nan", "inf", 1e999) parse; callers check std::isfinite.
bool parse_double(std::string_view token, double& value);
/// Parses a whole token as a signed 64-bit integer (a leading '+' allowed).
bool parse_int(std::string_view token, std::int64_t& value);

/// `token` shortened to at most 40 characters and quoted, for error messages.
std::string quote_token(std::string_view token);

/// Shortest decimal form of a double that reads back to the same bits (std::to_chars).
void append_double(std::string& out, double value);
/// Shortest decimal form of a float that reads back to the same float.
void append_float(std::string& out, float value);

}  // namespace whet::io_detail

namespace whet::io_detail {
/// A name usable as one blank-free token in a file header/group line: blanks and
/// control characters become '_', an empty name becomes `fallback`.
std::string token_safe_name(std::string_view name, std::string_view fallback);
/// Throws IoError(name, 0, "empty file") when data is empty or only blanks.
void require_not_blank(std::string_view data, const std::string& name);
}  // namespace whet::io_detail
