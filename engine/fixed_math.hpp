// Fixed-point trigonometry and vectors for the engine: a Q14 sine table over
// binary angles (65536 per turn), int32 vec3 and Q14 mat3, exact integer sqrt.
// Nothing here uses libm, so every compiler computes the same bits.
#pragma once

#include "splines/fixed.hpp"
#include "splines/rounding.hpp" // floor_div

#include <array>
#include <cstdint>
#include <limits>

namespace knot {

// The engine's formats (splines/fixed.hpp names them) under their short names:
// Q14 unit quantities, Q12 positions, Q8 factors.
inline constexpr int kUnitShift = QUnit::shift;
inline constexpr std::int32_t kUnit = QUnit::one;
inline constexpr int kPosShift = QPos::shift;
inline constexpr std::int32_t kPosOne = QPos::one;
inline constexpr int kFactorShift = QFactor::shift;
inline constexpr std::int32_t kFactorOne = QFactor::one;

inline constexpr int kSineBits = 12;
inline constexpr int kSineEntries = 1 << kSineBits;  // one full turn
inline constexpr int kSineFracBits = 16 - kSineBits; // angle bits interpolated between entries

// (v + 2^(s-1)) >> s: round to nearest, halves upward, for s >= 1.
constexpr std::int64_t round_shift(std::int64_t v, int s) {
    return (v + (std::int64_t{1} << (s - 1))) >> s;
}

// a * b >> 14, rounded to nearest (halves up): a Q14 factor applied to a
// value of any format, which keeps that format.
constexpr std::int32_t mul_q14(std::int64_t a, std::int64_t b) {
    return static_cast<std::int32_t>(round_shift(a * b, kUnitShift));
}

// The binary angle of step i of n around a full turn, rounded to nearest.
constexpr Angle step_angle(std::int64_t i, int n) {
    return static_cast<Angle>(floor_div(i * kAngleTurn + n / 2, n));
}
static_assert(step_angle(1, 3) == 21845 && step_angle(1, 6) == 10923);

// A value with `from` fractional bits in `to` fractional bits (0..30 each):
// exact when `to` is finer, rounded to nearest (halves up) when coarser;
// clamped to int32 (a plain track's int16 values never get there).
constexpr std::int32_t requantize(std::int32_t v, int from, int to) {
    std::int64_t r = v;
    if (to > from) r *= std::int64_t{1} << (to - from);
    if (to < from) r = round_shift(r, from - to);
    if (r > std::numeric_limits<std::int32_t>::max())
        return std::numeric_limits<std::int32_t>::max();
    if (r < std::numeric_limits<std::int32_t>::min())
        return std::numeric_limits<std::int32_t>::min();
    return static_cast<std::int32_t>(r);
}
static_assert(requantize(3, 4, 12) == 768);   // 3/16 is 768/4096
static_assert(requantize(-384, 8, 4) == -24); // -1.5
static_assert(requantize(-392, 8, 4) == -24); // -1.53125 rounds to -1.5
static_assert(requantize(-376, 8, 4) == -23); // -1.46875: halves go up
static_assert(requantize(7, 2, 0) == 2 && requantize(6, 2, 0) == 2 && requantize(5, 2, 0) == 1);

// A sum of angles, taken in 64 bits, reduced to one turn [0, 65536): all a
// rotation sees (sin_q14 reads the low 16 bits), and no int32 overflow on
// the way for unwrapped angles of up to 2^30 (16384 turns).
constexpr Angle wrap_angle(std::int64_t a) {
    return static_cast<Angle>(a & (kAngleTurn - 1));
}
static_assert(wrap_angle(-1) == 65535 && wrap_angle(3 * (std::int64_t{1} << 29)) == 0);

namespace detail {

// sin(k * pi/2 / 1024) for k in [0, 1024] by a Taylor series in double.
// Only + - * / are used, which IEEE 754 rounds exactly one way, and the
// table is built at compile time: the same table on every compiler.
constexpr double quarter_sine(int k) {
    const double x = 1.5707963267948966 * k / 1024.0;
    double term = x;
    double sum = x;
    for (int n = 1; n < 12; ++n) {
        term = -term * x * x / double((2 * n) * (2 * n + 1));
        sum += term;
    }
    return sum;
}

constexpr std::array<std::int16_t, kSineEntries> make_sine_table() {
    std::array<std::int16_t, kSineEntries> t{};
    constexpr int q = kSineEntries / 4;
    for (int k = 0; k <= q; ++k) {
        const double v = quarter_sine(k) * kUnit + 0.5;
        const auto s = static_cast<std::int16_t>(static_cast<std::int64_t>(v));
        // Quadrants are mirrored from one computed quarter, so sin(pi - a) == sin(a)
        // and sin(-a) == -sin(a) hold exactly.
        t[k] = s;
        t[2 * q - k] = s;
        if (k > 0) t[(4 * q - k) % kSineEntries] = static_cast<std::int16_t>(-s);
        t[(2 * q + k) % kSineEntries] = static_cast<std::int16_t>(-s);
    }
    return t;
}

} // namespace detail

inline constexpr std::array<std::int16_t, kSineEntries> kSineTable = detail::make_sine_table();
static_assert(kSineTable[0] == 0);
static_assert(kSineTable[kSineEntries / 4] == kUnit);
static_assert(kSineTable[kSineEntries / 8] == 11585); // 16384 / sqrt(2) = 11585.24
static_assert(kSineTable[kSineEntries / 2] == 0);
static_assert(kSineTable[3 * kSineEntries / 4] == -kUnit);

// Q14 sine of a binary angle, linearly interpolated between table entries.
constexpr std::int32_t sin_q14(Angle a) {
    const std::uint32_t u = static_cast<std::uint32_t>(a) & 0xFFFFu;
    const std::uint32_t i = u >> kSineFracBits;
    const std::int32_t f = static_cast<std::int32_t>(u & ((1u << kSineFracBits) - 1));
    const std::int32_t s0 = kSineTable[i];
    const std::int32_t s1 = kSineTable[(i + 1) & (kSineEntries - 1)];
    return s0 + (((s1 - s0) * f + (1 << (kSineFracBits - 1))) >> kSineFracBits);
}
constexpr std::int32_t cos_q14(Angle a) {
    return sin_q14(a + kAngleTurn / 4);
}
static_assert(sin_q14(kAngleTurn / 4) == kUnit);
static_assert(cos_q14(0) == kUnit);
static_assert(sin_q14(-kAngleTurn / 4) == -kUnit);

struct Vec3 {
    std::int32_t x = 0, y = 0, z = 0;
    friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};
static_assert(sizeof(Vec3) == 12);

constexpr Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator-(Vec3 a) {
    return {-a.x, -a.y, -a.z};
}

constexpr std::int64_t dot64(Vec3 a, Vec3 b) {
    return std::int64_t{a.x} * b.x + std::int64_t{a.y} * b.y + std::int64_t{a.z} * b.z;
}

// A 64-bit vector: cross products of Q12 positions need more than 32 bits.
struct Vec3l {
    std::int64_t x = 0, y = 0, z = 0;
};

constexpr Vec3l cross64(Vec3 a, Vec3 b) {
    return {std::int64_t{a.y} * b.z - std::int64_t{a.z} * b.y,
            std::int64_t{a.z} * b.x - std::int64_t{a.x} * b.z,
            std::int64_t{a.x} * b.y - std::int64_t{a.y} * b.x};
}

// Row-major Q14 matrix; rotations have entries in [-16384, 16384].
struct Mat3 {
    std::array<std::array<std::int32_t, 3>, 3> m{};
    friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

constexpr Mat3 identity_mat3() {
    Mat3 r;
    r.m[0][0] = r.m[1][1] = r.m[2][2] = kUnit;
    return r;
}

constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            std::int64_t s = 0;
            for (int k = 0; k < 3; ++k)
                s += std::int64_t{a.m[i][k]} * b.m[k][j];
            r.m[i][j] = static_cast<std::int32_t>(round_shift(s, kUnitShift));
        }
    return r;
}

constexpr Mat3 transpose(const Mat3& a) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[i][j] = a.m[j][i];
    return r;
}

// M v with M in Q14: the result keeps v's format.
constexpr Vec3 operator*(const Mat3& a, Vec3 v) {
    auto row = [&](int i) {
        const std::int64_t s = std::int64_t{a.m[i][0]} * v.x + std::int64_t{a.m[i][1]} * v.y +
                               std::int64_t{a.m[i][2]} * v.z;
        return static_cast<std::int32_t>(round_shift(s, kUnitShift));
    };
    return {row(0), row(1), row(2)};
}
static_assert(identity_mat3() * Vec3{1, -2, 3} == Vec3{1, -2, 3});

// The Q14 unit vector along v (any magnitude up to 2^62); zero stays zero.
constexpr Vec3 normalize_q14(Vec3l v) {
    auto mag = [](std::int64_t c) { return c < 0 ? -c : c; };
    std::int64_t m = mag(v.x);
    if (mag(v.y) > m) m = mag(v.y);
    if (mag(v.z) > m) m = mag(v.z);
    if (m == 0) return {};
    // Bring the largest component into [2^29, 2^30]: the squares then fit in
    // 64 bits and the length keeps 29 significant bits.
    while (m > (std::int64_t{1} << 30)) {
        v = {v.x >> 1, v.y >> 1, v.z >> 1};
        m >>= 1;
    }
    while (m < (std::int64_t{1} << 29)) {
        v = {v.x * 2, v.y * 2, v.z * 2};
        m *= 2;
    }
    const auto len = static_cast<std::int64_t>(
        isqrt64(static_cast<std::uint64_t>(v.x * v.x + v.y * v.y + v.z * v.z)));
    auto unit = [&](std::int64_t c) {
        return static_cast<std::int32_t>(floor_div(c * kUnit + len / 2, len));
    };
    return {unit(v.x), unit(v.y), unit(v.z)};
}
constexpr Vec3 normalize_q14(Vec3 v) {
    return normalize_q14(Vec3l{v.x, v.y, v.z});
}
static_assert(normalize_q14(Vec3{0, -5, 0}) == Vec3{0, -kUnit, 0});
static_assert(normalize_q14(Vec3{3, 4, 0}) == Vec3{9830, 13107, 0});

} // namespace knot
