#include "io/text_scan.h"
#include "io/resource_limits.h"

#include <charconv>
#include <limits>
#include <fstream>
#include <iterator>
#include <sstream>

#include "kernel/errors.h"

namespace whet::io_detail {

std::string read_file_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError(path.string(), 0, "is a directory, expected a file");
  check_file_budget(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string(), 0, "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError(path.string(), 0, "read error");
  return std::move(ss).str();
}

namespace {
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

void split_tokens(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && is_blank(line[i])) ++i;
    if (i >= n) break;
    std::size_t j = i;
    while (j < n && !is_blank(line[j])) ++j;
    out.push_back(line.substr(i, j - i));
    i = j;
  }
}

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= data_.size()) return false;
  std::size_t end = data_.find('\n', pos_);
  if (end == std::string_view::npos) end = data_.size();
  line = data_.substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end + 1;
  ++line_;
  return true;
}

bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves value unchanged on overflow: report it as infinite so callers
    // give the non-finite error, not "not a number".
    if (ptr != last) return false;
    value = std::numeric_limits<double>::infinity();
    return true;
  }
  return ec == std::errc() && ptr == last;
}

bool parse_int(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* last = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), last, value);
  return ec == std::errc() && ptr == last;
}

std::string quote_token(std::string_view token) {
  std::string s = "'";
  for (char c : token.substr(0, 40)) s += (static_cast<unsigned char>(c) < 32 ? '?' : c);
  if (token.size() > 40) s += "...";
  return s + "'";
}

void append_double(std::string& out, double value) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, ptr);
}

void append_float(std::string& out, float value) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, ptr);
}

}  // namespace whet::io_detail

namespace whet::io_detail {
std::string token_safe_name(std::string_view name, std::string_view fallback) {
  std::string s;
  for (char c : name) s += (static_cast<unsigned char>(c) <= 32 || c == 127) ? '_' : c;
  return s.empty() ? std::string(fallback) : s;
}
void require_not_blank(std::string_view data, const std::string& name) {
  for (char c : data)
    if (!(c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f')) return;
  throw IoError(name, 0, data.empty() ? "empty file" : "file contains only blanks");
}
}  // namespace whet::io_detail
