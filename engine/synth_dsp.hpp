// The synth's building blocks, integer only: oscillators on a 32-bit phase,
// a seeded noise LFSR, the ADSR envelope, a state-variable low-pass filter,
// equal-power panning and the limiter. Each is a small pure function (or a
// struct with explicit state) so tests can check it against a reference.
#pragma once

#include <array>
#include <cstdint>

namespace knot::synth {

inline constexpr int kSampleRate = 48000;
inline constexpr int kSamplesPerFrame = 960; // 48000 / 50: audio frame k is video frame k
inline constexpr int kQ15 = 32768;           // 1.0 in the synth's Q15 levels

// The phase increment per sample of MIDI note m (0..131; 60 is middle C,
// 69 is A 440 Hz): round(f * 2^32 / 48000), from the top octave by halving.
std::uint32_t note_increment(int midi);

// ---- oscillators: phase is a full turn in 2^32, output -32768..32767 ----
constexpr std::int32_t osc_saw(std::uint32_t phase) {
    return static_cast<std::int32_t>(phase >> 16) - 32768;
}
// A pulse, high while phase < width (width 2^31: a square). Its two levels are
// 65535 apart and placed so the wave has no DC at any width: 65535 - w and -w,
// w = width / 2^16 (a square: +32767 and -32768).
constexpr std::int32_t osc_square(std::uint32_t phase, std::uint32_t width) {
    const std::int32_t w = static_cast<std::int32_t>(width >> 16);
    return phase < width ? 65535 - w : -w;
}
constexpr std::int32_t osc_triangle(std::uint32_t phase) {
    // 0 at phase 0, rising to the top at a quarter turn, as a sine does.
    const std::int32_t p = static_cast<std::int32_t>((phase + 0x40000000u) >> 15); // 0..131071
    const std::int32_t v = p < 65536 ? p : 131071 - p;                             // 0..65535
    return v - 32768;
}

// A sine table of 1024 steps (plus the wrap entry), computed at compile time
// with a Taylor series in double: only + - * /, which IEEE fixes exactly, so
// every compiler gets the same table.
namespace detail {
constexpr double kPi = 3.14159265358979323846;
constexpr int kSineSteps = 1024;
constexpr double taylor_sin(double x) {
    double term = x, sum = x;
    for (int k = 1; k < 30; ++k) {
        term = -term * x * x / ((2.0 * k) * (2.0 * k + 1.0));
        sum += term;
    }
    return sum;
}
constexpr std::array<std::int32_t, kSineSteps + 1> make_sine_table() {
    std::array<std::int32_t, kSineSteps + 1> t{};
    for (int i = 0; i <= kSineSteps; ++i) {
        double x = 2.0 * kPi * i / kSineSteps;
        if (x > kPi) x -= 2.0 * kPi; // the series converges best near 0
        const double v = taylor_sin(x) * 32767.0;
        t[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(v < 0 ? v - 0.5 : v + 0.5);
    }
    return t;
}
inline constexpr std::array<std::int32_t, kSineSteps + 1> kSine = make_sine_table();
} // namespace detail

// Table sine with linear interpolation between the 1024 steps (-32767..32767).
constexpr std::int32_t osc_sine(std::uint32_t phase) {
    const std::uint32_t i = phase >> 22;
    const std::int32_t frac = static_cast<std::int32_t>((phase >> 6) & 0xFFFF); // Q16
    const std::int32_t a = detail::kSine[i], b = detail::kSine[i + 1];
    return a + static_cast<std::int32_t>((static_cast<std::int64_t>(b - a) * frac) >> 16);
}

// Noise: a 32-bit Galois LFSR (taps 32,22,2,1: maximal length), one step per
// sample; the low 16 bits are the sample. A zero seed is replaced by 1.
struct Lfsr {
    std::uint32_t state = 1;
    explicit constexpr Lfsr(std::uint32_t seed) : state(seed ? seed : 1u) {}
    constexpr std::int32_t next() {
        const std::uint32_t lsb = state & 1u;
        state >>= 1;
        if (lsb) state ^= 0x80200003u;
        return static_cast<std::int32_t>(state & 0xFFFFu) - 32768;
    }
};

// ---- ADSR: times in samples, levels in Q15 (32768 = full) ----
struct Adsr {
    std::int64_t attack = 0; // 0 -> full in `attack` samples (0: at once)
    std::int64_t decay = 0;  // full -> sustain in `decay` samples
    std::int32_t sustain = kQ15;
    std::int64_t release = 0; // from the level at gate-off to 0
};
// The level n samples after the note started, the gate open for `gate` samples.
// Straight lines between the corners, each rounded down.
std::int32_t adsr_level(const Adsr& env, std::int64_t n, std::int64_t gate);
// Samples after which the level stays 0.
constexpr std::int64_t adsr_length(const Adsr& env, std::int64_t gate) {
    return gate + env.release;
}

// ---- state-variable filter (Chamberlin), Q30 coefficients ----
// f = 2 sin(pi fc / fs), fc clamped to 20..8000 Hz where the filter is stable.
inline constexpr std::int32_t kMinCutoffHz = 20;
inline constexpr std::int32_t kMaxCutoffHz = 8000;
std::int32_t svf_frequency_q30(std::int32_t cutoff_hz);
// damping q = 1/Q from resonance 0..32768 (Q15): sqrt 2 (no peak) at 0 down to
// 0.1 at full. With f <= 1 and q <= sqrt 2, f^2 + 2fq < 4: the filter is stable.
std::int32_t svf_damping_q30(std::int32_t resonance_q15);

// The state is kept in Q8 of the sample scale (256 = one step of a 16-bit
// sample) and each product rounded, so the filter settles on its input exactly
// instead of on a truncation offset. It is clamped to +-2^24 samples, so
// resonance can never overflow.
struct Svf {
    std::int64_t low = 0;
    std::int64_t band = 0;
    std::int64_t high = 0;
};
// One sample: low += f*band; high = in - low - q*band; band += f*high.
inline void svf_step(Svf& s, std::int32_t in, std::int32_t f_q30, std::int32_t q_q30) {
    constexpr std::int64_t kLimit = std::int64_t{1} << 32;
    constexpr std::int64_t kHalf = std::int64_t{1} << 29;
    auto clamp = [](std::int64_t v) { return v > kLimit ? kLimit : v < -kLimit ? -kLimit : v; };
    s.low = clamp(s.low + ((f_q30 * s.band + kHalf) >> 30));
    s.high = clamp(std::int64_t{in} * 256 - s.low - ((q_q30 * s.band + kHalf) >> 30));
    s.band = clamp(s.band + ((f_q30 * s.high + kHalf) >> 30));
}
// A filter output (Q8 state) as a sample, rounded.
constexpr std::int32_t svf_out(std::int64_t q8) {
    return static_cast<std::int32_t>((q8 + 128) >> 8);
}

// A DC blocker, y[n] = x[n] - x[n-1] + R y[n-1] with R = 32735/32768 (a pole
// at about 7.7 Hz): pulses, sweeps and decaying drums leave no offset in the mix.
// y is kept in Q8; R y is truncated towards zero, so it decays to exactly 0 and
// is biased towards neither sign.
struct DcBlock {
    std::int32_t last_in = 0;
    std::int64_t out_q8 = 0;
};
inline std::int32_t dc_block(DcBlock& d, std::int32_t in) {
    const std::int64_t kept = d.out_q8 * 32735;
    // Towards zero without a branch: add 2^15 - 1 before the shift when negative.
    d.out_q8 = (std::int64_t{in} - d.last_in) * 256 + ((kept + ((kept >> 63) & 32767)) >> 15);
    d.last_in = in;
    return static_cast<std::int32_t>((d.out_q8 + 128) >> 8);
}

// ---- mixer ----
struct PanGains {
    std::int32_t left = kQ15;
    std::int32_t right = kQ15;
};
// pan -32768 (left) .. 32768 (right), equal power: cos/sin of a quarter turn.
PanGains pan_gains(std::int32_t pan_q15);

// The limiter: a soft knee from 24576 up, approaching 32767 but never reaching
// past it, so a loud mix is squashed, not wrapped. Odd: limit(-x) = -limit(x).
std::int16_t limit_sample(std::int64_t x);

} // namespace knot::synth
