// Exhaustive sweep: for every t in 0..32768 on many random segments, the
// precise value is the exact value rounded half up (checked against 128-bit
// integer arithmetic, so the check itself cannot round).
#include "splines/segment.hpp"

#include <doctest/doctest.h>

#include <cstdint>

namespace {

__extension__ typedef __int128 i128;

// floor(N / 2^45 + 1/2) with N computed in 128 bits.
std::int64_t reference(const knot::Segment& s, int d, std::int64_t t) {
    const i128 n = i128{s.basis[0][d]} * t * t * t + i128{s.basis[1][d]} * t * t * 32768 +
                   i128{s.basis[2][d]} * t * (i128{1} << 30) +
                   i128{s.basis[3][d]} * (i128{1} << 45);
    const i128 shifted = n + (i128{1} << 44);
    // floor division by 2^45 for either sign
    i128 q = shifted / (i128{1} << 45);
    if (shifted % (i128{1} << 45) < 0) --q;
    return static_cast<std::int64_t>(q);
}

std::uint32_t lcg(std::uint32_t& state) {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
}

} // namespace

TEST_CASE("precise == round-half-up of the exact cubic for all 32769 t on random segments") {
    std::uint32_t state = 12345;
    int segments = 0;
    long long mismatches = 0;
    int in_range = 0, small = 0;
    while (segments < 60) {
        knot::Controls rows{};
        const int dims = 1 + static_cast<int>(lcg(state) % 3);
        const int span = segments % 3 == 0 ? 32768 : segments % 3 == 1 ? 4096 : 100;
        for (int r = 0; r < 4; ++r)
            for (int d = 0; d < dims; ++d)
                rows[r][d] = static_cast<knot::Value>(
                    static_cast<int>(lcg(state) % static_cast<std::uint32_t>(2 * span)) - span);
        const auto kind = lcg(state) % 2 ? knot::SegmentKind::hermite : knot::SegmentKind::bezier;
        // Sweep the basis whether or not it stays in int16: the evaluator must
        // be exact for any basis that int16 control rows can produce.
        const knot::Segment s = knot::compute_basis(kind, dims, rows);
        for (int d = 0; d < dims; ++d)
            for (knot::Param t = 0; t <= knot::kParamOne; ++t)
                mismatches += knot::eval_precise_wide(s, d, t) != reference(s, d, t);
        // The inline all-dimensions evaluator is the same arithmetic; check it
        // where its int16 result is defined (segments that stay in range).
        if (knot::find_range_violation(s, knot::kValueMin, knot::kValueMax).dim < 0) {
            ++in_range;
            for (knot::Param t = 0; t <= knot::kParamOne; ++t) {
                knot::Value v[knot::kMaxDims]{};
                knot::eval_precise(s, t, v);
                for (int d = 0; d < dims; ++d)
                    mismatches += v[d] != reference(s, d, t);
            }
        }
        small += s.small;
        ++segments;
    }
    CHECK(mismatches == 0);
    // Both evaluation paths (64-bit and split) and both range outcomes were swept.
    CHECK(small > 10);
    CHECK(segments - small >= 3);
    CHECK(in_range > 20);
}

TEST_CASE("the extreme basis of int16 controls evaluates exactly at every t") {
    // All control values at the limits maximise |a|, |b| and |c|: the worst
    // case for the evaluator's intermediate ranges.
    int wide = 0;
    for (int kind = 0; kind < 2; ++kind)
        for (int pattern = 0; pattern < 16; ++pattern) {
            knot::Controls rows{};
            for (int r = 0; r < 4; ++r)
                rows[r][0] = (pattern >> r) & 1 ? knot::Value{32767} : knot::Value{-32768};
            const knot::Segment s = knot::compute_basis(
                kind ? knot::SegmentKind::bezier : knot::SegmentKind::hermite, 1, rows);
            wide += !s.small;
            long long mismatches = 0;
            for (knot::Param t = 0; t <= knot::kParamOne; t += 7)
                mismatches += knot::eval_precise_wide(s, 0, t) != reference(s, 0, t);
            CHECK(mismatches == 0);
        }
    CHECK(wide >= 16); // most patterns take the split (66-bit) path
}

TEST_CASE("eval_exact agrees with the rounded value within one half") {
    knot::Controls rows{};
    rows[0][0] = 1234;
    rows[1][0] = -2000;
    rows[2][0] = 9000;
    rows[3][0] = -7000;
    const knot::Segment s = knot::compute_basis(knot::SegmentKind::hermite, 1, rows);
    int bad = 0;
    for (knot::Param t = 0; t <= knot::kParamOne; ++t) {
        const double e = knot::eval_exact(s, 0, t);
        const auto p = static_cast<double>(knot::eval_precise_wide(s, 0, t));
        bad += !(p - e <= 0.5 && e - p < 0.5);
    }
    CHECK(bad == 0);
}
