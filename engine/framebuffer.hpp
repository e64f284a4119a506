// The 320x200 software framebuffer: 32-bit XRGB colour plus a depth buffer.
#pragma once

#include <array>
#include <cstdint>

namespace knot {

inline constexpr int kScreenW = 320;
inline constexpr int kScreenH = 200;
inline constexpr int kScreenPixels = kScreenW * kScreenH;

// 0x00RRGGBB; the top byte is always zero so frames compare bit for bit.
using Pixel = std::uint32_t;

constexpr Pixel rgb(int r, int g, int b) {
    return (Pixel(r & 255) << 16) | (Pixel(g & 255) << 8) | Pixel(b & 255);
}

struct Framebuffer {
    std::array<Pixel, kScreenPixels> color{};
    // Larger is nearer (1/z in fixed point), so a cleared buffer of 0 is "infinitely far".
    std::array<std::int32_t, kScreenPixels> depth{};
};

} // namespace knot
