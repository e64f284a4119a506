// One directional light plus ambient: the Gouraud intensity of a normal, the
// colour ramp that maps an intensity 0..255 to a pixel, and the Q8 mix of two
// colours that depth cueing blends with.
#pragma once

#include "engine/fixed_math.hpp"
#include "engine/framebuffer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace knot {

struct Light {
    Vec3 direction{0, 0, -kUnit}; // Q14 unit vector from the surface toward the light
    std::int32_t ambient = 48;    // 0..255
    std::int32_t diffuse = 207;   // 0..255, scaled by the cosine of the angle to the light
};

// Intensity 0..255 of a Q14 normal lit by a Q14 unit direction (both in the same space).
constexpr std::int32_t light_intensity(Vec3 normal, Vec3 to_light, std::int32_t ambient,
                                       std::int32_t diffuse) {
    const std::int64_t c = std::max<std::int64_t>(dot64(normal, to_light), 0); // Q28
    const std::int64_t i = ambient + ((c * diffuse + (std::int64_t{1} << 27)) >> 28);
    return static_cast<std::int32_t>(std::clamp<std::int64_t>(i, 0, 255));
}
static_assert(light_intensity({0, 0, kUnit}, {0, 0, kUnit}, 40, 200) == 240);
static_assert(light_intensity({0, 0, kUnit}, {0, 0, -kUnit}, 40, 200) == 40);

using ColorRamp = std::array<Pixel, 256>;

// ramp[i] = color * i / 255 * fade / 256 per channel, rounded: intensity 255
// at fade 256 is the material colour itself.
constexpr ColorRamp make_ramp(Pixel color, std::int32_t fade = kFactorOne) {
    ColorRamp r{};
    const std::int64_t f = std::clamp(fade, 0, kFactorOne);
    for (int i = 0; i < 256; ++i) {
        auto ch = [&](int shift) {
            const std::int64_t c = (color >> shift) & 255;
            return static_cast<int>((c * i * f + 255 * 128) / (255 * kFactorOne));
        };
        r[static_cast<std::size_t>(i)] = rgb(ch(16), ch(8), ch(0));
    }
    return r;
}
static_assert(make_ramp(rgb(255, 128, 2))[255] == rgb(255, 128, 2));
static_assert(make_ramp(rgb(255, 128, 2))[0] == 0);
static_assert(make_ramp(rgb(255, 255, 255), 128)[255] == rgb(128, 128, 128));

// color * fade / 256 per channel, rounded: the same as make_ramp(color, fade)[255].
constexpr Pixel fade_color(Pixel color, std::int32_t fade) {
    const std::int64_t f = std::clamp(fade, 0, kFactorOne);
    auto ch = [&](int shift) {
        return static_cast<int>((((color >> shift) & 255) * f + 128) >> 8);
    };
    return rgb(ch(16), ch(8), ch(0));
}
static_assert(fade_color(rgb(255, 128, 2), 256) == rgb(255, 128, 2));
static_assert(fade_color(rgb(255, 255, 3), 128) == make_ramp(rgb(255, 255, 3), 128)[255]);

// (a * (256 - w) + b * w + 128) >> 8 per channel (the mix rounded to nearest,
// halves up); w is 0..256, so w = 0 is a and w = 256 is b exactly. The rasterizer calls this per
// pixel, so red and blue share one multiply: each 16-bit lane holds at most
// 255 * 256 + 128 and cannot carry into the next.
constexpr Pixel mix_q8(Pixel a, Pixel b, std::uint32_t w) {
    const std::uint32_t v = kFactorOne - w;
    const std::uint32_t rb =
        (((a & 0xFF00FFu) * v + (b & 0xFF00FFu) * w + 0x800080u) >> 8) & 0xFF00FFu;
    const std::uint32_t g = (((a & 0xFF00u) * v + (b & 0xFF00u) * w + 0x8000u) >> 8) & 0xFF00u;
    return rb | g;
}
static_assert(mix_q8(rgb(255, 1, 2), rgb(3, 4, 255), 0) == rgb(255, 1, 2));
static_assert(mix_q8(rgb(255, 1, 2), rgb(3, 4, 255), 256) == rgb(3, 4, 255));
static_assert(mix_q8(rgb(0, 255, 10), rgb(255, 0, 20), 128) == rgb(128, 128, 15));
static_assert(mix_q8(rgb(255, 255, 255), rgb(255, 255, 255), 77) == rgb(255, 255, 255));

} // namespace knot
