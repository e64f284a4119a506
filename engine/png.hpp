// PNG output: stb_image_write with zlib plugged in, written atomically.
#pragma once

#include "engine/framebuffer.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace knot {

// Encodes w x h XRGB pixels (row stride in pixels) as an RGB PNG in memory.
std::vector<std::uint8_t> encode_png(const Pixel* xrgb, int w, int h, int stride);

// Writes bytes to a temporary file beside `path`, then renames it into place:
// the file appears whole or not at all. Throws std::runtime_error naming the path.
void write_file_atomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

// encode_png + write_file_atomic.
void write_png(const std::string& path, const Pixel* xrgb, int w, int h, int stride);
void write_png(const std::string& path, const Framebuffer& fb);

} // namespace knot
