// Clipping: huge triangles and triangles crossing the camera plane never
// write outside the target (run under ASan too) and draw what they should.
#include "raster_reference.hpp"

#include "engine/draw2d.hpp"
#include "engine/render.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;
using namespace knot::test;

TEST_CASE("a huge screen triangle fills the target and nothing beyond") {
    CountCanvas c(50, 30);
    const std::int32_t far = kMaxRasterCoord;
    CHECK(c.draw({-far, -far, {}}, {far, -far, {}}, {0, far, {}}));
    CHECK(c.border_writes() == 0);
    CHECK(c.total() == 50 * 30);
    CHECK(c.max_count() == 1);
}

TEST_CASE(
    "triangles beyond the coordinate limit are refused, wholly off-target ones write nothing") {
    CountCanvas c(50, 30);
    const std::int32_t over = kMaxRasterCoord + 1;
    CHECK_FALSE(c.draw({-over, 0, {}}, {0, 100, {}}, {100, 0, {}}));
    CHECK(c.draw({-5000, -5000, {}}, {-100, -5000, {}}, {-100, -100, {}}));
    CHECK(c.draw({900, 0, {}}, {5000, 400, {}}, {900, 400, {}}));
    CHECK(c.total() == 0);
}

namespace {

// A floor quad at y = -1 from z = -20 (behind the camera) to z = +20.
Mesh floor_quad() {
    Mesh m;
    const std::int32_t s = 20 * kPosOne, y = -kPosOne;
    append_quad(m, {-s, y, -s}, {s, y, -s}, {s, y, s}, {-s, y, s}, {0, kUnit, 0});
    compute_face_normals(m);
    return m;
}

long count_color(const Framebuffer& fb, Pixel p, int y0, int y1) {
    long n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < kScreenW; ++x)
            n += fb.color[static_cast<std::size_t>(y * kScreenW + x)] == p;
    return n;
}

} // namespace

TEST_CASE("a floor crossing the camera plane draws below the horizon only") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    Camera cam;
    cam.position = {0, 0, 0};
    cam.target = {0, 0, kPosOne};
    cam.zoom = 512;
    const View view = make_view(cam);
    Light light;
    light.direction = {0, kUnit, 0};
    light.ambient = 0;
    light.diffuse = 255;
    Style style;
    style.color = rgb(200, 100, 50);
    style.shading = Shading::flat;
    draw_mesh(*fb, view, floor_quad(), ObjectTransform{}, light, style);
    // The far edge z = 20 is 100 * 2 / 20 = 10 pixels below the centre line:
    // rows 110 and below are floor all the way across, rows above empty.
    CHECK(count_color(*fb, 0, 0, 110) == 110 * kScreenW);
    CHECK(count_color(*fb, rgb(200, 100, 50), 110, kScreenH) == (kScreenH - 110) * kScreenW);
    // Near clipping gives the polygon a near edge at z = 1/16: every drawn
    // pixel passed the depth test with a depth no nearer than that plane.
    std::int32_t nearest = 0;
    for (std::int32_t d : fb->depth)
        nearest = std::max(nearest, d);
    CHECK(nearest <= (kMaxDepth << kDepthFracBits));
    CHECK(nearest > 0);
}

TEST_CASE("one triangle cut by the near plane and both sides of the guard band") {
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    Camera cam;
    cam.position = {0, 0, 0};
    cam.target = {0, 0, kPosOne};
    cam.zoom = 512;
    const View view = make_view(cam);
    // Floor at y = -1: one corner 10 units behind the camera, two 20 units
    // ahead and 1000 units to either side (10000 pixels off screen).
    Mesh m;
    m.positions = {{0, -kPosOne, -10 * kPosOne},
                   {1000 * kPosOne, -kPosOne, 20 * kPosOne},
                   {-1000 * kPosOne, -kPosOne, 20 * kPosOne}};
    m.normals = {{0, kUnit, 0}, {0, kUnit, 0}, {0, kUnit, 0}};
    m.triangles = {{0, 2, 1}}; // facing up, toward the camera above it
    compute_face_normals(m);
    CHECK(outcode(view, m.positions[0]) ==
          (clip_near | clip_top | clip_bottom | clip_left | clip_right));
    CHECK(outcode(view, m.positions[1]) == clip_right);
    CHECK(outcode(view, m.positions[2]) == clip_left);
    Light light{{0, kUnit, 0}, 0, 255};
    Style style;
    style.color = rgb(200, 100, 50);
    style.shading = Shading::flat;
    draw_mesh(*fb, view, m, ObjectTransform{}, light, style);
    CHECK(count_color(*fb, 0, 0, 110) == 110 * kScreenW);
    CHECK(count_color(*fb, rgb(200, 100, 50), 110, kScreenH) == (kScreenH - 110) * kScreenW);
}
