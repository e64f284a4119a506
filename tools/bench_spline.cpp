// Spline evaluation speed: precise and truncating fixed point against GLM's
// float Hermite, on the same 3D segments and the same t values.
#include "tools/bench.hpp"

#include "splines/segment.hpp"
#include "tools/glm_reference.hpp"

#include <cstdint>
#include <vector>

namespace knot::bench {

namespace {

constexpr int kSegments = 64;
constexpr int kDims = 3;

struct Fixture {
    std::vector<Controls> rows;
    std::vector<Segment> segs;
    std::vector<glm::vec3> p0, p1, g0, g1; // the same values as floats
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
        f.rows.push_back(c);
        auto v = [&](int r) { return glm::vec3(c[r][0], c[r][1], c[r][2]); };
        f.p0.push_back(v(0));
        f.p1.push_back(v(1));
        f.g0.push_back(v(2));
        f.g1.push_back(v(3));
    }
    return f;
}

} // namespace

SplineFigures bench_splines(double seconds) {
    const Fixture f = make_fixture();
    volatile std::int64_t sink = 0;
    volatile float fsink = 0;
    // One evaluation = one segment at one t, all three dimensions.
    Param t = 0;
    int i = 0;
    auto step = [&] {
        t = (t + 7919) & 32767;
        i = (i + 1) & (kSegments - 1);
    };
    SplineFigures out;
    const std::vector<double> r = best_rates(
        3 * seconds, 10, 4096,
        [&] {
            Value v[kMaxDims]{};
            eval_precise(f.segs[static_cast<std::size_t>(i)], t, v);
            sink = sink + v[0] + v[1] + v[2];
            step();
        },
        [&] {
            std::int32_t v[kMaxDims]{};
            eval_truncating(f.segs[static_cast<std::size_t>(i)], t, v);
            sink = sink + v[0] + v[1] + v[2];
            step();
        },
        [&] {
            const auto k = static_cast<std::size_t>(i);
            const glm::vec3 v = glm::hermite(f.p0[k], f.g0[k], f.p1[k], f.g1[k],
                                             static_cast<float>(t) / static_cast<float>(kParamOne));
            fsink = fsink + v.x + v.y + v.z;
            step();
        });
    out.precise_evals_per_s = r[0];
    out.truncating_evals_per_s = r[1];
    out.float_evals_per_s = r[2];
    out.precise_vs_float = out.precise_evals_per_s / out.float_evals_per_s;
    (void)sink;
    (void)fsink;
    return out;
}

} // namespace knot::bench
