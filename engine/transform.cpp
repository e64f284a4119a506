// Camera and object matrices from binary angles and Q12 positions, and the
// projection that turns camera space into sub-pixel screen coordinates.
#include "engine/transform.hpp"

#include "engine/raster.hpp"
#include "splines/rotation.hpp"

#include <algorithm>

namespace knot {

Mat3 rotation_xyz(Angle rx, Angle ry, Angle rz) {
    Mat3 m;
    m.m = euler_rotation(rx, ry, rz);
    return m;
}

Mat3 rotation_from_quat(const Quat& q) {
    Mat3 m;
    m.m = quat_rotation(q);
    return m;
}

Mat3 object_rotation(const ObjectTransform& object) {
    return object.oriented ? rotation_from_quat(object.orientation)
                           : rotation_xyz(object.rx, object.ry, object.rz);
}

namespace {

Vec3 cross_unit(Vec3 a, Vec3 b) {
    return normalize_q14(cross64(a, b));
}

} // namespace

Mat3 look_at(Vec3 position, Vec3 target, Angle roll) {
    const Vec3l d{std::int64_t{target.x} - position.x, std::int64_t{target.y} - position.y,
                  std::int64_t{target.z} - position.z};
    Vec3 forward = normalize_q14(d);
    if (forward == Vec3{}) forward = {0, 0, kUnit};
    // right = up x forward; looking straight up or down, world z stands in for up.
    Vec3 right = cross_unit({0, kUnit, 0}, forward);
    if (right == Vec3{}) right = cross_unit({0, 0, kUnit}, forward);
    const Vec3 up = cross_unit(forward, right);
    const std::int32_t s = sin_q14(roll), c = cos_q14(roll);
    auto mix = [](Vec3 a, std::int32_t ka, Vec3 b, std::int32_t kb) {
        auto m = [&](std::int32_t u, std::int32_t v) {
            return static_cast<std::int32_t>(
                round_shift(std::int64_t{u} * ka + std::int64_t{v} * kb, kUnitShift));
        };
        return Vec3{m(a.x, b.x), m(a.y, b.y), m(a.z, b.z)};
    };
    const Vec3 r = mix(right, c, up, s);
    const Vec3 u = mix(up, c, right, -s);
    Mat3 out;
    out.m = {{{r.x, r.y, r.z}, {u.x, u.y, u.z}, {forward.x, forward.y, forward.z}}};
    return out;
}

View make_view(const Camera& camera, const Viewport& viewport) {
    View v;
    v.rotation = look_at(camera.position, camera.target, camera.roll);
    v.eye = camera.position;
    const std::int64_t zoom = std::clamp(camera.zoom, 1, QFactor::of(128));
    // The focal length is set by the 200-line screen: half-height mode keeps
    // square pixels on the doubled display by halving it vertically.
    v.kx = zoom * (kScreenH / 2) * kSubpixel;
    v.ky = zoom * (viewport.height / 2) * kSubpixel;
    v.cx = std::int64_t{viewport.width / 2} * kSubpixel;
    v.cy = std::int64_t{viewport.height / 2} * kSubpixel;
    v.near_plane = std::max(camera.near_plane, kMinNear);
    v.viewport = viewport;
    return v;
}

ModelView make_model_view(const View& view, const ObjectTransform& object) {
    const Mat3 m = view.rotation * object_rotation(object);
    ModelView mv;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            mv.linear.m[i][j] = static_cast<std::int32_t>(
                round_shift(std::int64_t{m.m[i][j]} * object.scale, kFactorShift));
    mv.offset = view.rotation * (object.position - view.eye);
    return mv;
}

ScreenPoint project(const View& view, Vec3 p) {
    const std::int64_t z = std::max(p.z, view.near_plane);
    const std::int64_t den = z * kFactorOne; // the zoom is Q8
    ScreenPoint s;
    s.x = static_cast<std::int32_t>(view.cx + floor_div(p.x * view.kx + den / 2, den));
    s.y = static_cast<std::int32_t>(view.cy - floor_div(p.y * view.ky + den / 2, den));
    s.depth = static_cast<std::int32_t>(kDepthNumerator / z);
    return s;
}

std::int64_t clip_distance(const View& view, Vec3 p, int plane) {
    const std::int64_t band = kGuardBand * kFactorOne * p.z;
    switch (plane) {
    case 0:
        return std::int64_t{p.z} - view.near_plane;
    case 1:
        return band - view.kx * p.x;
    case 2:
        return band + view.kx * p.x;
    case 3:
        return band - view.ky * p.y;
    default:
        return band + view.ky * p.y;
    }
}

std::uint8_t outcode(const View& view, Vec3 p) {
    const std::int64_t band = kGuardBand * kFactorOne * p.z;
    const std::int64_t x = view.kx * p.x, y = view.ky * p.y;
    return static_cast<std::uint8_t>(
        (p.z < view.near_plane ? clip_near : 0) | (band - x < 0 ? clip_right : 0) |
        (band + x < 0 ? clip_left : 0) | (band - y < 0 ? clip_top : 0) |
        (band + y < 0 ? clip_bottom : 0));
}

} // namespace knot
