// Q14 rotation matrices of Euler angles and of quaternions: the one place both
// are made, used by the engine (object and camera rotation) and by the Euler
// keys of orientation tracks, so that an Euler key and the engine's Euler
// rotation are the same matrix to 1 LSB.
#pragma once

#include "splines/quat.hpp"

#include <array>
#include <cstdint>

namespace knot {

// Rows of a rotation, entries Q14 (16384 = 1.0): the engine's Mat3 entries.
using RotationRows = std::array<std::array<std::int32_t, 3>, 3>;

// Rz(rz) Ry(ry) Rx(rx), angles in binary units (65536 a turn, any int32:
// only the angle modulo a turn matters). Q30 CORDIC sines, Q30 products and
// one rounding to Q14, so every entry is within 0.5 LSB (+ 2^-13) of exact.
RotationRows euler_rotation(std::int64_t rx, std::int64_t ry, std::int64_t rz);

// The rotation of a quaternion of any length: R = I + 2 [..] / |q|^2, each
// entry rounded once, so a quaternion a little off unit length still gives a
// rotation. The zero quaternion gives I.
RotationRows quat_rotation(const Quat& q);

// The Q14 key of an orientation track written as Euler angles (yaw about y,
// pitch about x, roll about z, binary units): the exact quaternion rounded
// per component when its quat_rotation is within 1 LSB of euler_rotation(
// pitch, yaw, roll) (about 96% of angles); otherwise, of the Q14 quaternions
// next to it (each component +-1) with |q| within 1 +- 2^-12, the one whose
// matrix is nearest (largest entry difference, then their sum, then the
// fewest components moved). Rounding alone is up to 2 LSB off; this is at
// most 1 (checked over random angles in tests/engine/test_quat_matrix.cpp).
Quat euler_key_quat(std::int64_t yaw, std::int64_t pitch, std::int64_t roll);

} // namespace knot
