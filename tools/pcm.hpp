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

// Stereo at 48000 Hz, at most max_frames sample frames (longer sound is cut).
// Mono goes to both sides; of more channels the first two are kept (WAV and
// Vorbis put front left and front right first). Another rate is resampled by
// linear interpolation in exact integers: output frame i is the source at
// position p = i * rate / 48000, (s[n] * (48000 - f) + s[n+1] * f) / 48000 for
// n = floor(p) and f the remainder, rounded half up; past the last source
// frame the last one is held. Output length: floor(frames * 48000 / rate).
std::vector<std::int16_t> to_soundtrack_pcm(const Pcm& in, std::int64_t max_frames);

} // namespace knot::cli
