// Automatic key tangents in int64: see tangents.hpp for the formulas.
#include "splines/tangents.hpp"

#include <stdexcept>

namespace knot {

namespace {

constexpr std::int64_t kMaxDelta = 65535;
constexpr std::int64_t kMaxLength = std::int64_t{1} << 26;

void check(const TangentInput& in) {
    const auto bad_delta = [](std::int64_t d) { return d < -kMaxDelta || d > kMaxDelta; };
    const auto bad_length = [](std::int64_t l) { return l < 1 || l > kMaxLength; };
    if (!in.has_prev && !in.has_next)
        throw std::invalid_argument("tangents need at least one neighbouring key");
    if (in.has_prev && (bad_delta(in.prev_delta) || bad_length(in.prev_length)))
        throw std::invalid_argument("previous segment out of the tangent range");
    if (in.has_next && (bad_delta(in.next_delta) || bad_length(in.next_length)))
        throw std::invalid_argument("next segment out of the tangent range");
}

// The end key of a track: the chord to its single neighbour, scaled by
// scale / 4096 (1.0 for catmull-rom and auto-clamped, 1-T for tcb).
KeyTangents end_tangents(const TangentInput& in, std::int64_t scale_q12) {
    KeyTangents t;
    if (in.has_next) t.out = div_round(in.next_delta * scale_q12, kTcbOne);
    if (in.has_prev) t.in = div_round(in.prev_delta * scale_q12, kTcbOne);
    return t;
}

} // namespace

std::int64_t div_round(std::int64_t num, std::int64_t den) {
    std::int64_t q = num / den;
    const std::int64_t r = num % den;
    // |r| < den, so 2|r| cannot overflow for the den used here (< 2^62).
    if (2 * (r < 0 ? -r : r) >= den) q += num < 0 ? -1 : 1;
    return q;
}

KeyTangents catmull_rom_tangents(const TangentInput& in) {
    check(in);
    if (!in.has_prev || !in.has_next) return end_tangents(in, kTcbOne);
    const std::int64_t chord = in.prev_delta + in.next_delta; // p[i+1] - p[i-1]
    const std::int64_t sum = in.prev_length + in.next_length;
    return {div_round(chord * in.prev_length, sum), div_round(chord * in.next_length, sum)};
}

KeyTangents tcb_tangents(const TangentInput& in, const Tcb& tcb) {
    check(in);
    const auto in_range = [](std::int32_t v) { return v >= -kTcbOne && v <= kTcbOne; };
    if (!in_range(tcb.tension) || !in_range(tcb.continuity) || !in_range(tcb.bias))
        throw std::invalid_argument("tcb parameters must be within -1..1");
    const std::int64_t one_t = kTcbOne - tcb.tension; // 0..8192
    if (!in.has_prev || !in.has_next) return end_tangents(in, one_t);
    const std::int64_t pc = kTcbOne + tcb.continuity, mc = kTcbOne - tcb.continuity;
    const std::int64_t pb = kTcbOne + tcb.bias, mb = kTcbOne - tcb.bias;
    // Products in Q36 (< 2^40) rounded to Q16 (< 2^20).
    const auto q16 = [&](std::int64_t c, std::int64_t b) {
        return div_round(one_t * c * b, std::int64_t{1} << 20);
    };
    const std::int64_t out_prev = q16(pc, pb), out_next = q16(mc, mb);
    const std::int64_t in_prev = q16(mc, pb), in_next = q16(pc, mb);
    // Numerators < 2^20 * 2^16 * 2 = 2^37, times a length <= 2^26: < 2^63.
    const std::int64_t sum = (in.prev_length + in.next_length) << 16;
    const std::int64_t out_num = out_prev * in.prev_delta + out_next * in.next_delta;
    const std::int64_t in_num = in_prev * in.prev_delta + in_next * in.next_delta;
    return {div_round(in_num * in.prev_length, sum), div_round(out_num * in.next_length, sum)};
}

KeyTangents auto_clamped_tangents(const TangentInput& in) {
    check(in);
    if (!in.has_prev || !in.has_next) return end_tangents(in, kTcbOne);
    const std::int64_t a = in.prev_delta, b = in.next_delta;
    if (a == 0 || b == 0 || (a < 0) != (b < 0)) return {0, 0};
    const std::int64_t sign = a < 0 ? -1 : 1;
    const std::int64_t ma = a * sign, mb = b * sign;
    // Candidate velocities as fractions num/den (value per frame); take the least.
    std::int64_t num = ma + mb, den = in.prev_length + in.next_length; // catmull-rom
    const auto clamp_to = [&](std::int64_t n, std::int64_t d) {
        if (n * den < num * d) num = n, den = d;
    };
    clamp_to(3 * mb, in.next_length); // out <= 3 * next chord
    clamp_to(3 * ma, in.prev_length); // in  <= 3 * previous chord
    // Rounding is monotone and 3*chord is an integer, so the rounded tangents
    // stay within the box.
    return {sign * div_round(num * in.prev_length, den),
            sign * div_round(num * in.next_length, den)};
}

} // namespace knot
