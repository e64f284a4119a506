// One directional light plus ambient: the Gouraud intensity of a normal, and
// the colour ramp that maps an intensity 0..255 to a pixel.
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
constexpr ColorRamp make_ramp(Pixel color, std::int32_t fade = 256) {
    ColorRamp r{};
    const std::int64_t f = std::clamp(fade, 0, 256);
    for (int i = 0; i < 256; ++i) {
        auto ch = [&](int shift) {
            const std::int64_t c = (color >> shift) & 255;
            return static_cast<int>((c * i * f + 255 * 128) / (255 * 256));
        };
        r[static_cast<std::size_t>(i)] = rgb(ch(16), ch(8), ch(0));
    }
    return r;
}
static_assert(make_ramp(rgb(255, 128, 2))[255] == rgb(255, 128, 2));
static_assert(make_ramp(rgb(255, 128, 2))[0] == 0);
static_assert(make_ramp(rgb(255, 255, 255), 128)[255] == rgb(128, 128, 128));

} // namespace knot
