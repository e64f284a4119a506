// The 2D layers behind the 3D objects, and the fade/flash pass over a frame.
#include "effects/backdrop.hpp"

#include "engine/fixed_math.hpp"
#include "engine/light.hpp"

#include <algorithm>

namespace knot::fx {

Pixel gradient_color(const GradientStop* stops, std::size_t count, std::int64_t num,
                     std::int64_t den) {
    if (count == 0) return 0;
    // Stops are Q8 fractions of the whole: compared times den, so no rounding before the mix.
    const std::int64_t pos = num * kFactorOne;
    std::size_t k = 0;
    while (k + 1 < count && pos >= std::int64_t{stops[k + 1].at} * den)
        ++k;
    if (k + 1 == count) return stops[k].color;
    const std::int64_t a = std::int64_t{stops[k].at} * den, b = std::int64_t{stops[k + 1].at} * den;
    if (b <= a) return stops[k].color;
    const auto w = static_cast<std::uint32_t>(
        std::clamp<std::int64_t>((pos - a) * kFactorOne / (b - a), 0, kFactorOne));
    return mix_q8(stops[k].color, stops[k + 1].color, w);
}

void fill_gradient(Framebuffer& fb, int rows, const GradientStop* stops, std::size_t count) {
    rows = std::clamp(rows, 0, kScreenH);
    if (count == 0 || rows == 0) return;
    for (int y = 0; y < rows; ++y) {
        // The row centre, (2y + 1) / (2 rows) of the height.
        const Pixel c = gradient_color(stops, count, 2 * y + 1, 2 * rows);
        std::fill(fb.color.begin() + y * kScreenW, fb.color.begin() + (y + 1) * kScreenW, c);
    }
}

void draw_starfield(Framebuffer& fb, const View& view, const Starfield& field,
                    std::int32_t travel) {
    const int rows = std::clamp(view.viewport.height, 0, kScreenH);
    const std::int64_t depth = std::max(field.depth, kPosOne);
    for (int i = 0; i < field.count; ++i) {
        const std::uint32_t h0 = hash32(field.seed * 0x9E3779B9u + static_cast<std::uint32_t>(i));
        const std::uint32_t h1 = hash32(h0), h2 = hash32(h1);
        // x in +-24 units, y in +-15, z along the field.
        const auto x = static_cast<std::int32_t>((h0 % (48u * kPosOne))) - QPos::of(24);
        const auto y = static_cast<std::int32_t>((h1 % (30u * kPosOne))) - QPos::of(15);
        const std::int64_t z0 = h2 % static_cast<std::uint32_t>(depth);
        std::int64_t z = (z0 - travel) % depth;
        if (z < 0) z += depth;
        z += kPosOne; // never nearer than one unit
        const ScreenPoint p = project(view, Vec3{x, y, static_cast<std::int32_t>(z)});
        const int px = p.x >> 4, py = p.y >> 4;
        if (px < 0 || py < 0 || px >= kScreenW || py >= rows) continue;
        // Nearer is brighter; the nearest quarter is drawn two pixels wide.
        const auto w = static_cast<std::int32_t>(kFactorOne - (z - kPosOne) * 224 / depth);
        const Pixel c =
            mix_q8(0, field.tint, static_cast<std::uint32_t>(std::clamp(w, 0, kFactorOne)));
        Pixel& dst = fb.color[static_cast<std::size_t>(py * kScreenW + px)];
        dst = std::max(dst, c);
        if (z - kPosOne < depth / 4 && px + 1 < kScreenW)
            fb.color[static_cast<std::size_t>(py * kScreenW + px + 1)] = c;
    }
}

void draw_plasma(Framebuffer& fb, int rows, Angle p1, Angle p2, const Palette& palette) {
    rows = std::clamp(rows, 0, kScreenH);
    // Wave numbers in binary angle units per pixel; the y waves are scaled
    // to the rows in use so the half-height frame shows the same picture.
    std::array<std::int32_t, kScreenW> wx{};
    std::array<std::int32_t, kScreenW + kScreenH> wd{};
    for (int x = 0; x < kScreenW; ++x)
        wx[static_cast<std::size_t>(x)] = sin_q14(p1 + x * 310);
    for (int d = 0; d < kScreenW + kScreenH; ++d)
        wd[static_cast<std::size_t>(d)] = sin_q14(p1 - p2 + d * 190);
    for (int y = 0; y < rows; ++y) {
        const int ys = y * kScreenH / std::max(rows, 1);
        const std::int32_t wy = sin_q14(p2 + ys * 420);
        Pixel* row = fb.color.data() + y * kScreenW;
        for (int x = 0; x < kScreenW; ++x) {
            const std::int32_t v = wx[static_cast<std::size_t>(x)] + wy +
                                   wd[static_cast<std::size_t>(x + ys)]; // -49152 .. 49152
            row[x] = palette[static_cast<std::size_t>((v + 49152) * 255 / 98304)];
        }
    }
}

void apply_fade(Framebuffer& fb, int rows, std::int32_t fade) {
    rows = std::clamp(rows, 0, kScreenH);
    const std::int32_t f = std::clamp(fade, 0, 2 * kFactorOne);
    if (f == kFactorOne) return;
    std::array<std::uint8_t, 256> lut{};
    for (int c = 0; c < 256; ++c)
        lut[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(
            f <= kFactorOne ? (c * f + QFactor::half) >> kFactorShift
                            : c + (((255 - c) * (f - kFactorOne) + QFactor::half) >> kFactorShift));
    for (int i = 0; i < rows * kScreenW; ++i) {
        const Pixel p = fb.color[static_cast<std::size_t>(i)];
        fb.color[static_cast<std::size_t>(i)] =
            rgb(lut[(p >> 16) & 255u], lut[(p >> 8) & 255u], lut[p & 255u]);
    }
}

} // namespace knot::fx
