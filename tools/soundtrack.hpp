// The sound of a run, whatever makes it: the demo's own synth (the default) or
// a user's music file (--music). Both give 960 stereo samples per video frame,
// so audio frame k belongs to video frame k, and say where the music is at a
// frame (the score's beat and row, or a module's order and row) for the HUD.
// The player, `render --wav` and `render --video` all take their sound here.
#pragma once

#include "effects/demo.hpp"
#include "engine/synth.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace knot::cli {

// Where the music is at a frame. The synth: beat and row counted from frame
// 0. A module: `order` (its pattern list position, else -1 for music that has
// none: the synth, WAV, Ogg), `row` in the pattern, its tempo (`bpm` and
// `speed`, ticks a row; 0 where there is none) and `beat`, the rows played
// since the start / 4 (a tracker's beat). WAV and Ogg: all zero, order -1.
struct MusicPosition {
    std::int64_t beat = 0;
    std::int64_t row = 0;
    int order = -1;
    int bpm = 0;
    int speed = 0;
};

class Soundtrack {
  public:
    virtual ~Soundtrack() = default;
    // Frame k's synth::kFrameValues samples (interleaved L R) into out: a pure
    // function of k, whatever was rendered before. Silence past the music's end.
    virtual void render_frame(Frame k, std::int16_t* out) = 0;
    virtual MusicPosition position(Frame k) const = 0;
    // One line for notes and the HUD, e.g. "the built-in score".
    virtual std::string describe() const = 0;
};

// music_file empty: the demo's synth bound to the demo's tracks, in `mode`.
// Otherwise the file (WAV, Ogg Vorbis or a tracker module, tools/music_file.hpp),
// decoded whole here; a file that cannot be played throws std::runtime_error
// with one line, "FILE: what is wrong".
std::unique_ptr<Soundtrack> make_soundtrack(const Demo& demo, EvalMode mode,
                                            const std::string& music_file);

// Frames from..to inclusive, synth::kFrameValues samples each, in order.
// between (if any) runs before each frame and may throw to give up (a signal).
std::vector<std::int16_t> render_soundtrack(Soundtrack& sound, Frame from, Frame to,
                                            const std::function<void()>& between = {});

} // namespace knot::cli
