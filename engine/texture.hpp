// Textures for the rasterizer: square power-of-two texel grids sampled
// nearest with wrap-around, the procedural ones the demo builds at start-up
// in integer code (XOR, plasma, checkers, a chrome environment map), and
// user PNGs.
#pragma once

#include "engine/framebuffer.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace knot {

// A size x size texture, size = 1 << log2_size (1..1024 texels a side);
// texels row-major, row 0 at v = 0.
struct Texture {
    int log2_size = 0;
    std::vector<Pixel> texels;
    int size() const { return 1 << log2_size; }
    // The texel at (u, v), wrapped: any integers.
    Pixel at(std::int64_t u, std::int64_t v) const {
        const std::int64_t m = size() - 1;
        return texels[static_cast<std::size_t>(((v & m) << log2_size) | (u & m))];
    }
};

inline constexpr int kMaxTextureLog2 = 10;

// A blank texture of 1 << log2_size texels a side; throws
// std::invalid_argument outside 0..kMaxTextureLog2.
Texture make_texture(int log2_size);

// (x ^ y) patterns between two colours: the classic demo XOR texture.
Texture make_xor_texture(int log2_size, Pixel dark, Pixel light);
// Squares of 1 << log2_cell texels alternating between two colours.
Texture make_checker_texture(int log2_size, int log2_cell, Pixel a, Pixel b);
// Sums of integer sines of x and y through a colour cycle: seamless because
// every term repeats a whole number of times across the texture.
Texture make_plasma_texture(int log2_size);
// A sphere map of a chrome world: a bright sky above a horizon, a dark
// ground below, and a highlight up and to the left; the centre texel is the
// direction straight back at the viewer.
Texture make_chrome_texture(int log2_size);

// A user texture from the bytes of a PNG file named `name` (RGB; alpha is
// dropped). Throws std::runtime_error with one line starting "NAME: " when
// the bytes are empty, over kMaxTexturePngBytes, not a PNG, or not square
// with a power-of-two side of 1..1024 texels.
inline constexpr std::size_t kMaxTexturePngBytes = std::size_t{64} << 20;
Texture decode_texture_png(std::string_view bytes, const std::string& name);

} // namespace knot
