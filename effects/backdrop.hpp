// 2D backgrounds and the brightness pass: gradients, a starfield and a plasma,
// all from integer arithmetic and a seeded integer hash (no randomness).
#pragma once

#include "engine/framebuffer.hpp"
#include "engine/hash.hpp"
#include "engine/transform.hpp"

#include <array>
#include <cstdint>

namespace knot::fx {

// A gradient through stops at rows given in 1/256 of the height (first at 0,
// last at 256, increasing), over rows 0 .. rows-1.
struct GradientStop {
    std::int32_t at = 0; // 0..256
    Pixel color = 0;
};
template <std::size_t N> using Gradient = std::array<GradientStop, N>;
void fill_gradient(Framebuffer& fb, int rows, const GradientStop* stops, std::size_t count);
template <std::size_t N> void fill_gradient(Framebuffer& fb, int rows, const Gradient<N>& g) {
    fill_gradient(fb, rows, g.data(), N);
}
// The gradient's colour num/den of the way from 0 to 256 (0 <= num/den <= 1),
// mixed between the two stops around it (mix_q8): the one stepping rule that
// fill_gradient applies per row centre and a palette per entry.
Pixel gradient_color(const GradientStop* stops, std::size_t count, std::int64_t num,
                     std::int64_t den);
template <std::size_t N>
Pixel gradient_color(const Gradient<N>& g, std::int64_t num, std::int64_t den) {
    return gradient_color(g.data(), N, num, den);
}

// Stars fixed in camera space (a warp field): `travel` (Q12 world units)
// moves every star toward the viewer, wrapping at the far end.
struct Starfield {
    std::uint32_t seed = 1;
    int count = 360;
    std::int32_t depth = QPos::of(48); // Q12 length of the field
    Pixel tint = rgb(200, 220, 255);
};
void draw_starfield(Framebuffer& fb, const View& view, const Starfield& field, std::int32_t travel);

// A slow plasma over rows 0 .. rows-1 from three sine waves with phases p1, p2.
using Palette = std::array<Pixel, 256>;
void draw_plasma(Framebuffer& fb, int rows, Angle p1, Angle p2, const Palette& palette);

// Brightness over rows 0 .. rows-1: fade Q8, 0 black, 256 unchanged, 512 white.
void apply_fade(Framebuffer& fb, int rows, std::int32_t fade);

} // namespace knot::fx
