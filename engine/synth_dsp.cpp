// The synth's building blocks (see synth_dsp.hpp): note pitches, the ADSR
// corners, the filter's coefficients, panning and the limiter's knee.
#include "engine/synth_dsp.hpp"

namespace knot::synth {

namespace {
// round(f * 2^32 / 48000) for MIDI notes 120..131 (C9..B9), f = 440 * 2^((m-69)/12).
constexpr std::array<std::uint32_t, 12> kTopOctave = {
    749115498u,  793660223u,  840853716u,  890853480u,  943826385u,  999949222u,
    1059409297u, 1122405052u, 1189146729u, 1259857073u, 1334772074u, 1414141751u};

std::int32_t clamp32(std::int64_t v, std::int64_t lo, std::int64_t hi) {
    return static_cast<std::int32_t>(v < lo ? lo : v > hi ? hi : v);
}
} // namespace

std::uint32_t note_increment(int midi) {
    if (midi < 0) midi = 0;
    if (midi > 131) midi = 131;
    const int shift = 10 - midi / 12;
    const std::uint32_t top = kTopOctave[static_cast<std::size_t>(midi % 12)];
    if (shift == 0) return top;
    return (top + (1u << (shift - 1))) >> shift; // rounded halving per octave
}

std::int32_t adsr_level(const Adsr& env, std::int64_t n, std::int64_t gate) {
    auto held = [&env](std::int64_t m) -> std::int64_t {
        if (m < 0) return 0;
        if (m < env.attack) return kQ15 * m / env.attack;
        m -= env.attack;
        if (m < env.decay) return kQ15 - (kQ15 - env.sustain) * m / env.decay;
        return env.sustain;
    };
    if (n < gate) return static_cast<std::int32_t>(held(n));
    const std::int64_t m = n - gate;
    if (m >= env.release) return 0;
    return static_cast<std::int32_t>(held(gate) * (env.release - m) / env.release);
}

std::int32_t svf_frequency_q30(std::int32_t cutoff_hz) {
    // x = pi fc / fs in Q30; 2 sin x from its series to x^7 (error < 1e-7 at 8 kHz).
    constexpr std::int64_t kPiOverFsQ46 = 4605623536; // round(pi * 2^46 / 48000)
    const std::int64_t x = (clamp32(cutoff_hz, kMinCutoffHz, kMaxCutoffHz) * kPiOverFsQ46) >> 16;
    const std::int64_t x2 = (x * x) >> 30;
    const std::int64_t x3 = (x2 * x) >> 30;
    const std::int64_t x5 = (x3 * x2) >> 30;
    const std::int64_t x7 = (x5 * x2) >> 30;
    return static_cast<std::int32_t>(2 * (x - x3 / 6 + x5 / 120 - x7 / 5040));
}

std::int32_t svf_damping_q30(std::int32_t resonance_q15) {
    constexpr std::int64_t kMost = 1518500247; // sqrt 2 in Q30
    constexpr std::int64_t kLeast = 107374182; // 0.1 in Q30
    const std::int64_t r = clamp32(resonance_q15, 0, kQ15);
    return static_cast<std::int32_t>(kMost - (kMost - kLeast) * r / kQ15);
}

PanGains pan_gains(std::int32_t pan_q15) {
    const std::int64_t p = clamp32(pan_q15, -kQ15, kQ15) + kQ15;     // 0..65536
    const std::uint32_t angle = static_cast<std::uint32_t>(p << 14); // a quarter turn at 65536
    return {osc_sine(angle + 0x40000000u), osc_sine(angle)};
}

std::int16_t limit_sample(std::int64_t x) {
    constexpr std::int64_t kKnee = 24576;
    constexpr std::int64_t kRoom = 32767 - kKnee;
    constexpr std::int64_t kHuge = std::int64_t{1} << 40;
    const bool negative = x < 0;
    std::int64_t a = negative ? (x < -kHuge ? kHuge : -x) : (x > kHuge ? kHuge : x);
    if (a > kKnee) {
        const std::int64_t d = a - kKnee;
        a = kKnee + kRoom * d / (d + kRoom); // slope 1 at the knee, below 32767 forever
    }
    return static_cast<std::int16_t>(negative ? -a : a);
}

} // namespace knot::synth
