// Track properties over many deterministic pseudo-random tracks: C1 at keys
// (catmull-rom, tcb with continuity 0) on uneven spacing, auto-clamped never
// overshooting at any frame, linear == spline at key frames, and the binary
// search agreeing with a linear scan.
#include "splines/track.hpp"

#include "test_track_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

using namespace knot;
using knot::test::Rng;

namespace {

Track random_track(Rng& rng, int nkeys, std::int32_t lo, std::int32_t hi, Interp kind,
                   int dims = 1) {
    Track t;
    t.name = std::string("r");
    t.dims = dims;
    Frame f = rng.range(-20, 20);
    for (int i = 0; i < nkeys; ++i) {
        Key k;
        k.frame = f;
        f += rng.range(1, 60); // uneven spacing
        for (int d = 0; d < dims; ++d)
            k.value[static_cast<std::size_t>(d)] = rng.range(lo, hi);
        k.interp = kind;
        t.keys.push_back(k);
    }
    return t;
}

// g0 and g1 (tangents at tau 0 and 1) of a Hermite segment's basis.
std::int64_t start_tangent(const Segment& s, int d) {
    return s.basis[2][static_cast<std::size_t>(d)];
}
std::int64_t end_tangent(const Segment& s, int d) {
    const auto du = static_cast<std::size_t>(d);
    return 3 * std::int64_t{s.basis[0][du]} + 2 * std::int64_t{s.basis[1][du]} + s.basis[2][du];
}

// Both tangents are round(V * length) of one exact velocity V, so
// |g1 * next - g0 * prev| <= (prev + next) / 2.
void check_c1(const Track& t) {
    for (std::size_t i = 1; i + 1 < t.keys.size(); ++i) {
        const std::int64_t prev = t.keys[i].frame - t.keys[i - 1].frame;
        const std::int64_t next = t.keys[i + 1].frame - t.keys[i].frame;
        for (int d = 0; d < t.dims; ++d) {
            const std::int64_t g1 = end_tangent(t.segments[i - 1], d);
            const std::int64_t g0 = start_tangent(t.segments[i], d);
            CHECK(2 * std::llabs(g1 * next - g0 * prev) <= prev + next);
        }
    }
}

} // namespace

TEST_CASE("catmull-rom is C1 in frame time at every interior key") {
    Rng rng(1);
    int built = 0;
    for (int n = 0; n < 200; ++n) {
        Track t = random_track(rng, 3 + n % 12, -8000, 8000, Interp::catmull_rom, 1 + n % 3);
        if (!try_build_track(t).empty()) continue;
        ++built;
        check_c1(t);
    }
    CHECK(built >= 190);
}

TEST_CASE("tcb with continuity 0 is C1 in frame time for any tension and bias") {
    Rng rng(2);
    int built = 0;
    for (int n = 0; n < 200; ++n) {
        Track t = random_track(rng, 3 + n % 12, -8000, 8000, Interp::tcb, 1 + n % 3);
        for (Key& k : t.keys)
            k.tcb = Tcb{rng.range(-4096, 4096), 0, rng.range(-4096, 4096)};
        if (!try_build_track(t).empty()) continue;
        ++built;
        check_c1(t);
    }
    CHECK(built >= 150);
}

TEST_CASE("auto-clamped never leaves the range of a segment's two keys, at any frame") {
    Rng rng(3);
    int built = 0;
    for (int n = 0; n < 300; ++n) {
        // Every third track has plateaus and repeated values.
        const std::int32_t spread = n % 3 == 0 ? 3 : 10000;
        Track t = random_track(rng, 2 + n % 15, -spread, spread, Interp::auto_clamped, 1 + n % 2);
        if (!try_build_track(t).empty()) continue;
        ++built;
        for (std::size_t i = 0; i + 1 < t.keys.size(); ++i)
            for (Frame f = t.keys[i].frame; f <= t.keys[i + 1].frame; ++f) {
                const TrackValue v = sample(t, f, EvalMode::spline);
                for (int d = 0; d < t.dims; ++d) {
                    const auto du = static_cast<std::size_t>(d);
                    const std::int32_t a = t.keys[i].value[du], b = t.keys[i + 1].value[du];
                    CHECK(v[du] >= std::min(a, b));
                    CHECK(v[du] <= std::max(a, b));
                }
            }
    }
    CHECK(built >= 280);
}

TEST_CASE("linear and spline modes agree at every key frame, for every kind") {
    Rng rng(4);
    int built = 0;
    for (int n = 0; n < 200; ++n) {
        Track t = random_track(rng, 2 + n % 10, -6000, 6000, Interp::linear, 1 + n % 4);
        t.angle = n % 5 == 0;
        for (Key& k : t.keys) {
            k.interp = static_cast<Interp>(rng.range(0, kInterpCount - 1));
            for (int d = 0; d < t.dims; ++d) {
                k.tangent_out[static_cast<std::size_t>(d)] = rng.range(-3000, 3000);
                k.tangent_in[static_cast<std::size_t>(d)] = rng.range(-3000, 3000);
            }
            if (k.interp == Interp::tcb)
                k.tcb = Tcb{rng.range(-4096, 4096), rng.range(-4096, 4096), rng.range(-4096, 4096)};
        }
        if (!try_build_track(t).empty()) continue;
        ++built;
        for (const Key& k : t.keys) {
            const TrackValue s = sample(t, k.frame, EvalMode::spline);
            const TrackValue l = sample(t, k.frame, EvalMode::linear);
            CHECK(s == l);
            CHECK(std::equal(s.begin(), s.begin() + t.dims, k.value.begin()));
        }
    }
    CHECK(built >= 150);
}

TEST_CASE("the binary search finds the same segment as a linear scan") {
    Rng rng(5);
    for (int n = 0; n < 50; ++n) {
        Track t = random_track(rng, 1 + n % 20, -5000, 5000, Interp::smooth);
        for (Key& k : t.keys)
            k.interp = static_cast<Interp>(rng.range(0, 2)); // step/linear/smooth
        build_track(t);
        const Frame first = t.keys.front().frame, last = t.keys.back().frame;
        for (Frame f = first - 5; f <= last + 5; ++f) {
            // Reference: scan for the last key at or before f (hold outside).
            const Frame g = std::clamp(f, first, last);
            std::size_t i = 0;
            while (i + 1 < t.keys.size() && t.keys[i + 1].frame <= g)
                ++i;
            std::int32_t expected = t.keys[i].value[0];
            if (i + 1 < t.keys.size() && t.keys[i].interp != Interp::step) {
                const double len = t.keys[i + 1].frame - t.keys[i].frame;
                const double along = g - t.keys[i].frame;
                // t rounded to the nearest 1/32768 (exact in double), a line exact then rounded.
                const auto param = static_cast<Param>(std::floor(along * 32768.0 / len + 0.5));
                if (t.keys[i].interp == Interp::linear) {
                    const double dv = t.keys[i + 1].value[0] - t.keys[i].value[0];
                    expected += static_cast<std::int32_t>(std::floor(dv * along / len + 0.5));
                } else {
                    Value v[kMaxDims] = {};
                    eval_precise(t.segments[i], param, v);
                    expected = v[0];
                }
            }
            CHECK(knot::test::at(t, f) == expected);
        }
    }
}
