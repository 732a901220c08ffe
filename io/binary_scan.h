#pragma once
// Internal helpers of the binary readers/writers: bounds-checked little/big endian
// scalar access with byte offsets for error messages. Not part of the public API.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "kernel/errors.h"

namespace whet::io_detail {

/// Reads scalars from a byte buffer at a moving offset; throws IoError(name, 0, ...,
/// offset) "unexpected end of file" when the buffer is too short.
class ByteCursor {
 public:
  ByteCursor(std::string_view data, std::size_t start, bool big_endian, const std::string& name)
      : data_(data), pos_(start), big_(big_endian), name_(name) {}
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  void need(std::size_t n, const std::string& what) const {
    if (remaining() < n)
      throw IoError(name_, 0, "unexpected end of file: expected " + what, static_cast<std::int64_t>(pos_));
  }
  template <class T>
  T read(const std::string& what) {
    need(sizeof(T), what);
    unsigned char b[sizeof(T)];
    std::memcpy(b, data_.data() + pos_, sizeof(T));
    const bool swap = big_ != (std::endian::native == std::endian::big);
    if (swap)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void skip(std::size_t n, const std::string& what) {
    need(n, what);
    pos_ += n;
  }

 private:
  std::string_view data_;
  std::size_t pos_;
  bool big_;
  const std::string& name_;
};

/// Appends the bytes of a scalar in the requested byte order.
template <class T>
void append_scalar(std::string& out, T v, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  const bool swap = big_endian != (std::endian::native == std::endian::big);
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace whet::io_detail
