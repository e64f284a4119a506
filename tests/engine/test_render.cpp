// draw_mesh: painter's sort order, depth-buffered equivalence, culling,
// half-height viewports.
#include "engine/draw2d.hpp"
#include "engine/render.hpp"

#include <doctest/doctest.h>

#include <memory>

using namespace knot;

namespace {

Pixel at(const Framebuffer& fb, int x, int y) {
    return fb.color[static_cast<std::size_t>(y * kScreenW + x)];
}

// Two camera-facing squares: the near one (z = 0) listed first, the far one
// (z = 2, larger, offset) last. Face normals are set by hand so that the
// near square is lit and the far one is not.
Mesh two_squares(bool near_first) {
    Mesh near_sq, far_sq;
    const std::int32_t h = kPosOne / 2, g = kPosOne;
    append_quad(near_sq, {-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}, {0, 0, -kUnit});
    append_quad(far_sq, {-g, -g, 2 * kPosOne}, {g + h, -g, 2 * kPosOne}, {g + h, g, 2 * kPosOne},
                {-g, g, 2 * kPosOne}, {0, 0, -kUnit});
    Mesh m = near_first ? near_sq : far_sq;
    const Mesh& second = near_first ? far_sq : near_sq;
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), second.positions.begin(), second.positions.end());
    m.normals.insert(m.normals.end(), second.normals.begin(), second.normals.end());
    for (Triangle t : second.triangles)
        m.triangles.push_back({t.a + base, t.b + base, t.c + base});
    compute_face_normals(m);
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        const bool is_near = (i < 2) == near_first;
        m.face_normals[i] = is_near ? Vec3{0, 0, -kUnit} : Vec3{0, 0, kUnit};
    }
    return m;
}

struct Scene {
    View view = make_view(Camera{});
    Light light{{0, 0, -kUnit}, 10, 245};
    Style style;
    Scene(Visibility v) {
        style.color = rgb(255, 255, 255);
        style.shading = Shading::flat;
        style.visibility = v;
    }
};

} // namespace

TEST_CASE("painter's sort draws far to near whatever the list order") {
    const Pixel lit = rgb(255, 255, 255), dark = rgb(10, 10, 10);
    for (bool near_first : {true, false}) {
        auto fb = std::make_unique<Framebuffer>();
        clear(*fb, 0);
        Scene s(Visibility::painter);
        draw_mesh(*fb, s.view, two_squares(near_first), ObjectTransform{}, s.light, s.style);
        CHECK(at(*fb, 160, 100) == lit);  // both squares cover the centre
        CHECK(at(*fb, 200, 100) == dark); // only the far square
        CHECK(at(*fb, 5, 5) == 0);
        long depth_writes = 0;
        for (std::int32_t d : fb->depth)
            depth_writes += d != 0;
        CHECK(depth_writes == 0);

        auto zb = std::make_unique<Framebuffer>();
        clear(*zb, 0);
        Scene z(Visibility::depth_buffer);
        draw_mesh(*zb, z.view, two_squares(near_first), ObjectTransform{}, z.light, z.style);
        CHECK(zb->color == fb->color);
    }
}

TEST_CASE("back faces are culled unless asked not to") {
    Mesh m;
    append_quad(m, {-kPosOne, -kPosOne, 0}, {kPosOne, -kPosOne, 0}, {kPosOne, kPosOne, 0},
                {-kPosOne, kPosOne, 0}, {0, 0, kUnit}); // faces away from the camera
    compute_face_normals(m);
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    Scene s(Visibility::depth_buffer);
    draw_mesh(*fb, s.view, m, ObjectTransform{}, s.light, s.style);
    CHECK(at(*fb, 160, 100) == 0);
    s.style.cull_back = false;
    draw_mesh(*fb, s.view, m, ObjectTransform{}, s.light, s.style);
    CHECK(at(*fb, 160, 100) == rgb(10, 10, 10)); // its normal faces away from the light
}

TEST_CASE("a half-height viewport draws into the first 100 rows only") {
    Camera cam;
    cam.zoom = 512;
    const View view = make_view(cam, Viewport{kScreenW, 100});
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    Scene s(Visibility::depth_buffer);
    const Mesh cube = make_cube(kPosOne);
    draw_mesh(*fb, view, cube, ObjectTransform{}, s.light, s.style);
    // The front face (z = -1, three units away) reaches 100 * 2 / 3 = 66.7
    // pixels either side of the centre, and half that in half-height rows.
    long rows_below = 0, covered = 0;
    for (int y = 0; y < kScreenH; ++y)
        for (int x = 0; x < kScreenW; ++x) {
            const bool on = at(*fb, x, y) != 0;
            covered += on;
            rows_below += on && y >= 100;
        }
    CHECK(rows_below == 0);
    CHECK(at(*fb, 160, 50) == rgb(255, 255, 255));
    CHECK(at(*fb, 160, 16) == 0);
    CHECK(at(*fb, 160, 17) == rgb(255, 255, 255));
    CHECK(at(*fb, 160, 82) == rgb(255, 255, 255));
    CHECK(at(*fb, 160, 83) == 0);
    CHECK(at(*fb, 93, 50) == rgb(255, 255, 255));
    CHECK(at(*fb, 92, 50) == 0);
    CHECK(at(*fb, 226, 50) == rgb(255, 255, 255));
    CHECK(at(*fb, 227, 50) == 0);
    CHECK(covered == 134 * 66);
}

TEST_CASE("lighting stays in the world when the object turns") {
    const Mesh cube = make_cube(kPosOne);
    Scene s(Visibility::depth_buffer);
    s.light = {{0, 0, -kUnit}, 0, 255}; // from the camera
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    ObjectTransform quarter;
    quarter.ry = kAngleTurn / 4; // a side face now looks at the camera
    draw_mesh(*fb, s.view, cube, quarter, s.light, s.style);
    CHECK(at(*fb, 160, 100) == rgb(255, 255, 255));
    clear(*fb, 0);
    ObjectTransform eighth;
    eighth.ry = kAngleTurn / 8; // two faces at 45 degrees: 255 * 11585 / 16384 = 180.3
    draw_mesh(*fb, s.view, cube, eighth, s.light, s.style);
    CHECK(at(*fb, 150, 100) == rgb(180, 180, 180));
    CHECK(at(*fb, 170, 100) == rgb(180, 180, 180));
}

TEST_CASE("Gouraud shading of a sphere lit from the camera peaks at its centre") {
    const Mesh sphere = make_sphere(kPosOne, 32, 16);
    Scene s(Visibility::depth_buffer);
    s.style.shading = Shading::gouraud;
    s.light = {{0, 0, -kUnit}, 0, 255};
    auto fb = std::make_unique<Framebuffer>();
    clear(*fb, 0);
    draw_mesh(*fb, s.view, sphere, ObjectTransform{}, s.light, s.style);
    // The vertex (0, 0, -1) faces the light head-on and projects to the
    // centre; half a pixel from it the intensity is still 255.
    CHECK(at(*fb, 160, 100) == rgb(255, 255, 255));
    CHECK(at(*fb, 160, 40) == 0);
}
