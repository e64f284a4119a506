// Procedural textures, made once at start-up from the integer sine table:
// the same texels on every compiler.
#include "engine/texture.hpp"

#include "engine/fixed_math.hpp"
#include "engine/light.hpp"

#include <algorithm>
#include <stdexcept>

namespace knot {

Texture make_texture(int log2_size) {
    if (log2_size < 0 || log2_size > kMaxTextureLog2)
        throw std::invalid_argument("make_texture: size must be 1 << 0..10 texels");
    Texture t;
    t.log2_size = log2_size;
    t.texels.assign(std::size_t{1} << (2 * log2_size), 0);
    return t;
}

namespace {

// Fills t from f(x, y).
template <class F> Texture fill(int log2_size, F&& f) {
    Texture t = make_texture(log2_size);
    const int n = t.size();
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            t.texels[static_cast<std::size_t>(y * n + x)] = f(x, y);
    return t;
}

// The Q8 weight 0..256 of b in a mix, from a level 0..255.
std::uint32_t weight(int level) {
    return static_cast<std::uint32_t>(level + (level >> 7));
}

} // namespace

Texture make_xor_texture(int log2_size, Pixel dark, Pixel light) {
    const int shift = log2_size > 8 ? log2_size - 8 : 0;
    const int up = log2_size < 8 ? 8 - log2_size : 0;
    return fill(log2_size, [&](int x, int y) {
        const int level = (((x ^ y) >> shift) << up) & 255;
        return mix_q8(dark, light, weight(level));
    });
}

Texture make_checker_texture(int log2_size, int log2_cell, Pixel a, Pixel b) {
    return fill(log2_size,
                [&](int x, int y) { return ((x >> log2_cell) ^ (y >> log2_cell)) & 1 ? b : a; });
}

Texture make_plasma_texture(int log2_size) {
    // Binary angles per texel: 1, 2 and 3 turns across the texture.
    const std::int64_t turn = kAngleTurn >> log2_size;
    return fill(log2_size, [&](int x, int y) {
        const std::int64_t s = sin_q14(static_cast<Angle>(x * turn)) +
                               sin_q14(static_cast<Angle>(y * 2 * turn)) +
                               sin_q14(static_cast<Angle>((x + y) * 3 * turn)) +
                               sin_q14(static_cast<Angle>((2 * x - y) * turn));
        // s in -4..4 (Q14): a phase through one colour cycle.
        const auto phase = static_cast<Angle>((s + 4 * kUnit) * kAngleTurn / (8 * kUnit));
        auto channel = [&](int offset) {
            const std::int32_t c = sin_q14(static_cast<Angle>(phase + offset));
            return static_cast<int>((std::int64_t{c} + kUnit) * 255 / (2 * kUnit));
        };
        return rgb(channel(0), channel(kAngleTurn / 3), channel(2 * kAngleTurn / 3));
    });
}

Texture make_chrome_texture(int log2_size) {
    const int n = 1 << log2_size;
    const std::int64_t r2 = std::int64_t{n} * n / 4; // the disc's radius squared, in texels
    return fill(log2_size, [&](int x, int y) {
        // Texel centre relative to the map's centre, in half texels.
        const std::int64_t dx = 2 * x + 1 - n, dy = 2 * y + 1 - n;
        const std::int64_t d2 = (dx * dx + dy * dy) / 4;
        // Sky above the horizon (dy < 0 is up), ground below: brightness
        // ramps toward the horizon, as a polished ball reflects a landscape.
        const int t = static_cast<int>(std::min<std::int64_t>(d2 * 255 / r2, 255));
        Pixel c;
        if (dy < 0) {
            c = mix_q8(rgb(40, 70, 160), rgb(230, 240, 255), weight(t));
        } else {
            const int band = static_cast<int>((dy * 16 / n) & 1);
            c = mix_q8(rgb(60, 40, 30), band ? rgb(150, 110, 60) : rgb(120, 85, 45),
                       weight(255 - t));
        }
        // A highlight up and to the left, where the light would be.
        const std::int64_t hx = dx + n / 2, hy = dy + n / 2;
        const std::int64_t h2 = hx * hx + hy * hy, hr2 = std::int64_t{n} * n / 16;
        if (h2 < hr2)
            c = mix_q8(c, rgb(255, 255, 255), weight(static_cast<int>(255 - h2 * 255 / hr2)));
        return c;
    });
}

} // namespace knot
