// Bresenham's line in every octant, both end points included: the one walk
// shared by the framebuffer's lines and the plot canvas of `knot plot`.
#pragma once

#include <cstdlib>

namespace knot {

// Calls plot(x, y) for every pixel of the line from (x0, y0) to (x1, y1).
// 64-bit error terms, so any int end points are safe.
template <class Plot> void walk_line(int x0, int y0, int x1, int y1, Plot&& plot) {
    long long x = x0, y = y0;
    const long long dx = std::llabs(static_cast<long long>(x1) - x0);
    const long long dy = -std::llabs(static_cast<long long>(y1) - y0);
    const long long sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    long long err = dx + dy;
    for (;;) {
        plot(x, y);
        if (x == x1 && y == y1) return;
        const long long e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            x += sx;
        }
        if (e2 <= dx) {
            err += dx;
            y += sy;
        }
    }
}

} // namespace knot
