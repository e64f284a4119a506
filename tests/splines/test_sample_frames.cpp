// The batched paths: eval_precise_batch against 128-bit integer arithmetic on
// random segments of every dimension count, and sample_frames against an
// exact model of a track (and against sample() where the model would be the
// sampler again: angles, loops, orientations), across batch boundaries.
#include "splines/orientation.hpp"
#include "splines/track.hpp"

#include "test_track_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

using namespace knot;
using knot::test::Rng;

namespace {

__extension__ typedef __int128 i128;

// floor(v + 1/2) of v = a tau^3 + b tau^2 + c tau + d, tau = t / 2^15, in 128 bits.
std::int64_t reference(const Segment& s, int d, std::int64_t t) {
    const auto du = static_cast<std::size_t>(d);
    const i128 n = i128{s.basis[0][du]} * t * t * t + i128{s.basis[1][du]} * t * t * 32768 +
                   i128{s.basis[2][du]} * t * (i128{1} << 30) +
                   i128{s.basis[3][du]} * (i128{1} << 45) + (i128{1} << 44);
    i128 q = n / (i128{1} << 45);
    if (n % (i128{1} << 45) < 0) --q;
    return static_cast<std::int64_t>(q);
}

// floor(num / den) for den > 0.
std::int64_t floor_quotient(std::int64_t num, std::int64_t den) {
    return num / den - (num % den < 0 ? 1 : 0);
}

// A plain track's value at f, held outside its keys: the last key at or
// before f found by a scan, a line rounded once, a curve's t rounded to
// nearest and its segment evaluated by reference().
std::int32_t model(const Track& t, Frame f, EvalMode mode, int d) {
    const auto du = static_cast<std::size_t>(d);
    const Frame g = std::clamp(f, t.keys.front().frame, t.keys.back().frame);
    std::size_t i = 0;
    while (i + 1 < t.keys.size() && t.keys[i + 1].frame <= g)
        ++i;
    const std::int32_t p0 = t.keys[i].value[du];
    const SegmentShape shape = interp_info(t.keys[i].interp).shape;
    if (i + 1 == t.keys.size() || shape == SegmentShape::hold) return p0;
    const std::int64_t along = g - t.keys[i].frame, len = t.keys[i + 1].frame - t.keys[i].frame;
    if (mode == EvalMode::linear || shape == SegmentShape::line) {
        const std::int64_t span = std::int64_t{t.keys[i + 1].value[du]} - p0;
        return static_cast<std::int32_t>(p0 + floor_quotient(2 * span * along + len, 2 * len));
    }
    const auto param = static_cast<std::int64_t>(std::floor(along * 32768.0 / len + 0.5));
    return static_cast<std::int32_t>(reference(t.segments[i], d, param));
}

Track random_plain(Rng& rng, int dims, int keys, std::int32_t lo, std::int32_t hi) {
    static constexpr Interp kinds[] = {Interp::step,        Interp::linear, Interp::smooth,
                                       Interp::catmull_rom, Interp::tcb,    Interp::auto_clamped,
                                       Interp::ramp};
    Track t;
    t.name = "r";
    t.dims = dims;
    Frame f = rng.range(-100, 100);
    for (int i = 0; i < keys; ++i) {
        Key k;
        k.frame = f;
        f += rng.range(1, 90);
        for (int d = 0; d < dims; ++d)
            k.value[static_cast<std::size_t>(d)] = rng.range(lo, hi);
        k.interp = kinds[rng.next() % std::size(kinds)];
        t.keys.push_back(k);
    }
    return t;
}

std::vector<TrackValue> frames_of(const Track& t, Frame first, std::size_t count, EvalMode mode) {
    std::vector<TrackValue> out(count);
    sample_frames(t, first, count, mode, out.data());
    return out;
}

} // namespace

TEST_CASE("eval_precise_batch is the rounded exact cubic for 1 to 6 dimensions, on both paths") {
    if (batch_path(3) != BatchPath::avx2) MESSAGE("this CPU has no AVX2: only the scalar path ran");
    for (const BatchPath path : {BatchPath::scalar, BatchPath::avx2}) {
        const std::string path_name = batch_path_name(path);
        CAPTURE(path_name);
        Rng rng(77);
        long long mismatches = 0, checked = 0;
        int wide_bases = 0; // exact only through the range check's bound (Segment::small)
        for (int round = 0; round < 60; ++round) {
            const int dims = 1 + round % 6;
            const int span = round % 3 == 0 ? 32767 : round % 3 == 1 ? 8000 : 300;
            std::vector<Segment> segs;
            while (segs.size() < 9) {
                Controls rows{};
                for (auto& row : rows)
                    for (int d = 0; d < dims; ++d)
                        row[static_cast<std::size_t>(d)] =
                            static_cast<Value>(rng.range(-span, span));
                const SegmentKind kind =
                    rng.next() % 2 ? SegmentKind::hermite : SegmentKind::bezier;
                try {
                    segs.push_back(make_segment(kind, dims, rows));
                } catch (const SegmentRangeError&) {
                    continue; // leaves int16: no segment to evaluate
                }
                wide_bases += !compute_basis(kind, dims, rows).small;
            }
            // 200 evaluations, t = 0 and 32768 among them, the segments in turn.
            std::vector<SegmentAt> at;
            for (std::int64_t k = 0; k < 200; ++k)
                at.push_back({&segs[static_cast<std::size_t>(k) % segs.size()],
                              static_cast<Param>(k == 199 ? 32768 : (k * 7919) % 32768)});
            // Batches of 1, 2, 3, ... evaluations: the AVX2 path writes four
            // values at a time where they fit, so every batch has an end to get right.
            const std::size_t n_dims = static_cast<std::size_t>(dims);
            constexpr Value kGuard = 0x5a5a;
            std::vector<Value> out(at.size() * n_dims + 4, kGuard);
            for (std::size_t first = 0, len = 1; first < at.size(); first += len, ++len) {
                len = std::min(len, at.size() - first);
                eval_precise_batch(&at[first], len, dims, &out[first * n_dims], path);
            }
            for (std::size_t k = 0; k < at.size(); ++k)
                for (int d = 0; d < dims; ++d) {
                    mismatches += out[k * n_dims + static_cast<std::size_t>(d)] !=
                                  reference(*at[k].segment, d, at[k].t);
                    ++checked;
                }
            for (std::size_t k = at.size() * n_dims; k < out.size(); ++k)
                mismatches += out[k] != kGuard; // nothing written past the batch
        }
        CHECK(mismatches == 0);
        CHECK(checked > 60 * 200);
        CHECK(wide_bases >= 10);
    }
}

TEST_CASE("the batch path: AVX2 for 1 to 4 dimensions where the CPU has it, scalar otherwise") {
    const BatchPath wide = batch_path(1);
#if defined(__x86_64__)
    // The CPU's own answer, asked here rather than through the code under test.
    __builtin_cpu_init();
    CHECK((wide == BatchPath::avx2) == (__builtin_cpu_supports("avx2") != 0));
#else
    CHECK(wide == BatchPath::scalar);
#endif
    for (int dims = 1; dims <= 4; ++dims)
        CHECK(batch_path(dims) == wide);
    for (int dims = 5; dims <= kMaxDims; ++dims)
        CHECK(batch_path(dims) == BatchPath::scalar);
    CHECK(std::string(batch_path_name(BatchPath::avx2)) == "avx2");
    CHECK(std::string(batch_path_name(BatchPath::scalar)) == "scalar");
}

TEST_CASE("a range-checked segment takes the quick form at every t, even with a wide basis") {
    // Smoothstep from -32768 to 32767: a = -131070, b = 196605, |a| + |b| >= 2^18.
    Controls rows{};
    rows[0][0] = -32768;
    rows[1][0] = 32767;
    CHECK_FALSE(compute_basis(SegmentKind::hermite, 1, rows).small);
    const Segment s = make_segment(SegmentKind::hermite, 1, rows);
    CHECK(s.small);
    std::vector<SegmentAt> at;
    for (Param t = 0; t <= kParamOne; ++t)
        at.push_back({&s, t});
    std::vector<Value> out(at.size());
    eval_precise_batch(at.data(), at.size(), 1, out.data());
    long long mismatches = 0;
    for (std::size_t k = 0; k < at.size(); ++k)
        mismatches += out[k] != reference(s, 0, at[k].t);
    CHECK(mismatches == 0);
    CHECK(out[16384] == 0);     // -32768 + 65535 / 2, halves up
    CHECK(out[8192] == -22528); // -32768 + 65535 * 5/32 = -22528.1...
}

TEST_CASE("sample_frames is the exact model at every frame, across batch boundaries") {
    Rng rng(2026);
    int wide_bases = 0;
    int built = 0;
    for (int n = 0; n < 40; ++n) {
        const int dims = 1 + n % 3;
        Track t = random_plain(rng, dims, 2 + n % 9, -4000, 4000);
        if (n % 2) // from one extreme to the other: smooth segments are wide
            for (std::size_t i = 0; i < t.keys.size(); ++i) {
                t.keys[i].interp = i % 3 ? Interp::smooth : Interp::linear;
                for (int d = 0; d < dims; ++d)
                    t.keys[i].value[static_cast<std::size_t>(d)] =
                        (i % 2 ? 1 : -1) * rng.range(27000, 32000);
            }
        if (!try_build_track(t).empty()) continue; // an overshooting curve: not this test's
        ++built;
        for (const Segment& seg : t.segments) {
            bool wide = false;
            for (int d = 0; d < dims; ++d) {
                const auto du = static_cast<std::size_t>(d);
                wide |= std::abs(std::int64_t{seg.basis[0][du]}) +
                            std::abs(std::int64_t{seg.basis[1][du]}) +
                            std::abs(std::int64_t{seg.basis[2][du]}) >=
                        (std::int64_t{1} << 18);
            }
            wide_bases += wide;
        }
        const Frame first = t.keys.front().frame - 70, last = t.keys.back().frame + 70;
        const auto count = static_cast<std::size_t>(last - first + 1);
        for (const EvalMode mode : {EvalMode::spline, EvalMode::linear}) {
            const std::vector<TrackValue> got = frames_of(t, first, count, mode);
            long long bad = 0;
            for (std::size_t k = 0; k < count; ++k)
                for (int d = 0; d < dims; ++d)
                    bad += got[k][static_cast<std::size_t>(d)] !=
                           model(t, first + static_cast<Frame>(k), mode, d);
            CAPTURE(n);
            CHECK(bad == 0);
        }
    }
    CHECK(built >= 30);
    CHECK(wide_bases >= 10); // exact only through the range check's bound (Segment::small)
}

TEST_CASE("sample_frames gives sample()'s value for angle, looping and orientation tracks") {
    Rng rng(99);
    std::vector<Track> tracks;
    for (int n = 0; n < 6; ++n) {
        Track t = random_plain(rng, 1 + n % 3, 3 + n, -20000, 20000);
        t.angle = true;
        t.shortest = n % 2 == 0;
        t.after = Extrapolation::loop;
        t.before = n % 3 == 0 ? Extrapolation::loop : Extrapolation::hold;
        tracks.push_back(t);
    }
    Track o = make_orientation_track("o");
    for (int i = 0; i < 6; ++i)
        o.keys.push_back(make_euler_key(i * 37, rng.range(-32768, 32768), rng.range(-16384, 16384),
                                        rng.range(-32768, 32768),
                                        i % 2 ? Interp::linear : Interp::catmull_rom));
    tracks.push_back(o);
    tracks.push_back(Track{}); // not built: zeros
    int checked = 0;
    for (Track& t : tracks) {
        if (!t.keys.empty() && !try_build_track(t).empty()) continue;
        const Frame first = t.keys.empty() ? 0 : t.keys.front().frame - 200;
        for (const EvalMode mode : {EvalMode::spline, EvalMode::linear}) {
            const std::vector<TrackValue> got = frames_of(t, first, 700, mode);
            long long bad = 0;
            for (std::size_t k = 0; k < got.size(); ++k)
                bad += got[k] != sample(t, first + static_cast<Frame>(k), mode);
            CHECK(bad == 0);
        }
        ++checked;
    }
    CHECK(checked >= 6);
}
