// Decimal text <-> raw fixed-point integers, exactly rounded and without
// floating point, so a track file means the same raw values on every machine.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace knot {

// raw = real * num / den. Q format q: {2^q, 1}; degrees in binary angle units:
// {8192, 45} (65536 / 360); Q12 TCB parameters: {4096, 1}; seconds to frames: {50, 1}.
// num must be 1..32768 and den 1..45.
struct DecimalScale {
    std::int64_t num = 1;
    std::int64_t den = 1;
};

// Significant digits (leading zeros, and trailing zeros of the fraction, do
// not count), and digits after the point (0.000001 has 6 and one significant).
inline constexpr int kMaxDecimalDigits = 14;
inline constexpr int kMaxFractionDigits = 30;

// too_long: more than kMaxDecimalDigits significant digits; too_precise: more
// than kMaxFractionDigits digits after the point (trailing zeros aside).
enum class DecimalStatus { ok, malformed, too_long, too_precise };

struct DecimalResult {
    DecimalStatus status = DecimalStatus::malformed;
    std::int64_t raw = 0;
    bool exact = false; // the decimal is exactly raw, no rounding happened
    // The sign of (exact value - raw), in raw units: -1 when raw was rounded
    // up from the decimal, +1 when rounded down, 0 when exact. Lets a caller
    // check a range before rounding (1.0001 is above 1 even if it rounds to 1).
    int residue = 0;
};

// A decimal as an exact fraction: value = mantissa / 10^frac_digits (sign in
// mantissa), trailing zeros of the fraction dropped. Same grammar and limits
// as parse_decimal.
struct DecimalParts {
    DecimalStatus status = DecimalStatus::malformed;
    std::int64_t mantissa = 0; // |mantissa| < 10^14
    int frac_digits = 0;       // 0..kMaxFractionDigits
    int significant = 0;       // significant digits (filled for too_long too)
};
DecimalParts parse_decimal_parts(std::string_view text);

// Grammar: [+-] digits [. digits] or [+-] . digits. Rounds to nearest, halves
// away from zero, exactly (128-bit integers).
DecimalResult parse_decimal(std::string_view text, DecimalScale scale);

// The shortest decimal that parse_decimal turns back into raw (|raw| <= 2^40).
std::string format_decimal(std::int64_t raw, DecimalScale scale);

} // namespace knot
