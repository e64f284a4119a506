// Timeline conversions in exact integer fractions (see timeline.hpp). The
// intermediate products use 128-bit integers: a bpm with three decimals times
// rows per beat with three decimals times a frame does not fit 64 bits.
#include "splines/timeline.hpp"

#include "splines/decimal.hpp"
#include "splines/rounding.hpp"

#include <algorithm>

namespace knot {

namespace {

constexpr Wide kWideLimit = Wide{1} << 62; // results beyond this are out of range

Wide gcd_wide(Wide a, Wide b) {
    if (a < 0) a = -a;
    while (b != 0) {
        const Wide r = a % b;
        a = b;
        b = r;
    }
    return a == 0 ? 1 : a;
}

Ratio reduce(Wide num, Wide den) {
    const Wide g = gcd_wide(num, den);
    return {static_cast<std::int64_t>(num / g), static_cast<std::int64_t>(den / g)};
}

// num / den as a decimal when it has one of at most kMaxDecimalDigits
// fraction digits, else "".
std::string exact_decimal(Wide num, Wide den) {
    const Ratio r = reduce(num, den);
    std::int64_t d = r.den;
    int twos = 0, fives = 0;
    while (d % 2 == 0)
        d /= 2, ++twos;
    while (d % 5 == 0)
        d /= 5, ++fives;
    const int k = std::max(twos, fives);
    if (d != 1 || k > kMaxDecimalDigits) return "";
    const Wide scaled = Wide{r.num} * (pow10(k) / r.den); // exact: den divides 10^k
    const bool negative = scaled < 0;
    const Wide mag = negative ? -scaled : scaled;
    const Wide p = pow10(k);
    std::string text = std::to_string(static_cast<std::int64_t>(mag / p));
    if (k > 0) {
        const std::string frac = std::to_string(static_cast<std::int64_t>(mag % p + p));
        text += '.';
        text.append(frac, 1, std::string::npos);
    }
    return (negative ? "-" : "") + text;
}

bool parse_ratio(std::string_view text, Wide lo_num, Wide lo_den, std::int64_t hi, Ratio& out) {
    const DecimalParts p = parse_decimal_parts(text);
    if (p.status != DecimalStatus::ok || p.frac_digits > kTimelineDigits) return false;
    const Wide den = pow10(p.frac_digits);
    // lo_num / lo_den <= mantissa / den <= hi
    if (Wide{p.mantissa} * lo_den < lo_num * den || Wide{p.mantissa} > Wide{hi} * den) return false;
    out = reduce(p.mantissa, den);
    return true;
}

} // namespace

Ratio frames_per_beat(const Timeline& tl) {
    return reduce(Wide{60} * tl.fps * tl.bpm.den, tl.bpm.num);
}

Ratio frames_per_row(const Timeline& tl) {
    return reduce(Wide{60} * tl.fps * tl.bpm.den * tl.rows_per_beat.den,
                  Wide{tl.bpm.num} * tl.rows_per_beat.num);
}

std::int64_t row_to_frame(const Timeline& tl, std::int64_t row) {
    const Ratio q = frames_per_row(tl);
    // floor(row q + 1/2)
    return static_cast<std::int64_t>(
        floor_div_wide(Wide{2} * row * q.num + q.den, Wide{2} * q.den));
}

std::int64_t frame_to_row(const Timeline& tl, std::int64_t frame) {
    // floor(r q + 1/2) <= f  <=>  2 r num < (2 f + 1) den  <=>  r <= floor(((2f+1) den - 1) / (2
    // num))
    const Ratio q = frames_per_row(tl);
    return static_cast<std::int64_t>(
        floor_div_wide((Wide{2} * frame + 1) * q.den - 1, Wide{2} * q.num));
}

Ratio frame_to_beat(const Timeline& tl, std::int64_t frame) {
    const Ratio b = frames_per_beat(tl);
    return reduce(Wide{frame} * b.den, b.num);
}

TimeResult parse_time(std::string_view text, const Timeline& tl) {
    TimeResult r;
    using S = TimeResult::Status;
    std::string_view body = text;
    Ratio per{1, 1}; // frames per unit
    if (!body.empty() && body.back() == 's') {
        r.unit = TimeUnit::seconds, per = {tl.fps, 1};
        body.remove_suffix(1);
    } else if (!body.empty() && body.front() == 'b') {
        r.unit = TimeUnit::beats, per = frames_per_beat(tl);
        body.remove_prefix(1);
    } else if (!body.empty() && body.front() == 'r') {
        r.unit = TimeUnit::rows, per = frames_per_row(tl);
        body.remove_prefix(1);
    }
    const bool whole_only = r.unit == TimeUnit::frames || r.unit == TimeUnit::rows;
    if (whole_only && body.find('.') != std::string_view::npos) return r; // malformed
    const DecimalParts p = parse_decimal_parts(body);
    if (p.status == DecimalStatus::too_long) r.status = S::too_long;
    if (p.status == DecimalStatus::too_precise) r.status = S::too_precise;
    if (p.status != DecimalStatus::ok) return r;
    const Wide num = Wide{p.mantissa} * per.num;
    const Wide den = pow10_wide(p.frac_digits) * per.den;
    const Wide below = floor_div_wide(num, den);
    if (below > kWideLimit || below < -kWideLimit) {
        r.status = S::out_of_range;
        return r;
    }
    r.below = static_cast<std::int64_t>(below);
    r.above = r.below + 1;
    if (num % den != 0) {
        r.status = S::off_grid;
        return r;
    }
    r.frame = r.below;
    r.status = S::ok;
    return r;
}

std::string format_time(std::int64_t frame, TimeUnit unit, const Timeline& tl) {
    std::string s;
    switch (unit) {
    case TimeUnit::frames:
        break;
    case TimeUnit::seconds:
        s = exact_decimal(frame, tl.fps);
        if (!s.empty()) s += 's';
        break;
    case TimeUnit::beats: {
        const Ratio b = frames_per_beat(tl);
        s = exact_decimal(Wide{frame} * b.den, b.num);
        if (!s.empty()) s = "b" + s;
        break;
    }
    case TimeUnit::rows: {
        const Ratio q = frames_per_row(tl);
        const Wide n = Wide{frame} * q.den;
        if (n % q.num == 0) s = "r" + std::to_string(static_cast<std::int64_t>(n / q.num));
        break;
    }
    }
    return s.empty() ? std::to_string(frame) : s;
}

bool parse_bpm(std::string_view text, Ratio& out) {
    return parse_ratio(text, 1, 1, kMaxBpm, out);
}

bool parse_rows_per_beat(std::string_view text, Ratio& out) {
    return parse_ratio(text, 1, pow10(kTimelineDigits), kMaxRowsPerBeat, out);
}

std::string format_ratio(const Ratio& r) {
    const std::string s = exact_decimal(r.num, r.den);
    return s.empty() ? std::to_string(r.num) + "/" + std::to_string(r.den) : s;
}

std::string timeline_text(const Timeline& tl) {
    return "fps=" + std::to_string(tl.fps) + " bpm=" + format_ratio(tl.bpm) +
           " rows_per_beat=" + format_ratio(tl.rows_per_beat);
}

} // namespace knot
