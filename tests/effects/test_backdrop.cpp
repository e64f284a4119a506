// The 2D layers: colour mix, gradient, fade, plasma and starfield, exactly.
#include "effects/backdrop.hpp"
#include "engine/draw2d.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;
using namespace knot::fx;

TEST_CASE("gradient_color: the stop below, mixed toward the next, rounded channel by channel") {
    const Gradient<3> g = {{{0, rgb(0, 0, 0)}, {128, rgb(255, 128, 10)}, {256, rgb(10, 20, 30)}}};
    CHECK(gradient_color(g, 0, 1) == rgb(0, 0, 0));
    // 1/4 of the whole: halfway from stop 0 to stop 1, w = 128:
    // (255 * 128 + 128) >> 8 = 128, (128 * 128 + 128) >> 8 = 64, (10 * 128 + 128) >> 8 = 5.
    CHECK(gradient_color(g, 1, 4) == rgb(128, 64, 5));
    CHECK(gradient_color(g, 1, 2) == rgb(255, 128, 10)); // on stop 1 exactly
    // 3/4: halfway from stop 1 to stop 2: (255 + 10) / 2 = 132.5 -> 133 (halves up), 74, 20.
    CHECK(gradient_color(g, 3, 4) == rgb(133, 74, 20));
    CHECK(gradient_color(g, 1, 1) == rgb(10, 20, 30)); // the last stop
    // A palette entry i is i/256 of the way: entry 64 is the 1/4 point.
    CHECK(gradient_color(g, 64, 256) == gradient_color(g, 1, 4));
}

TEST_CASE("fill_gradient samples each row's centre between its stops") {
    auto fb = std::make_unique<Framebuffer>();
    const Gradient<2> g = {{{0, rgb(0, 0, 0)}, {256, rgb(255, 255, 255)}}};
    fill_gradient(*fb, kScreenH, g);
    CHECK(fb->color[0] == rgb(0, 0, 0));
    CHECK(fb->color[100 * kScreenW + 7] == rgb(128, 128, 128));
    CHECK(fb->color[199 * kScreenW + 319] == rgb(254, 254, 254));
    // Half height: only rows 0..99 are touched.
    clear(*fb, rgb(1, 2, 3));
    fill_gradient(*fb, 100, g);
    CHECK(fb->color[99 * kScreenW] == rgb(253, 253, 253));
    CHECK(fb->color[100 * kScreenW] == rgb(1, 2, 3));
}

TEST_CASE("apply_fade darkens toward black below 256 and brightens toward white above") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, rgb(200, 100, 0));
    apply_fade(*fb, kScreenH, 128);
    CHECK(fb->color[0] == rgb(100, 50, 0));
    clear(*fb, rgb(200, 100, 0));
    apply_fade(*fb, kScreenH, 384);
    CHECK(fb->color[kScreenPixels - 1] == rgb(228, 178, 128));
    clear(*fb, rgb(200, 100, 0));
    apply_fade(*fb, 100, 0);
    CHECK(fb->color[99 * kScreenW + 319] == rgb(0, 0, 0));
    CHECK(fb->color[100 * kScreenW] == rgb(200, 100, 0));
    apply_fade(*fb, kScreenH, 512);
    CHECK(fb->color[0] == rgb(255, 255, 255));
    CHECK(fb->color[kScreenPixels - 1] == rgb(255, 255, 255));
}

TEST_CASE("draw_plasma maps the sum of three waves onto the palette") {
    Palette p{};
    for (int i = 0; i < 256; ++i)
        p[static_cast<std::size_t>(i)] = rgb(0, 0, i);
    auto fb = std::make_unique<Framebuffer>();
    draw_plasma(*fb, kScreenH, 0, 0, p);
    CHECK(fb->color[0] == rgb(0, 0, 127)); // sin 0 three times
    // Phases shift the picture: a quarter turn on p2 lifts row 0 by one wave.
    draw_plasma(*fb, kScreenH, 0, kAngleTurn / 4, p);
    CHECK(fb->color[0] == rgb(0, 0, 127)); // +1 from the y wave, -1 from the diagonal one
    draw_plasma(*fb, kScreenH, kAngleTurn / 4, 0, p);
    CHECK(fb->color[0] == rgb(0, 0, 212)); // +1 and +1: (49152 + 32768) * 255 / 98304
}

TEST_CASE("the starfield wraps after one field length and keeps to the screen") {
    Camera cam;
    const View view = make_view(cam);
    Starfield field;
    field.count = 200;
    auto a = std::make_unique<Framebuffer>(), b = std::make_unique<Framebuffer>();
    draw_starfield(*a, view, field, 12345);
    draw_starfield(*b, view, field, 12345 + field.depth);
    CHECK(a->color == b->color);
    int lit = 0;
    for (Pixel p : a->color)
        lit += p != 0;
    CHECK(lit > 50);
    CHECK(lit <= 2 * field.count);
    clear(*b, 0);
    draw_starfield(*b, view, field, 12345 + 4096);
    CHECK(a->color != b->color);
    // Half height: nothing below row 99.
    Viewport half{kScreenW, 100};
    clear(*b, 0);
    draw_starfield(*b, make_view(cam, half), field, 0);
    int below = 0;
    for (int i = 100 * kScreenW; i < kScreenPixels; ++i)
        below += b->color[static_cast<std::size_t>(i)] != 0;
    CHECK(below == 0);
}
