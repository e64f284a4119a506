// Decoded sound in any rate and channel count made into the soundtrack's own
// form: 48000 Hz, 16-bit, interleaved stereo. Pure integer code, so a music
// file gives the same samples everywhere (tested against a model in doubles).
#pragma once

#include "engine/synth_dsp.hpp"

#include <cstdint>
#include <vector>

namespace knot::cli {

// Interleaved samples as a decoder gives them.
struct Pcm {
    int rate = 0;                      // Hz, > 0
    int channels = 0;                  // 1..255
    std::vector<std::int16_t> samples; // channels values per sample frame
};

inline constexpr int kMusicRate = synth::kSampleRate; // 48000

// to_soundtrack_pcm a piece at a time: a decoder pushes its frames as it
// makes them, so only the output and a frame of the source are held, however
// high the file's rate (an Ogg file claiming 1 MHz took 4 bytes a source frame,
// gigabytes for ten minutes, before it was resampled). Gives exactly
// to_soundtrack_pcm's samples.
class Resampler {
  public:
    Resampler(int rate, int channels, std::int64_t max_frames); // rate > 0, channels > 0
    // `frames` sample frames of `channels` interleaved values each.
    void push(const std::int16_t* samples, std::int64_t frames);
    // Room for the output of this many source frames (at most max_frames), so
    // the output is not grown by doubling (twice its size for a moment).
    void expect(std::int64_t source_frames);
    bool full() const; // max_frames made: more source changes nothing
    // The output; the last source frame is held to the end.
    std::vector<std::int16_t> finish();

  private:
    void emit(bool last);
    std::int64_t rate_, channels_, max_frames_;
    std::int64_t received_ = 0;        // source frames pushed
    std::int64_t window_start_ = 0;    // the source frame window_[0] and [1] hold
    std::vector<std::int16_t> window_; // source frames still needed, as left, right
    std::vector<std::int16_t> out_;
};

// Stereo at 48000 Hz, at most max_frames sample frames (longer sound is cut).
// Mono goes to both sides; of more channels the first two are kept (WAV and
// Vorbis put front left and front right first). Another rate is resampled by
// linear interpolation in exact integers: output frame i is the source at
// position p = i * rate / 48000, (s[n] * (48000 - f) + s[n+1] * f) / 48000 for
// n = floor(p) and f the remainder, rounded half up; past the last source
// frame the last one is held. Output length: floor(frames * 48000 / rate).
std::vector<std::int16_t> to_soundtrack_pcm(const Pcm& in, std::int64_t max_frames);

} // namespace knot::cli
