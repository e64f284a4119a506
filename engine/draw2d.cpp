// 2D primitives, clipped pixel-exactly to the 320x200 framebuffer.
#include "engine/draw2d.hpp"

#include "engine/line_walk.hpp"

#include "engine/font8x8.hpp"

#include <algorithm>
#include <cstdlib>

namespace knot {

void clear(Framebuffer& fb, Pixel color) {
    fb.color.fill(color);
    fb.depth.fill(0);
}

void fill_rect(Framebuffer& fb, int x, int y, int w, int h, Pixel color) {
    const long x0 = std::max<long>(x, 0), y0 = std::max<long>(y, 0);
    const long x1 = std::min<long>(long{x} + w, kScreenW),
               y1 = std::min<long>(long{y} + h, kScreenH);
    if (x1 <= x0) return;
    for (long row = y0; row < y1; ++row)
        std::fill(fb.color.begin() + row * kScreenW + x0, fb.color.begin() + row * kScreenW + x1,
                  color);
}

namespace {

void plot(Framebuffer& fb, long long x, long long y, Pixel color) {
    if (x >= 0 && x < kScreenW && y >= 0 && y < kScreenH)
        fb.color[static_cast<std::size_t>(y * kScreenW + x)] = color;
}

} // namespace

void draw_line(Framebuffer& fb, int x0, int y0, int x1, int y1, Pixel color) {
    walk_line(x0, y0, x1, y1, [&](long long x, long long y) { plot(fb, x, y, color); });
}

int text_width(std::string_view text, int scale) {
    long longest = 0, line = 0;
    for (char c : text) {
        line = c == '\n' ? 0 : line + 1;
        longest = std::max(longest, line);
    }
    return static_cast<int>(longest * kGlyphSize * std::max(scale, 1));
}

int draw_text(Framebuffer& fb, int x, int y, std::string_view text, Pixel color, int scale) {
    scale = std::max(scale, 1);
    const long cell = long{kGlyphSize} * scale;
    long cx = x, cy = y;
    for (char c : text) {
        if (c == '\n') {
            cx = x;
            cy += cell;
            continue;
        }
        // Glyphs wholly off screen cost nothing.
        if (cx < kScreenW && cy < kScreenH && cx + cell > 0 && cy + cell > 0) {
            const Glyph g = glyph(c);
            for (int row = 0; row < kGlyphSize; ++row)
                for (int col = 0; col < kGlyphSize; ++col)
                    if (g[static_cast<std::size_t>(row)] & (0x80 >> col))
                        for (int v = 0; v < scale; ++v)
                            for (int u = 0; u < scale; ++u)
                                plot(fb, cx + long{col} * scale + u, cy + long{row} * scale + v,
                                     color);
        }
        cx += cell;
    }
    return text_width(text, scale);
}

} // namespace knot
