// An independent, deliberately slow coverage reference for the rasterizer
// tests: the edge-function inside test with the top-left rule, evaluated per
// pixel centre with no stepping, and a counting canvas.
#pragma once

#include "engine/raster.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace knot::test {

inline bool reference_covers(RasterVertex a, RasterVertex b, RasterVertex c, int i, int j) {
    std::int64_t area = signed_area2(a, b, c);
    if (area == 0) return false;
    if (area < 0) std::swap(b, c);
    const std::int64_t px = 16 * i + 8, py = 16 * j + 8;
    const RasterVertex v[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) {
        const RasterVertex p = v[e], q = v[(e + 1) % 3];
        const std::int64_t dx = q.x - p.x, dy = q.y - p.y;
        const std::int64_t f = dx * (py - p.y) - dy * (px - p.x);
        const bool top_left = dy < 0 || (dy == 0 && dx > 0);
        if (f < 0 || (f == 0 && !top_left)) return false;
    }
    return true;
}

// A w x h counting canvas inside a one-pixel border, so writes outside the
// target show up as non-zero border words. draw() rasterizes one triangle in
// flat fill onto a cleared scratch copy and adds 1 to every word it wrote:
// the counts say how many triangles covered each pixel, with no fill mode of
// the rasterizer's own kept for the tests' sake.
struct CountCanvas {
    int w, h;
    std::vector<Pixel> words, scratch;
    CountCanvas(int w_, int h_)
        : w(w_), h(h_), words(static_cast<std::size_t>((w_ + 2) * (h_ + 2))),
          scratch(words.size()) {}
    bool draw(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c,
              bool cull = false) {
        std::fill(scratch.begin(), scratch.end(), 0);
        RasterStyle s;
        s.fill = RasterFill::flat;
        s.flat_color = 1; // any colour but the cleared scratch's 0
        s.depth_test = false;
        s.cull_back = cull;
        const RasterTarget t{scratch.data() + (w + 2) + 1, nullptr, w, h, w + 2};
        const bool drawn = raster_triangle(t, s, a, b, c);
        for (std::size_t i = 0; i < words.size(); ++i)
            words[i] += scratch[i] != 0;
        return drawn;
    }
    Pixel at(int x, int y) const {
        return words[static_cast<std::size_t>((y + 1) * (w + 2) + x + 1)];
    }
    long border_writes() const {
        long n = 0;
        for (int y = -1; y <= h; ++y)
            for (int x = -1; x <= w; ++x)
                if ((x < 0 || y < 0 || x >= w || y >= h) && at(x, y) != 0) ++n;
        return n;
    }
    long total() const {
        long n = 0;
        for (Pixel p : words)
            n += p;
        return n;
    }
    int max_count() const {
        Pixel m = 0;
        for (Pixel p : words)
            m = p > m ? p : m;
        return static_cast<int>(m);
    }
};

} // namespace knot::test
