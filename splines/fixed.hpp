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

// A segment parameter t in Q1.15: 0..32768, where 32768 is exactly 1.0.
using Param = std::int32_t;
inline constexpr int kParamShift = 15;
inline constexpr Param kParamOne = Param{1} << kParamShift;
static_assert(kParamOne == 32768);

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
