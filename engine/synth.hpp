// The synth: a score laid out over the parts of the demo (a Song of note
// events), and the renderer that turns it into 960 stereo samples per video
// frame. Audio frame k is a pure function of (song, tracks, mode, k): every
// note is its own voice, rendered from the note's start, so seeking to any
// frame gives the same samples as playing up to it.
#pragma once

#include "engine/score.hpp"
#include "splines/track.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace knot::synth {

// A named part of the demo (a scene), frames inclusive.
struct SongSpan {
    std::string name;
    Frame first = 0;
    Frame last = 0;
};

struct NoteEvent {
    std::int64_t start = 0; // sample
    std::int64_t gate = 0;  // samples the gate is open
    std::int64_t end = 0;   // start + gate + release: silent from here
    std::int32_t velocity = kQ15;
    std::int32_t instrument = 0;
    std::int32_t count = 1; // notes sounding together (a chord): one voice, one filter
    std::array<std::uint8_t, kMaxChord> midi{};
    std::uint32_t seed = 1; // the noise of this note
};

struct Song {
    Score score;
    std::vector<NoteEvent> events; // sorted by start
    std::int64_t longest = 0;      // the longest end - start
    Frame frames = 0;              // the parts' length (the last span's last frame + 1)
};

// Lays the score's sections over the spans (lanes loop until each span ends;
// notes are cut at the span's end, their release rings on).
Song compile_song(const Score& score, const std::vector<SongSpan>& spans);

// The beat and row at a frame, for a HUD: counted from the frame's span start
// would break across parts, so this counts from frame 0.
struct BeatRow {
    std::int64_t beat = 0;
    std::int64_t row = 0;
};
BeatRow beat_row_at(const Score& score, Frame frame);

inline constexpr int kFrameValues = 2 * kSamplesPerFrame; // interleaved left, right

// One sounding note: its event and the state its samples have left behind.
struct Voice {
    std::size_t event = 0;
    std::int64_t pos = 0; // samples rendered since the note started
    std::array<std::uint32_t, kMaxChord> phase{}, phase2{}; // per note of the chord
    Lfsr noise{1};
    Svf svf;
    DcBlock dc;
};

class Renderer {
  public:
    // Binds the instruments' track parameters (throws std::runtime_error
    // naming the score position when a track is missing or not 1-dimensional).
    // `tracks` may be null when the score names no track.
    Renderer(const Song& song, const TrackSet* tracks, EvalMode mode,
             const std::string& score_name);

    // Frame k's 960 stereo samples (interleaved L R) into out[kFrameValues].
    // Frames in order are cheapest; any other frame first re-renders the echo's
    // memory, so the result never depends on what was rendered before.
    void render_frame(Frame k, std::int16_t* out);

  private:
    struct Curve {
        std::int32_t constant = 0;
        std::vector<std::int32_t> per_frame; // empty: constant
        std::int32_t at(Frame f) const;
    };
    struct Bound {
        Curve pulse_width, cutoff, resonance, volume;
    };
    void mix_frame(Frame j);
    void run_voice(Voice& v, std::int64_t from, std::int64_t to, std::int32_t* dry,
                   std::int32_t* send);

    const Song& song_;
    std::vector<Bound> bound_;
    Curve volume_;
    std::vector<Voice> active_;
    std::vector<std::int32_t> dry_;  // this frame, interleaved
    std::vector<std::int32_t> send_; // the echo's input, a ring over the echo's memory
    std::int64_t echo_delay_ = 0;    // samples
    Frame next_ = -1;                // the frame that follows the last one mixed
};

} // namespace knot::synth
