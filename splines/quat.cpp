// Quaternion arithmetic and CORDIC trigonometry in int64 (see quat.hpp for
// the formats). Every rounding is a shift or a rounded integer division.
#include "splines/quat.hpp"

#include "splines/tangents.hpp" // div_round

#include <algorithm>
#include <array>

namespace knot {

namespace {

// round(atan(2^-i) * 2^30): the CORDIC's elementary rotations.
constexpr std::array<std::int64_t, 31> kAtan = {
    843314857, 497837829, 263043837, 133525159, 67021687, 33543516, 16775851, 8388437,
    4194283,   2097149,   1048576,   524288,    262144,   131072,   65536,    32768,
    16384,     8192,      4096,      2048,      1024,     512,      256,      128,
    64,        32,        16,        8,         4,        2,        1};
constexpr FineAngle kFineHalfPi = 1686629713; // round(pi/2 * 2^30)
// The rotation-mode CORDIC runs at Q32 (two guard bits over Q30): it starts
// from the reciprocal of its gain, prod 1/sqrt(1 + 2^-2i) = 0.60725293500888.
constexpr int kGuard = 2;
constexpr std::int64_t kInvGain = 2608131498; // round(0.60725293500888 * 2^32)

constexpr std::int64_t shift_round(std::int64_t v, int s) {
    return (v + (std::int64_t{1} << (s - 1))) >> s;
}

std::int64_t magnitude(std::int64_t v) {
    return v < 0 ? -v : v;
}

} // namespace

FineAngle fine_from_binary(std::int64_t binary) {
    // One binary unit is 2 pi / 65536 radians = pi * 2^30 / 2^15 fine units.
    return div_round(binary * kFinePi, 32768);
}

SinCos cordic_sincos(FineAngle a) {
    a = std::clamp(a, -kFineLimit, kFineLimit);
    // a = k pi + z with z in [-pi/2, pi/2): sin and cos change sign with odd k.
    std::int64_t k = (a + kFineHalfPi) / kFinePi;
    if ((a + kFineHalfPi) % kFinePi < 0) --k;
    std::int64_t z = a - k * kFinePi;
    std::int64_t x = kInvGain, y = 0;
    for (int i = 0; i < static_cast<int>(kAtan.size()); ++i) {
        const std::int64_t dx = y >> i, dy = x >> i;
        if (z >= 0)
            x -= dx, y += dy, z -= kAtan[static_cast<std::size_t>(i)];
        else
            x += dx, y -= dy, z += kAtan[static_cast<std::size_t>(i)];
    }
    SinCos r{shift_round(y, kGuard), shift_round(x, kGuard)};
    if (k % 2 != 0) r.sin = -r.sin, r.cos = -r.cos;
    return r;
}

FineAngle cordic_atan2(std::int64_t y, std::int64_t x) {
    if (x == 0 && y == 0) return 0;
    // Scale so that the larger input lies in [2^31, 2^32): every step then
    // keeps 31 significant bits, and the iterations stay below 2^35.
    std::int64_t m = std::max(magnitude(x), magnitude(y));
    while (m >= (std::int64_t{1} << 32))
        x >>= 1, y >>= 1, m >>= 1;
    while (m < (std::int64_t{1} << 31))
        x *= 2, y *= 2, m *= 2;
    FineAngle z = 0;
    if (x < 0) { // rotate into the right half plane first
        const std::int64_t ox = x;
        if (y >= 0)
            x = y, y = -ox, z = kFineHalfPi;
        else
            x = -y, y = ox, z = -kFineHalfPi;
    }
    for (int i = 0; i < static_cast<int>(kAtan.size()); ++i) {
        const std::int64_t dx = y >> i, dy = x >> i;
        if (y > 0)
            x += dx, y -= dy, z += kAtan[static_cast<std::size_t>(i)];
        else
            x -= dx, y += dy, z -= kAtan[static_cast<std::size_t>(i)];
    }
    // The half-plane rotation can land a hair past pi; pi itself belongs here.
    return std::clamp(z, -kFinePi + 1, kFinePi);
}

std::int64_t wide_length(std::int64_t sx, std::int64_t sy, std::int64_t sz) {
    std::int64_t ax = magnitude(sx), ay = magnitude(sy), az = magnitude(sz);
    int shift = 0;
    // Each square below 2^62, their sum below 3 * 2^62 < 2^64.
    while (std::max({ax, ay, az}) >= (std::int64_t{1} << 31))
        ax >>= 1, ay >>= 1, az >>= 1, ++shift;
    const std::uint64_t sum = static_cast<std::uint64_t>(ax * ax) +
                              static_cast<std::uint64_t>(ay * ay) +
                              static_cast<std::uint64_t>(az * az);
    return static_cast<std::int64_t>(isqrt64(sum)) << shift;
}

WideQuat widen(const Quat& q) {
    constexpr std::int64_t k = std::int64_t{1} << (kWideShift - kQuatShift);
    return {q.w * k, q.x * k, q.y * k, q.z * k};
}

Quat narrow(const WideQuat& q) {
    constexpr int s = kWideShift - kQuatShift;
    // Halves away from zero, so that narrow(-q) == -narrow(q).
    const auto r = [](std::int64_t v) {
        return static_cast<std::int32_t>(v < 0 ? -shift_round(-v, s) : shift_round(v, s));
    };
    return {r(q.w), r(q.x), r(q.y), r(q.z)};
}

WideQuat operator*(const WideQuat& a, const WideQuat& b) {
    const auto r = [](std::int64_t v) { return shift_round(v, kWideShift); };
    return {r(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z),
            r(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y),
            r(a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x),
            r(a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w)};
}

WideQuat conjugate(const WideQuat& q) {
    return {q.w, -q.x, -q.y, -q.z};
}

WideQuat negate(const WideQuat& q) {
    return {-q.w, -q.x, -q.y, -q.z};
}

std::int64_t dot(const WideQuat& a, const WideQuat& b) {
    return shift_round(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z, kWideShift);
}

WideQuat normalize(const WideQuat& q) {
    // The length of (w, |xyz|) needs no fourth square: |xyz| first.
    const std::int64_t n = wide_length(q.w, wide_length(q.x, q.y, q.z), 0);
    if (n == 0) return {};
    const auto unit = [n](std::int64_t c) { return div_round(c * kWideOne, n); };
    if (n > 2 * kWideOne) return normalize({q.w / 2, q.x / 2, q.y / 2, q.z / 2});
    return {unit(q.w), unit(q.x), unit(q.y), unit(q.z)};
}

WideVec quat_log(const WideQuat& q) {
    const std::int64_t n = wide_length(q.x, q.y, q.z);
    if (n == 0) return {};
    const FineAngle alpha = cordic_atan2(n, q.w); // in [0, pi]
    return {div_round(alpha * q.x, n), div_round(alpha * q.y, n), div_round(alpha * q.z, n)};
}

WideQuat quat_exp(const WideVec& v) {
    std::int64_t theta = wide_length(v.x, v.y, v.z);
    if (theta == 0) return {};
    const SinCos sc = cordic_sincos(theta);
    WideVec d = v;
    while (theta >= (std::int64_t{1} << 31)) // keep c * sin below 2^61
        d = {d.x / 2, d.y / 2, d.z / 2}, theta /= 2;
    return {sc.cos, div_round(d.x * sc.sin, theta), div_round(d.y * sc.sin, theta),
            div_round(d.z * sc.sin, theta)};
}

WideQuat quat_from_axis_angle(std::int64_t ax, std::int64_t ay, std::int64_t az,
                              std::int64_t angle) {
    // Scale the axis up to about 2^30 first: the length is a floor, exact
    // only to one unit, so a short axis would lose its direction.
    if (ax == 0 && ay == 0 && az == 0) return {};
    while (std::max({magnitude(ax), magnitude(ay), magnitude(az)}) < (std::int64_t{1} << 29))
        ax *= 2, ay *= 2, az *= 2;
    const std::int64_t n = wide_length(ax, ay, az);
    const SinCos sc = cordic_sincos(div_round(fine_from_binary(angle), 2));
    return normalize(
        {sc.cos, div_round(ax * sc.sin, n), div_round(ay * sc.sin, n), div_round(az * sc.sin, n)});
}

WideQuat quat_from_euler(std::int64_t yaw, std::int64_t pitch, std::int64_t roll) {
    // A turn more on any angle is the same rotation with the quaternion
    // negated: each angle is reduced to [-half a turn, half a turn) and the
    // turns counted, so that a and a + 360 degrees give exactly q and -q.
    std::int64_t turns = 0;
    const auto half = [&turns](std::int64_t a) {
        std::int64_t r = a % 65536;
        if (r >= 32768) r -= 65536;
        if (r < -32768) r += 65536;
        turns += (a - r) / 65536;
        return cordic_sincos(div_round(fine_from_binary(r), 2));
    };
    const SinCos x = half(pitch), y = half(yaw), z = half(roll);
    const WideQuat qx{x.cos, x.sin, 0, 0}, qy{y.cos, 0, y.sin, 0}, qz{z.cos, 0, 0, z.sin};
    const WideQuat q = normalize(qz * (qy * qx));
    return turns % 2 == 0 ? q : negate(q);
}

Arc make_arc(const WideQuat& q0, const WideQuat& q1) {
    Arc arc;
    arc.from = q0;
    const WideVec l = quat_log(conjugate(q0) * q1);
    arc.angle = wide_length(l.x, l.y, l.z);
    if (arc.angle > 0)
        arc.axis = {div_round(l.x * kWideOne, arc.angle), div_round(l.y * kWideOne, arc.angle),
                    div_round(l.z * kWideOne, arc.angle)};
    return arc;
}

WideQuat arc_at(const Arc& arc, std::int64_t num, std::int64_t den) {
    if (arc.angle == 0 || num == 0) return arc.from;
    const SinCos sc = cordic_sincos(div_round(arc.angle * num, den));
    const auto r = [](std::int64_t v) { return shift_round(v, kWideShift); };
    const WideQuat step{sc.cos, r(sc.sin * arc.axis.x), r(sc.sin * arc.axis.y),
                        r(sc.sin * arc.axis.z)};
    return arc.from * step;
}

} // namespace knot
