// The plot canvas.
#include "tools/plot_canvas.hpp"

#include "engine/line_walk.hpp"

#include <cmath>
#include <cstdlib>
#include <stb_easy_font.h>

namespace knot::cli {

Canvas::Canvas(int w, int h, Pixel background)
    : w_(w), h_(h), px_(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), background) {}

void Canvas::set(int x, int y, Pixel c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    px_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x)] =
        c;
}

void Canvas::fill_rect(int x, int y, int w, int h, Pixel c) {
    const int x0 = x < 0 ? 0 : x, y0 = y < 0 ? 0 : y;
    const int x1 = x + w > w_ ? w_ : x + w, y1 = y + h > h_ ? h_ : y + h;
    for (int yy = y0; yy < y1; ++yy)
        for (int xx = x0; xx < x1; ++xx)
            px_[static_cast<std::size_t>(yy) * static_cast<std::size_t>(w_) +
                static_cast<std::size_t>(xx)] = c;
}

void Canvas::rect_outline(int x, int y, int w, int h, Pixel c) {
    if (w <= 0 || h <= 0) return;
    fill_rect(x, y, w, 1, c);
    fill_rect(x, y + h - 1, w, 1, c);
    fill_rect(x, y, 1, h, c);
    fill_rect(x + w - 1, y, 1, h, c);
}

void Canvas::line(int x0, int y0, int x1, int y1, Pixel c) {
    walk_line(x0, y0, x1, y1,
              [&](long long x, long long y) { set(static_cast<int>(x), static_cast<int>(y), c); });
}

namespace {

// stb_easy_font writes quads (4 vertices of x, y, z floats and 4 colour bytes);
// at integer origins every quad is an axis-aligned integer rectangle.
struct FontVertex {
    float x, y, z;
    unsigned char rgba[4];
};

std::vector<FontVertex> font_quads(const std::string& s) {
    std::vector<FontVertex> buf(s.size() * 256 + 64);
    std::string text = s;
    const int quads = stb_easy_font_print(0, 0, text.data(), nullptr, buf.data(),
                                          static_cast<int>(buf.size() * sizeof(FontVertex)));
    buf.resize(static_cast<std::size_t>(quads) * 4);
    return buf;
}

} // namespace

void Canvas::text(int x, int y, const std::string& s, Pixel c, int scale) {
    const std::vector<FontVertex> v = font_quads(s);
    for (std::size_t q = 0; q + 3 < v.size(); q += 4) {
        const int qx0 = static_cast<int>(std::lround(v[q].x)),
                  qy0 = static_cast<int>(std::lround(v[q].y));
        const int qx1 = static_cast<int>(std::lround(v[q + 2].x)),
                  qy1 = static_cast<int>(std::lround(v[q + 2].y));
        fill_rect(x + qx0 * scale, y + qy0 * scale, (qx1 - qx0) * scale, (qy1 - qy0) * scale, c);
    }
}

int text_width(const std::string& s) {
    std::string text = s;
    return stb_easy_font_width(text.data());
}

int text_height(const std::string& s) {
    std::string text = s;
    return stb_easy_font_height(text.data());
}

} // namespace knot::cli
