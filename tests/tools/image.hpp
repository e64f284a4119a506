// PNG and YUV helpers for the tools tests: the IHDR size, a full decode
// (stb_image) to 0x00RRGGBB pixels, and small comparisons.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace knot::test {

struct Image {
    int w = 0;
    int h = 0;
    std::vector<std::uint32_t> px; // 0x00RRGGBB, row-major
    std::uint32_t at(int x, int y) const { return px[static_cast<std::size_t>(y * w + x)]; }
};

// Width and height from the PNG signature and IHDR chunk; {0, 0} if it is not a PNG.
struct Size {
    int w = 0, h = 0;
    friend bool operator==(const Size&, const Size&) = default;
};
Size png_size(const std::string& bytes);

// Throws std::runtime_error if the file does not decode.
Image load_png(const std::string& path);

std::size_t distinct_colours(const Image& img);

} // namespace knot::test
