// Depth cueing: exact colours of fogged meshes at known depths (unfogged
// before near, the fog colour beyond far, the Q8 mix between), and the
// rasterizer's interpolation of the fog weight.
#include "engine/draw2d.hpp"
#include "engine/raster.hpp"
#include "engine/render.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;

namespace {

Pixel at(const Framebuffer& fb, int x, int y) {
    return fb.color[static_cast<std::size_t>(y * kScreenW + x)];
}

constexpr Pixel kBackground = rgb(1, 2, 3);
constexpr Pixel kMaterial = rgb(200, 100, 40);
constexpr Pixel kFog = rgb(20, 60, 180);

// A camera-facing square of half edge `half` (Q12) at world z = 0: four
// units in front of the default camera, so every vertex has camera depth
// 4 * 4096. Lit head-on, so flat and Gouraud both give the material colour.
Mesh square(std::int32_t half) {
    Mesh m;
    append_quad(m, {-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0},
                {0, 0, -kUnit});
    compute_face_normals(m);
    return m;
}

std::unique_ptr<Framebuffer> draw(const Mesh& mesh, const Style& style) {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, kBackground);
    const View view = make_view(Camera{});
    const Light light{{0, 0, -kUnit}, 10, 245};
    draw_mesh(*fb, view, mesh, ObjectTransform{}, light, style);
    return fb;
}

Style style(Shading shading, std::optional<Fog> fog) {
    Style s;
    s.color = kMaterial;
    s.shading = shading;
    s.fog = fog;
    return s;
}

} // namespace

TEST_CASE(
    "a fogged square at depth 4: unfogged before near, fog colour beyond far, the mix between") {
    const Mesh m = square(kPosOne);
    for (Shading shading : {Shading::flat, Shading::gouraud}) {
        CAPTURE(static_cast<int>(shading));
        const auto plain = draw(m, style(shading, std::nullopt));
        CHECK(at(*plain, 160, 100) == kMaterial);
        CHECK(at(*plain, 5, 5) == kBackground);

        // Near at depth 5: the whole frame is bit for bit the unfogged one.
        const auto near = draw(m, style(shading, Fog{5 * kPosOne, 9 * kPosOne, kFog}));
        CHECK(near->color == plain->color);
        CHECK(near->depth == plain->depth);

        // Far at depth 3: every covered pixel is the fog colour exactly.
        const auto far = draw(m, style(shading, Fog{1 * kPosOne, 3 * kPosOne, kFog}));
        CHECK(at(*far, 160, 100) == kFog);
        CHECK(at(*far, 140, 80) == kFog);
        CHECK(at(*far, 5, 5) == kBackground);
        long fogged = 0, covered = 0;
        for (std::size_t i = 0; i < far->color.size(); ++i) {
            covered += plain->color[i] != kBackground;
            fogged += far->color[i] == kFog;
        }
        CHECK(fogged == covered);

        // Depth 4 midway between 2 and 6: weight 128, so each channel is
        // (c * 128 + f * 128 + 128) >> 8: (200, 100, 40) and (20, 60, 180)
        // give (110.5, 80.5, 110.5) rounded down.
        const auto mid = draw(m, style(shading, Fog{2 * kPosOne, 6 * kPosOne, kFog}));
        CHECK(at(*mid, 160, 100) == rgb(110, 80, 110));
        CHECK(at(*mid, 185, 125) == rgb(110, 80, 110));
        CHECK(at(*mid, 5, 5) == kBackground);
    }
}

TEST_CASE("fog at a quarter of the way, in painter's mode, and faded with the object") {
    const Mesh m = square(kPosOne);
    // Depth 4 a quarter of the way from 3 to 7: weight 64;
    // red (200 * 192 + 20 * 64 + 128) >> 8 = 155, green 90, blue 75.
    Style s = style(Shading::flat, Fog{3 * kPosOne, 7 * kPosOne, kFog});
    s.visibility = Visibility::painter;
    CHECK(at(*draw(m, s), 160, 100) == rgb(155, 90, 75));

    // A fade dims the fog colour as well as the material.
    Style faded = style(Shading::gouraud, Fog{1 * kPosOne, 3 * kPosOne, kFog});
    faded.fade = 128;
    CHECK(at(*draw(m, faded), 160, 100) == rgb(10, 30, 90));
}

TEST_CASE("clipped corners take the fog weight of their own depth") {
    // 600 units across at depth 4 reaches far beyond the guard band, so every
    // triangle is clipped; the new corners are still at depth 4, weight 128.
    const Mesh m = square(300 * kPosOne);
    const auto mid = draw(m, style(Shading::gouraud, Fog{2 * kPosOne, 6 * kPosOne, kFog}));
    CHECK(at(*mid, 0, 0) == rgb(110, 80, 110));
    CHECK(at(*mid, 160, 100) == rgb(110, 80, 110));
    CHECK(at(*mid, 319, 199) == rgb(110, 80, 110));
}

TEST_CASE("the rasterizer interpolates the fog weight across the triangle") {
    // Weight 0 at the left corners, 256 at (128.5, 0.5): 2 a pixel along x.
    const RasterVertex a{8, 8, {100, 0, 0}}, b{16 * 128 + 8, 8, {100, 0, 256}},
        c{8, 16 * 128 + 8, {100, 0, 0}};
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, kBackground);
    RasterStyle rs;
    rs.fill = RasterFill::flat;
    rs.flat_color = rgb(0, 0, 0);
    rs.fog = true;
    rs.fog_color = rgb(255, 255, 255);
    CHECK(raster_triangle(raster_target(*fb), rs, a, b, c));
    CHECK(at(*fb, 0, 0) == rgb(0, 0, 0));
    CHECK(at(*fb, 32, 0) == rgb(64, 64, 64));    // (255 * 64 + 128) >> 8
    CHECK(at(*fb, 64, 0) == rgb(128, 128, 128)); // (255 * 128 + 128) >> 8
    CHECK(at(*fb, 64, 20) == rgb(128, 128, 128));
    CHECK(at(*fb, 127, 0) == rgb(253, 253, 253)); // (255 * 254 + 128) >> 8
    CHECK(at(*fb, 128, 0) == kBackground);

    // Without the fog flag the weights are ignored.
    rs.fog = false;
    clear(*fb, kBackground);
    CHECK(raster_triangle(raster_target(*fb), rs, a, b, c));
    CHECK(at(*fb, 127, 0) == rgb(0, 0, 0));
}
