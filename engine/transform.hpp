// Camera and object transforms in fixed point, and the perspective
// projection from camera space to sub-pixel screen coordinates and depth.
//
// World and camera space: x right, y up, z forward (away from the viewer);
// positions are Q12 world units, angles binary (65536 per turn).
#pragma once

#include "engine/fixed_math.hpp"
#include "engine/framebuffer.hpp"
#include "splines/quat.hpp"

#include <cstdint>

namespace knot {

struct Camera {
    Vec3 position{0, 0, -4 * kPosOne};
    Vec3 target{0, 0, 0};
    Angle roll = 0;
    // Q8 zoom = 1 / tan(half the vertical field of view of a 200-line
    // screen): 2.0 (512) is 53 degrees, 2.414 (618) is 45.
    std::int32_t zoom = 2 * kFactorOne;
    std::int32_t near_plane = kPosOne / 16; // Q12, at least kMinNear
};

// The depth of a camera-space point is 2^32 / z: with z >= 1/16 unit it
// fits kMaxDepth (2^24), and 1/z is linear across the screen.
inline constexpr std::int32_t kMinNear = kPosOne / 16;
inline constexpr std::int64_t kDepthNumerator = std::int64_t{1} << 32;

// Rotation about x, then y, then z, or (oriented) the rotation of a Q14
// unit quaternion from an orientation track; uniform scale Q8 (256 = 1.0).
struct ObjectTransform {
    Vec3 position{};
    Angle rx = 0, ry = 0, rz = 0;
    bool oriented = false;
    Quat orientation{};
    std::int32_t scale = kFactorOne;
};

// The rows drawn into: 200, or 100 for the Falcon's line-doubled mode,
// which keeps the horizontal focal length and halves the vertical one.
struct Viewport {
    int width = kScreenW;
    int height = kScreenH;
};

// Everything per camera that the per-vertex work needs.
struct View {
    Mat3 rotation;       // world -> camera, rows right, up, forward
    Vec3 eye;            // camera position, Q12
    std::int64_t kx = 0; // screen x = cx + X * kx / (Z * 256), in sub-pixels
    std::int64_t ky = 0; // screen y = cy - Y * ky / (Z * 256)
    std::int64_t cx = 0, cy = 0;
    std::int32_t near_plane = kMinNear;
    Viewport viewport;
};

// Q14 rotation Rz * Ry * Rx, each entry within 0.5 LSB of exact
// (splines/rotation.hpp, shared with the Euler keys of orientation tracks).
Mat3 rotation_xyz(Angle rx, Angle ry, Angle rz);

// The Q14 rotation matrix of a quaternion, directly (no Euler angles):
// splines/rotation.hpp's quat_rotation (each entry rounded once; any length;
// the zero quaternion gives I).
Mat3 rotation_from_quat(const Quat& q);

// The object's rotation: rotation_xyz or rotation_from_quat.
Mat3 object_rotation(const ObjectTransform& object);

// Looks from position to target (world y is up), then rolls about the view axis.
Mat3 look_at(Vec3 position, Vec3 target, Angle roll);

View make_view(const Camera& camera, const Viewport& viewport = {});

// Object -> camera space: camera = linear * p + offset (linear in Q14, scale included).
struct ModelView {
    Mat3 linear;
    Vec3 offset;
};

ModelView make_model_view(const View& view, const ObjectTransform& object);

constexpr Vec3 apply(const ModelView& mv, Vec3 p) {
    return mv.linear * p + mv.offset;
}

// Projected screen position in sub-pixels and depth of a camera-space point
// with z >= near plane, rounded to nearest.
struct ScreenPoint {
    std::int32_t x = 0, y = 0, depth = 0;
    friend constexpr bool operator==(const ScreenPoint&, const ScreenPoint&) = default;
};

ScreenPoint project(const View& view, Vec3 camera_point);

// Guard band: clipping keeps projected points within this many sub-pixels
// of the screen centre (4096 pixels), far inside kMaxRasterCoord.
inline constexpr std::int64_t kGuardBand = std::int64_t{4096} << 4;

// Bits of the planes a camera-space point is outside of: near, then the
// guard band's right, left, top and bottom.
enum ClipBit : std::uint8_t {
    clip_near = 1,
    clip_right = 2,
    clip_left = 4,
    clip_top = 8,
    clip_bottom = 16
};
inline constexpr int kClipPlanes = 5;

// Signed distance-like value of p to clip plane `plane` (0..4): >= 0 inside.
std::int64_t clip_distance(const View& view, Vec3 p, int plane);
std::uint8_t outcode(const View& view, Vec3 p);

} // namespace knot
