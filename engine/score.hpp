// The score: the synth's text format (docs/score.md). Instruments, patterns of
// notes on a row grid, and sections that loop patterns through a named part
// of the demo. Parsed with every error as FILE:LINE:COL like track files.
#pragma once

#include "engine/synth_dsp.hpp"
#include "splines/track_file.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace knot::synth {

// The oscillator of an instrument. Names (wave=...) in kWaveNames, same order.
enum class Wave : std::uint8_t { saw, square, triangle, sine, noise };
inline constexpr int kWaveCount = 5;
inline constexpr std::array<const char*, kWaveCount> kWaveNames = {"saw", "square", "triangle",
                                                                   "sine", "noise"};
// Which output of the state-variable filter an instrument takes.
enum class FilterMode : std::uint8_t { off, low, band, high };
inline constexpr int kFilterModeCount = 4;
inline constexpr std::array<const char*, kFilterModeCount> kFilterNames = {"off", "low", "band",
                                                                           "high"};

// A voice parameter that may follow a knot track: `value` in the parameter's
// unit (Q15 or Hz) or, when `track` is set, the track sampled per video frame.
struct Param {
    std::int32_t value = 0;
    std::string track;
    int line = 0;
    int column = 0;
};

struct Instrument {
    std::string name;
    Wave wave = Wave::saw;
    FilterMode filter = FilterMode::low;
    Param pulse_width{kQ15 / 2, {}, 0, 0}; // Q15 fraction of the period (square)
    Param cutoff{kMaxCutoffHz, {}, 0, 0};  // Hz
    Param resonance{0, {}, 0, 0};          // Q15
    Param volume{kQ15 / 2, {}, 0, 0};      // Q15
    std::int32_t env_cutoff = 0;           // Hz added to the cutoff at full envelope
    std::int32_t detune = 0;               // Q15: a second oscillator this much higher in pitch
    std::int32_t noise = 0;                // Q15 share of noise mixed in
    std::int32_t attack_ms = 2, decay_ms = 100, sustain = kQ15, release_ms = 50;
    std::int32_t sweep = 256;      // Q8 pitch multiple at the start (256: none)
    std::int32_t sweep_ms = 0;     // ... falling to 1x in this time
    std::int32_t pan = 0;          // Q15, -1 left .. 1 right
    std::int32_t echo = 0;         // Q15 send to the echo
    bool oneshot = false;          // ignore the note's length (drums)
    std::vector<std::int32_t> arp; // semitone offsets cycled while the note sounds
    std::int32_t arp_ms = 40;
    int line = 0;
    int column = 0;
};

inline constexpr int kMaxChord = 8;
struct PatternNote {
    int row = 0;  // from the pattern's start
    int rows = 0; // how long the gate is open
    std::int32_t velocity = kQ15;
    int count = 0;
    std::array<std::uint8_t, kMaxChord> midi{};
};

struct Pattern {
    std::string name;
    int instrument = 0;
    int step = 1; // rows per token
    int rows = 0; // its length
    std::vector<PatternNote> notes;
    int line = 0;
    int column = 0;
};

// One part of the demo: every lane (a list of patterns) loops from the part's
// first frame to its last. The scene "default" plays in parts no section names.
struct Section {
    std::string scene;
    std::vector<std::vector<int>> lanes;
    int line = 0;
    int column = 0;
};

struct Score {
    std::int64_t bpm_milli = 125000;         // beats per minute, x1000
    std::int64_t rows_per_beat_milli = 8000; // x1000
    Param volume{kQ15 * 3 / 4, {}, 0, 0};    // master, Q15 (up to 2.0)
    std::int32_t echo_rows = 0;              // 0: no echo
    std::int32_t echo_feedback = kQ15 / 2;   // Q15 gain of each repeat over the last
    std::int32_t echo_taps = 3;
    std::vector<Instrument> instruments;
    std::vector<Pattern> patterns;
    std::vector<Section> sections;
};

// Caps that keep hostile input cheap.
inline constexpr int kMaxInstruments = 256;
inline constexpr int kMaxPatterns = 4096;
inline constexpr int kMaxPatternTokens = 4096;
inline constexpr int kMaxLanePatterns = 1024;
inline constexpr int kMaxEchoTaps = 8;

struct ParsedScore {
    Score score;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return diagnostics.empty(); }
};

ParsedScore parse_score(std::string_view text, const std::string& filename);

// The first sample of row r of a part starting at sample 0: floor(r * 48000 * 60 / (bpm *
// rows_per_beat)).
std::int64_t row_sample(const Score& score, std::int64_t row);

} // namespace knot::synth
