// Unit quaternions in fixed point, for orientation tracks: the Q14 sample type
// (16384 = 1.0, w x y z), a Q30 working format, and the integer trigonometry
// (CORDIC) that slerp and squad are made of. No floating point, no libm: the
// same bits on every compiler and optimisation level.
#pragma once

#include "splines/fixed.hpp"

#include <cstdint>

namespace knot {

// A sampled orientation: a unit quaternion w x y z in Q14, |q| within
// 1 +- 2^-12. q and -q are the same rotation.
inline constexpr int kQuatShift = 14;
inline constexpr std::int32_t kQuatOne = std::int32_t{1} << kQuatShift;
static_assert(kQuatOne == 16384);
struct Quat {
    std::int32_t w = kQuatOne, x = 0, y = 0, z = 0;
    friend constexpr bool operator==(const Quat&, const Quat&) = default;
};
static_assert(sizeof(Quat) == 16);

// The working format: Q30 in int64. Products of two unit Q30 numbers are
// below 2^61 and a sum of four of them below 2^63, so a quaternion product
// never overflows; rounding to Q14 at the end hides the Q30 steps.
inline constexpr int kWideShift = 30;
inline constexpr std::int64_t kWideOne = std::int64_t{1} << kWideShift;
static_assert(kWideShift - kQuatShift == 16);
struct WideQuat {
    std::int64_t w = kWideOne, x = 0, y = 0, z = 0;
    friend constexpr bool operator==(const WideQuat&, const WideQuat&) = default;
};
// A rotation vector: the log of a unit quaternion, half the rotation angle
// times the unit axis, in Q30 radians.
struct WideVec {
    std::int64_t x = 0, y = 0, z = 0;
    friend constexpr bool operator==(const WideVec&, const WideVec&) = default;
};

// Fine angles: Q30 radians, int64.
using FineAngle = std::int64_t;
inline constexpr FineAngle kFinePi = 3373259426; // round(pi * 2^30)
// Fine angles handled by the CORDIC: |a| up to 2^36 (64 radians).
inline constexpr FineAngle kFineLimit = FineAngle{1} << 36;

// Binary angle units (65536 per turn) to fine angles, rounded.
FineAngle fine_from_binary(std::int64_t binary);

// sin and cos in Q30 by a 31-step rotation-mode CORDIC after reduction to
// [-pi/2, pi/2]; |a| <= kFineLimit. Error below 2^-25 (32 Q30 units).
struct SinCos {
    std::int64_t sin = 0, cos = kWideOne;
};
SinCos cordic_sincos(FineAngle a);

// atan2(y, x) in (-pi, pi] by a vectoring-mode CORDIC; 0 for (0, 0). Any
// int64 inputs with |y|, |x| <= 2^62. Error below 2^-26 radians.
FineAngle cordic_atan2(std::int64_t y, std::int64_t x);

// floor(sqrt(sx^2 + sy^2 + sz^2)) for any components up to 2^62, exactly
// when they are below 2^31 and to 2^-30 relative otherwise.
std::int64_t wide_length(std::int64_t sx, std::int64_t sy, std::int64_t sz);

WideQuat widen(const Quat& q);
// Rounded to Q14 (halves away from zero, so narrow(-q) == -narrow(q));
// callers normalise first.
Quat narrow(const WideQuat& q);

WideQuat operator*(const WideQuat& a, const WideQuat& b); // Hamilton product, Q30
WideQuat conjugate(const WideQuat& q);
WideQuat negate(const WideQuat& q);
std::int64_t dot(const WideQuat& a, const WideQuat& b); // Q30
// q / |q| in Q30; the zero quaternion becomes the identity.
WideQuat normalize(const WideQuat& q);

// log of a unit quaternion, (0, alpha * axis) with alpha in [0, pi]; exp of
// a rotation vector. exp(log(q)) == q to the CORDIC's error.
WideVec quat_log(const WideQuat& q);
WideQuat quat_exp(const WideVec& v);

// The unit quaternion of a rotation about an axis (any length but zero) by
// an angle in binary units: (cos a/2, sin a/2 * axis/|axis|); |component| < 2^31.
WideQuat quat_from_axis_angle(std::int64_t ax, std::int64_t ay, std::int64_t az,
                              std::int64_t angle);

// The orientation of Euler angles in binary units, in the engine's order:
// rotate about x by pitch, then about y by yaw, then about z by roll, i.e.
// the rotation matrix Rz(roll) Ry(yaw) Rx(pitch) of rotation_xyz(pitch, yaw,
// roll). Written in a track file as "yaw pitch roll".
WideQuat quat_from_euler(std::int64_t yaw, std::int64_t pitch, std::int64_t roll);

// A slerp from q0 prepared once: q(u) = q0 exp(u * log(q0^-1 q1)).
struct Arc {
    WideQuat from;
    WideVec axis;        // unit axis of the log, Q30 (zero when angle is 0)
    FineAngle angle = 0; // |log(q0^-1 q1)|: half the rotation angle
};
// No hemisphere flip: the arc goes the way q0 and q1 are given.
Arc make_arc(const WideQuat& q0, const WideQuat& q1);
// The point a fraction u = num/den of the way (0 <= num <= den, den >= 1).
WideQuat arc_at(const Arc& arc, std::int64_t num, std::int64_t den);

// One segment of an orientation track: the slerp between its keys, and for
// squad the slerp between its inner control points a (leaving the first key)
// and b (arriving at the second): squad(u) = slerp(keys(u), inner(u), 2u(1-u)).
struct SquadSegment {
    Arc keys;
    Arc inner;
    bool squad = false;
};

} // namespace knot
