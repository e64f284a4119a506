// Coverage of the rasterizer: the fill rule, shared edges and fans cover
// every pixel centre exactly once, matching a per-pixel reference.
#include "raster_reference.hpp"

#include "engine/fixed_math.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <random>

using namespace knot;
using namespace knot::test;

namespace {

RasterVertex sv(std::int32_t x, std::int32_t y) {
    return {x, y, {}};
}

// Pixels where the rasterizer's count differs from the reference's.
long mismatches(CountCanvas& c, const std::vector<std::array<RasterVertex, 3>>& tris) {
    long bad = 0;
    for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x) {
            Pixel expect = 0;
            for (const auto& t : tris)
                expect += reference_covers(t[0], t[1], t[2], x, y);
            bad += c.at(x, y) != expect;
        }
    return bad;
}

} // namespace

TEST_CASE("fill rule on a pixel-aligned square: exactly its 10x10 pixels") {
    CountCanvas c(40, 40);
    // Corners on pixel centres (10.5, 10.5) .. (20.5, 20.5): centres on the
    // top and left edges are in, those on the bottom and right edges out.
    const RasterVertex a = sv(168, 168), b = sv(328, 168), d = sv(328, 328), e = sv(168, 328);
    CHECK(c.draw(a, b, d));
    CHECK(c.draw(a, d, e));
    CHECK(c.total() == 100);
    CHECK(c.max_count() == 1);
    CHECK(c.at(10, 10) == 1);
    CHECK(c.at(19, 19) == 1);
    CHECK(c.at(20, 15) == 0);
    CHECK(c.at(15, 20) == 0);
    CHECK(c.at(9, 15) == 0);
}

TEST_CASE("fill rule on edges between pixel centres: same 10x10 pixels") {
    CountCanvas c(40, 40);
    // Corners on pixel corners (10,10)..(20,20): no centre lies on an edge.
    CHECK(c.draw(sv(160, 160), sv(320, 160), sv(320, 320)));
    CHECK(c.draw(sv(160, 160), sv(320, 320), sv(160, 320)));
    CHECK(c.total() == 100);
    CHECK(c.max_count() == 1);
    CHECK(c.at(10, 10) == 1);
    CHECK(c.at(20, 20) == 0);
}

TEST_CASE("two triangles sharing an edge write every pixel exactly once") {
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> coord(-40, 16 * 48 + 40);
    long bad = 0, doubles = 0, covered = 0, same_split = 0;
    for (int round = 0; round < 200; ++round) {
        CountCanvas c(48, 48), other(48, 48);
        const RasterVertex a = sv(coord(rng), coord(rng)), b = sv(coord(rng), coord(rng));
        const RasterVertex p = sv(coord(rng), coord(rng)), q = sv(coord(rng), coord(rng));
        // a-b is shared; p and q lie on either side or the same side.
        c.draw(a, b, p);
        c.draw(b, a, q);
        bad += mismatches(c, {{a, b, p}, {b, a, q}});
        if (signed_area2(a, b, p) * signed_area2(b, a, q) > 0) {
            doubles += c.max_count() > 1;
            covered += c.total();
            // A convex quad split along its other diagonal covers the same pixels.
            const bool convex = signed_area2(p, q, a) * signed_area2(p, q, b) < 0;
            if (convex) {
                other.draw(p, q, a);
                other.draw(q, p, b);
                same_split += other.words != c.words;
            }
        }
        bad += c.border_writes();
    }
    CHECK(bad == 0);
    CHECK(doubles == 0);
    CHECK(same_split == 0);
    CHECK(covered > 10000);
}

TEST_CASE("a fan around a centre covers its disc with no gaps or overlaps") {
    CountCanvas fan(64, 64), strip(64, 64);
    const int n = 24;
    // A regular 24-gon of radius 30 pixels; rounded corners stay convex
    // because each edge bulges 4 sub-pixels from its chord.
    const RasterVertex centre = sv(16 * 32 + 3, 16 * 32 - 5);
    std::vector<RasterVertex> ring;
    for (int k = 0; k < n; ++k) {
        const Angle t = k * kAngleTurn / n;
        ring.push_back(sv(centre.x + (480 * cos_q14(t) + 8192) / 16384,
                          centre.y + (480 * sin_q14(t) + 8192) / 16384));
    }
    std::vector<std::array<RasterVertex, 3>> tris;
    for (int k = 0; k < n; ++k) {
        const RasterVertex a = ring[static_cast<std::size_t>(k)];
        const RasterVertex b = ring[static_cast<std::size_t>((k + 1) % n)];
        fan.draw(centre, a, b);
        tris.push_back({centre, a, b});
    }
    // The same polygon as a fan from one of its corners.
    for (int k = 1; k + 1 < n; ++k)
        strip.draw(ring[0], ring[static_cast<std::size_t>(k)],
                   ring[static_cast<std::size_t>(k + 1)]);
    CHECK(fan.max_count() == 1);
    CHECK(mismatches(fan, tris) == 0);
    CHECK(fan.words == strip.words);
    CHECK(fan.at(32, 32) == 1);
    CHECK(fan.total() > 2700);
}

TEST_CASE("random triangles match the reference exactly, both windings") {
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> coord(-100, 16 * 32 + 100);
    long bad = 0;
    for (int round = 0; round < 300; ++round) {
        CountCanvas c(32, 32);
        const RasterVertex a = sv(coord(rng), coord(rng)), b = sv(coord(rng), coord(rng)),
                           d = sv(coord(rng), coord(rng));
        c.draw(a, b, d);
        bad += mismatches(c, {{a, b, d}}) + c.border_writes();
    }
    CHECK(bad == 0);
}

TEST_CASE("degenerate, sub-pixel and back-facing triangles") {
    CountCanvas c(16, 16);
    CHECK_FALSE(c.draw(sv(8, 8), sv(100, 100), sv(200, 200)));
    CHECK_FALSE(c.draw(sv(8, 8), sv(8, 8), sv(8, 8)));
    // A sliver between rows of pixel centres covers nothing but is accepted.
    CHECK(c.draw(sv(17, 17), sv(31, 18), sv(30, 20)));
    CHECK(c.total() == 0);
    // A tiny triangle around one pixel centre (24, 24) covers exactly it.
    CHECK(c.draw(sv(22, 22), sv(27, 23), sv(23, 27)));
    CHECK(c.total() == 1);
    CHECK(c.at(1, 1) == 1);
    // Counter-clockwise on screen is a back face: culled when asked.
    CHECK_FALSE(c.draw(sv(0, 0), sv(0, 160), sv(160, 0), true));
    CHECK(c.draw(sv(0, 0), sv(160, 0), sv(0, 160), true));
}

TEST_CASE("a mesh sharing edges of every orientation covers its rectangle exactly once") {
    // A 6 x 4 grid of cells 6 pixels square, corners on pixel centres, so
    // most edges run through pixel centres and the fill rule decides them.
    // Each cell is a fan from a centre vertex to 12 points around its border
    // (corners and thirds of each side): horizontal, vertical, diagonal and
    // 1:3 / 3:1 edges in both directions, each shared by two triangles.
    // Odd cells move the centre off the grid, for edges of arbitrary slope.
    constexpr int kCell = 6 * 16, kCols = 6, kRows = 4;
    constexpr int x0 = 16 * 3 + 8, y0 = 16 * 2 + 8; // pixel centres (3, 2)
    CountCanvas c(kCols * 6 + 8, kRows * 6 + 6);
    long drawn = 0;
    for (int row = 0; row < kRows; ++row)
        for (int col = 0; col < kCols; ++col) {
            const int cx = x0 + col * kCell, cy = y0 + row * kCell;
            std::vector<RasterVertex> ring;
            for (int k = 0; k < 3; ++k)
                ring.push_back(sv(cx + k * kCell / 3, cy));
            for (int k = 0; k < 3; ++k)
                ring.push_back(sv(cx + kCell, cy + k * kCell / 3));
            for (int k = 0; k < 3; ++k)
                ring.push_back(sv(cx + kCell - k * kCell / 3, cy + kCell));
            for (int k = 0; k < 3; ++k)
                ring.push_back(sv(cx, cy + kCell - k * kCell / 3));
            const bool odd = (row + col) % 2 == 1;
            const RasterVertex centre =
                sv(cx + kCell / 2 + (odd ? 5 : 0), cy + kCell / 2 - (odd ? 3 : 0));
            for (std::size_t k = 0; k < ring.size(); ++k) {
                // Alternate the windings: the rule must not depend on them.
                const RasterVertex& a = ring[k];
                const RasterVertex& b = ring[(k + 1) % ring.size()];
                drawn += k % 2 ? c.draw(centre, a, b) : c.draw(centre, b, a);
            }
        }
    CHECK(drawn == kRows * kCols * 12);
    // The union's top and left sides run through the centres of row 2 and
    // column 3, which are in; its bottom and right sides through row 26 and
    // column 39, which are out.
    long outside = 0, not_once = 0;
    for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x) {
            const bool in = x >= 3 && x < 3 + kCols * 6 && y >= 2 && y < 2 + kRows * 6;
            if (in)
                not_once += c.at(x, y) != 1;
            else
                outside += c.at(x, y) != 0;
        }
    CHECK(not_once == 0);
    CHECK(outside == 0);
    CHECK(c.border_writes() == 0);
    CHECK(c.total() == kCols * 6 * kRows * 6);
}

TEST_CASE(
    "horizontal edges through pixel centres: a top edge keeps its row, a bottom edge does not") {
    // Triangles with one horizontal edge along row 4's centres, above and below it.
    CountCanvas below(16, 16), above(16, 16);
    const RasterVertex l = sv(16 * 2 + 8, 16 * 4 + 8), r = sv(16 * 10 + 8, 16 * 4 + 8);
    CHECK(below.draw(l, r, sv(16 * 6 + 8, 16 * 8 + 8)));
    CHECK(above.draw(l, r, sv(16 * 6 + 8, 16 * 0 + 8)));
    long row4_below = 0, row4_above = 0;
    for (int x = 0; x < 16; ++x) {
        row4_below += below.at(x, 4);
        row4_above += above.at(x, 4);
    }
    CHECK(row4_below == 8); // pixels 2..9: the left end is in, the right end out
    CHECK(row4_above == 0);
    CHECK(below.at(2, 4) == 1);
    CHECK(below.at(10, 4) == 0);
}
