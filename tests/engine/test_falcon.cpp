// The Falcon look: RGB565 with bit-replicated expansion, and line doubling.
#include "engine/draw2d.hpp"
#include "engine/falcon.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;

TEST_CASE("RGB565 quantisation and bit-replicated expansion") {
    CHECK(to_rgb565(rgb(255, 255, 255)) == 0xFFFF);
    CHECK(to_rgb565(rgb(255, 0, 0)) == 0xF800);
    CHECK(to_rgb565(rgb(0, 255, 0)) == 0x07E0);
    CHECK(to_rgb565(rgb(0, 0, 255)) == 0x001F);
    CHECK(from_rgb565(0xFFFF) == rgb(255, 255, 255));
    CHECK(from_rgb565(0x8410) == rgb(132, 130, 132)); // 10000 100000 10000
    CHECK(falcon_quantize(rgb(100, 150, 200)) == rgb(99, 150, 206));
    CHECK(falcon_quantize(rgb(7, 3, 7)) == rgb(0, 0, 0));
}

TEST_CASE("every RGB565 code survives expansion and requantisation") {
    int bad = 0;
    for (int c = 0; c < 65536; ++c)
        bad += to_rgb565(from_rgb565(static_cast<std::uint16_t>(c))) != c;
    CHECK(bad == 0);
    // And quantising twice changes nothing.
    CHECK(falcon_quantize(falcon_quantize(rgb(13, 201, 77))) == falcon_quantize(rgb(13, 201, 77)));
}

TEST_CASE("the Falcon look quantises a whole frame") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, rgb(100, 150, 200));
    fill_rect(*fb, 0, 0, 1, 1, rgb(255, 255, 255));
    apply_falcon_look(*fb);
    CHECK(fb->color[0] == rgb(255, 255, 255));
    CHECK(fb->color[1] == rgb(99, 150, 206));
    CHECK(fb->color[kScreenPixels - 1] == rgb(99, 150, 206));
}

TEST_CASE("half-height mode doubles every line") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    for (int y = 0; y < kHalfHeight; ++y)
        fill_rect(*fb, y, y, 3, 1, rgb(y, 0, 255 - y));
    line_double(*fb);
    int bad = 0;
    for (int y = 0; y < kScreenH; ++y)
        for (int x = 0; x < kScreenW; ++x) {
            const int r = y / 2;
            const Pixel want = (x >= r && x < r + 3) ? rgb(r, 0, 255 - r) : 0;
            bad += fb->color[static_cast<std::size_t>(y * kScreenW + x)] != want;
        }
    CHECK(bad == 0);
    CHECK(fb->color[199 * kScreenW + 99] == rgb(99, 0, 156));
}
