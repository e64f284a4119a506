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

// The end key of a track: the chord to its single neighbour.
KeyTangents end_tangents(const TangentInput& in) {
    KeyTangents t;
    if (in.has_next) t.out = in.next_delta;
    if (in.has_prev) t.in = in.prev_delta;
    return t;
}

} // namespace

KeyTangents catmull_rom_tangents(const TangentInput& in) {
    check(in);
    if (!in.has_prev || !in.has_next) return end_tangents(in);
    const std::int64_t chord = in.prev_delta + in.next_delta; // p[i+1] - p[i-1]
    const std::int64_t sum = in.prev_length + in.next_length;
    return {div_round(chord * in.prev_length, sum), div_round(chord * in.next_length, sum)};
}

KeyTangents tcb_tangents(const TangentInput& in, const Tcb& tcb) {
    check(in);
    const auto in_range = [](std::int32_t v) { return v >= -kTcbOne && v <= kTcbOne; };
    if (!in_range(tcb.tension) || !in_range(tcb.continuity) || !in_range(tcb.bias))
        throw std::invalid_argument("tcb parameters must be within -1..1");
    // Everything in Q12 (one = 4096): 1-T, 1+C, 1-C, 1+B, 1-B in 0..8192, |C| in 0..4096.
    const Wide one = kTcbOne;
    const Wide one_t = one - tcb.tension;
    const Wide pc = one + tcb.continuity, mc = one - tcb.continuity;
    const Wide pb = one + tcb.bias, mb = one - tcb.bias;
    // Weights of (dprev, dnext), in Q24: out uses (1+C)(1+B), (1-C)(1-B); in
    // uses (1-C)(1+B), (1+C)(1-B).
    const Wide out_prev = pc * pb, out_next = mc * mb, in_prev = mc * pb, in_next = pc * mb;
    KeyTangents t;
    if (!in.has_prev || !in.has_next) {
        // 3D Studio's end key: its one chord d stands for both sides, fp = fn = 1:
        // out = (1-T)/2 [(1+C)(1+B) + (1-C)(1-B)] d = (1-T)(1+CB) d,
        // in  = (1-T)/2 [(1-C)(1+B) + (1+C)(1-B)] d = (1-T)(1-CB) d.
        const Wide den = 2 * one * one * one;
        if (in.has_next)
            t.out = static_cast<std::int64_t>(
                div_round_wide(one_t * (out_prev + out_next) * in.next_delta, den));
        if (in.has_prev)
            t.in = static_cast<std::int64_t>(
                div_round_wide(one_t * (in_prev + in_next) * in.prev_delta, den));
        return t;
    }
    // Interior key: (1-T)/2 [weights . deltas] times fn' (out) or fp' (in), where
    // fn = 2 next / sum, fp = 2 prev / sum, blended towards 1 by |C|:
    // f' = f + |C| - |C| f = (2 (1-|C|) len + |C| sum) / sum.
    // |numerator| < 2^13 * 2^43 * 2^41 = 2^97; the denominator is 2^49 sum.
    const Wide ac = tcb.continuity < 0 ? -tcb.continuity : tcb.continuity;
    const Wide sum = Wide{in.prev_length} + in.next_length;
    const Wide den = 2 * one * one * one * one * sum;
    const Wide fn = 2 * (one - ac) * in.next_length + ac * sum; // fn' * sum, Q12
    const Wide fp = 2 * (one - ac) * in.prev_length + ac * sum;
    const Wide out_num = one_t * (out_prev * in.prev_delta + out_next * in.next_delta) * fn;
    const Wide in_num = one_t * (in_prev * in.prev_delta + in_next * in.next_delta) * fp;
    t.out = static_cast<std::int64_t>(div_round_wide(out_num, den));
    t.in = static_cast<std::int64_t>(div_round_wide(in_num, den));
    return t;
}

KeyTangents auto_clamped_tangents(const TangentInput& in) {
    check(in);
    if (!in.has_prev || !in.has_next) return end_tangents(in);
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
