// 2D primitives and text, clipped to the screen.
#include "engine/draw2d.hpp"
#include "engine/font8x8.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;

namespace {

long count(const Framebuffer& fb, Pixel p) {
    long n = 0;
    for (Pixel q : fb.color)
        n += q == p;
    return n;
}

} // namespace

TEST_CASE("clear resets colour and depth") {
    auto fb = std::make_unique<Framebuffer>();
    fb->depth.fill(5);
    clear(*fb, rgb(1, 2, 3));
    CHECK(count(*fb, rgb(1, 2, 3)) == kScreenPixels);
    CHECK(fb->depth[123] == 0);
}

TEST_CASE("rectangles clip to the screen") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    fill_rect(*fb, -5, -5, 10, 10, 7);
    CHECK(count(*fb, 7) == 25);
    fill_rect(*fb, 315, 195, 100, 100, 8);
    CHECK(count(*fb, 8) == 25);
    fill_rect(*fb, 10, 10, -3, 4, 9);
    CHECK(count(*fb, 9) == 0);
}

TEST_CASE("lines include both end points and clip") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    draw_line(*fb, 0, 0, 9, 9, 1);
    CHECK(count(*fb, 1) == 10);
    CHECK(fb->color[9 * kScreenW + 9] == 1);
    draw_line(*fb, -100, 50, 500, 50, 2);
    CHECK(count(*fb, 2) == kScreenW);
    draw_line(*fb, 20, 0, 30, 3, 3); // shallow: one pixel per column
    CHECK(count(*fb, 3) == 11);
}

TEST_CASE("text draws glyph pixels and measures lines") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    CHECK(draw_text(*fb, 0, 0, "I", 5) == 8);
    CHECK(count(*fb, 5) == 11);
    CHECK(fb->color[1] == 0);
    CHECK(fb->color[2] == 5); // the I's top bar covers cell columns 2..4
    CHECK(draw_text(*fb, 100, 100, "II", 6, 2) == 32);
    CHECK(count(*fb, 6) == 2 * 11 * 4);
    CHECK(text_width("AB\nC") == 16);
    // Lower case has letters of its own (paths on the player's screen read as typed):
    // rows of 'a' and 'x' as drawn in the font's art (bit 6 is the cell's column 1).
    CHECK(glyph('a') != glyph('A'));
    CHECK(glyph('a') == Glyph{0x00, 0x00, 0x38, 0x04, 0x3c, 0x44, 0x3c, 0x00});
    CHECK(glyph('x') == Glyph{0x00, 0x00, 0x44, 0x28, 0x10, 0x28, 0x44, 0x00});
    CHECK(glyph('\x01') == glyph('?'));
    draw_text(*fb, -4, 196, "W", 7); // partly off screen: clipped, not wrapped
    CHECK(count(*fb, 7) == 4);       // the right stroke of W's rows 0..3
}

TEST_CASE("a newline starts the next line at the first one's x, one cell (times scale) down") {
    auto lines = std::make_unique<Framebuffer>();
    auto apart = std::make_unique<Framebuffer>();
    for (const int scale : {1, 3}) {
        CAPTURE(scale);
        clear(*lines, 0);
        clear(*apart, 0);
        // The widest line's width, as text_width says.
        CHECK(draw_text(*lines, 10, 20, "AB\nC", 9, scale) == 16 * scale);
        draw_text(*apart, 10, 20, "AB", 9, scale);
        draw_text(*apart, 10, 20 + 8 * scale, "C", 9, scale);
        CHECK(lines->color == apart->color);
        CHECK(count(*lines, 9) > 0);
    }
}
