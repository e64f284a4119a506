// Camera and object transforms: known points land on exact sub-pixels.
#include "engine/transform.hpp"

#include <doctest/doctest.h>

using namespace knot;

TEST_CASE("rotations by quarter turns move axes exactly") {
    const Mat3 rx = rotation_xyz(kAngleTurn / 4, 0, 0);
    CHECK(rx * Vec3{0, 4096, 0} == Vec3{0, 0, 4096});
    const Mat3 ry = rotation_xyz(0, kAngleTurn / 4, 0);
    CHECK(ry * Vec3{4096, 0, 0} == Vec3{0, 0, -4096});
    const Mat3 rz = rotation_xyz(0, 0, kAngleTurn / 4);
    CHECK(rz * Vec3{4096, 0, 0} == Vec3{0, 4096, 0});
    // x first, then y: (0,1,0) -> (0,0,1) -> (1,0,0).
    CHECK(rotation_xyz(kAngleTurn / 4, kAngleTurn / 4, 0) * Vec3{0, 4096, 0} == Vec3{4096, 0, 0});
}

TEST_CASE("look_at builds right, up and forward rows") {
    CHECK(look_at({0, 0, -4 * kPosOne}, {0, 0, 0}, 0) == identity_mat3());
    const Mat3 side = look_at({0, 0, 0}, {kPosOne, 0, 0}, 0); // looking along +x
    CHECK(side.m[0][0] == 0);
    CHECK(side.m[0][2] == -16384);
    CHECK(side.m[2][0] == 16384);
    const Mat3 rolled = look_at({0, 0, -kPosOne}, {0, 0, 0}, kAngleTurn / 4);
    CHECK(rolled * Vec3{0, 4096, 0} == Vec3{4096, 0, 0});
    const Mat3 down =
        look_at({0, 5 * kPosOne, 0}, {0, 0, 0}, 0); // straight down: no NaN-like collapse
    CHECK(down * Vec3{0, -4096, 0} == Vec3{0, 0, 4096});
}

TEST_CASE("projection of known points to exact sub-pixels") {
    Camera cam; // at (0,0,-4) looking at the origin
    cam.zoom = 512;
    const View view = make_view(cam);
    const ModelView mv = make_model_view(view, ObjectTransform{});
    const Vec3 right = apply(mv, {kPosOne, 0, 0});
    CHECK(right == Vec3{4096, 0, 16384});
    // zoom 2 at distance 4: one unit is 100 * 2 / 4 = 50 pixels = 800 sub-pixels.
    CHECK(project(view, right) == ScreenPoint{2560 + 800, 1600, 262144});
    CHECK(project(view, apply(mv, {0, kPosOne, 0})) == ScreenPoint{2560, 1600 - 800, 262144});
    CHECK(project(view, apply(mv, {0, 0, 0})) == ScreenPoint{2560, 1600, 262144});
    // Scale 2, moved to x = 1: the point (1,0,0) lands at x = 3 units.
    ObjectTransform o;
    o.position = {kPosOne, 0, 0};
    o.scale = 512;
    CHECK(project(view, apply(make_model_view(view, o), {kPosOne, 0, 0})).x == 2560 + 2400);
    // Half-height: vertical distances halve, horizontal stay.
    const View half = make_view(cam, Viewport{320, 100});
    CHECK(project(half, right) == ScreenPoint{3360, 800, 262144});
    CHECK(project(half, apply(mv, {0, kPosOne, 0})).y == 800 - 400);
}

TEST_CASE("outcodes flag the near plane and the guard band") {
    const View view = make_view(Camera{});
    CHECK(outcode(view, {0, 0, 16384}) == 0);
    CHECK(outcode(view, {0, 0, 100}) == clip_near);
    CHECK(outcode(view, {0, 0, -16384}) ==
          (clip_near | clip_right | clip_left | clip_top | clip_bottom));
    // 4096 pixels right of centre at z = 4: X = 4096 * 16 * 256 * Z / kx.
    const std::int32_t edge = static_cast<std::int32_t>(kGuardBand * 256 * 16384 / view.kx);
    CHECK(outcode(view, {edge, 0, 16384}) == 0);
    CHECK(outcode(view, {edge + 1, 0, 16384}) == clip_right);
    CHECK(outcode(view, {-edge - 1, 0, 16384}) == clip_left);
}
