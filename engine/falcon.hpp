// The "Falcon look": the Falcon's 16-bit truecolor (RGB565) as its Videl
// shows it, and the half-height mode that renders 320x100 and doubles lines.
#pragma once

#include "engine/framebuffer.hpp"

#include <cstdint>

namespace knot {

constexpr std::uint16_t to_rgb565(Pixel p) {
    return static_cast<std::uint16_t>(((p >> 8) & 0xF800u) | ((p >> 5) & 0x07E0u) |
                                      ((p >> 3) & 0x001Fu));
}

// Expands with bit replication, so 0x1F becomes 0xFF and 0 stays 0.
constexpr Pixel from_rgb565(std::uint16_t c) {
    const int r = (c >> 11) & 31, g = (c >> 5) & 63, b = c & 31;
    return rgb((r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2));
}

constexpr Pixel falcon_quantize(Pixel p) {
    return from_rgb565(to_rgb565(p));
}

// Quantizes every pixel of the frame in place.
void apply_falcon_look(Framebuffer& fb);

inline constexpr int kHalfHeight = kScreenH / 2;

// Doubles rows 0..99 into 0..199 (row r shown as rows 2r and 2r+1): draw a
// half-height frame with Viewport{320, 100}, then call this.
void line_double(Framebuffer& fb);

} // namespace knot
