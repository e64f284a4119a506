// The number types of knot, defined once. Every fixed-point quantity that
// crosses a module boundary uses one of these aliases.
#pragma once

#include <cstdint>
#include <limits>

namespace knot {

// A control value of a segment or a key: int16, in the Q format of its track.
using Value = std::int16_t;
inline constexpr std::int32_t kValueMin = std::numeric_limits<Value>::min();
inline constexpr std::int32_t kValueMax = std::numeric_limits<Value>::max();

// A fixed-point format: an int32 whose value is raw / 2^Frac, in the spirit of
// fpm's fixed<int32_t, int64_t, Frac> but as constants and conversions rather
// than a wrapper type, so that every product stays visibly 64-bit where it must.
// Each engine quantity's format is named once, below; code writes
// QPos::of(20) or kFactorOne, never a bare 4096 or 256 meaning "one".
template <int Frac> struct QFormat {
    static_assert(Frac >= 1 && Frac <= 16,
                  "a sign, a fraction and at least 15 integer bits in an int32");
    static constexpr int shift = Frac;
    static constexpr std::int32_t one = std::int32_t{1} << Frac;
    static constexpr std::int32_t half = one / 2;

    // n whole units; |n| < 2^(31 - Frac), checked when used in a constant.
    static constexpr std::int32_t of(std::int64_t n) {
        const std::int64_t raw = n * one;
        if (raw < std::numeric_limits<std::int32_t>::min() ||
            raw > std::numeric_limits<std::int32_t>::max())
            throw "QFormat::of: out of the int32 range"; // a compile error in a constant expression
        return static_cast<std::int32_t>(raw);
    }
    // num / den units (den > 0), rounded to nearest, halves up: ratio(7, 4) is 1.75.
    static constexpr std::int32_t ratio(std::int64_t num, std::int64_t den) {
        const std::int64_t scaled = num * one * 2 + den;
        std::int64_t q = scaled / (2 * den);
        if (scaled % (2 * den) < 0) --q; // floor
        return static_cast<std::int32_t>(q);
    }
    // The real value, for tools and tests (never on the way to a pixel).
    static constexpr double to_double(std::int64_t raw) { return static_cast<double>(raw) / one; }
};

// Plain factors: camera zoom, object scale, fades and brightness, blend and fog
// weights: 256 is 1.0.
using QFactor = QFormat<8>;
// Positions (mesh and world) in world units: 1/4096 of a unit is 1/60 pixel
// for an object four units away, finer than the sub-pixel grid.
using QPos = QFormat<12>;
// Unit quantities: sines, rotation-matrix entries, normals, quaternions.
using QUnit = QFormat<14>;
// A segment parameter t: 0..32768, where 32768 is exactly 1.0.
using QParam = QFormat<15>;
// Morph weights: 4096 is all of the target shape.
using QMorph = QFormat<12>;
// Texture coordinates, in repeats of the texture: 65536 is once across it.
using QUv = QFormat<16>;

static_assert(QFactor::one == 256 && QPos::one == 4096 && QUnit::one == 16384 &&
              QParam::one == 32768 && QUv::one == 65536);
static_assert(QPos::of(20) == 81920 && QPos::of(-3) == -12288);
static_assert(QPos::ratio(7, 4) == 7168 && QPos::ratio(-7, 4) == -7168 &&
              QPos::ratio(2, 5) == 1638);
static_assert(QFactor::ratio(1, 3) == 85 && QFactor::ratio(-1, 512) == 0 &&
              QFactor::ratio(-3, 512) == -1);
static_assert(QFactor::to_double(384) == 1.5);

// A segment parameter t in Q1.15 (QParam).
using Param = std::int32_t;
inline constexpr int kParamShift = QParam::shift;
inline constexpr Param kParamOne = QParam::one;

// A basis coefficient: a row of a basis matrix applied to four int16 control
// rows. The largest row weight sum is 12 (Bezier's b row: 3 + 6 + 3), so
// |coefficient| <= 12 * 32768 < 2^19: 20 bits with the sign, an int32.
using Coeff = std::int32_t;

// Binary angle units: 65536 per turn. An angle track can spin many turns, so
// its unwrapped value is 32-bit; only a single segment's span is 16-bit.
using Angle = std::int32_t;
inline constexpr Angle kAngleTurn = 65536;

// The widest number of dimensions a segment or track carries (camera position
// is 3, an RGB fade 3; 8 leaves room without a heap allocation per segment).
inline constexpr int kMaxDims = 8;

// The demo's clock: frames at 50 per second.
using Frame = std::int32_t;
inline constexpr int kFramesPerSecond = 50;

// floor(sqrt(v)), exact for every 64-bit unsigned v.
constexpr std::uint64_t isqrt64(std::uint64_t v) {
    std::uint64_t r = 0;
    std::uint64_t bit = std::uint64_t{1} << 62;
    while (bit > v)
        bit >>= 2;
    while (bit != 0) {
        if (v >= r + bit) {
            v -= r + bit;
            r = (r >> 1) + bit;
        } else {
            r >>= 1;
        }
        bit >>= 2;
    }
    return r;
}
static_assert(isqrt64(0) == 0 && isqrt64(15) == 3 && isqrt64(16) == 4);
static_assert(isqrt64(~std::uint64_t{0}) == 4294967295u);

} // namespace knot
