// Integer division with a stated rounding, next to the number types of
// fixed.hpp: every place in splines/ that divides and rounds uses these.
#pragma once

#include <cstdint>

namespace knot {

// A 128-bit integer for the few exact products that need more than 64 bits
// (GCC and Clang on 64-bit targets; __extension__ keeps -Wpedantic quiet).
__extension__ typedef __int128 Wide;

// round(num / den), halves away from zero; den > 0 and |num| < 2^62 (so
// 2|r| cannot overflow).
constexpr std::int64_t div_round(std::int64_t num, std::int64_t den) {
    std::int64_t q = num / den;
    const std::int64_t r = num % den;
    if (2 * (r < 0 ? -r : r) >= den) q += num < 0 ? -1 : 1;
    return q;
}

// floor(a / b), b > 0.
constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    // With b > 0 the remainder is negative exactly when a / b rounded up;
    // subtracting the comparison keeps data-dependent signs off the branch predictor.
    return a / b - (a % b < 0);
}

// The same in 128 bits: den > 0, |num| < 2^126.
constexpr Wide div_round_wide(Wide num, Wide den) {
    Wide q = num / den;
    const Wide r = num % den;
    if (2 * (r < 0 ? -r : r) >= den) q += num < 0 ? -1 : 1;
    return q;
}

// floor(a / b), b > 0.
constexpr Wide floor_div_wide(Wide a, Wide b) {
    Wide q = a / b;
    if (a % b != 0 && a < 0) --q;
    return q;
}

// 10^k: k <= 18 for int64, k <= 38 for Wide.
constexpr std::int64_t pow10(int k) {
    std::int64_t p = 1;
    for (int i = 0; i < k; ++i)
        p *= 10;
    return p;
}
constexpr Wide pow10_wide(int k) {
    Wide p = 1;
    for (int i = 0; i < k; ++i)
        p *= 10;
    return p;
}

} // namespace knot
