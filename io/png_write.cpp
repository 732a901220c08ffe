#include "io/png_write.h"

#include <climits>

#include "io/atomic_file.h"
#include "kernel/errors.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace whet {
namespace {
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

std::string encode_png(const RgbImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw InvalidInput("encode_png: image " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " with " + std::to_string(image.pixels.size()) + " bytes is empty or inconsistent");
  if (image.width > INT_MAX / 3) throw InvalidInput("encode_png: image too wide");
  std::string out;
  // stb's settings are globals left at their defaults (zlib level 8, adaptive filters
  // chosen from the pixels only), so the bytes depend on the pixels alone.
  const int ok = stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 3, image.pixels.data(),
                                        image.width * 3);
  if (ok == 0 || out.empty()) throw InvalidInput("encode_png: the PNG encoder failed (out of memory?)");
  return out;
}

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  const std::string bytes = encode_png(image);
  write_file_atomically(path, bytes);
}

}  // namespace whet
