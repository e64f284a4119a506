// Depth ordering and flat versus Gouraud colours at chosen pixels.
#include "engine/draw2d.hpp"
#include "engine/light.hpp"
#include "engine/raster.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;

namespace {

Pixel at(const Framebuffer& fb, int x, int y) {
    return fb.color[static_cast<std::size_t>(y * kScreenW + x)];
}

RasterStyle flat(Pixel c) {
    RasterStyle s;
    s.fill = RasterFill::flat;
    s.flat_color = c;
    return s;
}

} // namespace

TEST_CASE("the nearer triangle wins whatever the drawing order") {
    const RasterVertex a{160, 160, {1000, 0}}, b{1600, 160, {1000, 0}}, c{160, 1600, {1000, 0}};
    const RasterVertex d{480, 480, {2000, 0}}, e{2000, 480, {2000, 0}}, f{480, 2000, {2000, 0}};
    auto one = std::make_unique<Framebuffer>();
    auto two = std::make_unique<Framebuffer>();
    clear(*one, 0);
    clear(*two, 0);
    RasterTarget t1 = raster_target(*one), t2 = raster_target(*two);
    raster_triangle(t1, flat(rgb(255, 0, 0)), a, b, c); // far first
    raster_triangle(t1, flat(rgb(0, 255, 0)), d, e, f);
    raster_triangle(t2, flat(rgb(0, 255, 0)), d, e, f); // near first
    raster_triangle(t2, flat(rgb(255, 0, 0)), a, b, c);
    CHECK(one->color == two->color);
    CHECK(one->depth == two->depth);
    CHECK(at(*one, 40, 40) == rgb(0, 255, 0));
    CHECK(at(*one, 20, 20) == rgb(255, 0, 0));
    CHECK(one->depth[40 * kScreenW + 40] == 2000 << kDepthFracBits);
    CHECK(one->depth[20 * kScreenW + 20] == 1000 << kDepthFracBits);
}

TEST_CASE("depth is interpolated linearly across the screen") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    // Depth 0 at x = 0.5 px rising 100 per pixel along x.
    const RasterVertex a{8, 8, {0, 0}}, b{16 * 100 + 8, 8, {10000, 0}}, c{8, 16 * 100 + 8, {0, 0}};
    raster_triangle(raster_target(*fb), flat(1), a, b, c);
    CHECK(fb->depth[10 * kScreenW + 50] == 5000 << kDepthFracBits);
    CHECK(fb->depth[0 * kScreenW + 1] == 100 << kDepthFracBits);
}

TEST_CASE("flat and Gouraud shading of a known triangle") {
    const ColorRamp grey = make_ramp(rgb(255, 255, 255));
    // Shade 0 at the left corners, 200 at (100.5, 0.5): 2 levels a pixel along x.
    const RasterVertex a{8, 8, {100, 0}}, b{16 * 100 + 8, 8, {100, 200}},
        c{8, 16 * 100 + 8, {100, 0}};
    auto g = std::make_unique<Framebuffer>();
    clear(*g, rgb(1, 2, 3));
    RasterStyle gs;
    gs.fill = RasterFill::gouraud;
    gs.ramp = grey.data();
    CHECK(raster_triangle(raster_target(*g), gs, a, b, c));
    CHECK(at(*g, 0, 0) == rgb(0, 0, 0));
    CHECK(at(*g, 50, 0) == rgb(100, 100, 100));
    CHECK(at(*g, 25, 10) == rgb(50, 50, 50));
    CHECK(at(*g, 99, 0) == rgb(198, 198, 198));
    CHECK(at(*g, 100, 0) == rgb(1, 2, 3)); // right edge through the centre: outside
    CHECK(at(*g, 60, 40) == rgb(1, 2, 3)); // beyond the hypotenuse

    auto f = std::make_unique<Framebuffer>();
    clear(*f, rgb(1, 2, 3));
    CHECK(raster_triangle(raster_target(*f), flat(rgb(9, 8, 7)), a, b, c));
    CHECK(at(*f, 0, 0) == rgb(9, 8, 7));
    CHECK(at(*f, 50, 0) == rgb(9, 8, 7));
    CHECK(at(*f, 25, 10) == rgb(9, 8, 7));
    long same = 0;
    for (std::size_t i = 0; i < f->color.size(); ++i)
        same += (f->color[i] == rgb(9, 8, 7)) == (g->color[i] != rgb(1, 2, 3));
    CHECK(same == kScreenPixels); // both cover the same pixels
}

TEST_CASE("painter's mode neither reads nor writes depth") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    fb->depth.fill(1 << 30);
    RasterStyle s = flat(rgb(5, 5, 5));
    s.depth_test = false;
    CHECK(raster_triangle(raster_target(*fb), s, {8, 8, {10, 0}}, {808, 8, {10, 0}},
                          {8, 808, {10, 0}}));
    CHECK(at(*fb, 10, 10) == rgb(5, 5, 5));
    CHECK(fb->depth[10 * kScreenW + 10] == 1 << 30);
}
