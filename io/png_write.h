#pragma once
// PNG output of rendered images through stb_image_write (Debian libstb-dev), written
// atomically (io/atomic_file.h: temporary file in the target's folder, then rename).
#include <filesystem>
#include <string>

#include "kernel/rasterizer.h"

namespace whet {

/// Encodes an 8-bit RGB image as PNG bytes (zlib level 8, no filter heuristics that
/// depend on anything but the pixels: the same image gives the same bytes).
/// Throws InvalidInput for an empty or inconsistent image (pixels.size() != 3 w h).
std::string encode_png(const RgbImage& image);

/// Writes the image as a PNG file atomically; no partial file is left on failure.
/// Throws IoError(path) when the file cannot be written, InvalidInput like encode_png().
void write_png(const std::filesystem::path& path, const RgbImage& image);

}  // namespace whet
