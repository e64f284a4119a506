// The extruded letters: the text's font pixels as a voxel grid one block
// deep, with inner faces left out.
#include "engine/letters.hpp"

#include "engine/font8x8.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace knot {

Mesh make_text_mesh(std::string_view text, std::int32_t pixel, std::int32_t depth) {
    if (pixel <= 0 || depth <= 0) throw std::invalid_argument("make_text_mesh: positive sizes");
    int columns = 0, lines = 1, col = 0;
    for (char c : text) {
        col = c == '\n' ? 0 : col + 1;
        lines += c == '\n';
        columns = std::max(columns, col);
    }
    const int w = columns * kGlyphSize, h = lines * kGlyphSize;
    std::vector<std::uint8_t> set(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    int line = 0;
    col = 0;
    for (char c : text) {
        if (c == '\n') {
            ++line;
            col = 0;
            continue;
        }
        const Glyph g = glyph(c);
        for (int r = 0; r < kGlyphSize; ++r)
            for (int k = 0; k < kGlyphSize; ++k)
                if (g[static_cast<std::size_t>(r)] & (0x80 >> k))
                    set[static_cast<std::size_t>((line * kGlyphSize + r) * w + col * kGlyphSize +
                                                 k)] = 1;
        ++col;
    }
    auto filled = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < w && y < h && set[static_cast<std::size_t>(y * w + x)];
    };
    // Centre on the bounding box of the set pixels, not of the cells, whose
    // right and bottom margins are blank.
    int x_lo = w, x_hi = -1, y_lo = h, y_hi = -1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (filled(x, y)) {
                x_lo = std::min(x_lo, x);
                x_hi = std::max(x_hi, x);
                y_lo = std::min(y_lo, y);
                y_hi = std::max(y_hi, y);
            }
    Mesh m;
    if (x_hi < 0) return m;
    // Grid line coordinates in Q12, measured in doubled cells so the centre is exact.
    const std::int64_t cx2 = x_lo + x_hi + 1, cy2 = y_lo + y_hi + 1;
    auto gx = [&](int x) {
        return static_cast<std::int32_t>((2 * std::int64_t{x} - cx2) * pixel / 2);
    };
    auto gy = [&](int y) {
        return static_cast<std::int32_t>((cy2 - 2 * std::int64_t{y}) * pixel / 2);
    };
    const std::int32_t zf = -depth / 2, zb = depth - depth / 2;
    for (int y = y_lo; y <= y_hi; ++y) {
        for (int x = x_lo; x <= x_hi; ++x) {
            if (!filled(x, y)) continue;
            const std::int32_t x0 = gx(x), x1 = gx(x + 1), y0 = gy(y), y1 = gy(y + 1);
            append_quad(m, {x0, y0, zf}, {x1, y0, zf}, {x1, y1, zf}, {x0, y1, zf}, {0, 0, -kUnit});
            append_quad(m, {x0, y0, zb}, {x0, y1, zb}, {x1, y1, zb}, {x1, y0, zb}, {0, 0, kUnit});
            if (!filled(x, y - 1))
                append_quad(m, {x0, y0, zf}, {x0, y0, zb}, {x1, y0, zb}, {x1, y0, zf},
                            {0, kUnit, 0});
            if (!filled(x, y + 1))
                append_quad(m, {x0, y1, zf}, {x1, y1, zf}, {x1, y1, zb}, {x0, y1, zb},
                            {0, -kUnit, 0});
            if (!filled(x - 1, y))
                append_quad(m, {x0, y0, zf}, {x0, y1, zf}, {x0, y1, zb}, {x0, y0, zb},
                            {-kUnit, 0, 0});
            if (!filled(x + 1, y))
                append_quad(m, {x1, y0, zf}, {x1, y0, zb}, {x1, y1, zb}, {x1, y1, zf},
                            {kUnit, 0, 0});
        }
    }
    compute_face_normals(m);
    return m;
}

} // namespace knot
