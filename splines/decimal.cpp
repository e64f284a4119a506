// Exact decimal parsing and shortest round-trip formatting for fixed point.
#include "splines/decimal.hpp"

#include "splines/rounding.hpp"

namespace knot {

namespace {

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

} // namespace

DecimalParts parse_decimal_parts(std::string_view text) {
    DecimalParts result;
    std::size_t i = 0;
    bool negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
    const std::size_t int_begin = i;
    while (i < text.size() && is_digit(text[i]))
        ++i;
    std::string_view int_part = text.substr(int_begin, i - int_begin);
    std::string_view frac_part;
    if (i < text.size() && text[i] == '.') {
        const std::size_t frac_begin = ++i;
        while (i < text.size() && is_digit(text[i]))
            ++i;
        frac_part = text.substr(frac_begin, i - frac_begin);
    }
    if (i != text.size() || (int_part.empty() && frac_part.empty())) return result;
    // Leading zeros of the integer part and trailing zeros of the fraction
    // carry no information; what is left must fit the digit budget.
    while (!int_part.empty() && int_part.front() == '0')
        int_part.remove_prefix(1);
    while (!frac_part.empty() && frac_part.back() == '0')
        frac_part.remove_suffix(1);
    std::size_t significant = int_part.size() + frac_part.size();
    if (int_part.empty()) {
        std::size_t z = 0;
        while (z < frac_part.size() && frac_part[z] == '0')
            ++z;
        significant -= z;
    }
    result.significant = static_cast<int>(significant);
    result.frac_digits = static_cast<int>(frac_part.size());
    // Only a number below 1 can have more fraction digits than significant ones.
    if (significant > kMaxDecimalDigits) {
        result.status = DecimalStatus::too_long;
        return result;
    }
    if (frac_part.size() > kMaxFractionDigits) {
        result.status = DecimalStatus::too_precise;
        return result;
    }
    std::int64_t mantissa = 0;
    for (char c : int_part)
        mantissa = mantissa * 10 + (c - '0');
    for (char c : frac_part)
        mantissa = mantissa * 10 + (c - '0');
    result.status = DecimalStatus::ok;
    result.mantissa = negative ? -mantissa : mantissa;
    return result;
}

DecimalResult parse_decimal(std::string_view text, DecimalScale scale) {
    DecimalResult result;
    const DecimalParts parts = parse_decimal_parts(text);
    result.status = parts.status;
    if (parts.status != DecimalStatus::ok) return result;
    const bool negative = parts.mantissa < 0;
    // mantissa < 10^14, num <= 2^15, den * 10^30 < 2^106: all fit Wide.
    const Wide numerator = Wide{negative ? -parts.mantissa : parts.mantissa} * scale.num;
    const Wide denominator = Wide{scale.den} * pow10_wide(parts.frac_digits);
    const Wide magnitude = div_round_wide(numerator, denominator);
    const Wide rest = numerator - magnitude * denominator; // exact - raw, times denominator
    result.exact = rest == 0;
    const int down = rest > 0 ? 1 : rest < 0 ? -1 : 0; // in magnitude
    result.residue = negative ? -down : down;
    result.raw = static_cast<std::int64_t>(negative ? -magnitude : magnitude);
    return result;
}

std::string format_decimal(std::int64_t raw, DecimalScale scale) {
    const bool negative = raw < 0;
    const std::int64_t magnitude = negative ? -raw : raw;
    // 10^-k below one raw step is always enough: num/den <= 32768 needs k <= 5.
    for (int k = 0; k <= 6; ++k) {
        const std::int64_t p = pow10(k);
        const std::int64_t mantissa = div_round(magnitude * scale.den * p, scale.num);
        if (div_round(mantissa * scale.num, scale.den * p) != magnitude) continue;
        // Integer part, then exactly k fraction digits (zero padded).
        std::string text = std::to_string(mantissa / p);
        if (k > 0) {
            const std::string frac = std::to_string(mantissa % p + p); // "1" + k digits
            text += '.';
            text.append(frac, 1, std::string::npos);
        }
        const std::string& digits = text;
        return (negative && mantissa != 0 ? "-" : "") + digits;
    }
    return std::to_string(raw); // unreachable for valid scales
}

} // namespace knot
