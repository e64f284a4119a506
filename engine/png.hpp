// PNG output: RGB, SUB filter, knot's deflate (engine/png.cpp), written by OutputFile
// (engine/atomic_file.hpp).
#pragma once

#include "engine/framebuffer.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace knot {

// Encodes w x h XRGB pixels (row stride in pixels) as an RGB PNG in memory.
std::vector<std::uint8_t> encode_png(const Pixel* xrgb, int w, int h, int stride);

// encode_png + write_file_atomic (whole or not at all; see engine/atomic_file.hpp).
void write_png(const std::string& path, const Pixel* xrgb, int w, int h, int stride);
void write_png(const std::string& path, const Framebuffer& fb);

} // namespace knot
