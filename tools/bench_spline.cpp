// Spline evaluation speed: precise and truncating fixed point against GLM's
// float Hermite, on the same 3D segments and the same t values.
#include "tools/bench.hpp"

#include "splines/segment.hpp"
#include "splines/track.hpp"
#include "tools/glm_reference.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace knot::bench {

namespace {

constexpr int kSegments = 64;
constexpr int kDims = 3;
constexpr std::size_t kSequence = 4096; // a multiple of kSampleBatch

// A float Hermite segment: the same rows as a Segment's, in glm::hermite's order.
struct FloatSegment {
    glm::vec3 p0, g0, p1, g1;
};
struct FloatAt {
    const FloatSegment* segment = nullptr;
    Param t = 0;
};

struct Fixture {
    std::vector<Segment> segs;
    std::vector<FloatSegment> floats; // the same values as floats
    // The same (segment, t) sequence for both: t steps by a prime, the segment
    // by one, so no batch repeats a segment at the same t.
    std::vector<SegmentAt> at;
    std::vector<FloatAt> float_at;
};

Fixture make_fixture() {
    Fixture f;
    std::uint32_t state = 2024;
    auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return static_cast<int>((state >> 8) % 8000u) - 4000;
    };
    while (static_cast<int>(f.segs.size()) < kSegments) {
        Controls c{};
        for (int r = 0; r < 4; ++r)
            for (int d = 0; d < kDims; ++d)
                c[r][d] = static_cast<Value>(next());
        f.segs.push_back(make_segment(SegmentKind::hermite, kDims, c));
        auto v = [&](int r) { return glm::vec3(c[r][0], c[r][1], c[r][2]); };
        f.floats.push_back({v(0), v(2), v(1), v(3)});
    }
    for (std::size_t k = 0; k < kSequence; ++k) {
        const auto t = static_cast<Param>((k * 7919) % kParamOne);
        f.at.push_back({&f.segs[k % kSegments], t});
        f.float_at.push_back({&f.floats[k % kSegments], t});
    }
    return f;
}

} // namespace

SplineFigures bench_splines(double seconds) {
    const Fixture f = make_fixture();
    // One call = one batch of kSampleBatch evaluations (one segment at one t,
    // all three dimensions each), handed to eval_precise_batch as the track
    // sampler (sample_frames) hands them, on the path this CPU takes and on
    // the scalar one; the others loop over the same batch.
    constexpr std::size_t n = kSampleBatch;
    std::size_t pos = 0;
    auto next = [&pos] { pos = (pos + n) % kSequence; };
    Value fixed[n * kDims];
    std::int32_t wide[n * kDims];
    glm::vec3 floats[n];
    volatile std::int64_t sink = 0;
    volatile float fsink = 0;
    SplineFigures out;
    const std::vector<double> r = best_rates(
        3 * seconds, 10, 64,
        [&] {
            eval_precise_batch(&f.at[pos], n, kDims, fixed);
            sink = sink + fixed[pos % (n * kDims)];
            next();
        },
        [&] {
            eval_precise_batch(&f.at[pos], n, kDims, fixed, BatchPath::scalar);
            sink = sink + fixed[pos % (n * kDims)];
            next();
        },
        [&] {
            for (std::size_t k = 0; k < n; ++k)
                eval_truncating(*f.at[pos + k].segment, f.at[pos + k].t, &wide[k * kDims]);
            sink = sink + wide[pos % (n * kDims)];
            next();
        },
        [&] {
            for (std::size_t k = 0; k < n; ++k) {
                const FloatSegment& s = *f.float_at[pos + k].segment;
                const float tau =
                    static_cast<float>(f.float_at[pos + k].t) / static_cast<float>(kParamOne);
                floats[k] = glm::hermite(s.p0, s.g0, s.p1, s.g1, tau);
            }
            fsink = fsink + floats[pos % n].x;
            next();
        });
    out.precise_path = batch_path_name(batch_path(kDims));
    out.precise_evals_per_s = r[0] * n;
    out.precise_scalar_evals_per_s = r[1] * n;
    out.truncating_evals_per_s = r[2] * n;
    out.float_evals_per_s = r[3] * n;
    out.precise_vs_float = out.precise_evals_per_s / out.float_evals_per_s;
    (void)sink;
    (void)fsink;
    return out;
}

} // namespace knot::bench
