// The synth's building blocks against independent references: hand-computed
// waves and envelope corners, libm's sin and pow, and a double-precision model
// of the state-variable filter.
#include "engine/synth_dsp.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <tuple>

using namespace knot::synth;

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
double phase_turns(std::uint32_t p) {
    return static_cast<double>(p) / 4294967296.0;
}
} // namespace

TEST_CASE("note_increment: A 440 exactly, every note within 1 of f * 2^32 / 48000") {
    CHECK(note_increment(69) == 39370534u); // round(440 * 2^32 / 48000) = round(39370533.55)
    for (int m = 0; m <= 131; ++m) {
        const double f = 440.0 * std::pow(2.0, (m - 69) / 12.0);
        const double want = f * 4294967296.0 / 48000.0;
        CHECK(std::fabs(static_cast<double>(note_increment(m)) - want) <= 1.0);
    }
    CHECK(note_increment(-5) == note_increment(0));
    CHECK(note_increment(500) == note_increment(131));
}

TEST_CASE("square: exact period, levels and zero mean at any pulse width") {
    // 2^26 a sample: a period of exactly 64 samples.
    const std::uint32_t inc = 1u << 26;
    for (auto [width, high_samples, high, low] :
         {std::tuple{0x80000000u, 32, 32767, -32768}, std::tuple{0x40000000u, 16, 49151, -16384}}) {
        std::uint32_t phase = 0;
        long long sum = 0;
        int highs = 0, edges = 0, last = 0;
        for (int n = 0; n < 6400; ++n) {
            const int v = osc_square(phase, width);
            CHECK((v == high || v == low));
            if (n < 64) highs += v == high;
            if (n > 0 && v != last) ++edges;
            sum += v;
            last = v;
            phase += inc;
        }
        CHECK(highs == high_samples);
        CHECK(edges == 199); // 100 periods: 200 edges, the first not counted
        CHECK(high - low == 65535);
        // Per period: high_samples * high + (64 - high_samples) * low.
        CHECK(sum == 100LL * (high_samples * high + (64 - high_samples) * low));
    }
}

TEST_CASE("saw and triangle: values at the corners of a turn") {
    CHECK(osc_saw(0) == -32768);
    CHECK(osc_saw(0x80000000u) == 0);
    CHECK(osc_saw(0xFFFFFFFFu) == 32767);
    CHECK(osc_triangle(0) == 0);
    CHECK(osc_triangle(0x40000000u) == 32767);  // a quarter: the top
    CHECK(osc_triangle(0xC0000000u) == -32768); // three quarters: the bottom
    // Between the corners it follows the ideal triangle within 1.
    for (std::uint32_t p = 0; p < 0xFFF00000u; p += 0x00100001u) {
        const double t = phase_turns(p);
        const double ideal = t < 0.25 ? 4 * t : t < 0.75 ? 2 - 4 * t : 4 * t - 4; // -1..1
        CHECK(std::fabs(osc_triangle(p) - (ideal * 32767.5 - 0.5)) <= 1.0);
    }
}

TEST_CASE("sine table: within 1.65 of 32767 sin(x) everywhere") {
    double worst = 0;
    for (std::uint32_t p = 0; p < 0xFFF00000u; p += 0x000F0F0Fu) {
        const double want = 32767.0 * std::sin(kTwoPi * phase_turns(p));
        worst = std::max(worst, std::fabs(osc_sine(p) - want));
    }
    // Table rounding (0.5), the interpolation's chord (0.15) and its floor (1).
    CHECK(worst < 1.65);
    CHECK(osc_sine(0) == 0);
    CHECK(osc_sine(0x40000000u) == 32767);
    CHECK(osc_sine(0xC0000000u) == -32767);
}

TEST_CASE("noise LFSR: never stuck, no repeat in a million steps, balanced") {
    Lfsr zero(0);
    CHECK(zero.state == 1u);
    Lfsr a(12345), b(12345), c(54321);
    long long sum = 0;
    std::set<std::uint32_t> seen;
    bool differ = false;
    for (int i = 0; i < 1000000; ++i) {
        const int v = a.next();
        CHECK_FALSE(v != b.next()); // the same seed, the same noise
        differ = differ || v != c.next();
        sum += v;
        if (i < 100000) CHECK(seen.insert(a.state).second);
        if (a.state == 0) FAIL("LFSR reached 0");
    }
    CHECK(differ);
    CHECK(std::llabs(sum / 1000000) < 200); // mean within 0.6% of full scale of 0
}

TEST_CASE("ADSR: levels at given samples (hand-computed)") {
    const Adsr env{100, 100, 16384, 200};
    CHECK(adsr_level(env, 0, 300) == 0);
    CHECK(adsr_level(env, 50, 300) == 16384);  // half way up
    CHECK(adsr_level(env, 100, 300) == 32768); // the top
    CHECK(adsr_level(env, 150, 300) == 24576); // half way down to sustain
    CHECK(adsr_level(env, 250, 300) == 16384); // sustain
    CHECK(adsr_level(env, 300, 300) == 16384); // gate off: release starts here
    CHECK(adsr_level(env, 400, 300) == 8192);  // half released
    CHECK(adsr_level(env, 500, 300) == 0);
    CHECK(adsr_level(env, 100000, 300) == 0);
    // A gate closed during the attack releases from where the attack got to.
    CHECK(adsr_level(env, 50, 50) == 16384);
    CHECK(adsr_level(env, 150, 50) == 8192);
    CHECK(adsr_length(env, 300) == 500);
    // attack 0: full at once; release 0: silent at gate off.
    CHECK(adsr_level({0, 0, kQ15, 0}, 0, 10) == kQ15);
    CHECK(adsr_level({0, 0, kQ15, 0}, 10, 10) == 0);
}

TEST_CASE("filter coefficients: 2 sin(pi fc / fs) and the damping range") {
    for (int hz : {20, 100, 440, 1000, 2500, 5000, 8000}) {
        const double want = 2.0 * std::sin(3.14159265358979323846 * hz / 48000.0) * 1073741824.0;
        CHECK(std::fabs(svf_frequency_q30(hz) - want) <= 16.0); // 1.5e-8 of 1.0
    }
    CHECK(svf_frequency_q30(5) == svf_frequency_q30(20));
    CHECK(svf_frequency_q30(20000) == svf_frequency_q30(8000));
    CHECK(svf_damping_q30(0) == 1518500247);   // sqrt 2
    CHECK(svf_damping_q30(kQ15) == 107374182); // 0.1
}

namespace {
// The same recurrence in double precision with exact coefficients.
struct SvfModel {
    double low = 0, band = 0, high = 0;
    void step(double in, double f, double q) {
        low += f * band;
        high = in - low - q * band;
        band += f * high;
    }
};
} // namespace

TEST_CASE("filter: step response follows a double-precision model") {
    for (const auto& setting :
         {std::pair{200, 0}, std::pair{1000, 16384}, std::pair{3000, 29000}, std::pair{8000, 0}}) {
        // Named copies: CAPTURE's lambda cannot take a structured binding in clang 14.
        const int hz = setting.first, res = setting.second;
        CAPTURE(hz);
        CAPTURE(res);
        const double f = 2.0 * std::sin(3.14159265358979323846 * hz / 48000.0);
        const double q = std::sqrt(2.0) - (std::sqrt(2.0) - 0.1) * res / 32768.0;
        Svf s;
        SvfModel m;
        double worst = 0, peak = 0;
        for (int n = 0; n < 48000; ++n) {
            svf_step(s, 10000, svf_frequency_q30(hz), svf_damping_q30(res));
            m.step(10000.0, f, q);
            worst = std::max(worst, std::fabs(svf_out(s.low) - m.low));
            peak = std::max(peak, m.low);
        }
        CHECK(worst <= 0.005 * peak + 3); // coefficient rounding and truncation only
        CHECK(svf_out(s.low) == 10000);   // unity gain at DC, exactly
    }
}

TEST_CASE("filter: a full-scale resonant square never overflows the state") {
    Svf s;
    std::uint32_t phase = 0;
    for (int n = 0; n < 96000; ++n) {
        svf_step(s, osc_square(phase, 0x80000000u), svf_frequency_q30(8000), svf_damping_q30(kQ15));
        phase += note_increment(100);
        CHECK(std::llabs(s.low) <= (1LL << 32));
    }
}

TEST_CASE("DC blocker: a step decays with the pole's time constant") {
    DcBlock d;
    CHECK(dc_block(d, 10000) == 10000);
    int y = 0;
    for (int n = 1; n <= 4800; ++n)
        y = dc_block(d, 10000);
    // 10000 * R^4800, R = 32735/32768 (about 79.5); truncating R y loses under
    // one Q8 step a sample, at most 1 / (1 - R) = 993 steps = 3.9 in all.
    CHECK(std::abs(y - 10000.0 * std::pow(32735.0 / 32768.0, 4800)) <= 3.9);
    for (int n = 0; n < 96000; ++n)
        y = dc_block(d, 10000);
    CHECK(y == 0);
}

TEST_CASE("pan: equal power, hard left and right") {
    CHECK(pan_gains(0).left == 23170); // round(32767 cos 45 degrees)
    CHECK(pan_gains(0).right == 23170);
    CHECK(pan_gains(-kQ15).left == 32767);
    CHECK(pan_gains(-kQ15).right == 0);
    CHECK(pan_gains(kQ15).left == 0);
    CHECK(pan_gains(kQ15).right == 32767);
}

TEST_CASE("limiter: identity below the knee, never past 32767, odd, monotonic") {
    CHECK(limit_sample(0) == 0);
    CHECK(limit_sample(-1000) == -1000);
    CHECK(limit_sample(24576) == 24576);
    CHECK(limit_sample(32767) == 28671); // 24576 + 8191 * 8191 / 16382
    CHECK(limit_sample(1LL << 50) == 32766);
    CHECK(limit_sample(-(1LL << 50)) == -32766);
    int last = -32767;
    for (long long x = -200000; x <= 200000; x += 7) {
        const int y = limit_sample(x);
        CHECK(y >= last);
        CHECK(y == -limit_sample(-x));
        last = y;
    }
}
