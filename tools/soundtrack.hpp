// The sound of a run, whatever makes it: the demo's own synth (the default) or
// a user's music file (--music). Both give 960 stereo samples per video frame,
// so audio frame k belongs to video frame k, and say where the music is at a
// frame (the score's beat and row, or a module's order and row) for the HUD.
// The player, `render --wav` and `render --video` all take their sound here.
#pragma once

#include "effects/demo.hpp"
#include "engine/synth.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace knot::cli {

// Where the music is at a frame. `order` is a module's order (pattern list
// position); it stays -1 for music that has none (the synth, a WAV).
struct MusicPosition {
    std::int64_t beat = 0;
    std::int64_t row = 0;
    int order = -1;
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
std::unique_ptr<Soundtrack> make_soundtrack(const Demo& demo, EvalMode mode, const std::string& music_file);

// Frames from..to inclusive, synth::kFrameValues samples each, in order.
std::vector<std::int16_t> render_soundtrack(Soundtrack& sound, Frame from, Frame to);

} // namespace knot::cli
